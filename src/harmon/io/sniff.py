"""What a file is, from its first bytes: so that a wrong format gets a message naming what it is."""

from __future__ import annotations

from pathlib import Path

KINDS = {
    "npy": "a NumPy .npy array",
    "npz": "a zip archive (.npz)",
    "pickle": "a Python pickle",
    "bvh": "a BVH motion-capture text file",
    "json": "a JSON text file",
    "text": "a text file",
    "empty": "an empty file",
    "binary": "a binary file of unknown kind",
}


def sniff(path: Path | str) -> str:
    """One of :data:`KINDS` for the file at ``path`` (read: its first 512 bytes)."""
    with open(path, "rb") as fh:
        head = fh.read(512)
    if not head:
        return "empty"
    if head.startswith(b"\x93NUMPY"):
        return "npy"
    if head.startswith((b"PK\x03\x04", b"PK\x05\x06")):
        return "npz"
    if head[:1] == b"\x80" and len(head) > 1 and head[1] <= 5:
        return "pickle"
    try:
        text = head.decode("utf-8").lstrip("\ufeff \t\r\n")
    except UnicodeDecodeError:
        return "binary"
    if text.upper().startswith("HIERARCHY"):
        return "bvh"
    if text.startswith(("{", "[")):
        return "json"
    return "text"


def describe(path: Path | str) -> str:
    """``"a BVH motion-capture text file"`` and so on."""
    return KINDS[sniff(path)]
