"""What an export reads: one motion (a folder holding ``motion.npz``, or the file) or every motion of a
batch output (a folder with ``index.jsonl``), each as the kinematic or the simulated motion.

The simulated motion of a folder ``DIR`` is ``DIR/execute/sim/motion.npz`` (``harmon execute DIR
--out DIR --sim``); ``DIR`` may also be the ``execute`` folder itself. A clip's name is the folder's
name (or the file's stem when it is not ``motion``); a batch's clips are named after their output
folders below the batch, ``/`` written ``__`` so every clip sits directly in the export folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from harmon.batch.index import FILE_NAME as INDEX_FILE
from harmon.batch.index import Index, batch_folder
from harmon.errors import InputError
from harmon.io.motion_file import FILE_NAME as MOTION_FILE
from harmon.io.motion_file import resolve_motion_path

EXECUTE_DIR, SIM_DIR = "execute", "sim"


@dataclass(frozen=True)
class ClipInput:
    name: str  # the clip's name in the export
    motion: Path  # the motion file to read
    folder: Path  # the motion's folder (its report.json names the robot)


@dataclass(frozen=True)
class ExportInputs:
    path: Path  # what was given: a motion folder or file, or a batch output
    clips: tuple[ClipInput, ...]
    dataset: bool  # read from a batch's index.jsonl
    skipped: tuple[tuple[str, str], ...] = ()  # (batch input, why it is not exported)


def simulated_motion(folder: Path) -> Path:
    """``folder``'s simulated motion file, or an ``InputError`` saying how to make it."""
    for path in (folder / EXECUTE_DIR / SIM_DIR / MOTION_FILE, folder / SIM_DIR / MOTION_FILE):
        if path.is_file():
            return path
    raise InputError(
        str(folder / EXECUTE_DIR / SIM_DIR / MOTION_FILE),
        f"no simulated motion; run harmon execute {folder} --out {folder} --sim first (or use --source motion)",
    )


def _clip_name(motion: Path) -> str:
    """A motion file's clip name: its stem, or its folder's name for a ``motion.npz``."""
    return motion.stem if motion.stem != "motion" else motion.resolve().parent.name


def single_input(path: Path, source: str) -> ExportInputs:
    """The one motion of a folder or a motion file."""
    if source == "sim":
        folder = path if path.is_dir() else path.parent
        name = folder.resolve().parent.name if folder.name == EXECUTE_DIR else folder.resolve().name
        return ExportInputs(path, (ClipInput(name, simulated_motion(folder), folder),), dataset=False)
    motion = resolve_motion_path(path)
    return ExportInputs(path, (ClipInput(_clip_name(motion), motion, motion.parent),), dataset=False)


def batch_inputs(batch: Path, source: str) -> ExportInputs:
    """Every finished input of the batch ``batch`` (failed and missing ones are skipped, with why)."""
    clips, skipped = [], []
    for record in Index(batch).load().values():
        if record.status != "done":
            skipped.append((record.input, f"its retargeting failed: {record.error}"))
            continue
        folder = batch / record.output
        try:
            motion = simulated_motion(folder) if source == "sim" else resolve_motion_path(folder)
        except InputError as exc:
            skipped.append((record.input, str(exc)))
            continue
        clips.append(ClipInput(record.output.replace("/", "__"), motion, folder))
    if not clips:
        why = f"; e.g. {skipped[0][0]}: {skipped[0][1]}" if skipped else ""
        raise InputError(str(batch / INDEX_FILE), f"lists no motion to export{why}")
    return ExportInputs(batch, tuple(clips), dataset=True, skipped=tuple(skipped))


def export_inputs(path: Path | str, source: str = "motion") -> ExportInputs:
    """The motions of ``path``: a batch output (or its ``index.jsonl``), a motion folder or file."""
    path = Path(path)
    batch = batch_folder(path)
    if batch is not None:
        return batch_inputs(batch, source)
    if not path.exists():
        raise InputError(str(path), "no such motion folder, motion file or batch output")
    return single_input(path, source)


__all__ = ["ClipInput", "ExportInputs", "batch_inputs", "export_inputs", "simulated_motion", "single_input"]
