"""The ``library`` generator: retrieve the best-matching clip of a user's motion library by text.

Clips are ranked by BM25 between the description and their labels (see
:mod:`harmon.motion.generators.library_index` for where labels come from); only the chosen file is
parsed. The clip is trimmed, or looped with a crossfade, to the requested duration. The plan records
the query terms, the top five clips with scores, and the choice. The ranking does not depend on the
seed; ties go to the first file name.
"""

from __future__ import annotations

import logging
import typing
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harmon.configs import configured, option
from harmon.errors import InputError
from harmon.motion.generators.bm25 import Bm25Index, analyse
from harmon.motion.generators.library_index import LibraryClip, scan_library

if TYPE_CHECKING:
    from harmon.motion.generators.base import GeneratedMotion

log = logging.getLogger(__name__)

TOP = 5  # clips listed in the plan


@dataclass(frozen=True)
class LibraryConfig:
    """The library generator: the folder of labelled clips and how to read them."""

    library: Path | None = option(
        None, help="Motion library folder (BVH or HumanML3D files with labels), for --generator library.", reads=True
    )
    smpl_model: Path | str | None = None  # SMPL model .npz: AMASS clips are included when given
    bvh_map: Path | str | dict[str, Any] | None = None  # for BVH skeletons without a preset

    def __post_init__(self) -> None:
        if self.library is None:
            raise InputError("--library", "the library generator needs a folder: pass --library PATH")


class LibraryGenerator:
    """Retrieval from a folder of labelled BVH / HumanML3D (/ AMASS, given a model) files."""

    name = "library"

    def __init__(self, config: LibraryConfig | None = None, /, **options: Any) -> None:
        self.config = configured(LibraryConfig, config, options, self.name)
        self.root = Path(typing.cast(Path, self.config.library))
        self.smpl_model = self.config.smpl_model
        self.bvh_map = self.config.bvh_map
        self.clips: list[LibraryClip] = scan_library(self.root, include_npz=self.smpl_model is not None)
        self.index = Bm25Index.from_texts([c.label for c in self.clips])
        log.info("library %s: %d clips", self.root, len(self.clips))

    def rank(self, text: str) -> list[tuple[LibraryClip, float]]:
        """Clips by decreasing score (then by name)."""
        scores = self.index.scores([term for _, term in analyse(text)])
        order = sorted(range(len(self.clips)), key=lambda i: (-scores[i], self.clips[i].name))
        return [(self.clips[i], scores[i]) for i in order]

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        from harmon.motion.generators.base import GeneratedMotion
        from harmon.motion.generators.fit import fit_duration
        from harmon.motion.importers import OPTIONS, detect_format, load_motion

        words = analyse(text)
        ranking = self.rank(text)
        best, score = ranking[0]
        if score <= 0.0:
            known = sorted({c.label for c in self.clips})
            labels = "; ".join(known[:20]) + (f"; ... ({len(known)} labels)" if len(known) > 20 else "")
            raise InputError(str(self.root), f"no clip's label shares a word with {text!r} (labels: {labels})")
        vocabulary = self.index.vocabulary
        unparsed = tuple(dict.fromkeys(word for word, term in words if term not in vocabulary))
        used = OPTIONS[detect_format(best.path)[0]]  # a clip's format takes only its own options
        motion = load_motion(
            best.path,
            smpl_model=self.smpl_model if "smpl_model" in used else None,
            bvh_map=self.bvh_map if "bvh_map" in used else None,
        )
        motion, fit = fit_duration(motion, duration)
        plan = {
            "generator": self.name,
            "library": str(self.root),
            "text": text,
            "terms": [term for _, term in words],
            "ranking": [{"file": clip.name, "label": clip.label, "score": round(s, 4)} for clip, s in ranking[:TOP]],
            "chosen": {"file": best.name, "label": best.label, "score": round(score, 4), "label_from": best.label_from},
            "fps": motion.fps,
            "duration": round(motion.duration, 4),
            **fit,
        }
        log.info("library: %r -> %s (score %.3f)", text, best.name, score)
        return GeneratedMotion(human=replace(motion, text=text), plan=plan, unparsed=unparsed)
