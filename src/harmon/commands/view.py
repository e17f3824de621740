"""``harmon view``: output folders in the browser, side by side and in sync (or as one HTML page)."""

from __future__ import annotations

import logging
import threading
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from harmon.commands.common import console, served_at
from harmon.commands.flags import Configs, Part, takes
from harmon.view.config import ViewConfig


@takes(Part(ViewConfig, "Viewer"))
def run(
    dirs: Annotated[
        list[Path], typer.Argument(help="Output folders holding motion.npz (harmon generate / retarget outputs).")
    ],
    *,
    configs: Configs,
) -> None:
    """Show output folders in the browser: robot and human skeleton, playback, plan timeline, joint plots, editing rounds."""
    from harmon.view.app import Viewer, export_html
    from harmon.view.runs import load_runs

    # A malformed request to the viewer is refused and the viewer goes on; the websocket library would
    # also log each one with a traceback, which is not an error of the viewer.
    logging.getLogger("websockets").setLevel(logging.CRITICAL)
    config = configs.get(ViewConfig)
    runs = load_runs(dirs)
    shown = console()
    if config.export is not None:
        path = export_html(runs, config.export)
        shown.print(f"[bold]{escape(str(path))}[/bold]: {len(runs)} run(s), open it in a browser")
        return
    viewer = Viewer(runs, host=config.host, port=config.port)
    moved = f" (port {config.port} was taken)" if viewer.port != config.port else ""
    where = escape(served_at(viewer.host, viewer.port))
    shown.print(f"harmon view: {len(runs)} run(s) at [bold]{where}[/bold]{moved}; Ctrl-C to stop")
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        shown.print("harmon view: stopped")
    finally:
        viewer.close()
