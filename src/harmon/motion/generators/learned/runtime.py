"""What every learned generator needs first: torch present, a device, a seeded random source."""

from __future__ import annotations

from typing import Any

from harmon.errors import InputError, MissingDependencyError

INSTALL = "torch: pip install 'harmon[learned]' (or install torch yourself, e.g. the CPU build)"
DEVICES = ("cpu", "cuda")


def require_torch(feature: str) -> None:
    """Raise :class:`MissingDependencyError` naming ``feature`` when torch cannot be imported."""
    try:
        import torch  # noqa: F401
    except ImportError:
        raise MissingDependencyError(feature, INSTALL) from None


def resolve_device(device: str | None) -> str:
    """``cpu``, ``cuda`` or None (cuda when available, else cpu); cuda must really be there."""
    import torch

    if device is None:
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device not in DEVICES:
        raise InputError("--device", f"must be one of {', '.join(DEVICES)}, got {device!r}")
    if device == "cuda" and not torch.cuda.is_available():
        raise InputError("--device", "cuda was asked for but torch sees no CUDA device (or is a CPU build)")
    return device


def seeded_generator(seed: int, device: str) -> Any:
    """A ``torch.Generator`` on ``device`` seeded with ``seed``: the only random source of a run."""
    import torch

    generator = torch.Generator(device=device)
    generator.manual_seed(int(seed))
    return generator
