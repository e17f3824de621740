"""The ``momask`` generator: MoMask (Guo et al.) from the user's ``checkpoints/t2m`` folder.

Read as the reference ``gen_t2m.py`` reads it: ``<model_name>/opt.txt`` names the RVQ-VAE
(``vq_name``), whose ``opt.txt`` gives the code sizes; weights from ``<model_name>/model/latest.tar``,
``<res_name>/model/net_best_fid.tar``, ``<vq_name>/model/net_best_fid.tar`` and
``length_estimator/model/finest.tar``; statistics from ``<vq_name>/meta/mean.npy`` and ``std.npy``.

Sampling as ``gen_t2m.py``: CLIP ViT-B/32 (float32 on CPU, float16 on CUDA), length drawn from the
length estimator unless ``duration`` is given (then ``int(duration·20) // 4`` tokens), 18 masked
steps with guidance 4, categorical draws, top-k 0.9, temperature 1; the residual layers with
guidance 5; decoding, de-normalisation, joints of the first ``4·tokens`` frames.
"""

from __future__ import annotations

import logging
import time
import typing
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harmon.configs import configured
from harmon.errors import InputError
from harmon.motion.generators.base import GeneratedMotion
from harmon.motion.generators.learned.config import MomaskConfig
from harmon.motion.generators.learned.runtime import require_torch, resolve_device, seeded_generator

if TYPE_CHECKING:  # both import torch
    from harmon.motion.generators.learned.momask_transformers import TransformerConfig
    from harmon.motion.generators.learned.rvq import RvqConfig

log = logging.getLogger(__name__)

STEPS = 18  # gen_t2m.py's --time_steps
GUIDANCE = 4.0  # --cond_scale
MIN_TOKENS = 3  # 12 frames, 0.6 s: the shortest motion Harmon takes from the length estimator
_VQ = ("nb_code", "code_dim", "output_emb_width", "width", "down_t", "stride_t", "depth", "dilation_growth_rate")
_TRANS = ("latent_dim", "ff_size", "n_layers", "n_heads", "vq_name")


class MomaskGenerator:
    """MoMask text-to-motion, loaded once, sampled per call."""

    name = "momask"

    def __init__(
        self, config: MomaskConfig | None = None, /, progress: Callable[[int, int], None] | None = None, **options: Any
    ) -> None:
        self.config = configured(MomaskConfig, config, options, self.name)
        c = self.config
        require_torch("the momask generator")
        from harmon.motion.generators.learned.clip_text import resolve_clip_path

        started = time.perf_counter()
        self.root = Path(typing.cast(Path, c.checkpoints)).expanduser()
        if not self.root.is_dir():
            raise InputError(str(self.root), "no such MoMask checkpoints folder (expected PATH/checkpoints/t2m)")
        self.model_name, self.res_name = c.model_name, c.res_name
        self.clip_path = resolve_clip_path(c.clip)
        self.steps = STEPS if c.steps is None else int(c.steps)
        self.guidance = GUIDANCE if c.guidance is None else float(c.guidance)
        self.gumbel = c.gumbel
        self.progress = progress  # (done, total) masked steps
        self.device = resolve_device(c.device)
        self._load()
        self.load_seconds = time.perf_counter() - started

    def _options(self) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
        from harmon.motion.generators.learned.checkpoints import read_opt_txt, require

        model_opt = read_opt_txt(self.root / self.model_name)
        res_opt = read_opt_txt(self.root / self.res_name)
        require(model_opt, _TRANS, str(self.root / self.model_name / "opt.txt"))
        require(res_opt, _TRANS, str(self.root / self.res_name / "opt.txt"))
        if res_opt["vq_name"] != model_opt["vq_name"]:
            raise InputError(
                str(self.root / self.res_name / "opt.txt"),
                f"vq_name {res_opt['vq_name']!r} differs from the masked transformer's {model_opt['vq_name']!r}",
            )
        self.vq_name = str(model_opt["vq_name"])
        vq_source = str(self.root / self.vq_name / "opt.txt")
        vq_opt = read_opt_txt(self.root / self.vq_name)
        require(vq_opt, _VQ, vq_source)
        if vq_opt.get("dataset_name", "t2m") != "t2m":
            raise InputError(vq_source, "only HumanML3D (dataset_name t2m) MoMask models are supported")
        if vq_opt.get("shared_codebook") or str(vq_opt.get("vq_norm", "None")) != "None":
            raise InputError(vq_source, "shared-codebook and normalised RVQ-VAEs are not supported")
        if vq_opt["output_emb_width"] != vq_opt["code_dim"]:
            raise InputError(vq_source, "output_emb_width must equal code_dim")
        return model_opt, res_opt, vq_opt

    def _load(self) -> None:
        from harmon.motion.generators.learned.clip_text import load_clip_text
        from harmon.motion.generators.learned.features import load_stats
        from harmon.motion.generators.learned.momask_transformers import MaskTransformer, ResidualTransformer
        from harmon.motion.generators.learned.rvq import RvqVae

        model_opt, res_opt, vq_opt = self._options()
        rvq = _rvq_config(vq_opt)
        self.vq = self._module(RvqVae(rvq), self.vq_name, "net_best_fid.tar", ["vq_model", "net"], rvq.describe())
        base = _transformer_config(model_opt, rvq)
        self.masked = self._module(
            MaskTransformer(base),
            self.model_name,
            "latest.tar",
            ["t2m_transformer", "trans"],
            base.describe("masked transformer"),
        )
        res = _transformer_config(res_opt, rvq)
        self.residual = self._module(
            ResidualTransformer(res),
            self.res_name,
            "net_best_fid.tar",
            ["res_transformer"],
            res.describe("residual transformer"),
        )
        self.clip = load_clip_text(self.clip_path, self.device, half=self.device != "cpu")
        meta = self.root / self.vq_name / "meta"
        self.mean, self.std = load_stats(meta / "mean.npy", meta / "std.npy")
        self._estimator: Any = None

    def _module(self, module: Any, folder: str, file: str, keys: list[str], declared: str) -> Any:
        """``module`` with the weights of ``folder/model/file`` (the first of ``keys`` it holds), on the device."""
        from harmon.motion.generators.learned.checkpoints import load_matching, load_torch_file, pick_state_dict

        path = self.root / folder / "model" / file
        state = pick_state_dict(load_torch_file(path, "MoMask checkpoint"), keys, str(path))
        load_matching(module, state, str(path), declared, ignore=("clip_model.",))
        return module.eval().to(self.device)

    def estimator(self) -> Any:
        """The length estimator, loaded on first use (only runs without a duration)."""
        if self._estimator is None:
            from harmon.motion.generators.learned.checkpoints import load_matching, load_torch_file, pick_state_dict
            from harmon.motion.generators.learned.length_estimator import LengthEstimator

            path = self.root / "length_estimator" / "model" / "finest.tar"
            module = LengthEstimator()
            state = pick_state_dict(
                load_torch_file(path, "MoMask length estimator (or pass --duration)"), ["estimator"], str(path)
            )
            load_matching(module, state, str(path), "length estimator 512-512-256-128-50")
            self._estimator = module.eval().to(self.device)
        return self._estimator

    def _tokens(self, embed: Any, duration: float | None, generator: Any) -> tuple[int, tuple[str, ...]]:
        import torch

        from harmon.motion.generators.learned.features import FPS, MAX_FRAMES, UNIT

        if duration is not None:
            frames = int(float(duration) * FPS)
            tokens = min(frames, MAX_FRAMES) // UNIT
            notes = (
                (f"duration capped at {MAX_FRAMES / FPS:g} s (MoMask's HumanML3D limit)",)
                if frames > MAX_FRAMES
                else ()
            )
            return max(tokens, 1), notes
        with torch.no_grad():
            drawn = int(self.estimator().sample(embed, generator)[0])
        if drawn < MIN_TOKENS:
            return MIN_TOKENS, (
                f"the length estimator drew {drawn} tokens; raised to {MIN_TOKENS} ({MIN_TOKENS * UNIT} frames)",
            )
        return drawn, ()

    def generate(self, text: str, duration: float | None = None, seed: int = 0) -> GeneratedMotion:
        import torch

        from harmon.motion.generators.learned.features import FPS, UNIT, denormalise, text_features, to_motion
        from harmon.motion.generators.learned.momask_sampler import (
            GeneratorDraws,
            MaskedSettings,
            ResidualSettings,
            generate_base,
            generate_residual,
        )

        generator = seeded_generator(seed, self.device)
        timing: dict[str, float] = {"load_s": round(self.load_seconds, 3)}
        self.load_seconds = 0.0  # a later call reuses the loaded model: its plan records no load
        started = time.perf_counter()
        embed = text_features(self.clip, text)
        tokens, notes = self._tokens(embed, duration, generator)
        timing["text_s"] = round(time.perf_counter() - started, 3)
        started = time.perf_counter()
        lengths = torch.tensor([tokens], device=self.device)
        draws = GeneratorDraws(generator)
        settings = MaskedSettings(steps=self.steps, scale=self.guidance, gumbel=self.gumbel)
        base = generate_base(self.masked, embed, lengths, settings, draws, progress=self.progress)
        ids = generate_residual(self.residual, base, embed, lengths, ResidualSettings(), draws)
        with torch.no_grad():
            decoded = self.vq.decode(ids)[0, : tokens * UNIT].cpu().numpy()  # (T, 263) normalised
        timing["sample_s"] = round(time.perf_counter() - started, 3)
        human = to_motion(denormalise(decoded, self.mean, self.std), f"momask:{self.root / self.model_name}", text)
        plan = {
            "generator": self.name,
            "model": self.masked.config.describe("masked transformer"),
            "residual": self.residual.config.describe("residual transformer"),
            "rvq": self.vq.config.describe(),
            "checkpoints": str(self.root),
            "model_name": self.model_name,
            "res_name": self.res_name,
            "vq_name": self.vq_name,
            "clip": str(self.clip_path),
            "steps": self.steps,
            "guidance": self.guidance,
            "residual_guidance": ResidualSettings().scale,
            "sampling": "gumbel" if self.gumbel else "categorical",
            "length": "given" if duration is not None else "length estimator",
            "tokens": tokens,
            "seed": seed,
            "device": self.device,
            "torch": torch.__version__,
            "frames": tokens * UNIT,
            "fps": FPS,
            "duration": round(human.duration, 4),
            "timing": timing,
            "notes": list(notes),
        }
        log.info("momask: %d tokens in %.2f s", tokens, timing["sample_s"])
        return GeneratedMotion(human=human, plan=plan, notes=notes)


def _rvq_config(vq_opt: dict[str, Any]) -> RvqConfig:
    """The residual VQ-VAE's sizes from its ``opt.txt`` values."""
    from harmon.motion.generators.learned.rvq import RvqConfig

    return RvqConfig(
        nb_code=vq_opt["nb_code"],
        code_dim=vq_opt["code_dim"],
        width=vq_opt["width"],
        down_t=vq_opt["down_t"],
        stride_t=vq_opt["stride_t"],
        depth=vq_opt["depth"],
        dilation_growth_rate=vq_opt["dilation_growth_rate"],
        activation=str(vq_opt.get("vq_act", "relu")),
        num_quantizers=int(vq_opt.get("num_quantizers", 1)),
    )


def _transformer_config(opt: dict[str, Any], rvq: RvqConfig) -> TransformerConfig:
    """A transformer's sizes from its ``opt.txt`` values and the VQ-VAE it reads the codes of."""
    from harmon.motion.generators.learned.momask_transformers import TransformerConfig

    return TransformerConfig(
        latent_dim=opt["latent_dim"],
        ff_size=opt["ff_size"],
        n_layers=opt["n_layers"],
        n_heads=opt["n_heads"],
        num_tokens=rvq.nb_code,
        code_dim=rvq.code_dim,
        num_quantizers=rvq.num_quantizers,
        share_weight=bool(opt.get("share_weight", False)),
    )
