"""The learned priors' options: what both take (:class:`LearnedConfig`), then MDM's and MoMask's own.

Paths are the user's own files (Harmon never downloads a model). ``None`` means the documented
default: the checkpoint's steps, the paper's guidance, cuda when available.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from harmon.configs import check_fields, option
from harmon.errors import InputError

MODEL_NAME = "t2m_nlayer8_nhead6_ld384_ff1024_cdp0.1_rvq6ns"  # the released masked transformer
RES_NAME = "tres_nlayer8_ld384_ff1024_rvq6ns_cdp0.2_sw"  # the released residual transformer


@dataclass(frozen=True)
class LearnedConfig:
    """Options both learned priors take."""

    clip: Path | None = option(
        None, help="OpenAI's CLIP ViT-B-32.pt, for mdm and momask (default ~/.cache/clip/ViT-B-32.pt).", reads=True
    )
    steps: int | None = option(
        None, help="mdm: diffusion steps, respaced (default the checkpoint's); momask: masked steps (18).", low=1
    )
    guidance: float | None = option(None, help="Classifier-free guidance scale (mdm 2.5, momask 4; 1 turns it off).")
    device: str | None = option(None, help="cpu or cuda, for mdm and momask (default cuda when available).")

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class MdmConfig(LearnedConfig):
    """MDM: a ``model000XXXXXX.pt`` with its ``args.json``, and HumanML3D's statistics."""

    model: Path | None = option(
        None, help="MDM checkpoint PATH/model000XXXXXX.pt (args.json beside it), for --generator mdm.", reads=True
    )
    humanml3d: Path | None = option(
        None,
        help="Folder with HumanML3D Mean.npy and Std.npy, for mdm (default beside the checkpoint, or MDM's dataset/HumanML3D).",
        reads=True,
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.model is None:
            raise InputError("--model", "the mdm generator needs --model PATH/model000XXXXXX.pt (args.json beside it)")


@dataclass(frozen=True)
class MomaskConfig(LearnedConfig):
    """MoMask: its ``checkpoints/t2m`` folder and the transformers in it."""

    checkpoints: Path | None = option(
        None, help="MoMask's checkpoints folder PATH/checkpoints/t2m, for --generator momask.", reads=True
    )
    model_name: str = option(MODEL_NAME, help="MoMask masked-transformer folder.")
    res_name: str = option(RES_NAME, help="MoMask residual-transformer folder.")
    gumbel: bool = False  # Gumbel-max draws instead of categorical ones (the reference's option)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.checkpoints is None:
            raise InputError("--checkpoints", "the momask generator needs --checkpoints PATH/checkpoints/t2m")


__all__ = ["MODEL_NAME", "RES_NAME", "LearnedConfig", "MdmConfig", "MomaskConfig"]
