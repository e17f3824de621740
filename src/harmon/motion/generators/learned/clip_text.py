"""CLIP's text tower, read from the user's weights (OpenAI's TorchScript ``ViT-B-32.pt``, or a state dict).

Encoding: token embedding + positional embedding; pre-norm residual blocks (causal self-attention,
then a 4x MLP with QuickGELU ``x·sigmoid(1.702x)``); final LayerNorm; the feature at the end token
(the largest id in each row) times ``text_projection``. Sizes come from the weights: width from
``ln_final``, heads = width / 64, layers from the ``transformer.resblocks.N`` keys.

Precision: ``float32``, or ``float16`` as MDM runs CLIP on every device (``convert_weights``: linear,
attention and projection weights in half precision; embeddings and LayerNorms stay float32, the
LayerNorms computing in float32 and returning half).
"""

from __future__ import annotations

import logging
import re
import warnings
from pathlib import Path

import torch
from torch import nn

from harmon.errors import CheckpointError, InputError, MissingDependencyError
from harmon.motion.generators.learned.checkpoints import load_matching
from harmon.motion.generators.learned.layers import SelfAttention

log = logging.getLogger(__name__)

DEFAULT_PATH = Path("~/.cache/clip/ViT-B-32.pt")  # where openai/CLIP's clip.load('ViT-B/32') keeps the file
WHERE = (
    "OpenAI's CLIP ViT-B/32 weights ViT-B-32.pt (the file the openai/CLIP package downloads to ~/.cache/clip/ "
    "on first use, as MDM and MoMask set it up): pass --clip PATH or put it at ~/.cache/clip/ViT-B-32.pt"
)
_TEXT_KEYS = ("token_embedding.", "positional_embedding", "transformer.", "ln_final.", "text_projection")


class LayerNorm32(nn.LayerNorm):
    """LayerNorm computed in float32 whatever the input precision, returned in the input's dtype."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return super().forward(x.float()).to(x.dtype)


class Mlp(nn.Module):
    def __init__(self, width: int) -> None:
        super().__init__()
        self.c_fc = nn.Linear(width, 4 * width)
        self.c_proj = nn.Linear(4 * width, width)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = self.c_fc(x)
        return self.c_proj(h * torch.sigmoid(1.702 * h))


class PreNormBlock(nn.Module):
    def __init__(self, width: int, heads: int) -> None:
        super().__init__()
        self.attn = SelfAttention(width, heads)
        self.ln_1 = LayerNorm32(width)
        self.mlp = Mlp(width)
        self.ln_2 = LayerNorm32(width)

    def forward(self, x: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
        x = x + self.attn(self.ln_1(x), bias)
        return x + self.mlp(self.ln_2(x))


class Blocks(nn.Module):
    def __init__(self, width: int, heads: int, layers: int) -> None:
        super().__init__()
        self.resblocks = nn.ModuleList([PreNormBlock(width, heads) for _ in range(layers)])


class ClipTextEncoder(nn.Module):
    """Token ids (B, L) -> text features (B, embed_dim) float32."""

    def __init__(self, vocab: int, context: int, width: int, layers: int, embed_dim: int) -> None:
        super().__init__()
        self.width, self.heads, self.context = width, max(1, width // 64), context
        self.token_embedding = nn.Embedding(vocab, width)
        self.positional_embedding = nn.Parameter(torch.empty(context, width))
        self.transformer = Blocks(width, self.heads, layers)
        self.ln_final = LayerNorm32(width)
        self.text_projection = nn.Parameter(torch.empty(width, embed_dim))
        self.dtype = torch.float32

    def to_half(self) -> ClipTextEncoder:
        """MDM's precision: linear, attention and projection weights in float16."""
        for module in self.modules():
            if isinstance(module, nn.Linear | SelfAttention):
                module.half()
        self.text_projection.data = self.text_projection.data.half()
        self.dtype = torch.float16
        return self

    def forward(self, tokens: torch.Tensor) -> torch.Tensor:
        length = tokens.shape[1]
        x = self.token_embedding(tokens).to(self.dtype) + self.positional_embedding[:length].to(self.dtype)
        causal = torch.full((length, length), float("-inf"), device=x.device).triu(1).to(self.dtype)  # (L, L)
        for block in self.transformer.resblocks:
            x = block(x, causal)
        x = self.ln_final(x)
        pooled = x[torch.arange(x.shape[0], device=x.device), tokens.argmax(dim=-1)]  # (B, width) at the end token
        return (pooled @ self.text_projection).float()


def _read_weights(path: Path) -> dict[str, torch.Tensor]:
    """A TorchScript archive's state dict (OpenAI's release), else a plain state dict saved with torch.save."""
    try:
        with warnings.catch_warnings():  # torch.jit.load is deprecated in new torch; OpenAI's file needs it
            warnings.simplefilter("ignore", DeprecationWarning)
            archive = torch.jit.load(str(path), map_location="cpu")
        return {k: v.detach() for k, v in archive.state_dict().items()}
    except RuntimeError as exc:
        log.debug("%s is not a TorchScript archive (%s); trying a state dict", path, str(exc).splitlines()[0])
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise InputError(
            str(path), f"is neither a TorchScript CLIP archive nor a state dict ({type(exc).__name__})"
        ) from None
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    if not isinstance(state, dict):
        raise InputError(str(path), "does not hold CLIP weights")
    return {str(k): v.detach() for k, v in state.items() if isinstance(v, torch.Tensor)}


def resolve_clip_path(path: Path | str | None) -> Path:
    """``path`` when given, else ``~/.cache/clip/ViT-B-32.pt``; a missing file says where users get it."""
    chosen = Path(path).expanduser() if path is not None else DEFAULT_PATH.expanduser()
    if not chosen.is_file():
        raise MissingDependencyError(f"CLIP text encoding ({chosen} not found)", WHERE)
    return chosen


def load_clip_text(path: Path, device: str = "cpu", half: bool = False) -> ClipTextEncoder:
    """The text tower of the CLIP weights at ``path``, in eval mode on ``device``."""
    weights = {k: v for k, v in _read_weights(path).items() if k.startswith(_TEXT_KEYS)}
    for key in ("token_embedding.weight", "positional_embedding", "ln_final.weight", "text_projection"):
        if key not in weights:
            raise CheckpointError(str(path), f"is not a CLIP model: it has no {key!r}", missing=[key])
    blocks = {int(m.group(1)) for k in weights if (m := re.match(r"transformer\.resblocks\.(\d+)\.", k))}
    vocab, width = weights["token_embedding.weight"].shape
    encoder = ClipTextEncoder(
        vocab=vocab,
        context=weights["positional_embedding"].shape[0],
        width=width,
        layers=len(blocks),
        embed_dim=weights["text_projection"].shape[1],
    )
    declared = f"CLIP text tower: width {width}, {encoder.heads} heads, {len(blocks)} layers"
    load_matching(encoder, {k: v.float() for k, v in weights.items()}, str(path), declared)
    if half:
        encoder.to_half()
    return encoder.eval().to(device)


def encode(encoder: ClipTextEncoder, tokens: torch.Tensor) -> torch.Tensor:
    """(B, L) ids -> (B, embed_dim) float32 features, without gradients."""
    with torch.no_grad():
        return encoder(tokens.to(next(encoder.parameters()).device))


__all__ = ["DEFAULT_PATH", "ClipTextEncoder", "encode", "load_clip_text", "resolve_clip_path"]
