"""A user's motion library: the motion files of a folder and their text labels.

Labels come, first found, from an annotation file at the library root (``labels.tsv``: one
``relative/path<TAB>text`` per line; ``labels.json``: ``{"relative/path": "text" | ["text", ...]}``),
from a caption file beside the motion (``NAME.txt``, or ``../texts/NAME.txt`` as HumanML3D lays it
out; lines ``caption#tokens#...``, the caption kept), or from the file name:
``dataset-2_wave-right-hand_normal_001.bvh`` -> "wave right hand" (``_``-separated fields holding
digits, and fields every file of the folder shares, are dropped). No file is parsed here.
"""

from __future__ import annotations

import json
import logging
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from harmon.errors import InputError

log = logging.getLogger(__name__)

MOTION_SUFFIXES = (".bvh", ".npy", ".npz")
LABEL_FILES = ("labels.tsv", "labels.json")


@dataclass(frozen=True)
class LibraryClip:
    path: Path  # the motion file
    name: str  # path relative to the library root, with "/" separators
    label: str  # the text it is retrieved by
    label_from: str  # "labels.tsv", "labels.json", "caption file" or "file name"


def _read_annotations(root: Path) -> tuple[dict[str, str], str]:
    for file_name in LABEL_FILES:
        path = root / file_name
        if not path.is_file():
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        if file_name.endswith(".json"):
            try:
                data = json.loads(text)
            except json.JSONDecodeError as exc:
                raise InputError(str(path), f"is not valid JSON ({exc})") from None
            if not isinstance(data, dict):
                raise InputError(str(path), 'must map files to texts: {"file.bvh": "text", ...}')
            out = {}
            for key, value in data.items():
                texts = value if isinstance(value, list) else [value]
                out[str(key)] = " ; ".join(str(t) for t in texts)
            return out, file_name
        out = {}
        for number, line in enumerate(text.splitlines(), start=1):
            if not line.strip() or line.startswith("#"):
                continue
            if "\t" not in line:
                raise InputError(str(path), f"line {number} needs 'file<TAB>text'")
            key, label = line.split("\t", 1)
            out[key.strip()] = f"{out[key.strip()]} ; {label.strip()}" if key.strip() in out else label.strip()
        return out, file_name
    return {}, ""


def _caption(path: Path) -> str:
    for candidate in (path.with_suffix(".txt"), path.parent.parent / "texts" / f"{path.stem}.txt"):
        if candidate.is_file():
            lines = candidate.read_text(encoding="utf-8", errors="replace").splitlines()
            captions = [ln.split("#", 1)[0].strip() for ln in lines if ln.split("#", 1)[0].strip()]
            if captions:
                return " ; ".join(captions)
    return ""


def _fields(path: Path) -> list[str]:
    return [f for f in re.split(r"_+", path.stem) if f and not re.search(r"\d", f)]


def name_labels(paths: list[Path]) -> dict[Path, str]:
    """Labels from file names; fields shared by every file of a folder (a style, a set) are dropped."""
    fields = {p: _fields(p) for p in paths}
    shared = Counter(f for p in paths for f in set(fields[p]))
    common = {f for f, n in shared.items() if n == len(paths) and len(paths) > 1}
    labels = {}
    for p in paths:
        kept = [f for f in fields[p] if f not in common] or fields[p]
        labels[p] = " ".join(re.sub(r"[-.\s]+", " ", f).strip() for f in kept).strip()
    return labels


def scan_library(root: Path | str, include_npz: bool = False) -> list[LibraryClip]:
    """Every labelled motion file under ``root`` (recursively), sorted by name."""
    root = Path(root)
    if not root.is_dir():
        raise InputError(str(root), "motion library must be a folder of .bvh / .npy files")
    suffixes = MOTION_SUFFIXES if include_npz else tuple(s for s in MOTION_SUFFIXES if s != ".npz")
    files = sorted(p for p in root.rglob("*") if p.is_file() and p.suffix.lower() in suffixes)
    annotations, annotation_file = _read_annotations(root)
    from_names = name_labels(files)
    clips = []
    for path in files:
        name = path.relative_to(root).as_posix()
        if name in annotations or path.name in annotations:
            label, source = annotations.get(name, annotations.get(path.name, "")), annotation_file
        elif caption := _caption(path):
            label, source = caption, "caption file"
        else:
            label, source = from_names[path], "file name"
        if label:
            clips.append(LibraryClip(path, name, label, source))
        else:
            log.info("%s: no label (annotation, caption or name); left out of the library", path)
    if not clips:
        raise InputError(str(root), f"holds no labelled motion files ({', '.join(suffixes)})")
    return clips
