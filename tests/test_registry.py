"""The registry helper imports lazily and names the valid choices on a typo."""

from __future__ import annotations

import sys

import pytest

from harmon.errors import UnknownNameError
from harmon.registry import Registry


def test_lookup_imports_only_when_asked():
    sys.modules.pop("json.tool", None)
    reg: Registry = Registry("thing", {"tool": "json.tool:main", "dumps": "json:dumps"})
    assert "json.tool" not in sys.modules
    assert reg.load("dumps")({"a": 1}) == '{"a": 1}'
    assert "json.tool" not in sys.modules
    assert sorted(reg) == ["dumps", "tool"] and "tool" in reg and len(reg) == 2


def test_unknown_name_lists_the_valid_ones():
    reg: Registry = Registry("generator", {"composer": "json:dumps", "file": "json:loads"})
    with pytest.raises(UnknownNameError, match=r"unknown generator 'compser'; valid: composer, file"):
        reg.load("compser")


def test_malformed_target_is_refused_at_definition():
    with pytest.raises(ValueError, match="module:attribute"):
        Registry("thing", {"x": "json.dumps"})


def test_generators_use_the_registry():
    from harmon.motion.generators import BACKENDS, get_generator

    assert set(BACKENDS) >= {"composer", "file", "library"}
    with pytest.raises(UnknownNameError, match="valid: composer"):
        get_generator("nope")


def test_every_registry_entry_loads_and_the_choices_agree():
    from typing import get_args

    from harmon.agents.backend import BACKENDS as LLM
    from harmon.agents.commands import PRIMITIVE_MODES
    from harmon.choices import BackendName, EditModeName, ExportFormat, LlmKind, Primitives
    from harmon.cli import COMMANDS
    from harmon.edit.modes import MODES
    from harmon.execute.adapters import ADAPTERS
    from harmon.export.base import Exporter
    from harmon.export.formats import FORMATS
    from harmon.motion.generators import BACKENDS as GENERATORS
    from harmon.motion.importers import IMPORTERS, OPTIONS

    for registry in (COMMANDS, LLM, ADAPTERS, GENERATORS, IMPORTERS):
        for name in registry:
            assert callable(registry.load(name)) or hasattr(registry.load(name), "registered_commands"), name
    assert all(isinstance(FORMATS.load(name), Exporter) for name in FORMATS)
    assert tuple(MODES) == get_args(EditModeName) and get_args(Primitives) == PRIMITIVE_MODES
    assert tuple(ADAPTERS) == get_args(BackendName) and tuple(LLM) == get_args(LlmKind)
    assert set(OPTIONS) == set(IMPORTERS) and tuple(FORMATS) == get_args(ExportFormat)


def test_robot_adapters_declare_what_they_do():
    from harmon.execute.adapters.dry_run import DryRunAdapter
    from harmon.execute.adapters.grx import GrxAdapter

    assert (DryRunAdapter.realtime, DryRunAdapter.log_file) == (False, "dry_run.jsonl")
    assert (GrxAdapter.realtime, GrxAdapter.log_file) == (True, None)
