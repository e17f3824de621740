"""Malformed predicates fail with an error naming the prompt id and the field."""

from __future__ import annotations

import pytest

from harmon.evaluate.parse import PredicateError, parse_predicate, parse_predicates
from harmon.evaluate.predicates import Holds, Not, Oscillates
from harmon.robots import get_spec

KEYPOINTS = tuple(get_spec("gr1t1").keypoints)


def test_every_dev_prompt_parses(shared_eval):
    import json

    for line in (shared_eval / "dev_prompts.jsonl").read_text().splitlines():
        raw = json.loads(line)
        preds = parse_predicates(raw["preds"], raw["id"], KEYPOINTS)
        assert len(preds) == len(raw["preds"])


def test_parsed_types_carry_their_parameters():
    pred = parse_predicate(
        {
            "type": "not",
            "pred": {
                "type": "holds",
                "lhs": "pos.right_hand.z",
                "op": ">",
                "rhs": "pos.right_shoulder.z",
                "for": 0.5,
                "offset": 0.1,
            },
        },
        "d02",
        KEYPOINTS,
    )
    assert isinstance(pred, Not) and isinstance(pred.pred, Holds)
    assert pred.pred.seconds == 0.5 and pred.pred.condition.offset == 0.1
    assert pred.describe() == "not (holds pos.right_hand.z > pos.right_shoulder.z + 0.1 for 0.5 s)"
    osc = parse_predicate(
        {"type": "oscillates", "signal": "head.pitch", "min_reversals": 2, "min_amplitude": 8}, "d07", KEYPOINTS
    )
    assert isinstance(osc, Oscillates) and osc.when is None and osc.min_amplitude == 8.0


@pytest.mark.parametrize(
    "raw, field, needle",
    [
        ({"type": "hold", "lhs": "time", "op": ">", "rhs": 1, "for": 1}, "preds[0].type", "valid: holds"),
        ({"type": "holds", "lhs": "time", "op": ">", "rhs": 1}, "preds[0]", "missing key 'for'"),
        ({"type": "holds", "lhs": "time", "op": ">=", "rhs": 1, "for": 1}, "preds[0].op", "'>' or '<'"),
        ({"type": "holds", "lhs": "time", "op": ">", "rhs": 1, "for": "1s"}, "preds[0].for", "number"),
        ({"type": "holds", "lhs": "pos.nose.z", "op": ">", "rhs": 1, "for": 1}, "preds[0].lhs", "K: pelvis"),
        ({"type": "max", "signal": "torso.pitch", "min": 20, "mni": 3}, "preds[0].mni", "unknown key"),
        ({"type": "delta_final", "signal": "root.x"}, "preds[0]", "needs 'min', 'max'"),
        ({"type": "episodes", "lhs": "time", "op": "<", "rhs": 1, "min": 2.5}, "preds[0].min", "integer"),
        (
            {
                "type": "oscillates",
                "signal": "head.yaw",
                "min_reversals": 2,
                "min_amplitude": 15,
                "when": {"lhs": "head.yaw", "op": ">", "rhs": "curl.left_toe"},
            },
            "preds[0].when.rhs",
            "unknown signal",
        ),
        ({"type": "any", "preds": []}, "preds[0].preds", "non-empty"),
        ({"type": "not", "pred": {"type": "max", "signal": "root.q", "min": 1}}, "preds[0].pred.signal", "root.x"),
    ],
)
def test_malformed_predicates_name_prompt_and_field(raw, field, needle):
    with pytest.raises(PredicateError) as info:
        parse_predicates([raw], "d42", KEYPOINTS)
    message = str(info.value)
    assert info.value.prompt == "d42" and info.value.field == field
    assert message.startswith(f"prompt d42: {field}:") and needle in message, message
    assert "\n" not in message


def test_preds_must_be_a_list():
    with pytest.raises(PredicateError, match="preds: must be a list"):
        parse_predicates({"type": "max"}, "d01", KEYPOINTS)
