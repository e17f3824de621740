"""MoMask's residual VQ-VAE: HumanML3D features <-> Q layers of code indices, 4x fewer tokens than frames.

- Encoder (Conv1d over time): conv 3 -> relu; per downsampling: conv (kernel 2s, stride s, pad s/2)
  then a residual stack; conv 3 to the code width.
- Decoder: conv 3 -> relu; per upsampling: residual stack, nearest x2, conv 3; conv 3 -> relu -> conv 3.
- Residual stack: ``depth`` blocks ``x + conv1x1(act(conv3_dilated(act(x))))`` with dilations
  ``rate^(depth-1), ..., rate, 1`` (the reference builds them increasing and reverses them).
- Quantizer (inference): layer q takes the code nearest to the current residual
  (||x||^2 - 2 x·c + ||c||^2), its straight-through value ``x + (c - x)`` is subtracted from the residual;
  decoding sums the layers' codes (index -1 gives a zero code) and runs the decoder.

Module indices mirror the checkpoint keys (``encoder.model.2.1.model.0.conv1.weight`` ...).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

ACTIVATIONS = {"relu": nn.ReLU, "silu": nn.SiLU, "gelu": nn.GELU}


@dataclass(frozen=True)
class RvqConfig:
    """The options of an RVQ-VAE ``opt.txt`` this module needs."""

    features: int = 263
    nb_code: int = 512
    code_dim: int = 512
    width: int = 512
    down_t: int = 2
    stride_t: int = 2
    depth: int = 3
    dilation_growth_rate: int = 3
    activation: str = "relu"
    num_quantizers: int = 6

    def describe(self) -> str:
        return (
            f"RVQ-VAE: {self.num_quantizers} quantizers x {self.nb_code} codes of {self.code_dim}, width {self.width}, "
            f"down_t {self.down_t}, depth {self.depth}"
        )


class ResBlock(nn.Module):
    def __init__(self, width: int, dilation: int, activation: str) -> None:
        super().__init__()
        self.act1, self.act2 = ACTIVATIONS[activation](), ACTIVATIONS[activation]()
        self.conv1 = nn.Conv1d(width, width, 3, 1, dilation, dilation)
        self.conv2 = nn.Conv1d(width, width, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.conv2(self.act2(self.conv1(self.act1(x))))


class ResStack(nn.Module):
    def __init__(self, width: int, depth: int, rate: int, activation: str) -> None:
        super().__init__()
        dilations = [rate**d for d in reversed(range(depth))]
        self.model = nn.Sequential(*[ResBlock(width, d, activation) for d in dilations])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.model(x)


class Upsample(nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.interpolate(x, scale_factor=2.0, mode="nearest")


class Coder(nn.Module):
    """Holds ``model``, an ``nn.Sequential`` whose indices match the checkpoint's."""

    def __init__(self, layers: list[nn.Module]) -> None:
        super().__init__()
        self.model = nn.Sequential(*layers)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.model(x)


def build_encoder(c: RvqConfig) -> Coder:
    s = c.stride_t
    layers: list[nn.Module] = [nn.Conv1d(c.features, c.width, 3, 1, 1), nn.ReLU()]
    for _ in range(c.down_t):
        down = nn.Conv1d(c.width, c.width, 2 * s, s, s // 2)
        layers.append(nn.Sequential(down, ResStack(c.width, c.depth, c.dilation_growth_rate, c.activation)))
    layers.append(nn.Conv1d(c.width, c.code_dim, 3, 1, 1))
    return Coder(layers)


def build_decoder(c: RvqConfig) -> Coder:
    layers: list[nn.Module] = [nn.Conv1d(c.code_dim, c.width, 3, 1, 1), nn.ReLU()]
    for _ in range(c.down_t):
        stack = ResStack(c.width, c.depth, c.dilation_growth_rate, c.activation)
        layers.append(nn.Sequential(stack, Upsample(), nn.Conv1d(c.width, c.width, 3, 1, 1)))
    layers += [nn.Conv1d(c.width, c.width, 3, 1, 1), nn.ReLU(), nn.Conv1d(c.width, c.features, 3, 1, 1)]
    return Coder(layers)


class Codebook(nn.Module):
    codebook: torch.Tensor

    def __init__(self, nb_code: int, code_dim: int) -> None:
        super().__init__()
        self.register_buffer("codebook", torch.zeros(nb_code, code_dim))  # (K, C)


class ResidualQuantizer(nn.Module):
    def __init__(self, c: RvqConfig) -> None:
        super().__init__()
        self.books = [Codebook(c.nb_code, c.code_dim) for _ in range(c.num_quantizers)]
        self.layers = nn.ModuleList(self.books)

    def codebooks(self) -> torch.Tensor:
        return torch.stack([layer.codebook for layer in self.books])  # (Q, K, C)

    def quantize(self, latent: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``latent`` (B, C, N) -> indices (B, N, Q) and each layer's quantized value (Q, B, C, N)."""
        batch, width, tokens = latent.shape
        residual = latent
        indices, quantized = [], []
        for layer in self.books:
            flat = residual.permute(0, 2, 1).reshape(-1, width)  # (B·N, C)
            book = layer.codebook  # (K, C)
            distance = (flat**2).sum(-1, keepdim=True) - 2 * flat @ book.t() + (book.t() ** 2).sum(0, keepdim=True)
            index = (-distance).argmax(-1)  # (B·N,)
            code = flat + (book[index] - flat)  # straight-through value
            value = code.view(batch, tokens, width).permute(0, 2, 1)  # (B, C, N)
            residual = residual - value
            indices.append(index.view(batch, tokens))
            quantized.append(value)
        return torch.stack(indices, -1), torch.stack(quantized)

    def codes(self, indices: torch.Tensor) -> torch.Tensor:
        """Indices (B, N, q <= Q), -1 for none -> codes (Q, B, N, C), zero where -1 or beyond q."""
        missing = len(self.layers) - indices.shape[-1]
        indices = F.pad(indices, (0, missing), value=-1) if missing > 0 else indices
        absent = indices < 0  # (B, N, Q)
        books = self.codebooks()  # (Q, K, C)
        gathered = torch.stack([books[q][indices[..., q].clamp(min=0)] for q in range(books.shape[0])])
        return gathered.masked_fill(absent.permute(2, 0, 1)[..., None], 0.0)


class RvqVae(nn.Module):
    def __init__(self, config: RvqConfig) -> None:
        super().__init__()
        self.config = config
        self.encoder = build_encoder(config)
        self.decoder = build_decoder(config)
        self.quantizer = ResidualQuantizer(config)

    def encode(self, motion: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Normalised features (B, T, F) -> indices (B, T/4, Q) and quantized values (Q, B, C, T/4)."""
        return self.quantizer.quantize(self.encoder(motion.permute(0, 2, 1).float()))

    def decode(self, indices: torch.Tensor) -> torch.Tensor:
        """Indices (B, N, q) -> normalised features (B, 4N, F)."""
        latent = self.quantizer.codes(indices).sum(dim=0).permute(0, 2, 1)  # (B, C, N)
        return self.decoder(latent).permute(0, 2, 1)
