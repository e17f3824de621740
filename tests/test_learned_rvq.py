"""MoMask's RVQ-VAE on the fixtures: encoder output, nearest codes, straight-through values, decoding."""

from __future__ import annotations

import numpy as np
import torch

from tests.learned_cases import FORWARD, assert_close, momask_cases, rvq_model, tensor


def test_encode_gives_the_reference_codes_and_values():
    vq, c = rvq_model(), momask_cases()
    motion = tensor(c["rvq_encode_motion"])  # (2, 40, 263) normalised features
    with torch.no_grad():
        assert_close(vq.encoder(motion.permute(0, 2, 1)), c["rvq_encode_encoder_out"], FORWARD)
        indices, values = vq.encode(motion)
        assert indices.shape == (2, 10, 6)  # 4x fewer tokens than frames, 6 layers
        assert np.array_equal(indices.numpy(), c["rvq_encode_code_idx"])
        assert_close(values, c["rvq_encode_all_codes"], FORWARD)
        assert_close(vq.decode(indices), c["rvq_encode_recon"], FORWARD)


def test_decode_treats_minus_one_and_missing_layers_as_zero_codes():
    vq, c = rvq_model(), momask_cases()
    with torch.no_grad():
        assert_close(vq.decode(tensor(c["rvq_decode_ids"])), c["rvq_decode_motion"], FORWARD)
        base_only = vq.decode(tensor(c["rvq_decode_ids_q1"]))
        assert_close(base_only, c["rvq_decode_motion_q1"], FORWARD)
        padded = tensor(c["rvq_decode_ids_q1"]).clone()
        assert torch.equal(vq.decode(torch.nn.functional.pad(padded, (0, 5), value=-1)), base_only)
    codes = vq.quantizer.codes(tensor(c["rvq_decode_ids"]))  # (Q, B, N, C)
    assert codes.shape == (6, 2, 10, 48) and torch.all(codes[:, 1, 7:] == 0)  # sample 2: -1 at tokens 7-9
