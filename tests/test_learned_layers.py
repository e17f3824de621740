"""Shared transformer pieces against torch's own layers with the same weights, and the encoding table."""

from __future__ import annotations

import torch
from torch import nn

from harmon.motion.generators.learned.layers import EncoderLayer, SelfAttention, padding_bias, sinusoid_table
from tests.learned_cases import CHECKPOINTS, MODEL_NAME, load_state, need_fixtures


def _randomised(module: nn.Module, seed: int) -> nn.Module:
    generator = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for p in module.parameters():
            p.copy_(torch.randn(p.shape, generator=generator) * 0.3)
    return module.eval()


def test_self_attention_equals_torch_multihead_attention_with_padding():
    torch.manual_seed(0)
    reference = _randomised(nn.MultiheadAttention(32, 4), 1)
    ours = SelfAttention(32, 4)
    ours.load_state_dict(reference.state_dict())
    x = torch.randn(3, 7, 32)  # (B, L, D)
    padded = torch.zeros(3, 7, dtype=torch.bool)
    padded[1, 5:] = True
    expected = reference(x.transpose(0, 1), x.transpose(0, 1), x.transpose(0, 1), key_padding_mask=padded)[0]
    got = ours(x, padding_bias(padded, x.dtype))
    torch.testing.assert_close(got, expected.transpose(0, 1), atol=1e-5, rtol=0)


def test_encoder_layer_equals_torch_post_norm_gelu_layer():
    reference = _randomised(nn.TransformerEncoderLayer(32, 4, 64, dropout=0.1, activation="gelu"), 2)
    ours = EncoderLayer(32, 4, 64)
    ours.load_state_dict(reference.state_dict())
    x = torch.randn(2, 9, 32)
    padded = torch.zeros(2, 9, dtype=torch.bool)
    padded[0, 6:] = True
    expected = reference(x.transpose(0, 1), src_key_padding_mask=padded).transpose(0, 1)
    torch.testing.assert_close(ours(x, padding_bias(padded, x.dtype)), expected, atol=1e-5, rtol=0)


def test_sinusoid_table_equals_the_encoding_saved_in_momask_checkpoints():
    need_fixtures()
    saved = load_state(CHECKPOINTS / MODEL_NAME / "model" / "latest.tar", ["t2m_transformer"])["position_enc.pe"]
    table = sinusoid_table(5000, 64)
    # float32 sin of arguments up to 5000 rad differs by a few ulp between CPUs' math libraries: the
    # deviation grows with position (measured: 4e-6 below position 100, 2.4e-4 at 5000)
    torch.testing.assert_close(table[:200], saved[:200], atol=1e-5, rtol=0)  # every HumanML3D length (<= 196)
    torch.testing.assert_close(table, saved, atol=5e-4, rtol=0)
    assert table[0, 0, 0] == 0 and table[0, 0, 1] == 1  # sin on even channels, cos on odd ones
