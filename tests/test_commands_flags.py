"""The command line is made from configs: each option declared once, refused where it does not apply."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import pytest
import typer
from typer.main import get_command

from harmon.commands.app import build_app
from harmon.commands.flags import Configs, Part, takes
from harmon.configs import When, check_fields, declared, option

OWN = {"out", "force", "help"}  # a command's own parameters besides its arguments


@dataclass(frozen=True)
class Light:
    """A toy config: one field is one option."""

    mode: Literal["on", "off"] = option("on", help="Switch.")
    level: int = option(3, help="Brightness.", low=1, high=5, when=When("mode", ("on",)))

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class Timer:
    minutes: float = option(1.0, help="Minutes before it turns off.", low=0.5, unit="min")

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class Dimmer(Light):
    """A config that adds one field: the command gets one more flag, nothing else changes."""

    fade: bool = option(False, help="Fade instead of switching.")


def _app(*parts: Part, seen: list | None = None) -> typer.Typer:
    app = typer.Typer()

    @app.command()
    @takes(*parts)
    def lamp(name: Annotated[str, typer.Argument()], *, configs: Configs) -> None:
        """A lamp."""
        if seen is not None:
            seen.append((name, configs))

    return app


def _invoke(app: typer.Typer, args: list[str]) -> tuple[int, str]:
    from harmon.commands.app import run_app

    return run_app(list(args), app=app), ""


def test_options_help_defaults_and_refusals_come_from_the_fields(capsys):
    seen: list = []
    parts = (Part(Light, "Light"), Part(Timer, "Timer", when=When("mode", ("off",))))
    app = _app(*parts, seen=seen)
    assert _invoke(app, ["hall", "--level", "5", "--mode", "on"])[0] == 0
    name, configs = seen[-1]
    assert name == "hall"
    assert configs.get(Light) == Light("on", 5) and configs.optional(Timer) is None
    for args, said in (
        (["hall", "--minutes", "2"], "--minutes: applies only with --mode off"),
        (["hall", "--mode", "off", "--level", "2"], "--level: applies only with --mode on"),
        (["hall", "--level", "9"], "--level: must be between 1 and 5, got 9"),
        (["hall", "--mode", "off", "--minutes", "0.1"], "--minutes: must be at least 0.5 min, got 0.1"),
    ):
        code, _ = _invoke(app, args)
        err = capsys.readouterr().err
        assert code == 2 and said in err and err.count("\n") == 1, (args, err)
    assert _invoke(app, ["hall", "--help"])[0] == 0
    shown = " ".join(capsys.readouterr().out.split())
    for text in ("Brightness. [range: 1 to 5] [default: 3]", "Timer (with --mode off)", "<on|off>"):
        assert text in shown, text


def test_adding_an_option_is_one_field():
    seen: list = []
    app = _app(Part(Dimmer, "Light"), seen=seen)
    assert _invoke(app, ["hall", "--fade"])[0] == 0
    assert seen[-1][1].get(Dimmer) == Dimmer(fade=True)


def _commands():
    root = get_command(build_app())
    for name, command in root.commands.items():
        subs = getattr(command, "commands", None)
        yield from (((f"{name} {s}"), c) for s, c in subs.items()) if subs else [(name, command)]


def test_every_option_of_every_command_is_a_config_field():
    for name, command in _commands():
        parts = getattr(command.callback, "parts", ())
        fields = {d.name: d for p in parts for d in p.options}
        options = [p for p in command.params if isinstance(p, typer.core.TyperOption) and p.name not in OWN]
        for param in options:
            assert param.name in fields, f"harmon {name} {param.opts[0]} is declared outside a config"
            assert param.help and fields[param.name].spec.help in param.help, (name, param.name)


def test_help_lists_every_option_with_its_config(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")
    from harmon.cli import main

    assert main(["generate", "--help"]) == 0
    shown = " ".join(capsys.readouterr().out.split())
    for panel in ("MDM / MoMask (with --generator mdm or momask)", "Execution (with --execute)", "Editing"):
        assert panel in shown, panel
    from harmon.execute.config import ExecuteConfig

    for item in declared(ExecuteConfig):
        assert (item.flag in shown) == (item.name != "no_video"), item.flag  # generate offers three of four


def test_config_json_holds_the_resolved_tree(tmp_path, capsys):
    from harmon.cli import main

    out = tmp_path / "o"
    args = ["generate", "a person nods", "--out", str(out), "--no-render", "--mode", "none", "--duration", "1"]
    assert main([*args, "--execute", "--rate", "25"]) == 0, capsys.readouterr().err
    config = json.loads((out / "config.json").read_text())
    assert config["execute"] == {
        "rate": 25.0,
        "sim": False,
        "sim_base": "free",
        "no_video": False,
        "backend": "dry-run",
    }
    assert config["generator_options"] == {"fps": 30.0, "height": 1.72}  # the composer's, defaults included
    assert config["ik"]["solver"] == "daqp" and config["edit"]["mode"] == "none"
    assert Path(config["ik"]["convergence_tasks"][0]) == Path("pelvis")


@pytest.mark.parametrize("stream", ["stdout", "stderr"])
def test_a_piped_output_is_never_wrapped(stream, monkeypatch, capsys):
    from harmon.commands.common import console

    monkeypatch.delenv("COLUMNS", raising=False)
    long = "quality: 10 / 11 checks pass; failed: " + "x" * 150 + " (limit <= 0.05)"
    console(stderr=stream == "stderr").print(long)
    assert getattr(capsys.readouterr(), "out" if stream == "stdout" else "err") == long + "\n"


def test_a_server_on_every_address_says_so():
    from harmon.commands.common import served_at

    assert served_at("127.0.0.1", 8000) == "http://127.0.0.1:8000/"
    wide = served_at("0.0.0.0", 8000)
    assert not wide.startswith("http://127.0.0.1") and "every address" in wide and ":8000/" in wide
    assert served_at("::1", 80) == "http://[::1]:80/"


def test_help_reads_every_config_without_loading_a_heavy_library():
    import subprocess
    import sys

    code = (
        "import sys; from harmon.commands.app import build_app; build_app(); "
        "print(sorted(m for m in ('numpy', 'pydantic', 'mujoco', 'pinocchio', 'torch', 'viser') if m in sys.modules))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr
