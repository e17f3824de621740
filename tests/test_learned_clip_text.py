"""CLIP's text tower from the fixtures' TorchScript archive: float32 and MDM's float16 path."""

from __future__ import annotations

import pytest
import torch

from harmon.errors import InputError, MissingDependencyError
from harmon.motion.generators.learned.clip_text import encode, load_clip_text, resolve_clip_path
from tests.learned_cases import (
    CLIP,
    FORWARD,
    MDM_MODEL,
    assert_close,
    mdm_cases,
    momask_cases,
    need_fixtures,
    tensor,
)


def test_float32_features_equal_the_reference_for_both_token_layouts():
    need_fixtures()
    encoder = load_clip_text(CLIP)
    assert (encoder.width, encoder.heads, len(encoder.transformer.resblocks), encoder.context) == (64, 1, 2, 77)
    assert_close(encode(encoder, tensor(mdm_cases()["text_tokens"]).long()), mdm_cases()["text_embed_fp32"], FORWARD)
    assert_close(encode(encoder, tensor(momask_cases()["text_tokens"]).long()), momask_cases()["text_embed"], FORWARD)


def test_mdm_float16_path_reproduces_mdm_text_embedding():
    need_fixtures()
    encoder = load_clip_text(CLIP, half=True)
    assert encoder.text_projection.dtype == torch.float16 and encoder.ln_final.weight.dtype == torch.float32
    features = encode(encoder, tensor(mdm_cases()["text_tokens"]).long())
    # the README's bound for float16 on another CPU; this CPU reproduces it exactly
    assert_close(features, mdm_cases()["text_embed"][0], 5e-3)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_a_plain_state_dict_file_gives_the_same_features(tmp_path):
    need_fixtures()
    archive = torch.jit.load(str(CLIP), map_location="cpu")
    torch.save(archive.state_dict(), tmp_path / "clip_state.pt")
    tokens = tensor(momask_cases()["text_tokens"]).long()
    assert torch.equal(encode(load_clip_text(tmp_path / "clip_state.pt"), tokens), encode(load_clip_text(CLIP), tokens))


def test_missing_clip_file_says_which_file_and_where_users_get_it(tmp_path, monkeypatch):
    need_fixtures()
    monkeypatch.setenv("HOME", str(tmp_path))
    with pytest.raises(MissingDependencyError, match=r"ViT-B-32\.pt.*~/\.cache/clip/.*--clip PATH"):
        resolve_clip_path(None)
    (tmp_path / ".cache" / "clip").mkdir(parents=True)
    (tmp_path / ".cache" / "clip" / "ViT-B-32.pt").write_bytes(CLIP.read_bytes())
    assert resolve_clip_path(None) == tmp_path / ".cache" / "clip" / "ViT-B-32.pt"


def test_a_file_that_is_not_clip_is_an_input_error(tmp_path):
    need_fixtures()
    (tmp_path / "junk.pt").write_text("not a model")
    with pytest.raises(InputError, match="neither a TorchScript CLIP archive nor a state dict"):
        load_clip_text(tmp_path / "junk.pt")
    with pytest.raises(InputError, match="not a CLIP model: it has no 'token_embedding.weight'"):
        load_clip_text(MDM_MODEL)
