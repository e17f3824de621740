"""MDM sampling: classifier-free guidance around the denoiser, then the reverse diffusion loop.

Guidance (scale s != 1): x0 = uncond + s·(cond - uncond), the unconditional pass zeroing the text
feature; with s = 1 the conditional prediction alone. The loop starts from pure noise and walks the
spaced steps from last to first; every step draws fresh noise (the last one too, multiplied by 0),
so a run consumes 1 + N draws of the motion's shape. All randomness comes from ``noise``: a seeded
generator in normal use, recorded tensors in tests.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from harmon.motion.generators.learned.diffusion import Schedule, reverse_step
from harmon.motion.generators.learned.mdm_model import MdmDenoiser

NoiseSource = Callable[[tuple[int, ...]], torch.Tensor]  # shape -> standard normal tensor
StepProgress = Callable[[int, int], None]  # (done, total)


def generator_noise(generator: torch.Generator) -> NoiseSource:
    """Standard normal draws from ``generator`` on its device."""
    return lambda shape: torch.randn(shape, generator=generator, device=generator.device)


@dataclass(frozen=True)
class Conditioning:
    """What the denoiser is conditioned on, for a batch of B motions."""

    text: torch.Tensor  # (B, 512) CLIP features
    scale: torch.Tensor | None  # (B,) guidance scales, None without guidance
    valid: torch.Tensor | None = None  # (B, T) True on real frames


def predict_x0(model: MdmDenoiser, x: torch.Tensor, t: torch.Tensor, cond: Conditioning) -> torch.Tensor:
    """The (guided) x0 prediction at trained steps ``t`` (B,)."""
    out = model(x, t, cond.text, cond.valid)
    if cond.scale is None:
        return out
    uncond = model(x, t, cond.text, cond.valid, uncond=True)
    return uncond + cond.scale.view(-1, 1, 1, 1) * (out - uncond)


def sample(
    model: MdmDenoiser,
    schedule: Schedule,
    cond: Conditioning,
    shape: tuple[int, int, int, int],
    noise: NoiseSource,
    progress: StepProgress | None = None,
    first_step: list[torch.Tensor] | None = None,
) -> torch.Tensor:
    """x0 of shape ``shape`` (B, F, 1, T) after the whole reverse loop.

    ``first_step``, when given, receives x after the first step (for checking a run step by step).
    """
    device = cond.text.device
    timestep_map = torch.from_numpy(schedule.timestep_map).to(device)
    x = noise(shape).to(device)
    total = schedule.num_steps
    with torch.no_grad():
        for done, step in enumerate(reversed(range(total)), 1):
            t = torch.full((shape[0],), step, dtype=torch.long, device=device)
            x0 = predict_x0(model, x, timestep_map[t], cond)
            x = reverse_step(schedule, x, t, x0, noise(shape).to(device)).x_prev
            if first_step is not None and done == 1:
                first_step.append(x)
            if progress is not None:
                progress(done, total)
    return x
