"""``make_study``: every (description, mode) generated and rendered, written as a study folder.

Layout of ``STUDY/``:

- ``study.json``: the prompts file, the modes, the seed, and per item its description and clips
  (an opaque token, the hidden mode, the video and the generate output folder);
- ``runs/item_NNN/MODE/``: the ``harmon generate`` output of each mode (motion, plan, agents, report)
  and its render (video from a front camera that turns with the robot, frames);
- ``media/item_NNN/TOKEN.mp4``: the videos the raters see, named by token only;
- ``config.json``: the options the study was made with; ``report.json``: what was made, how long
  each stage took and every run's notes;
- ``answers.jsonl`` and ``raters.json``: written by ``harmon study serve``.

Clip tokens come from a random generator seeded with ``seed``: the same prompts, modes and seed
give the same study. Only each prompt's ``id`` and ``text`` are read; ``preds`` may be absent.
"""

from __future__ import annotations

import json
import logging
import random
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from harmon.choices import EditMode
from harmon.edit.config import EditConfig
from harmon.io.atomic import atomic_output_dir
from harmon.io.config import write_config
from harmon.io.report import Report
from harmon.motion.generators.config import GenerationConfig
from harmon.render.config import Camera, RenderConfig
from harmon.study.config import check_modes
from harmon.study.spec import STUDY_FILE, Clip, Item, Study

if TYPE_CHECKING:
    from harmon.robots import RobotModel

log = logging.getLogger(__name__)

Progress = Callable[[int, int, str], None]  # (done, total, what)
CAMERA: Camera = "follow-heading"  # each video turns with the robot: a wave after a turn is still seen from the front


@dataclass
class _Maker:
    """The state of one study being made in the temporary folder ``tmp``."""

    tmp: Path
    robot: RobotModel
    generation: GenerationConfig
    edit: EditConfig
    render: RenderConfig
    report: Report
    rng: random.Random
    progress: Progress | None
    total: int
    done: int = 0

    def clip(self, folder: str, text: str, mode: str) -> tuple[Clip, list[str]]:
        """One (description, mode): generated, rendered, its video copied under a token."""
        from harmon.pipeline import generate
        from harmon.render.outputs import render_to_folder

        run = Path("runs") / folder / mode
        g = self.generation
        with self.report.stage("generate"):
            result = generate(
                text,
                self.tmp / run,
                robot=self.robot,
                seed=g.seed,
                duration=g.duration,
                render=False,
                edit=replace(self.edit, mode=cast(EditMode, mode)),
            )
        plan = json.loads((self.tmp / run / "plan.json").read_text())
        with self.report.stage("render"):
            render_to_folder(result.motion, self.tmp / run, robot=self.robot, **self.render.drawing(), plan=plan)
        token = f"{self.rng.getrandbits(48):012x}"
        video = Path("media") / folder / f"{token}.mp4"
        (self.tmp / video).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(self.tmp / run / "video.mp4", self.tmp / video)
        self.done += 1
        if self.progress:
            self.progress(self.done, self.total, f"{folder} {mode}")
        notes = [f"{folder} {mode}: {note}" for note in result.notes]
        return Clip(clip=token, mode=mode, video=video.as_posix(), run=run.as_posix()), notes


def make_study(
    prompts: Path | str,
    out: Path | str,
    *,
    modes: Sequence[str] = ("harmon", "retarget-only", "vlm-only"),
    robot: RobotModel,
    generation: GenerationConfig | None = None,
    edit: EditConfig | None = None,
    render: RenderConfig | None = None,
    progress: Progress | None = None,
    force: bool = False,
) -> Study:
    """Generate and render every prompt of ``prompts`` in every mode; write the study folder ``out``.

    ``generation``: the seed and duration (the composer makes every motion); ``edit``: the agents'
    model (its mode is each of ``modes``); ``render``: the video's size (the camera turns with the robot).
    """
    from harmon.evaluate.prompts import load_prompts

    names = check_modes(list(modes))
    generation, edit = generation or GenerationConfig(), edit or EditConfig()
    render = replace(render or RenderConfig(), camera=CAMERA)
    edit.check()
    items_in = load_prompts(prompts, tuple(robot.spec.keypoints), with_preds=False)
    report = Report()
    with atomic_output_dir(out, force=force) as tmp:
        rng, total = random.Random(generation.seed), len(items_in) * len(names)
        maker = _Maker(tmp, robot, generation, edit, render, report, rng, progress, total)
        items, notes = [], []
        for n, prompt in enumerate(items_in):
            made = [maker.clip(f"item_{n:03d}", prompt.text, mode) for mode in names]
            clips = [clip for clip, _ in made]
            notes += [note for _, said in made for note in said]
            maker.rng.shuffle(clips)
            items.append(Item(id=prompt.id, text=prompt.text, clips=tuple(clips)))
        study = _study(prompts, names, robot.reference, generation.seed, items)
        (tmp / STUDY_FILE).write_text(study.model_dump_json(indent=2, by_alias=True) + "\n")
        settings: dict[str, Any] = {"prompts": prompts, "modes": names, "robot": robot.reference}
        write_config(tmp, "study make", {**settings, "generation": generation, "edit": edit, "render": render})
        report.set("items", len(items))
        report.set("clips", maker.done)
        report.set("notes", notes)
        report.write(tmp / "report.json")
    log.info("study of %d items x %d modes written to %s", len(items), len(names), out)
    return study


def _study(prompts: Path | str, modes: list[str], robot: str, seed: int, items: list[Item]) -> Study:
    return Study.model_validate(
        {
            "schema": "harmon.study/1",
            "prompts": str(prompts),
            "modes": modes,
            "robot": robot,
            "seed": seed,
            "items": items,
        }
    )


__all__ = ["make_study"]
