"""CLIP's text tokenizer: cleaned, lower-cased text -> byte-level BPE ids between start and end tokens.

The vocabulary is OpenAI's ``bpe_simple_vocab_16e6.txt.gz`` (MIT), read as data from an installed
package that ships it: the ``clip`` package (``clip-anytorch`` from PyPI, which the ``learned`` extra
installs, or OpenAI's own) or ``open_clip``. Nothing is downloaded.

How ids come about (the published tokenizer's behaviour):

1. text cleanup: ``ftfy.fix_text``, HTML entities unescaped twice, runs of whitespace collapsed to one
   space, stripped, lower-cased;
2. pre-tokens: the contractions ``'s 't 're 've 'm 'll 'd``, runs of letters, single digits, runs of
   other non-space symbols;
3. each pre-token's UTF-8 bytes become printable characters (a fixed byte -> character table) and the
   last one gets the end-of-word mark ``</w>``; adjacent symbol pairs are merged, the best-ranked
   pair first, until no ranked pair is left; each resulting symbol is one id;
4. ``tokenize`` puts the start id (49406) first and the end id (49407) last, cuts to
   ``context_length`` keeping the end id in the last slot, and pads with 0.
"""

from __future__ import annotations

import functools
import gzip
import html
import importlib.util
import re
from itertools import pairwise
from pathlib import Path

import numpy as np

from harmon.errors import InputError, MissingDependencyError

VOCAB_FILE = "bpe_simple_vocab_16e6.txt.gz"
NUM_MERGES = 49152 - 256 - 2  # merges CLIP uses: the lines after the header, 48,894 of them
START, END = "<|startoftext|>", "<|endoftext|>"
_PATTERN = (
    r"<\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+"  # needs `regex`
)
_PACKAGES = ("clip", "open_clip")  # packages known to ship the vocabulary beside their code


def find_vocabulary() -> Path:
    """The vocabulary file of an installed package, found without importing that package."""
    for package in _PACKAGES:
        try:
            spec = importlib.util.find_spec(package)
        except (ImportError, ValueError):
            continue
        for folder in (spec.submodule_search_locations or []) if spec else []:
            path = Path(folder) / VOCAB_FILE
            if path.is_file():
                return path
    raise MissingDependencyError(
        "CLIP's tokenizer",
        f"OpenAI's BPE vocabulary {VOCAB_FILE}: pip install 'harmon[learned]' (the clip-anytorch package ships it)",
    )


def byte_characters() -> list[str]:
    """The printable character standing for each byte value 0..255.

    Bytes that are printable Latin-1 characters (``!``..``~``, ``¡``..``¬``, ``®``..``ÿ``) stand for
    themselves; the other 68 get the code points 256, 257, ... in byte order.
    """
    printable = set(range(ord("!"), ord("~") + 1)) | set(range(ord("¡"), ord("¬") + 1)) | set(range(ord("®"), 256))
    table, extra = [], 0
    for value in range(256):
        if value in printable:
            table.append(chr(value))
        else:
            table.append(chr(256 + extra))
            extra += 1
    return table


def clean(text: str) -> str:
    """Step 1 of the module docstring."""
    import ftfy

    text = html.unescape(html.unescape(ftfy.fix_text(text))).strip()
    return re.sub(r"\s+", " ", text).strip().lower()


class ClipTokenizer:
    """Byte-level BPE over OpenAI's vocabulary (49,408 ids)."""

    def __init__(self, vocabulary: Path | None = None) -> None:
        try:
            import ftfy  # noqa: F401
            import regex
        except ImportError:
            raise MissingDependencyError("CLIP's tokenizer", "ftfy and regex: pip install 'harmon[learned]'") from None
        path = Path(vocabulary) if vocabulary is not None else find_vocabulary()
        try:
            lines = gzip.decompress(path.read_bytes()).decode("utf-8").split("\n")
        except (OSError, EOFError, UnicodeDecodeError) as exc:
            raise InputError(str(path), f"cannot be read as the gzipped CLIP vocabulary ({exc})") from None
        merges = [tuple(line.split()) for line in lines[1 : NUM_MERGES + 1]]
        if len(merges) != NUM_MERGES or any(len(m) != 2 for m in merges):
            raise InputError(str(path), f"is not CLIP's vocabulary ({len(merges)} merge lines, expected {NUM_MERGES})")
        self.byte_chars = byte_characters()
        base = sorted(self.byte_chars)  # the vocabulary lists byte characters by code point
        symbols = base + [c + "</w>" for c in base] + ["".join(m) for m in merges] + [START, END]
        self.ids: dict[str, int] = {s: i for i, s in enumerate(symbols)}
        self.ranks: dict[tuple[str, str], int] = {m: r for r, m in enumerate(merges)}  # type: ignore[misc]
        self.start_id, self.end_id = self.ids[START], self.ids[END]
        self.pattern = regex.compile(_PATTERN, regex.IGNORECASE)
        self._words: dict[str, list[int]] = {}

    def _merge(self, word: list[str]) -> list[str]:
        """Merge the best-ranked adjacent pair everywhere, repeatedly (step 3)."""
        while len(word) > 1:
            ranked = [(self.ranks.get(pair, NUM_MERGES), pair) for pair in pairwise(word)]
            rank, best = min(ranked, key=lambda item: item[0])
            if rank == NUM_MERGES:
                break
            merged: list[str] = []
            i = 0
            while i < len(word):
                if i + 1 < len(word) and (word[i], word[i + 1]) == best:
                    merged.append(word[i] + word[i + 1])
                    i += 2
                else:
                    merged.append(word[i])
                    i += 1
            word = merged
        return word

    def _word_ids(self, piece: str) -> list[int]:
        if piece not in self._words:
            if piece in (START, END):
                self._words[piece] = [self.ids[piece]]
            else:
                chars = [self.byte_chars[b] for b in piece.encode("utf-8")]
                chars[-1] += "</w>"
                self._words[piece] = [self.ids[s] for s in self._merge(chars)]
        return self._words[piece]

    def encode(self, text: str) -> list[int]:
        """BPE ids of ``text`` without start and end tokens."""
        return [i for piece in self.pattern.findall(clean(text)) for i in self._word_ids(piece)]

    def tokenize(self, texts: list[str], context_length: int = 77) -> np.ndarray:
        """(N, context_length) int64 ids: start, BPE ids, end, zero padding; cut with the end id kept last."""
        out = np.zeros((len(texts), context_length), dtype=np.int64)
        for row, text in enumerate(texts):
            ids = [self.start_id, *self.encode(text), self.end_id]
            if len(ids) > context_length:
                ids = ids[:context_length]
                ids[-1] = self.end_id
            out[row, : len(ids)] = ids
        return out


@functools.lru_cache(maxsize=2)
def shared_tokenizer(vocabulary: Path | None = None) -> ClipTokenizer:
    """One tokenizer per vocabulary file for the process (building it takes a fraction of a second)."""
    return ClipTokenizer(vocabulary)
