"""Reading the reference repositories' files: option dumps and checkpoints, with one-line errors.

- MDM writes ``args.json`` (``json.dump`` of every training option) beside ``model*.pt``.
- MoMask writes ``opt.txt`` (``key: value`` lines between two dashed rules) in each model folder.
- Checkpoints are loaded with ``weights_only=True``: plain tensors and containers, no pickled code.

:func:`load_matching` compares a checkpoint's keys and shapes with the module built from the
declared options before loading, so a checkpoint of another size or architecture is reported by
its first missing and first unexpected key instead of a torch traceback.
"""

from __future__ import annotations

import json
import pickle
import zipfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import torch
from torch import nn

from harmon.errors import CheckpointError, InputError


def read_args_json(model_path: Path) -> dict[str, Any]:
    """MDM's ``args.json`` from the checkpoint's folder."""
    path = model_path.parent / "args.json"
    if not path.is_file():
        raise InputError(
            str(path), "MDM's args.json is missing: it must lie beside the checkpoint, as training wrote it"
        )
    try:
        args = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(str(path), f"cannot be read as JSON ({exc})") from None
    if not isinstance(args, dict):
        raise InputError(str(path), "must hold a JSON object of training options")
    return args


def _option_value(text: str) -> Any:
    """MoMask's ``get_opt`` reading: True/False, an int, a float, else the string (``'None'`` stays text)."""
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_opt_txt(folder: Path) -> dict[str, Any]:
    """The options MoMask's training script dumped into ``folder/opt.txt``."""
    path = folder / "opt.txt"
    if not path.is_file():
        raise InputError(str(path), "MoMask's opt.txt is missing: each model folder must hold the one training wrote")
    options: dict[str, Any] = {}
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(str(path), f"cannot be read ({exc})") from None
    for number, line in enumerate(lines, 1):
        stripped = line.strip()
        if not stripped or stripped.startswith("---"):
            continue
        key, sep, value = line.partition(": ")
        if not sep:
            raise InputError(str(path), f"line {number} is not 'key: value': {stripped[:60]!r}")
        options[key.strip()] = _option_value(value.strip())
    return options


def require(options: Mapping[str, Any], keys: Iterable[str], source: str) -> None:
    """Every key present, else one error naming the first missing one."""
    for key in keys:
        if key not in options:
            raise InputError(source, f"option {key!r} is missing")


def load_torch_file(path: Path, what: str) -> Any:
    """``torch.load`` on CPU with ``weights_only=True``; a missing or unreadable file is an input error."""
    if not path.is_file():
        raise InputError(str(path), f"no such {what}")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except (OSError, RuntimeError, EOFError, zipfile.BadZipFile, pickle.UnpicklingError, ValueError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise InputError(str(path), f"cannot be read as a PyTorch checkpoint ({first[:200]})") from None


def pick_state_dict(checkpoint: Any, keys: Iterable[str], source: str) -> dict[str, torch.Tensor]:
    """The state dict stored under the first of ``keys`` present (or the checkpoint itself with no keys)."""
    names = list(keys)
    if not isinstance(checkpoint, Mapping):
        raise CheckpointError(source, f"holds a {type(checkpoint).__name__}, not a dictionary of weights")
    for name in names:
        if name in checkpoint:
            checkpoint = checkpoint[name]
            break
    else:
        if names:
            raise CheckpointError(
                source, f"has no {' or '.join(repr(n) for n in names)} entry (has {sorted(checkpoint)[:8]})"
            )
    if not isinstance(checkpoint, Mapping) or not all(isinstance(v, torch.Tensor) for v in checkpoint.values()):
        raise CheckpointError(source, "does not hold a state dict of tensors")
    return {str(k): v.detach() for k, v in checkpoint.items()}


def load_matching(
    module: nn.Module, state: Mapping[str, torch.Tensor], source: str, declared: str, ignore: Iterable[str] = ()
) -> None:
    """Load ``state`` into ``module`` when keys and shapes match exactly, else a :class:`CheckpointError`.

    ``declared`` describes the architecture the options declare (for the message); keys starting with
    any of ``ignore`` are dropped from the checkpoint first (e.g. ``clip_model.``).
    """
    skip = tuple(ignore)
    given = {k: v for k, v in state.items() if not (skip and k.startswith(skip))}
    expected = module.state_dict()
    missing = [k for k in expected if k not in given]
    unexpected = [k for k in given if k not in expected]
    if missing or unexpected:
        parts = []
        if missing:
            parts.append(f"first missing key {missing[0]!r} ({len(missing)} missing)")
        if unexpected:
            parts.append(f"first unexpected key {unexpected[0]!r} ({len(unexpected)} unexpected)")
        raise CheckpointError(
            source, f"does not match the declared architecture ({declared}): {'; '.join(parts)}", missing, unexpected
        )
    for key, tensor in expected.items():
        if tuple(given[key].shape) != tuple(tensor.shape):
            raise CheckpointError(
                source,
                f"does not match the declared architecture ({declared}): {key!r} has shape "
                f"{tuple(given[key].shape)}, expected {tuple(tensor.shape)}",
            )
    module.load_state_dict({k: v.to(expected[k].dtype) for k, v in given.items()}, strict=True)
