"""The ``mdm`` generator from the fixture checkpoint: options, files it reads, errors, and ``harmon generate``."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
import torch

from harmon.cli import main
from harmon.errors import CheckpointError, InputError
from harmon.evaluate.contract import check_contract
from harmon.io.motion_file import load_robot_motion
from harmon.motion.generators import get_generator
from harmon.motion.generators.learned.mdm import MdmGenerator, parse_args, stats_folder
from harmon.robots import load_robot
from tests.learned_cases import CLIP, HUMANML3D, MDM, MDM_MODEL, need_fixtures

ARGS = json.loads((MDM / "args.json").read_text()) if (MDM / "args.json").is_file() else {}


def _options(**extra):
    return {"model": MDM_MODEL, "clip": CLIP, "humanml3d": HUMANML3D, **extra}


@pytest.fixture(scope="module")
def generator() -> MdmGenerator:
    need_fixtures()
    return get_generator("mdm", **_options(steps=10))


def _copy(tmp_path, **changes):
    folder = tmp_path / "save" / "tiny"
    folder.mkdir(parents=True)
    shutil.copy(MDM_MODEL, folder / MDM_MODEL.name)
    (folder / "args.json").write_text(json.dumps({**ARGS, **changes}))
    return folder / MDM_MODEL.name


def test_args_json_declares_what_runs(generator):
    assert generator.model.config.latent_dim == 64 and len(generator.model.seqTransEncoder.layers) == 2
    assert generator.schedule.num_steps == 10 and generator.args.diffusion_steps == 50 and generator.guidance == 2.5
    for key, value in [("arch", "trans_dec"), ("dataset", "kit"), ("text_encoder_type", "bert")]:
        with pytest.raises(InputError, match=f"{key} '{value}' is not supported"):
            parse_args({**ARGS, key: value}, "args.json")
    with pytest.raises(InputError, match="prefix-completion"):
        parse_args({**ARGS, "context_len": 20, "pred_len": 40}, "args.json")
    with pytest.raises(InputError, match="option 'latent_dim' is missing"):
        parse_args({k: v for k, v in ARGS.items() if k != "latent_dim"}, "args.json")


def test_generated_motion_is_reproducible_and_recorded(generator):
    a = generator.generate("a man jumps.", duration=2.0, seed=1)
    b = generator.generate("a man jumps.", duration=2.0, seed=1)
    c = generator.generate("a man jumps.", duration=2.0, seed=2)
    assert a.human.num_frames == 40 and a.human.fps == 20.0 and a.human.text == "a man jumps."
    assert np.array_equal(a.human.joints, b.human.joints)
    assert np.abs(a.human.joints - c.human.joints).max() > 0.01
    plan = a.plan
    assert plan["checkpoint"] == str(MDM_MODEL) and plan["steps"] == 10 and plan["trained_steps"] == 50
    assert plan["guidance"] == 2.5 and plan["seed"] == 1 and plan["device"] == "cpu" and plan["frames"] == 40
    assert set(plan["timing"]) == {"load_s", "text_s", "sample_s"}
    long = generator.generate("a man jumps.", duration=12.0, seed=1)
    assert long.human.num_frames == 196 and "capped at 9.8 s" in long.notes[0]


def test_statistics_are_found_beside_the_checkpoint_or_in_mdms_dataset_folder(tmp_path):
    need_fixtures()
    model = _copy(tmp_path)
    with pytest.raises(InputError, match="Mean.npy and Std.npy.*pass --humanml3d DIR"):
        stats_folder(model, None)
    dataset = tmp_path / "dataset" / "HumanML3D"  # MDM's layout: save/NAME/model.pt beside dataset/HumanML3D
    dataset.mkdir(parents=True)
    for name in ("Mean.npy", "Std.npy"):
        shutil.copy(HUMANML3D / name, dataset / name)
    assert stats_folder(model, None) == dataset
    assert stats_folder(model, "given") == type(dataset)("given")


def test_ema_checkpoints_load_the_averaged_weights(tmp_path):
    need_fixtures()
    model = _copy(tmp_path, use_ema=True)
    state = torch.load(MDM_MODEL, weights_only=True)
    noisy = {k: v + 1.0 for k, v in state.items()}
    torch.save({"model": noisy, "model_avg": state}, model)
    loaded = MdmGenerator(**_options(model=model)).model.embed_text.weight
    assert torch.equal(loaded, state["embed_text.weight"])
    (model.parent / "args.json").write_text(json.dumps({**ARGS, "use_ema": False}))
    assert torch.equal(MdmGenerator(**_options(model=model)).model.embed_text.weight, noisy["embed_text.weight"])


def test_a_checkpoint_of_another_architecture_names_its_first_missing_and_unexpected_keys(tmp_path):
    need_fixtures()
    model = _copy(tmp_path, layers=3)
    with pytest.raises(CheckpointError, match=r"layers\.2\.self_attn\.in_proj_weight' \(12 missing\)"):
        MdmGenerator(**_options(model=model))
    state = torch.load(MDM_MODEL, weights_only=True)
    state["embed_txt.weight"] = state.pop("embed_text.weight")
    torch.save(state, model)
    (model.parent / "args.json").write_text(json.dumps(ARGS))
    with pytest.raises(CheckpointError) as info:
        MdmGenerator(**_options(model=model))
    assert "first missing key 'embed_text.weight'" in str(info.value)
    assert "first unexpected key 'embed_txt.weight'" in str(info.value)


def _run(args, capsys):
    code = main(args)
    return code, capsys.readouterr().err


def test_harmon_generate_with_mdm_writes_a_contract_motion_and_repeats_with_the_seed(tmp_path, capsys):
    need_fixtures()
    outs = [tmp_path / n for n in ("a", "b")]
    for out in outs:
        args = ["generate", "a man jumps.", "--generator", "mdm", "--model", str(MDM_MODEL), "--clip", str(CLIP)]
        args += ["--humanml3d", str(HUMANML3D), "--steps", "10", "--duration", "3", "--seed", "4", "--no-render"]
        code, err = _run([*args, "--out", str(out)], capsys)
        assert code == 0, err
    a, b = (load_robot_motion(o) for o in outs)
    assert a.num_frames == 60 and np.array_equal(a.joint_pos, b.joint_pos)
    assert np.load(outs[0] / "human_motion.npy").shape == (60, 22, 3)
    plan = json.loads((outs[0] / "plan.json").read_text())
    assert plan["generator"] == "mdm" and plan["plan"]["steps"] == 10 and plan["plan"]["seed"] == 4
    assert plan["plan"]["checkpoint"] == str(MDM_MODEL) and plan["plan"]["timing"]["sample_s"] > 0
    contract = check_contract(a, load_robot("gr1t1"))
    assert contract.passed, contract.summary()  # random weights float; the retargeter keeps them grounded


@pytest.mark.parametrize(
    ("setup", "message"),
    [
        ("no_args", "args.json is missing"),
        ("no_clip", "ViT-B-32.pt not found) needs OpenAI's CLIP ViT-B/32 weights"),
        ("bad_keys", "does not match the declared architecture"),
        ("no_model", "the mdm generator needs --model"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(setup, message, tmp_path, capsys, monkeypatch):
    need_fixtures()
    args = ["generate", "x", "--generator", "mdm", "--humanml3d", str(HUMANML3D), "--out", str(tmp_path / "out")]
    if setup == "no_args":
        (tmp_path / "alone").mkdir()
        shutil.copy(MDM_MODEL, tmp_path / "alone" / MDM_MODEL.name)
        args += ["--model", str(tmp_path / "alone" / MDM_MODEL.name), "--clip", str(CLIP)]
    elif setup == "no_clip":
        monkeypatch.setenv("HOME", str(tmp_path))
        args += ["--model", str(MDM_MODEL)]
    elif setup == "bad_keys":
        args += ["--model", str(_copy(tmp_path, latent_dim=128)), "--clip", str(CLIP)]
    code, err = _run(args, capsys)
    assert code == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_sampling_steps_are_reported_for_a_progress_bar():
    need_fixtures()
    calls: list[tuple[int, int]] = []
    generator = MdmGenerator(**_options(steps=4), progress=lambda done, total: calls.append((done, total)))
    generator.generate("a man jumps.", duration=1.0)
    assert calls == [(1, 4), (2, 4), (3, 4), (4, 4)]


def test_harmon_eval_runs_the_prompts_through_mdm(tmp_path, capsys):
    """Every prompt generated by the checkpoint and checked (random weights: random motion, judged as any other)."""
    need_fixtures()
    prompts = tmp_path / "prompts.jsonl"
    lines = [{"id": "up", "text": "a person raises the right hand", "preds": []}]
    lines.append({"id": "jump", "text": "a man jumps.", "preds": []})
    prompts.write_text("".join(json.dumps(line) + "\n" for line in lines))
    args = ["eval", str(prompts), "--out", str(tmp_path / "out"), "--generator", "mdm", "--model", str(MDM_MODEL)]
    args += ["--clip", str(CLIP), "--humanml3d", str(HUMANML3D), "--steps", "5", "--duration", "2", "--mode", "none"]
    code, err = _run(args, capsys)
    results = json.loads((tmp_path / "out" / "results.json").read_text())
    assert code == 0, err
    assert [(r["id"], r["error"]) for r in results["prompts"]] == [("up", None), ("jump", None)]
    assert results["options"]["generator"] == "mdm" and results["options"]["generator_options"]["model"] == str(
        MDM_MODEL
    )
    for name in ("up", "jump"):
        plan = json.loads((tmp_path / "out" / name / "plan.json").read_text())
        assert plan["generator"] == "mdm" and plan["plan"]["steps"] == 5
        assert load_robot_motion(tmp_path / "out" / name).num_frames == 40  # 2 s at 20 fps


def test_learned_flags_are_refused_in_eval_without_a_learned_generator(tmp_path, capsys):
    prompts = tmp_path / "prompts.jsonl"
    prompts.write_text(json.dumps({"id": "a", "text": "a person waves", "preds": []}) + "\n")
    code, err = _run(["eval", str(prompts), "--out", str(tmp_path / "out"), "--steps", "5"], capsys)
    assert code == 2 and err.count("\n") == 1 and "--steps: applies only with --generator mdm or momask" in err, err
    assert not (tmp_path / "out").exists()


def test_harmon_eval_loads_the_checkpoint_once_for_all_prompts(tmp_path, capsys):
    need_fixtures()
    prompts = tmp_path / "prompts.jsonl"
    prompts.write_text(
        "".join(json.dumps({"id": f"p{k}", "text": "a man jumps.", "preds": []}) + "\n" for k in range(3))
    )
    args = ["eval", str(prompts), "--out", str(tmp_path / "out"), "--generator", "mdm", "--model", str(MDM_MODEL)]
    args += ["--clip", str(CLIP), "--humanml3d", str(HUMANML3D), "--steps", "3", "--duration", "1", "--mode", "none"]
    assert _run(args, capsys)[0] == 0
    loads = [
        json.loads((tmp_path / "out" / f"p{k}" / "plan.json").read_text())["plan"]["timing"]["load_s"] for k in range(3)
    ]
    assert loads[0] > 0 and loads[1:] == [0.0, 0.0], loads
