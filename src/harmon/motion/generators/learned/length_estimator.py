"""MoMask's length estimator: a CLIP text feature -> a distribution over motion lengths in tokens.

An MLP 512 -> 512 -> 256 -> 128 -> 50, each hidden layer Linear, LayerNorm, LeakyReLU(0.2) (dropout
between them at training). The sampled class is the length in tokens (x4 frames at 20 fps, so up to
9.8 s). Module indices follow the checkpoint (``output.0``, ``output.1``, ``output.4`` ...).
"""

from __future__ import annotations

from itertools import pairwise

import torch
from torch import nn

CLIP_DIM = 512
CLASSES = 50  # token lengths 0..49


class LengthEstimator(nn.Module):
    def __init__(self, input_size: int = CLIP_DIM, classes: int = CLASSES, width: int = 512) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        sizes = [input_size, width, width // 2, width // 4]
        for i, (a, b) in enumerate(pairwise(sizes)):
            layers += [nn.Linear(a, b), nn.LayerNorm(b), nn.LeakyReLU(0.2)]
            if i < len(sizes) - 2:
                layers.append(nn.Dropout(0.2))
        layers.append(nn.Linear(sizes[-1], classes))
        self.output = nn.Sequential(*layers)

    def forward(self, text: torch.Tensor) -> torch.Tensor:
        """(B, 512) text features -> (B, 50) logits over token lengths."""
        return self.output(text)

    def sample(self, text: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
        """(B,) token lengths drawn from softmax(logits)."""
        probs = torch.softmax(self(text), dim=-1)
        return torch.multinomial(probs, 1, generator=generator)[:, 0]
