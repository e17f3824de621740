"""Raters and their tokens: a name is claimed once, and only its token may answer under it.

``POST /api/raters`` with a new name returns a random token, which the rating page keeps in the
browser and sends with every answer (``Authorization: Bearer TOKEN``). The study folder keeps only
each token's SHA-256 (``raters.json``, replaced whole on every change), so a copy of the folder does
not let anyone answer as a rater.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import os
import secrets
import threading
from pathlib import Path

log = logging.getLogger(__name__)

RATERS_FILE = "raters.json"
TOKEN_BYTES = 24  # 192 random bits, 32 URL-safe characters


def _digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


class NameTaken(Exception):
    """The rater name was claimed by someone else (who holds its token)."""


class RaterTokens:
    """The raters of a study and the digests of their tokens, in ``folder/raters.json``."""

    def __init__(self, folder: Path | str) -> None:
        self.path = Path(folder) / RATERS_FILE
        self._lock = threading.Lock()
        self._digests: dict[str, str] = self._read()

    def _read(self) -> dict[str, str]:
        if not self.path.is_file():
            return {}
        try:
            raw = json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            log.warning("%s: unreadable, no rater can answer until it is fixed (%s)", self.path, exc)
            return {}
        return {str(k): str(v) for k, v in raw.items()} if isinstance(raw, dict) else {}

    def _write(self) -> None:
        tmp = self.path.with_name(f".{self.path.name}.tmp")
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(self._digests, f, indent=2, sort_keys=True, ensure_ascii=False)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def join(self, rater: str) -> str:
        """A new token for ``rater``; :class:`NameTaken` when the name is already someone's."""
        with self._lock:
            if rater in self._digests:
                raise NameTaken(rater)
            token = secrets.token_urlsafe(TOKEN_BYTES)
            self._digests[rater] = _digest(token)
            self._write()
        return token

    def holds(self, rater: str, token: str) -> bool:
        """Whether ``token`` is ``rater``'s (compared in constant time)."""
        with self._lock:
            expected = self._digests.get(rater)
        return expected is not None and hmac.compare_digest(expected, _digest(token))

    def __contains__(self, rater: object) -> bool:
        with self._lock:
            return rater in self._digests


__all__ = ["RATERS_FILE", "NameTaken", "RaterTokens"]
