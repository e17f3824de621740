"""Named, lazily imported implementations: generators, LLM backends, robot adapters, importers.

A registry maps a user-facing name to ``"module:attribute"``. Nothing is imported until a name is
looked up, so optional dependencies (torch, openai, a robot SDK) are only needed when used, and an
unknown name fails with ``UnknownNameError`` listing the valid ones.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping
from typing import Any, Generic, TypeVar

from harmon.errors import UnknownNameError

T = TypeVar("T")


class Registry(Mapping[str, str], Generic[T]):
    """``kind`` names what is registered (for error messages), ``entries`` maps name -> "module:attr"."""

    def __init__(self, kind: str, entries: Mapping[str, str]) -> None:
        for name, target in entries.items():
            if target.count(":") != 1:
                raise ValueError(f"{kind} {name!r}: target must be 'module:attribute', got {target!r}")
        self.kind = kind
        self._entries = dict(entries)

    def __getitem__(self, name: str) -> str:
        return self._entries[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def check(self, name: str) -> str:
        """``name`` itself when registered, else ``UnknownNameError`` naming the valid choices."""
        if name not in self._entries:
            raise UnknownNameError(self.kind, name, self._entries)
        return name

    def load(self, name: str) -> T:
        """The object registered as ``name``, importing its module now."""
        module, attribute = self._entries[self.check(name)].split(":")
        return getattr(importlib.import_module(module), attribute)

    def create(self, name: str, *args: Any, **kwargs: Any) -> Any:
        """Call the registered factory ``name`` with the given arguments."""
        factory: Any = self.load(name)
        return factory(*args, **kwargs)
