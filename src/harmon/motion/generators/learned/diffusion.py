"""MDM's Gaussian diffusion schedule (float64 tables) and one reverse step.

- Betas: ``cosine`` (Nichol & Dhariwal): beta_i = min(1 - abar((i+1)/N) / abar(i/N), 0.999) with
  abar(s) = cos((s + 0.008) / 1.008 · pi/2)^2; ``linear``: N evenly spaced values from 1e-4·1000/N
  to 0.02·1000/N.
- The sampler runs a *spaced* schedule: a subset of the trained steps (all of them unless respaced),
  whose betas are recomputed as 1 - abar_k / abar_prev over the kept steps. The model is told each
  kept step's index in the trained schedule (``timestep_map``).
- MDM predicts x0; the reverse step uses the posterior q(x_{t-1} | x_t, x0):
  mean = coef1[t]·x0 + coef2[t]·x_t, and x_{t-1} = mean + [t > 0]·exp(log_var[t] / 2)·noise, with
  the "small" variance (posterior variance, its first entry replaced by the second before the log)
  or the "large" one (betas, first entry the posterior's).
- Coefficients are looked up in float64 and cast to float32 before any arithmetic with tensors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import torch

from harmon.errors import InputError

SCHEDULES = ("cosine", "linear")


def named_betas(name: str, steps: int) -> np.ndarray:
    """(steps,) float64 betas of the schedule ``name`` over ``steps`` training steps."""
    if name == "linear":
        scale = 1000 / steps
        return np.linspace(scale * 0.0001, scale * 0.02, steps, dtype=np.float64)
    if name == "cosine":

        def abar(s: float) -> float:
            return math.cos((s + 0.008) / 1.008 * math.pi / 2) ** 2

        return np.array([min(1 - abar((i + 1) / steps) / abar(i / steps), 0.999) for i in range(steps)])
    raise InputError("noise_schedule", f"unknown schedule {name!r}; valid: {', '.join(SCHEDULES)}")


def spaced_steps(trained: int, count: int) -> list[int]:
    """``count`` of the ``trained`` step indices, evenly spread and rounded, first and last included."""
    if not 1 <= count <= trained:
        raise InputError("--steps", f"must be between 1 and the checkpoint's {trained} diffusion steps, got {count}")
    stride = 1.0 if count == 1 else (trained - 1) / (count - 1)
    taken, position = set(), 0.0
    for _ in range(count):  # accumulated, then rounded half to even, as the reference respacing does
        taken.add(round(position))
        position += stride
    return sorted(taken)


@dataclass(frozen=True)
class Schedule:
    """The spaced schedule the sampler walks; every array (N,) float64, indexed by spaced step."""

    betas: np.ndarray
    timestep_map: np.ndarray  # (N,) int64: trained step index of each spaced step
    large_variance: bool = False  # MDM's sigma_small=False
    tables: dict[str, np.ndarray] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        betas = np.asarray(self.betas, dtype=np.float64)
        acp = np.cumprod(1.0 - betas)
        acp_prev = np.append(1.0, acp[:-1])
        posterior = betas * (1.0 - acp_prev) / (1.0 - acp)
        tables = {
            "betas": betas,
            "alphas_cumprod": acp,
            "alphas_cumprod_prev": acp_prev,
            "sqrt_alphas_cumprod": np.sqrt(acp),
            "sqrt_one_minus_alphas_cumprod": np.sqrt(1.0 - acp),
            "sqrt_recip_alphas_cumprod": np.sqrt(1.0 / acp),
            "sqrt_recipm1_alphas_cumprod": np.sqrt(1.0 / acp - 1),
            "posterior_variance": posterior,
            "posterior_log_variance_clipped": np.log(np.append(posterior[1], posterior[1:])),
            "posterior_mean_coef1": betas * np.sqrt(acp_prev) / (1.0 - acp),
            "posterior_mean_coef2": (1.0 - acp_prev) * np.sqrt(1.0 - betas) / (1.0 - acp),
        }
        tables["log_variance"] = (
            np.log(np.append(posterior[1], betas[1:]))
            if self.large_variance
            else tables["posterior_log_variance_clipped"]
        )
        object.__setattr__(self, "tables", tables)

    @property
    def num_steps(self) -> int:
        return len(self.betas)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.tables[name]

    def at(self, name: str, t: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
        """Table ``name`` at steps ``t`` (B,), as float32 shaped to broadcast over ``like`` (B, ...)."""
        values = torch.from_numpy(self.tables[name]).to(t.device)[t].float()
        return values.view(-1, *([1] * (like.dim() - 1)))


def make_schedule(name: str, trained_steps: int, steps: int | None = None, large_variance: bool = False) -> Schedule:
    """The schedule a checkpoint trained with ``trained_steps`` samples with, respaced to ``steps``."""
    base = Schedule(named_betas(name, trained_steps), np.arange(trained_steps))
    kept = list(range(trained_steps)) if steps is None else spaced_steps(trained_steps, steps)
    acp = base["alphas_cumprod"]
    betas, last = [], 1.0
    for index in kept:
        betas.append(1 - acp[index] / last)
        last = acp[index]
    return Schedule(np.array(betas), np.array(kept, dtype=np.int64), large_variance)


@dataclass(frozen=True)
class Step:
    """One reverse step's results, each shaped like x_t."""

    mean: torch.Tensor
    log_variance: torch.Tensor
    x_prev: torch.Tensor


def reverse_step(schedule: Schedule, x_t: torch.Tensor, t: torch.Tensor, x0: torch.Tensor, noise: torch.Tensor) -> Step:
    """x_{t-1} from x_t and the predicted x0 at spaced steps ``t`` (B,), with ``noise`` ~ N(0, 1)."""
    mean = schedule.at("posterior_mean_coef1", t, x_t) * x0 + schedule.at("posterior_mean_coef2", t, x_t) * x_t
    log_variance = schedule.at("log_variance", t, x_t).expand_as(x_t)
    nonzero = (t != 0).float().view(-1, *([1] * (x_t.dim() - 1)))
    return Step(mean, log_variance, mean + nonzero * torch.exp(0.5 * log_variance) * noise)
