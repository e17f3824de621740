"""Transformer pieces shared by CLIP, MDM and MoMask, batch-first, with the checkpoints' parameter names.

Parameter names follow the files these models are saved in (``self_attn.in_proj_weight``,
``linear1``, ``norm1`` ...: the layout of ``torch.nn.TransformerEncoderLayer`` state dicts), so a
checkpoint loads by name. Sequences are ``(B, L, D)`` here; the reference code runs sequence-first,
which changes no value.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


class SelfAttention(nn.Module):
    """Multi-head self-attention with one packed q/k/v projection."""

    def __init__(self, width: int, heads: int) -> None:
        super().__init__()
        if width % heads:
            raise ValueError(f"width {width} is not divisible by {heads} heads")
        self.heads = heads
        self.in_proj_weight = nn.Parameter(torch.empty(3 * width, width))  # (3D, D) rows: q, k, v
        self.in_proj_bias = nn.Parameter(torch.empty(3 * width))
        self.out_proj = nn.Linear(width, width)

    def forward(self, x: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
        """``x`` (B, L, D); ``bias`` added to the attention scores, broadcast to (B, heads, L, L)."""
        batch, length, width = x.shape
        qkv = F.linear(x, self.in_proj_weight, self.in_proj_bias)  # (B, L, 3D)
        q, k, v = (t.view(batch, length, self.heads, width // self.heads).transpose(1, 2) for t in qkv.chunk(3, -1))
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=bias)  # (B, H, L, D/H)
        return self.out_proj(out.transpose(1, 2).reshape(batch, length, width))


def padding_bias(padded: torch.Tensor | None, dtype: torch.dtype) -> torch.Tensor | None:
    """(B, L) True at keys no query may attend to -> additive score bias (B, 1, 1, L): 0 or -inf."""
    if padded is None:
        return None
    bias = torch.zeros(padded.shape, dtype=dtype, device=padded.device)
    return bias.masked_fill(padded, float("-inf"))[:, None, None, :]


class EncoderLayer(nn.Module):
    """Post-norm encoder layer: ``x = norm1(x + attn(x))``, ``x = norm2(x + linear2(gelu(linear1(x))))``."""

    def __init__(self, width: int, heads: int, ff_size: int, eps: float = 1e-5) -> None:
        super().__init__()
        self.self_attn = SelfAttention(width, heads)
        self.linear1 = nn.Linear(width, ff_size)
        self.linear2 = nn.Linear(ff_size, width)
        self.norm1 = nn.LayerNorm(width, eps=eps)
        self.norm2 = nn.LayerNorm(width, eps=eps)

    def forward(self, x: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
        x = self.norm1(x + self.self_attn(x, bias))
        return self.norm2(x + self.linear2(F.gelu(self.linear1(x))))


class Encoder(nn.Module):
    """A stack of :class:`EncoderLayer` (``layers.N.*``) with an optional key-padding mask."""

    def __init__(self, width: int, heads: int, ff_size: int, num_layers: int) -> None:
        super().__init__()
        self.layers = nn.ModuleList([EncoderLayer(width, heads, ff_size) for _ in range(num_layers)])

    def forward(self, x: torch.Tensor, padded: torch.Tensor | None = None) -> torch.Tensor:
        """``x`` (B, L, D); ``padded`` (B, L) bool, True where a position must not be attended to."""
        bias = padding_bias(padded, x.dtype)
        for layer in self.layers:
            x = layer(x, bias)
        return x


def sinusoid_table(length: int, width: int) -> torch.Tensor:
    """(length, 1, width) float32 positional encoding: sin on even channels, cos on odd ones.

    Channel pair ``2i, 2i+1`` uses the frequency ``exp(2i · (-ln 10000 / width))``.
    """
    position = torch.arange(length, dtype=torch.float32)[:, None]  # (length, 1)
    frequency = torch.exp(torch.arange(0, width, 2).float() * (-math.log(10000.0) / width))  # (width/2,)
    table = torch.zeros(length, width)
    table[:, 0::2] = torch.sin(position * frequency)
    table[:, 1::2] = torch.cos(position * frequency)
    return table[:, None, :]


class TokenHead(nn.Module):
    """MoMask's output head: ``poseFinal(LayerNorm(gelu(dense(x))))`` with LayerNorm eps 1e-12."""

    def __init__(self, width: int, out_features: int) -> None:
        super().__init__()
        self.dense = nn.Linear(width, width)
        self.LayerNorm = nn.LayerNorm(width, eps=1e-12)
        self.poseFinal = nn.Linear(width, out_features)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.poseFinal(self.LayerNorm(F.gelu(self.dense(x))))
