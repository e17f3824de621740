"""The reference fixtures for MDM and MoMask (``../shared/reference/learned``): paths, cases, tiny models.

Tests using them skip with a reason when the fixtures are absent (``conftest.py`` skips the
``test_learned_*`` files when torch is).
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
import torch

from tests.conftest import SHARED

ROOT = SHARED / "reference" / "learned"
MDM = ROOT / "mdm"
MDM_MODEL = MDM / "model000000000.pt"
CLIP = MDM / "clip_tiny.pt"
CHECKPOINTS = ROOT / "momask" / "checkpoints" / "t2m"
MODEL_NAME = "t2m_tiny_nlayer2_nhead4_ld64_ff128_cdp0.1"
RES_NAME = "tres_tiny_nlayer2_nhead4_ld64_ff128_cdp0.2_sw"
VQ_NAME = "rvq_tiny_nq6_dc48_nc32"
HUMANML3D = SHARED / "data" / "humanml3d"
TEXTS = [
    "a person walks forward, turns around, and then sits down on a chair while waving both hands slowly above the head.",
    "a man jumps.",
]
# tolerances of the fixtures' README: float32 forwards, guided outputs and the 10-step sample, float64 tables
FORWARD, GUIDED, TABLE = 1e-5, 5e-5, 1e-12


def need_fixtures() -> None:
    """Skip, with where to get them, unless the reference fixtures and HumanML3D's statistics are there."""
    if not (MDM / "cases.npz").is_file() or not (ROOT / "momask" / "cases.npz").is_file():
        pytest.skip(f"reference fixtures not found at {ROOT} (set HARMON_SHARED to the shared folder)")
    if not (HUMANML3D / "Mean.npy").is_file():
        pytest.skip(f"HumanML3D's Mean.npy and Std.npy not found in {HUMANML3D}")


@cache
def _cases(which: str) -> dict[str, np.ndarray]:
    with np.load(ROOT / which / "cases.npz") as data:
        return {k: data[k] for k in data.files}


def mdm_cases() -> dict[str, np.ndarray]:
    need_fixtures()
    return _cases("mdm")


def momask_cases() -> dict[str, np.ndarray]:
    need_fixtures()
    return _cases("momask")


def tensor(array: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.ascontiguousarray(array))


def assert_close(actual: torch.Tensor | np.ndarray, expected: np.ndarray, atol: float) -> None:
    got = actual.detach().cpu().numpy() if isinstance(actual, torch.Tensor) else np.asarray(actual)
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=0, atol=atol)


def load_state(path: Path, keys: list[str]) -> dict[str, torch.Tensor]:
    from harmon.motion.generators.learned.checkpoints import load_torch_file, pick_state_dict

    return pick_state_dict(load_torch_file(path, "checkpoint"), keys, str(path))


def mdm_model():
    from harmon.motion.generators.learned.checkpoints import load_matching
    from harmon.motion.generators.learned.mdm_model import DenoiserConfig, MdmDenoiser

    need_fixtures()
    model = MdmDenoiser(DenoiserConfig(latent_dim=64, layers=2))
    state = {k: v for k, v in load_state(MDM_MODEL, []).items() if "sequence_pos_encoder" not in k}
    load_matching(model, state, str(MDM_MODEL), "tiny MDM")
    return model.eval()


def tiny_transformer_config():
    from harmon.motion.generators.learned.momask_transformers import TransformerConfig

    return TransformerConfig(latent_dim=64, ff_size=128, n_layers=2, n_heads=4, num_tokens=32, code_dim=48)


def mask_transformer():
    from harmon.motion.generators.learned.checkpoints import load_matching
    from harmon.motion.generators.learned.momask_transformers import MaskTransformer

    need_fixtures()
    path = CHECKPOINTS / MODEL_NAME / "model" / "latest.tar"
    model = MaskTransformer(tiny_transformer_config())
    load_matching(model, load_state(path, ["t2m_transformer", "trans"]), str(path), "tiny masked transformer")
    return model.eval()


def residual_transformer():
    from dataclasses import replace

    from harmon.motion.generators.learned.checkpoints import load_matching
    from harmon.motion.generators.learned.momask_transformers import ResidualTransformer

    need_fixtures()
    path = CHECKPOINTS / RES_NAME / "model" / "net_best_fid.tar"
    model = ResidualTransformer(replace(tiny_transformer_config(), share_weight=True))
    load_matching(model, load_state(path, ["res_transformer"]), str(path), "tiny residual transformer")
    return model.eval()


def rvq_model():
    from harmon.motion.generators.learned.checkpoints import load_matching
    from harmon.motion.generators.learned.rvq import RvqConfig, RvqVae

    need_fixtures()
    path = CHECKPOINTS / VQ_NAME / "model" / "net_best_fid.tar"
    model = RvqVae(RvqConfig(nb_code=32, code_dim=48, width=64))
    load_matching(model, load_state(path, ["vq_model", "net"]), str(path), "tiny RVQ-VAE")
    return model.eval()


def vq_stats() -> tuple[np.ndarray, np.ndarray]:
    meta = CHECKPOINTS / VQ_NAME / "meta"
    return np.load(meta / "mean.npy"), np.load(meta / "std.npy")


def humanml3d_stats() -> tuple[np.ndarray, np.ndarray]:
    if not (HUMANML3D / "Mean.npy").is_file():
        pytest.skip(f"HumanML3D statistics not found at {HUMANML3D}")
    return np.load(HUMANML3D / "Mean.npy"), np.load(HUMANML3D / "Std.npy")
