"""The named choices of Harmon's options, as ``Literal`` types (light to import: the command line's
``--help`` reads them before any stage is loaded).

The registries that implement them check the same names (a test keeps them in step).
"""

from __future__ import annotations

from typing import Literal

EditModeName = Literal["harmon", "retarget-only", "vlm-only", "no-head-finger"]
EditMode = Literal[EditModeName, "none"]  # "none": no editing stage at all
Primitives = Literal["fixed", "flexible"]  # wrist primitives with the paper's distances, or each its own
BackendName = Literal["dry-run", "grx"]  # robot backends of the execution stage
SimBase = Literal["free", "welded"]  # the simulation's root link: on its own feet, or held on the planned path
LlmKind = Literal["offline", "replay", "openai"]  # how the editing agents are answered
GeneratorName = Literal["composer", "library", "file", "mdm", "momask"]  # human-motion generators
MotionFormat = Literal["auto", "bvh", "humanml3d", "hml263", "mdm", "amass"]  # input formats of harmon retarget
# trainer formats of harmon export (harmon.export.formats.FORMATS)
ExportFormat = Literal["mjlab", "beyondmimic", "unitree-csv", "holosoma", "protomotions", "sonic", "gmr", "csv"]
