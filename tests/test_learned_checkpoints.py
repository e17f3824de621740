"""Reading option dumps and checkpoints: values, and one-line errors naming what does not match."""

from __future__ import annotations

import pytest
import torch
from torch import nn

from harmon.errors import CheckpointError, InputError
from harmon.motion.generators.learned.checkpoints import (
    load_matching,
    load_torch_file,
    pick_state_dict,
    read_args_json,
    read_opt_txt,
)
from tests.learned_cases import CHECKPOINTS, MDM_MODEL, MODEL_NAME, VQ_NAME, need_fixtures


def test_opt_txt_values_are_read_as_momask_reads_them():
    need_fixtures()
    vq = read_opt_txt(CHECKPOINTS / VQ_NAME)
    assert vq["nb_code"] == 32 and vq["num_quantizers"] == 6 and vq["shared_codebook"] is False
    assert vq["vq_norm"] == "None" and vq["lr"] == pytest.approx(2e-4) and vq["milestones"] == "[150000, 250000]"
    assert read_opt_txt(CHECKPOINTS / MODEL_NAME)["vq_name"] == VQ_NAME


def test_missing_option_files_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="opt.txt is missing"):
        read_opt_txt(tmp_path)
    (tmp_path / "model.pt").write_bytes(b"")
    with pytest.raises(InputError, match="args.json is missing: it must lie beside the checkpoint"):
        read_args_json(tmp_path / "model.pt")
    (tmp_path / "args.json").write_text("{not json")
    with pytest.raises(InputError, match="cannot be read as JSON"):
        read_args_json(tmp_path / "model.pt")
    (tmp_path / "opt.txt").write_text("------------ Options -------------\nname only\n")
    with pytest.raises(InputError, match="line 2 is not 'key: value'"):
        read_opt_txt(tmp_path)


class Small(nn.Module):
    def __init__(self, width: int = 3) -> None:
        super().__init__()
        self.first = nn.Linear(2, width)
        self.second = nn.Linear(width, 1)


def test_key_mismatch_names_the_first_missing_and_unexpected_keys():
    state = Small().state_dict()
    state["renamed.weight"] = state.pop("second.weight")
    with pytest.raises(CheckpointError) as info:
        load_matching(Small(), state, "ckpt.pt", "Small width 3")
    message = str(info.value)
    assert "first missing key 'second.weight' (1 missing)" in message
    assert "first unexpected key 'renamed.weight' (1 unexpected)" in message and "Small width 3" in message
    assert info.value.missing == ["second.weight"] and info.value.unexpected == ["renamed.weight"]
    with pytest.raises(CheckpointError, match=r"'first.weight' has shape \(4, 2\), expected \(3, 2\)"):
        load_matching(Small(), Small(4).state_dict(), "ckpt.pt", "Small width 3")


def test_matching_state_loads_and_ignored_prefixes_are_dropped():
    source, target = Small(), Small()
    state = {**source.state_dict(), "clip_model.token_embedding.weight": torch.zeros(1)}
    load_matching(target, state, "ckpt.pt", "Small", ignore=("clip_model.",))
    assert torch.equal(target.first.weight, source.first.weight)


@pytest.mark.filterwarnings("ignore:Detected pickle protocol")
def test_unreadable_checkpoints_and_wrong_containers(tmp_path):
    (tmp_path / "broken.pt").write_bytes(b"\x80\x04garbage")
    with pytest.raises(InputError, match="cannot be read as a PyTorch checkpoint"):
        load_torch_file(tmp_path / "broken.pt", "checkpoint")
    with pytest.raises(InputError, match="no such MDM checkpoint"):
        load_torch_file(tmp_path / "absent.pt", "MDM checkpoint")
    with pytest.raises(CheckpointError, match="has no 'vq_model' or 'net' entry"):
        pick_state_dict({"ep": 0}, ["vq_model", "net"], "net_best_fid.tar")
    need_fixtures()
    state = pick_state_dict(load_torch_file(MDM_MODEL, "checkpoint"), [], str(MDM_MODEL))
    assert len(state) == 36 and not isinstance(state["embed_text.weight"], nn.Parameter)
