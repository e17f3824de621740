"""MoMask's length estimator on the fixtures, and seeded length draws."""

from __future__ import annotations

import torch

from harmon.motion.generators.learned.checkpoints import load_matching
from harmon.motion.generators.learned.length_estimator import LengthEstimator
from tests.learned_cases import CHECKPOINTS, FORWARD, assert_close, load_state, momask_cases, need_fixtures, tensor


def _estimator() -> LengthEstimator:
    need_fixtures()
    path = CHECKPOINTS / "length_estimator" / "model" / "finest.tar"
    module = LengthEstimator()
    load_matching(module, load_state(path, ["estimator"]), str(path), "length estimator")
    return module.eval()


def test_logits_and_probabilities_equal_the_reference():
    c, estimator = momask_cases(), _estimator()
    with torch.no_grad():
        logits = estimator(tensor(c["lenest_text_embed"]))
    assert_close(logits, c["lenest_logits"], FORWARD)
    assert_close(torch.softmax(logits, -1), c["lenest_probs"], FORWARD)


def test_drawn_lengths_follow_the_seed_and_stay_in_range():
    c, estimator = momask_cases(), _estimator()
    text = tensor(c["lenest_text_embed"])
    with torch.no_grad():
        a = estimator.sample(text, torch.Generator().manual_seed(1))
        b = estimator.sample(text, torch.Generator().manual_seed(1))
        many = torch.stack([estimator.sample(text, torch.Generator().manual_seed(s)) for s in range(20)])
    assert torch.equal(a, b) and a.shape == (2,)
    assert int(many.min()) >= 0 and int(many.max()) < 50 and len(set(many[:, 0].tolist())) > 1
