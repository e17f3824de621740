"""The ``mdm`` generator: MDM (Tevet et al.) from the user's ``model*.pt`` and the ``args.json`` beside it.

As the reference ``sample/generate.py`` does for a text prompt: CLIP ViT-B/32 in float16 on the
22-token cut of the text, classifier-free guidance (scale 2.5 unless ``guidance``; none at 1) over
the checkpoint's diffusion schedule (or ``steps`` of it, respaced), ``min(196, int(duration·20))``
frames (6 s unless ``duration``), de-normalised with HumanML3D's ``Mean.npy``/``Std.npy``.

MDM reads those statistics from ``dataset/HumanML3D/`` of its own repository, relative to where it
runs. Harmon takes ``humanml3d`` (a folder holding both files), else looks beside the checkpoint,
then in ``dataset/HumanML3D`` two folders above it (the repository layout ``save/NAME/model*.pt``).
Supported: the ``trans_enc`` architecture on ``humanml`` with CLIP text conditioning (the released
text-to-motion models); plain or ``{"model", "model_avg"}`` checkpoints.
"""

from __future__ import annotations

import logging
import time
import typing
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harmon.configs import configured
from harmon.errors import InputError
from harmon.motion.generators.base import GeneratedMotion
from harmon.motion.generators.learned.config import MdmConfig
from harmon.motion.generators.learned.runtime import require_torch, resolve_device, seeded_generator

log = logging.getLogger(__name__)

GUIDANCE = 2.5  # generate.py's --guidance_param default
DURATION = 6.0  # [s] generate.py's --motion_length default
TEXT_CONTEXT = 22  # 20 words + start + end, MDM's cut for humanml
_ARGS = ("arch", "dataset", "latent_dim", "layers", "diffusion_steps", "noise_schedule", "cond_mask_prob")


@dataclass(frozen=True)
class MdmArgs:
    """What Harmon uses of an ``args.json``."""

    latent_dim: int
    layers: int
    diffusion_steps: int
    noise_schedule: str
    cond_mask_prob: float
    sigma_small: bool = True
    mask_frames: bool = False
    pos_embed_max_len: int = 5000
    use_ema: bool = False


def parse_args(args: dict[str, Any], source: str) -> MdmArgs:
    """Check an ``args.json`` describes a model Harmon runs, and keep what it needs."""
    from harmon.motion.generators.learned.checkpoints import require

    require(args, _ARGS, source)
    unsupported = {
        "arch": (args["arch"], "trans_enc"),
        "dataset": (args["dataset"], "humanml"),
        "text_encoder_type": (args.get("text_encoder_type", "clip"), "clip"),
        "emb_policy": (args.get("emb_policy", "add"), "add"),
    }
    for key, (value, wanted) in unsupported.items():
        if value != wanted:
            raise InputError(
                source, f"{key} {value!r} is not supported: Harmon runs MDM's {wanted} text-to-motion models"
            )
    if (
        args.get("unconstrained")
        or args.get("context_len", 0)
        or args.get("pred_len", 0)
        or args.get("multi_target_cond")
    ):
        raise InputError(
            source, "unconstrained, prefix-completion (DiP) and target-conditioned MDM models are not supported"
        )
    return MdmArgs(
        latent_dim=int(args["latent_dim"]),
        layers=int(args["layers"]),
        diffusion_steps=int(args["diffusion_steps"]),
        noise_schedule=str(args["noise_schedule"]),
        cond_mask_prob=float(args["cond_mask_prob"]),
        sigma_small=bool(args.get("sigma_small", True)),
        mask_frames=bool(args.get("mask_frames", False)),
        pos_embed_max_len=int(args.get("pos_embed_max_len", 5000)),
        use_ema=bool(args.get("use_ema", False)),
    )


def stats_folder(model: Path, given: Path | str | None) -> Path:
    """The folder holding ``Mean.npy`` and ``Std.npy`` (see the module docstring)."""
    if given is not None:
        return Path(given)
    candidates = [model.parent, model.parent.parent.parent / "dataset" / "HumanML3D"]
    for folder in candidates:
        if (folder / "Mean.npy").is_file() and (folder / "Std.npy").is_file():
            return folder
    raise InputError(
        str(model),
        "HumanML3D's Mean.npy and Std.npy (MDM's dataset/HumanML3D/) were not found beside the checkpoint or in "
        f"{candidates[1]}: pass --humanml3d DIR",
    )


class MdmGenerator:
    """MDM text-to-motion, loaded once, sampled per call."""

    name = "mdm"

    def __init__(
        self, config: MdmConfig | None = None, /, progress: Callable[[int, int], None] | None = None, **options: Any
    ) -> None:
        self.config = configured(MdmConfig, config, options, self.name)
        model, clip, humanml3d = self.config.model, self.config.clip, self.config.humanml3d
        require_torch("the mdm generator")
        from harmon.motion.generators.learned.checkpoints import read_args_json
        from harmon.motion.generators.learned.clip_text import resolve_clip_path

        started = time.perf_counter()
        self.model_path = Path(typing.cast(Path, model)).expanduser()
        if not self.model_path.is_file():
            raise InputError(str(self.model_path), "no such MDM checkpoint")
        self.args = parse_args(read_args_json(self.model_path), str(self.model_path.parent / "args.json"))
        self.clip_path = resolve_clip_path(clip)
        self.stats = stats_folder(self.model_path, humanml3d)
        self.guidance = GUIDANCE if self.config.guidance is None else float(self.config.guidance)
        if self.guidance != 1 and self.args.cond_mask_prob <= 0:
            raise InputError("--guidance", "this checkpoint was trained without condition dropout: use --guidance 1")
        self.device = resolve_device(self.config.device)
        self.steps = self.config.steps
        self.progress = progress  # (done, total) sampling steps
        self._load()
        self.load_seconds = time.perf_counter() - started

    def _load(self) -> None:
        from harmon.motion.generators.learned.checkpoints import load_matching, load_torch_file, pick_state_dict
        from harmon.motion.generators.learned.clip_text import load_clip_text
        from harmon.motion.generators.learned.diffusion import make_schedule
        from harmon.motion.generators.learned.features import load_stats
        from harmon.motion.generators.learned.mdm_model import DenoiserConfig, MdmDenoiser

        a = self.args
        config = DenoiserConfig(a.latent_dim, a.layers, max_len=a.pos_embed_max_len, mask_frames=a.mask_frames)
        checkpoint = load_torch_file(self.model_path, "MDM checkpoint")
        keys = ["model_avg", "model"] if a.use_ema else ["model"]
        if isinstance(checkpoint, dict) and not any(k in checkpoint for k in keys):
            keys = []  # a plain state dict, as saved without EMA
        state = pick_state_dict(checkpoint, keys, str(self.model_path))
        state = {k: v for k, v in state.items() if "sequence_pos_encoder" not in k}  # MDM rebuilds the encoding
        self.model = MdmDenoiser(config)
        load_matching(self.model, state, str(self.model_path), config.describe(), ignore=("clip_model.",))
        self.model.eval().to(self.device)
        self.clip = load_clip_text(self.clip_path, self.device, half=True)
        self.schedule = make_schedule(a.noise_schedule, a.diffusion_steps, self.steps, large_variance=not a.sigma_small)
        self.mean, self.std = load_stats(self.stats / "Mean.npy", self.stats / "Std.npy")

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        import torch

        from harmon.motion.generators.learned.features import FPS, MAX_FRAMES, denormalise, text_features, to_motion
        from harmon.motion.generators.learned.mdm_sampler import Conditioning, generator_noise, sample

        asked = DURATION if duration is None else float(duration)
        frames = min(MAX_FRAMES, int(asked * FPS))
        notes = (
            (f"duration capped at {MAX_FRAMES / FPS:g} s ({MAX_FRAMES} frames, MDM's HumanML3D limit)",)
            if int(asked * FPS) > MAX_FRAMES
            else ()
        )
        timing: dict[str, float] = {"load_s": round(self.load_seconds, 3)}
        self.load_seconds = 0.0  # a later call reuses the loaded model: its plan records no load
        started = time.perf_counter()
        embed = text_features(self.clip, text, TEXT_CONTEXT)
        timing["text_s"] = round(time.perf_counter() - started, 3)
        scale = None if self.guidance == 1 else torch.full((1,), self.guidance, device=self.device)
        valid = torch.ones(1, frames, dtype=torch.bool, device=self.device)
        started = time.perf_counter()
        x = sample(
            self.model,
            self.schedule,
            Conditioning(embed, scale, valid),
            (1, self.model.config.features, 1, frames),
            generator_noise(seeded_generator(seed, self.device)),
            self.progress,
        )
        timing["sample_s"] = round(time.perf_counter() - started, 3)
        features = denormalise(x[0, :, 0].T.cpu().numpy(), self.mean, self.std)  # (T, 263)
        human = to_motion(features, f"mdm:{self.model_path}", text)
        plan = {
            "generator": self.name,
            "model": self.model.config.describe(),
            "checkpoint": str(self.model_path),
            "args": str(self.model_path.parent / "args.json"),
            "clip": str(self.clip_path),
            "humanml3d_stats": str(self.stats),
            "trained_steps": self.args.diffusion_steps,
            "steps": self.schedule.num_steps,
            "noise_schedule": self.args.noise_schedule,
            "guidance": self.guidance,
            "seed": seed,
            "device": self.device,
            "torch": torch.__version__,
            "frames": frames,
            "fps": FPS,
            "duration": round(human.duration, 4),
            "timing": timing,
            "notes": list(notes),
        }
        log.info("mdm: %d frames, %d steps in %.2f s", frames, self.schedule.num_steps, timing["sample_s"])
        return GeneratedMotion(human=human, plan=plan, notes=notes)
