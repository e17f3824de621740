"""The ``momask`` generator from the fixture checkpoints folder: lengths, files it reads, errors, the command."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from harmon.cli import main
from harmon.errors import CheckpointError, InputError
from harmon.evaluate.contract import check_contract
from harmon.io.motion_file import load_robot_motion
from harmon.motion.generators import get_generator
from harmon.motion.generators.learned.momask import MomaskGenerator
from harmon.robots import load_robot
from tests.learned_cases import CHECKPOINTS, CLIP, MODEL_NAME, RES_NAME, VQ_NAME, need_fixtures


def _options(**extra):
    return {"checkpoints": CHECKPOINTS, "model_name": MODEL_NAME, "res_name": RES_NAME, "clip": CLIP, **extra}


@pytest.fixture(scope="module")
def generator() -> MomaskGenerator:
    need_fixtures()
    return get_generator("momask", **_options())


def _edit(tmp_path, folder, old, new):
    root = tmp_path / "t2m"
    shutil.copytree(CHECKPOINTS, root)
    opt = root / folder / "opt.txt"
    opt.write_text(opt.read_text().replace(old, new))
    return root


def test_opt_files_declare_the_models(generator):
    assert (
        generator.vq_name == VQ_NAME and generator.vq.config.nb_code == 32 and generator.vq.config.num_quantizers == 6
    )
    assert generator.masked.config.share_weight is False and generator.residual.config.share_weight is True
    assert (generator.steps, generator.guidance, generator.gumbel) == (18, 4.0, False)


def test_length_comes_from_the_estimator_or_the_duration_and_the_seed_repeats(generator):
    drawn = generator.generate("a man jumps.", seed=5)
    again = generator.generate("a man jumps.", seed=5)
    assert np.array_equal(drawn.human.joints, again.human.joints)
    assert drawn.plan["length"] == "length estimator" and drawn.human.num_frames == 4 * drawn.plan["tokens"]
    given = generator.generate("a man jumps.", duration=3.0, seed=5)
    assert given.plan["tokens"] == 15 and given.human.num_frames == 60 and given.plan["length"] == "given"
    other = generator.generate("a man jumps.", duration=3.0, seed=6)
    assert np.abs(given.human.joints - other.human.joints).max() > 0.01
    plan = given.plan
    assert plan["model_name"] == MODEL_NAME and plan["res_name"] == RES_NAME and plan["vq_name"] == VQ_NAME
    assert plan["steps"] == 18 and plan["guidance"] == 4.0 and plan["residual_guidance"] == 5.0 and plan["seed"] == 5
    assert set(plan["timing"]) == {"load_s", "text_s", "sample_s"}
    capped = generator.generate("a man jumps.", duration=15.0, seed=5)
    assert capped.plan["tokens"] == 49 and "capped" in capped.notes[0]


def test_mismatched_vq_names_and_architectures_are_reported(tmp_path):
    need_fixtures()
    root = _edit(tmp_path, RES_NAME, f"vq_name: {VQ_NAME}", "vq_name: rvq_other")
    with pytest.raises(InputError, match="vq_name 'rvq_other' differs from the masked transformer's"):
        MomaskGenerator(**_options(checkpoints=root))
    shutil.rmtree(root)
    root = _edit(tmp_path, MODEL_NAME, "n_layers: 2", "n_layers: 3")
    with pytest.raises(
        CheckpointError, match=r"first missing key 'seqTransEncoder\.layers\.2\.self_attn\.in_proj_weight'"
    ):
        MomaskGenerator(**_options(checkpoints=root))


def test_without_the_length_estimator_a_duration_is_needed(tmp_path):
    need_fixtures()
    root = tmp_path / "t2m"
    shutil.copytree(CHECKPOINTS, root, ignore=shutil.ignore_patterns("finest.tar"))
    generator = MomaskGenerator(**_options(checkpoints=root))
    assert generator.generate("a man jumps.", duration=1.0).human.num_frames == 20
    with pytest.raises(InputError, match="no such MoMask length estimator"):
        generator.generate("a man jumps.")


def _run(args, capsys):
    code = main(args)
    return code, capsys.readouterr().err


def test_harmon_generate_with_momask_writes_a_contract_motion(tmp_path, capsys):
    need_fixtures()
    out = tmp_path / "out"
    args = ["generate", "a man jumps.", "--generator", "momask", "--checkpoints", str(CHECKPOINTS), "--clip", str(CLIP)]
    args += ["--model-name", MODEL_NAME, "--res-name", RES_NAME, "--duration", "3", "--seed", "2", "--no-render"]
    code, err = _run([*args, "--out", str(out)], capsys)
    assert code == 0, err
    motion = load_robot_motion(out)
    assert motion.num_frames == 60 and motion.text == "a man jumps."
    plan = json.loads((out / "plan.json").read_text())
    assert plan["generator"] == "momask" and plan["plan"]["tokens"] == 15 and plan["plan"]["seed"] == 2
    contract = check_contract(motion, load_robot("gr1t1"))
    assert contract.passed, contract.summary()  # random weights float; the retargeter keeps them grounded


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ([], "the momask generator needs --checkpoints"),
        (
            ["--checkpoints", "CHECKPOINTS"],
            f"{'t2m_nlayer8_nhead6_ld384_ff1024_cdp0.1_rvq6ns'}/opt.txt: MoMask's opt.txt is missing",
        ),
        (["--checkpoints", "MISSING"], "no such MoMask checkpoints folder"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, message, tmp_path, capsys):
    need_fixtures()
    paths = {"CHECKPOINTS": str(CHECKPOINTS), "MISSING": str(tmp_path / "nothing")}
    args = [paths.get(a, a) for a in args]
    code, err = _run(
        ["generate", "x", "--generator", "momask", "--clip", str(CLIP), *args, "--out", str(tmp_path / "o")], capsys
    )
    assert code == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_masked_steps_are_reported_for_a_progress_bar():
    need_fixtures()
    calls: list[tuple[int, int]] = []
    generator = MomaskGenerator(**_options(steps=5), progress=lambda done, total: calls.append((done, total)))
    generator.generate("a man jumps.", duration=1.0)
    assert calls == [(i, 5) for i in range(1, 6)]
