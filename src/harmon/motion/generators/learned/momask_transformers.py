"""MoMask's two token transformers: the masked one (base-layer codes) and the residual one (layers 1..Q-1).

Masked transformer, for ids (B, N) over V codes plus ``mask_id`` = V and ``pad_id`` = V + 1:
token embedding (V+2, code_dim) -> Linear to D -> + pe[0..N-1]; the condition token
``cond_emb(text)`` (zero text for the unconditional pass, so just the bias) is put first without
positional encoding; post-norm encoder with padded tokens masked as keys; the condition output
dropped; head dense -> gelu -> LayerNorm(1e-12) -> Linear to V. Logits (B, N, V).

Residual transformer, for layer q in 1..Q-1 and the running sum of the previous layers' token
embeddings (B, N, code_dim): Linear to D -> + pe; the sequence ``[cond_emb(text),
quant_emb(one_hot(q, Q)), tokens]``; the first two outputs dropped; the same head to code_dim; logits
(B, N, V+1) = h · W[q-1]^T, so the pad token V is a legal prediction. With ``share_weight`` the
stacks are W_embed = [token_embed_weight_; embed_proj_shared_weight] and W_out =
[embed_proj_shared_weight; output_proj_weight_] (layer j's output projection is layer j+1's input
embedding); without it each stack is stored and the reference adds ``2·logits + bias``.

Guidance: uncond + s·(cond - uncond). Attribute names follow the checkpoints.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from harmon.motion.generators.learned.layers import Encoder, TokenHead, sinusoid_table

CLIP_DIM = 512


@dataclass(frozen=True)
class TransformerConfig:
    """A transformer ``opt.txt``'s sizes, with the RVQ's token count and code width."""

    latent_dim: int = 384
    ff_size: int = 1024
    n_layers: int = 8
    n_heads: int = 6
    num_tokens: int = 512  # V, the RVQ's nb_code
    code_dim: int = 512
    num_quantizers: int = 6
    share_weight: bool = True
    max_len: int = 5000

    def describe(self, kind: str) -> str:
        return f"{kind}: latent {self.latent_dim}, {self.n_layers} layers, {self.n_heads} heads, ff {self.ff_size}"


class _Tokens(nn.Module):
    def __init__(self, code_dim: int, width: int) -> None:
        super().__init__()
        self.poseEmbedding = nn.Linear(code_dim, width)


class _Positions(nn.Module):
    pe: torch.Tensor

    def __init__(self, max_len: int, width: int) -> None:
        super().__init__()
        self.register_buffer("pe", sinusoid_table(max_len, width))  # (max_len, 1, D), stored in the checkpoints


class _Body(nn.Module):
    """Parts both transformers share: token input, positions, encoder, text condition, head."""

    def __init__(self, c: TransformerConfig, head_out: int) -> None:
        super().__init__()
        self.input_process = _Tokens(c.code_dim, c.latent_dim)
        self.position_enc = _Positions(c.max_len, c.latent_dim)
        self.seqTransEncoder = Encoder(c.latent_dim, c.n_heads, c.ff_size, c.n_layers)
        self.cond_emb = nn.Linear(CLIP_DIM, c.latent_dim)
        self.output_process = TokenHead(c.latent_dim, head_out)

    def _run(self, x: torch.Tensor, prefix: list[torch.Tensor], padded: torch.Tensor) -> torch.Tensor:
        """``x`` (B, N, code_dim), ``prefix`` tokens (B, D) each, ``padded`` (B, N) -> head output (B, N, ·)."""
        h = self.input_process.poseEmbedding(x) + self.position_enc.pe[: x.shape[1], 0]
        h = torch.cat([*(p[:, None] for p in prefix), h], dim=1)
        h = self.seqTransEncoder(h, F.pad(padded, (len(prefix), 0), value=False))
        return self.output_process(h[:, len(prefix) :])


class MaskTransformer(_Body):
    def __init__(self, c: TransformerConfig) -> None:
        super().__init__(c, c.num_tokens)
        self.config = c
        self.mask_id, self.pad_id = c.num_tokens, c.num_tokens + 1
        self.token_emb = nn.Embedding(c.num_tokens + 2, c.code_dim)

    def forward(
        self, ids: torch.Tensor, text: torch.Tensor, padded: torch.Tensor, uncond: bool = False
    ) -> torch.Tensor:
        """``ids`` (B, N), ``text`` (B, 512), ``padded`` (B, N) True at padding -> logits (B, N, V)."""
        cond = self.cond_emb(torch.zeros_like(text) if uncond else text)
        return self._run(self.token_emb(ids), [cond], padded)

    def guided(self, ids: torch.Tensor, text: torch.Tensor, padded: torch.Tensor, scale: float) -> torch.Tensor:
        logits = self(ids, text, padded)
        if scale == 1:
            return logits
        uncond = self(ids, text, padded, uncond=True)
        return uncond + (logits - uncond) * scale


class ResidualTransformer(_Body):
    def __init__(self, c: TransformerConfig) -> None:
        super().__init__(c, c.code_dim)
        self.config = c
        self.pad_id = c.num_tokens
        q, v, d = c.num_quantizers, c.num_tokens + 1, c.code_dim
        self.quant_emb = nn.Linear(q, c.latent_dim)
        if c.share_weight:
            self.embed_proj_shared_weight = nn.Parameter(torch.zeros(q - 2, v, d))
            self.token_embed_weight_ = nn.Parameter(torch.zeros(1, v, d))
            self.output_proj_weight_ = nn.Parameter(torch.zeros(1, v, d))
        else:
            self.token_embed_weight = nn.Parameter(torch.zeros(q - 1, v, d))
            self.output_proj_weight = nn.Parameter(torch.zeros(q - 1, v, d))
            self.output_proj_bias = nn.Parameter(torch.zeros(q, v))

    def embed_weights(self) -> torch.Tensor:
        """(Q-1, V+1, code_dim): row q-1 embeds the ids of layer q-1 into layer q's history."""
        if self.config.share_weight:
            return torch.cat([self.token_embed_weight_, self.embed_proj_shared_weight])
        return self.token_embed_weight

    def output_weights(self) -> torch.Tensor:
        """(Q-1, V+1, code_dim): row q-1 projects the head output to layer q's logits."""
        if self.config.share_weight:
            return torch.cat([self.embed_proj_shared_weight, self.output_proj_weight_])
        return self.output_proj_weight

    def forward(
        self, history: torch.Tensor, q: int, text: torch.Tensor, padded: torch.Tensor, uncond: bool = False
    ) -> torch.Tensor:
        """``history`` (B, N, code_dim), layer ``q`` >= 1 -> logits (B, N, V+1)."""
        batch = history.shape[0]
        cond = self.cond_emb(torch.zeros_like(text) if uncond else text)
        layer = F.one_hot(torch.full((batch,), q, dtype=torch.long, device=history.device), self.config.num_quantizers)
        h = self._run(history, [cond, self.quant_emb(layer.float())], padded)  # (B, N, code_dim)
        logits = h @ self.output_weights()[q - 1].t()
        if not self.config.share_weight:
            logits = 2 * logits + self.output_proj_bias[q - 1]  # the reference's `output += output + bias`
        return logits

    def guided(
        self, history: torch.Tensor, q: int, text: torch.Tensor, padded: torch.Tensor, scale: float
    ) -> torch.Tensor:
        logits = self(history, q, text, padded)
        if scale == 1:
            return logits
        uncond = self(history, q, text, padded, uncond=True)
        return uncond + (logits - uncond) * scale
