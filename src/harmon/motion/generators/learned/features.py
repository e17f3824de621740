"""What both learned generators share around the network: text features in, HumanML3D features out.

- Text: CLIP tokens of the description (MDM cuts them to 22 and zero-pads to 77; MoMask keeps 77).
- Out: normalised features (T, 263) are de-normalised with the HumanML3D ``Mean.npy``/``Std.npy``
  the model was trained with (``x·std + mean`` in float32), and the joints recovered from their RIC
  part (:mod:`harmon.motion.importers.hml263`) at 20 fps in Harmon's canonical frame.
"""

from __future__ import annotations

import logging
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from harmon.errors import InputError
from harmon.motion.generators.learned.clip_text import ClipTextEncoder, encode
from harmon.motion.generators.learned.tokenizer import shared_tokenizer
from harmon.motion.importers.common import load_npy
from harmon.motion.importers.hml263 import DEFAULT_FPS, FEATURE_DIM, load_hml263
from harmon.types import HumanMotion

log = logging.getLogger(__name__)

FPS = DEFAULT_FPS  # [Hz] HumanML3D
UNIT = 4  # frames per MoMask token
MAX_FRAMES = 196  # HumanML3D's longest motion, both models' limit


def text_features(encoder: ClipTextEncoder, text: str, context: int | None = None) -> torch.Tensor:
    """(1, 512) CLIP feature of ``text``; ``context`` < 77 cuts the tokens there and zero-pads them to 77."""
    tokenizer = shared_tokenizer()
    if context is None:
        tokens = tokenizer.tokenize([text], encoder.context)
    else:
        tokens = np.zeros((1, encoder.context), dtype=np.int64)
        tokens[:, :context] = tokenizer.tokenize([text], context)
    return encode(encoder, torch.from_numpy(tokens))


def load_stats(mean_path: Path, std_path: Path) -> tuple[np.ndarray, np.ndarray]:
    """The (263,) float32 mean and std a model de-normalises with."""
    arrays = []
    for path in (mean_path, std_path):
        if not path.is_file():
            raise InputError(str(path), "the HumanML3D statistics file is missing")
        array = np.asarray(load_npy(path))
        if array.shape != (FEATURE_DIM,):
            raise InputError(str(path), f"must hold ({FEATURE_DIM},) HumanML3D statistics, got shape {array.shape}")
        arrays.append(array.astype(np.float32))
    return arrays[0], arrays[1]


def denormalise(features: np.ndarray, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """(T, 263) normalised -> de-normalised features, float32 as the reference computes them."""
    return np.asarray(features, dtype=np.float32) * std + mean


def to_motion(features: np.ndarray, source: str, text: str) -> HumanMotion:
    """De-normalised (T, 263) features -> a canonical 20 fps human motion carrying ``text``."""
    return replace(load_hml263(source, fps=FPS, array=features), text=text)
