"""Packages whose names are imported on first use, so that their light modules (a config) stay light.

``harmon --help`` reads every component's config; the config sits beside the component, in a
package whose other modules load MuJoCo, Pinocchio or torch. Such a package's ``__init__`` maps each
name it exports to the module defining it and imports that module only when the name is used.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any


def lazy_exports(package: str, exports: Mapping[str, str]) -> Callable[[str], Any]:
    """A module ``__getattr__`` for ``package``: name -> the module that defines it, imported once."""

    def __getattr__(name: str) -> Any:
        module = exports.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)
        return value

    return __getattr__


__all__ = ["lazy_exports"]
