"""MoMask's sampling: masked generation of the base codes, then the residual layers one by one.

Masked stage, S steps (18 by default), for token lengths L (B,) and N = max L:

1. all real positions start as ``mask_id``, padding as ``pad_id``; scores 0 (padding 1e5);
2. step s masks the round(cos(pi/2 · s/(S-1)) · L) (at least 1; half to even) lowest-scored positions;
3. guided logits; all but the top ceil(0.1·V) logits per position set to -inf;
4. a new id at each masked position: Gumbel argmax (``gumbel``) or a categorical draw from
   softmax(filtered / temperature) (the reference default);
5. a masked position's new score is softmax(unfiltered logits) at its id; the others get 1e5, so
   they are never masked again;
6. padding becomes -1.

Residual stage, layer q = 1..Q-1: the history sums the previous layer's token embeddings (padding
as ``pad_id``), guided logits (scale 5), top-k, Gumbel argmax, padding reset to ``pad_id``; at the
end every ``pad_id`` (also one predicted at a real position) becomes -1, i.e. no code.

All randomness goes through a :class:`Draws`; :class:`GeneratorDraws` uses a seeded generator.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import torch
import torch.nn.functional as F

from harmon.motion.generators.learned.momask_transformers import MaskTransformer, ResidualTransformer

Trace = dict[str, list[torch.Tensor]]  # optional per-step records, for locating a divergence


class Draws(Protocol):
    def uniform(self, shape: tuple[int, ...]) -> torch.Tensor:
        """U(0, 1) samples for Gumbel noise."""
        ...

    def categorical(self, probs: torch.Tensor) -> torch.Tensor:
        """One index per row of ``probs`` (..., V)."""
        ...


class GeneratorDraws:
    def __init__(self, generator: torch.Generator) -> None:
        self.generator = generator

    def uniform(self, shape: tuple[int, ...]) -> torch.Tensor:
        return torch.rand(shape, generator=self.generator, device=self.generator.device)

    def categorical(self, probs: torch.Tensor) -> torch.Tensor:
        flat = probs.reshape(-1, probs.shape[-1])
        return torch.multinomial(flat, 1, generator=self.generator).view(probs.shape[:-1])


@dataclass(frozen=True)
class MaskedSettings:
    steps: int = 18
    scale: float = 4.0
    temperature: float = 1.0
    topk_keep: float = 0.9  # the reference's topk_filter_thres: keep the top ceil((1 - 0.9)·V)
    gumbel: bool = False


@dataclass(frozen=True)
class ResidualSettings:
    scale: float = 5.0
    temperature: float = 1.0
    topk_keep: float = 0.9


def top_k(logits: torch.Tensor, thres: float) -> torch.Tensor:
    """Logits (..., V) with all but the ceil((1 - thres)·V) largest set to -inf."""
    k = math.ceil((1 - thres) * logits.shape[-1])
    values, index = logits.topk(k, dim=-1)
    return torch.full_like(logits, float("-inf")).scatter_(-1, index, values)


def gumbel_argmax(logits: torch.Tensor, temperature: float, uniform: torch.Tensor) -> torch.Tensor:
    """argmax(logits / T + g), g = -log(-log U) with both logs' arguments floored at 1e-20."""
    g = -torch.log((-torch.log(uniform.clamp(min=1e-20))).clamp(min=1e-20))
    return (logits / max(temperature, 1e-10) + g).argmax(dim=-1)


def padding(lengths: torch.Tensor, size: int) -> torch.Tensor:
    """(B, size) True at positions >= length."""
    return torch.arange(size, device=lengths.device)[None, :] >= lengths[:, None]


def _record(trace: Trace | None, name: str, value: torch.Tensor) -> None:
    if trace is not None:
        trace.setdefault(name, []).append(value.clone())


def generate_base(
    model: MaskTransformer,
    text: torch.Tensor,
    lengths: torch.Tensor,
    settings: MaskedSettings,
    draws: Draws,
    trace: Trace | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> torch.Tensor:
    """Base-layer ids (B, max L), -1 at padding, for text features (B, 512) and token lengths (B,)."""
    padded = padding(lengths, int(lengths.max()))
    ids = torch.where(padded, model.pad_id, model.mask_id)
    scores = torch.where(padded, 1e5, 0.0)
    with torch.no_grad():
        for step, time in enumerate(torch.linspace(0, 1, settings.steps, device=text.device)):
            ratio = torch.cos(time * math.pi * 0.5)
            count = torch.round(ratio * lengths).clamp(min=1)  # (B,)
            masked = scores.argsort(dim=1).argsort(dim=1) < count[:, None]
            ids = torch.where(masked, model.mask_id, ids)
            _record(trace, "ids_in", ids)
            _record(trace, "num_masked", count)
            logits = model.guided(ids, text, padded, settings.scale)  # (B, N, V)
            _record(trace, "logits", logits)
            filtered = top_k(logits, settings.topk_keep)
            if settings.gumbel:
                chosen = gumbel_argmax(filtered, settings.temperature, draws.uniform(tuple(filtered.shape)))
            else:
                chosen = draws.categorical(F.softmax(filtered / settings.temperature, dim=-1))
            ids = torch.where(masked, chosen, ids)
            scores = logits.softmax(dim=-1).gather(2, chosen[..., None])[..., 0].masked_fill(~masked, 1e5)
            if progress is not None:
                progress(step + 1, settings.steps)
    return torch.where(padded, -1, ids)


def generate_residual(
    model: ResidualTransformer,
    base: torch.Tensor,
    text: torch.Tensor,
    lengths: torch.Tensor,
    settings: ResidualSettings,
    draws: Draws,
    trace: Trace | None = None,
) -> torch.Tensor:
    """All Q layers' ids (B, N, Q), -1 for no code, from the base ids (B, N)."""
    padded = padding(lengths, base.shape[1])
    ids = torch.where(padded, model.pad_id, base)
    layers = [ids]
    embed = model.embed_weights()  # (Q-1, V+1, code_dim)
    history: torch.Tensor | None = None
    with torch.no_grad():
        for q in range(1, model.config.num_quantizers):
            gathered = embed[q - 1][ids]  # (B, N, code_dim)
            history = gathered if history is None else history + gathered
            _record(trace, "history", history)
            logits = model.guided(history, q, text, padded, settings.scale)  # (B, N, V+1)
            _record(trace, "logits", logits)
            filtered = top_k(logits, settings.topk_keep)
            chosen = gumbel_argmax(filtered, settings.temperature, draws.uniform(tuple(filtered.shape)))
            ids = torch.where(padded, model.pad_id, chosen)
            layers.append(ids)
    stacked = torch.stack(layers, dim=-1)
    return torch.where(stacked == model.pad_id, -1, stacked)
