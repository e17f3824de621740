"""``harmon study make | serve | score``: the paper's human study for any descriptions and modes."""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.markup import escape

from harmon.commands.common import ForceOpt, console, output_dir, served_at
from harmon.commands.flags import Configs, Part, takes
from harmon.commands.parts import ROBOT, RobotChoice
from harmon.configs import check_fields, option
from harmon.edit.config import EditConfig
from harmon.motion.generators.config import GenerationConfig
from harmon.render.config import RenderConfig
from harmon.study.config import StudyConfig

app = typer.Typer(help="The human study of the paper: make a study, serve it to raters, score the answers.")


@dataclass(frozen=True)
class ServeConfig:
    """Where ``harmon study serve`` listens."""

    port: int = option(8000, help="Port to listen on (0: any free port).", low=0, high=65535)
    host: str = option("127.0.0.1", help="Address to listen on; 127.0.0.1 keeps the study to this machine.")

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class ScoreConfig:
    """How ``harmon study score`` prints the scores."""

    json_out: bool = option(False, help="Print the scores as JSON instead of a table.", flag="--json")


MAKE = (
    Part(StudyConfig, "Study"),
    ROBOT,
    Part(GenerationConfig, "Motion", only=("seed", "duration")),
    Part(RenderConfig, "Video", only=("size",)),
    Part(EditConfig, "Editing agents", only=("llm", "base_url")),
)


@app.command("make")
@takes(*MAKE)
def make(
    prompts: Annotated[
        Path, typer.Argument(help="JSON-lines prompts file: {id, text} per line (preds, if any, are not used).")
    ],
    out: Annotated[Path, typer.Option("--out", help="Study folder (replaced whole on success).")],
    force: ForceOpt = False,
    *,
    configs: Configs,
) -> None:
    """Generate every (description, mode), render each from a camera turning with the robot; write STUDY/."""
    from harmon.commands.progress import stage_progress
    from harmon.robots import load_robot
    from harmon.study.make import make_study

    model = load_robot(configs.get(RobotChoice).robot)  # the one robot every clip's stages receive
    out = output_dir(out, force, inputs=[prompts])
    with stage_progress() as progress:
        report = (lambda done, total, what: progress("study", done, total)) if progress else None
        study = make_study(
            prompts,
            out,
            modes=configs.get(StudyConfig).names,
            robot=model,
            generation=configs.get(GenerationConfig),
            edit=configs.get(EditConfig),
            render=configs.get(RenderConfig),
            progress=report,
            force=force,
        )
    console().print(
        f"[bold]{escape(str(out))}[/bold]: {len(study.items)} items x {len(study.modes)} modes "
        f"({', '.join(study.modes)}); serve it with: harmon study serve {escape(str(out))}"
    )


@app.command("serve")
@takes(Part(ServeConfig, "Server"))
def serve(
    study: Annotated[Path, typer.Argument(help="A study folder made by harmon study make.")],
    *,
    configs: Configs,
) -> None:
    """Serve the rating page; answers go to STUDY/answers.jsonl as they come. Ctrl-C to stop."""
    from harmon.study.server import make_server

    config = configs.get(ServeConfig)
    server = make_server(study, host=config.host, port=config.port)
    where = served_at(str(server.server_address[0]), int(server.server_address[1]))
    shown = console()
    shown.print(f"harmon study: serving {escape(str(study))} at [bold]{escape(where)}[/bold]; Ctrl-C to stop")
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        shown.print("harmon study: stopped; answers are in " + escape(str(Path(study) / "answers.jsonl")))
    finally:
        server.shutdown()
        server.server_close()


@app.command("score")
@takes(Part(ScoreConfig, "Output"))
def score(
    study: Annotated[Path, typer.Argument(help="A study folder with answers.")],
    *,
    configs: Configs,
) -> None:
    """Print the paper's table: normalized score per mode (and per aspect), favoured share, raters, items."""
    import json

    from harmon.study.score import score_study
    from harmon.study.spec import ANSWERS_FILE, load_study
    from harmon.study.store import AnswerStore

    spec = load_study(study)
    result = score_study(spec, AnswerStore(Path(study) / ANSWERS_FILE).latest())
    if configs.get(ScoreConfig).json_out:
        print(json.dumps(result.to_dict(), indent=2))
        return
    _table(study, result)


def _table(study: Path, result: Any) -> None:
    from rich.table import Table

    from harmon.study.spec import ASPECTS

    table = Table(
        title=f"harmon study {escape(study.name)}: {result.raters} raters, {result.items}/{result.total_items} items"
    )
    columns = (
        "mode",
        "normalized score %",
        *(f"{label} %" for _, label in ASPECTS),
        "favoured %",
        "favoured / harmon %",
    )
    for col in columns:
        table.add_column(col, justify="right" if col != "mode" else "left")
    for m in result.modes:
        relative = "-" if m.relative is None else f"{m.relative:.1f}"
        aspects = (f"{m.aspects[k]:.1f}" for k, _ in ASPECTS)
        table.add_row(escape(m.mode), f"{m.normalized:.1f}", *aspects, f"{m.favoured:.1f}", relative)
    shown = console()
    shown.print(table)
    shown.print(
        f"raters {result.raters}, items {result.items} of {result.total_items}, assessments {result.answers} "
        "(each rater's last answer per item)"
    )
