"""MDM's denoiser (``trans_enc``): noisy HumanML3D features, a timestep and a text feature -> x0.

Forward, for ``x`` (B, 263, 1, T) (MDM's layout: features, one "feature" axis, frames):

1. condition token = ``time_embed(pe[t])`` (Linear, SiLU, Linear) + ``embed_text(text)`` (Linear
   512 -> D; the text feature is zeroed for the unconditional pass);
2. frames = ``input_process.poseEmbedding`` (Linear 263 -> D) of each frame;
3. ``[condition; frames]`` plus ``pe[0..T]`` (so the condition token sits at position 0);
4. post-norm encoder layers (gelu), optionally with padded frames masked as keys (``mask_frames``;
   the condition token is never masked);
5. the condition output dropped, ``output_process.poseFinal`` (Linear D -> 263) per frame.

Sizes fixed by MDM whatever ``args.json`` says: 4 heads, feed-forward 1024, CLIP dim 512.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from harmon.motion.generators.learned.layers import Encoder, sinusoid_table

HEADS = 4
FF_SIZE = 1024
CLIP_DIM = 512
HML_FEATURES = 263  # HumanML3D, 22 joints


@dataclass(frozen=True)
class DenoiserConfig:
    """The architecture an ``args.json`` declares (plus MDM's fixed sizes)."""

    latent_dim: int = 512
    layers: int = 8
    features: int = HML_FEATURES
    heads: int = HEADS
    ff_size: int = FF_SIZE
    clip_dim: int = CLIP_DIM
    max_len: int = 5000  # pos_embed_max_len
    mask_frames: bool = False

    def describe(self) -> str:
        return f"MDM trans_enc: latent {self.latent_dim}, {self.layers} layers, {self.heads} heads, ff {self.ff_size}"


class _Frames(nn.Module):
    def __init__(self, features: int, width: int) -> None:
        super().__init__()
        self.poseEmbedding = nn.Linear(features, width)


class _Output(nn.Module):
    def __init__(self, width: int, features: int) -> None:
        super().__init__()
        self.poseFinal = nn.Linear(width, features)


class _Timestep(nn.Module):
    def __init__(self, width: int) -> None:
        super().__init__()
        self.time_embed = nn.Sequential(nn.Linear(width, width), nn.SiLU(), nn.Linear(width, width))


class MdmDenoiser(nn.Module):
    """Attribute names follow MDM's checkpoints (``seqTransEncoder``, ``embed_timestep`` ...)."""

    pe: torch.Tensor

    def __init__(self, config: DenoiserConfig) -> None:
        super().__init__()
        self.config = config
        width = config.latent_dim
        self.input_process = _Frames(config.features, width)
        self.seqTransEncoder = Encoder(width, config.heads, config.ff_size, config.layers)
        self.embed_timestep = _Timestep(width)
        self.embed_text = nn.Linear(config.clip_dim, width)
        self.output_process = _Output(width, config.features)
        self.register_buffer("pe", sinusoid_table(config.max_len, width)[:, 0], persistent=False)  # (max_len, D)

    def forward(
        self,
        x: torch.Tensor,
        t: torch.Tensor,
        text: torch.Tensor,
        valid: torch.Tensor | None = None,
        uncond: bool = False,
    ) -> torch.Tensor:
        """``x`` (B, F, 1, T), ``t`` (B,) int, ``text`` (B, 512), ``valid`` (B, T) True on real frames.

        ``valid`` is used only when the model was trained with ``mask_frames``. Returns (B, F, 1, T).
        """
        frames = x.shape[-1]
        if uncond:
            text = torch.zeros_like(text)
        cond = self.embed_text(text) + self.embed_timestep.time_embed(self.pe[t])  # (B, D)
        h = self.input_process.poseEmbedding(x[:, :, 0].transpose(1, 2))  # (B, T, D)
        h = torch.cat([cond[:, None], h], dim=1) + self.pe[: frames + 1]  # (B, T+1, D)
        padded = None
        if self.config.mask_frames and valid is not None:
            padded = F.pad(~valid, (1, 0), value=False)  # (B, T+1), the condition token always visible
        h = self.seqTransEncoder(h, padded)[:, 1:]
        return self.output_process.poseFinal(h).transpose(1, 2)[:, :, None]  # (B, F, 1, T)
