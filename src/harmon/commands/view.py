"""``harmon view``: output folders in the browser, side by side and in sync (or as one HTML page)."""

from __future__ import annotations

import logging
import threading
from pathlib import Path
from typing import Annotated

import typer

from harmon.errors import InputError


def run(
    dirs: Annotated[
        list[Path], typer.Argument(help="Output folders holding motion.npz (harmon generate / retarget outputs).")
    ],
    port: Annotated[int, typer.Option(help="Port of the viewer (the next free one if it is taken).")] = 8080,
    host: Annotated[
        str, typer.Option(help="Address to listen on; 127.0.0.1 keeps the viewer to this machine.")
    ] = "127.0.0.1",
    export: Annotated[
        Path | None,
        typer.Option(
            help="Write one self-contained HTML page playing the motions (opens offline in any browser) and exit."
        ),
    ] = None,
) -> None:
    """Show output folders in the browser: robot and human skeleton, playback, plan timeline, joint plots, editing rounds."""
    from rich.console import Console
    from rich.markup import escape

    from harmon.view.app import Viewer, export_html
    from harmon.view.runs import load_runs

    # A malformed request to the viewer is refused and the viewer goes on; the websocket library would
    # also log each one with a traceback, which is not an error of the viewer.
    logging.getLogger("websockets").setLevel(logging.CRITICAL)
    if not 1 <= port <= 65535:
        raise InputError("--port", f"must be between 1 and 65535, got {port}")
    runs = load_runs(dirs)
    console = Console()
    if export is not None:
        path = export_html(runs, export)
        console.print(f"[bold]{escape(str(path))}[/bold]: {len(runs)} run(s), open it in a browser")
        return
    viewer = Viewer(runs, host=host, port=port)
    moved = f" (port {port} was taken)" if viewer.port != port else ""
    console.print(
        f"harmon view: {len(runs)} run(s) at [bold]{viewer.url}[/bold]{moved}; Ctrl-C to stop", soft_wrap=True
    )
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        console.print("harmon view: stopped")
    finally:
        viewer.close()
