"""Speed of the learned priors at their released sizes, with random weights: seconds for one motion.

    python benchmarks/learned_speed.py [--seconds 6] [--repeats 1] [--device cpu|cuda]

Writes random-weight checkpoints of the released architectures, in the official on-disk layouts,
into a temporary folder, loads them through the ``mdm`` and ``momask`` generators and times
``generate()`` for one ``--seconds`` motion (120 frames at 6 s):

- CLIP ViT-B/32 text tower: width 512, 12 layers, 8 heads, vocabulary 49,408, 77 tokens (saved as a
  state dict; float16 for MDM, float32 for MoMask on the CPU, as the references run it);
- MDM ``trans_enc``: latent 512, 8 layers, 4 heads, feed-forward 1024; once as the original
  1,000-step model, once as the 50-step model (``mask_frames``), both with guidance 2.5;
- MoMask: RVQ-VAE 6 x 512 codes of 512, width 512, depth 3, two x2 downsamplings; masked and
  residual transformers latent 384, 8 layers, 6 heads, feed-forward 1024; 18 masked steps,
  guidance 4 and 5, the length given (the estimator is not timed).

Reports the best and median wall time of ``--repeats`` runs (text encoding and sampling apart),
the process CPU time of the best run (less sensitive to a busy machine) and the load time. Random weights make random motion: the numbers are speed only. torch uses every core this
process may run on (``taskset -c 0`` gives one).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from harmon.motion.generators.learned.clip_text import ClipTextEncoder
from harmon.motion.generators.learned.length_estimator import LengthEstimator
from harmon.motion.generators.learned.mdm import MdmGenerator
from harmon.motion.generators.learned.mdm_model import DenoiserConfig, MdmDenoiser
from harmon.motion.generators.learned.momask import MODEL_NAME, RES_NAME, MomaskGenerator
from harmon.motion.generators.learned.momask_transformers import MaskTransformer, ResidualTransformer, TransformerConfig
from harmon.motion.generators.learned.rvq import RvqConfig, RvqVae

TEXT = "a person walks forward, turns around and waves with the right hand"
VQ_NAME = "rvq_nq6_dc512_nc512_noshare_qdp0.2"


def randomise(module: nn.Module, seed: int) -> dict[str, torch.Tensor]:
    """Random weights (N(0, 1/fan_in) matrices, small biases, unit norms, N(0, 1) codebooks) as a state dict."""
    generator = torch.Generator().manual_seed(seed)
    state = module.state_dict()
    for name, value in state.items():
        if value.dim() >= 2:
            conv = name.startswith(("encoder.", "decoder."))
            fan_in = int(np.prod(value.shape[1:])) if value.dim() == 2 or conv else value.shape[-1]
            scale = 1.0 if "codebook" in name or "embedding" in name else fan_in**-0.5
            value.copy_(torch.randn(value.shape, generator=generator) * scale)
        elif name.endswith("weight"):  # 1-D weights are LayerNorm scales
            value.fill_(1.0)
        else:
            value.copy_(torch.randn(value.shape, generator=generator) * 0.01)
    return state


def write_clip(folder: Path) -> Path:
    path = folder / "ViT-B-32-text.pt"
    torch.save(randomise(ClipTextEncoder(49408, 77, 512, 12, 512), 1), path)
    return path


def write_stats(folder: Path, names: tuple[str, str]) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    np.save(folder / names[0], np.zeros(263, dtype=np.float32))
    np.save(folder / names[1], np.ones(263, dtype=np.float32))


def write_mdm(folder: Path, steps: int, mask_frames: bool) -> Path:
    folder.mkdir(parents=True)
    args = {"arch": "trans_enc", "dataset": "humanml", "latent_dim": 512, "layers": 8, "diffusion_steps": steps}
    args |= {"noise_schedule": "cosine", "cond_mask_prob": 0.1, "mask_frames": mask_frames, "sigma_small": True}
    (folder / "args.json").write_text(json.dumps(args, indent=4, sort_keys=True))
    path = folder / "model000000000.pt"
    torch.save(randomise(MdmDenoiser(DenoiserConfig(512, 8, mask_frames=mask_frames)), 2), path)
    write_stats(folder, ("Mean.npy", "Std.npy"))
    return path


def _opt(folder: Path, options: dict) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    lines = ["------------ Options -------------", *(f"{k}: {v}" for k, v in sorted(options.items()))]
    (folder / "opt.txt").write_text("\n".join([*lines, "-------------- End ----------------", ""]))


def write_momask(root: Path) -> Path:
    rvq = RvqConfig(nb_code=512, code_dim=512, width=512, num_quantizers=6)
    vq_opt = {"nb_code": 512, "code_dim": 512, "output_emb_width": 512, "width": 512, "down_t": 2, "stride_t": 2}
    vq_opt |= {"depth": 3, "dilation_growth_rate": 3, "vq_act": "relu", "vq_norm": None, "num_quantizers": 6}
    _opt(root / VQ_NAME, vq_opt | {"dataset_name": "t2m", "shared_codebook": False})
    (root / VQ_NAME / "model").mkdir()
    torch.save({"vq_model": randomise(RvqVae(rvq), 3), "ep": 0}, root / VQ_NAME / "model" / "net_best_fid.tar")
    write_stats(root / VQ_NAME / "meta", ("mean.npy", "std.npy"))
    sizes = {"latent_dim": 384, "ff_size": 1024, "n_layers": 8, "n_heads": 6, "vq_name": VQ_NAME}
    base = TransformerConfig(num_tokens=512, code_dim=512, share_weight=False)
    _opt(root / MODEL_NAME, sizes | {"share_weight": False, "cond_drop_prob": 0.1})
    (root / MODEL_NAME / "model").mkdir()
    torch.save(
        {"t2m_transformer": randomise(MaskTransformer(base), 4), "ep": 0}, root / MODEL_NAME / "model" / "latest.tar"
    )
    res = TransformerConfig(num_tokens=512, code_dim=512, share_weight=True)
    _opt(root / RES_NAME, sizes | {"share_weight": True, "cond_drop_prob": 0.2})
    (root / RES_NAME / "model").mkdir()
    torch.save(
        {"res_transformer": randomise(ResidualTransformer(res), 5), "ep": 0},
        root / RES_NAME / "model" / "net_best_fid.tar",
    )
    (root / "length_estimator" / "model").mkdir(parents=True)
    torch.save({"estimator": randomise(LengthEstimator(), 6)}, root / "length_estimator" / "model" / "finest.tar")
    return root


def timed(name: str, make, seconds: float, repeats: int) -> dict:
    started = time.perf_counter()
    generator = make()
    load = time.perf_counter() - started
    runs = []
    for seed in range(repeats):
        started, cpu = time.perf_counter(), time.process_time()
        result = generator.generate(TEXT, duration=seconds, seed=seed)
        runs.append(
            {"total_s": time.perf_counter() - started, "cpu_s": time.process_time() - cpu, **result.plan["timing"]}
        )
    totals = [r["total_s"] for r in runs]
    row = {
        "model": name,
        "frames": result.human.num_frames,
        "load_s": round(load, 2),
        "best_s": round(min(totals), 2),
        "median_s": round(statistics.median(totals), 2),
        "text_s": round(min(r["text_s"] for r in runs), 3),
        "sample_s": round(min(r["sample_s"] for r in runs), 2),
        "cpu_s": round(min(r["cpu_s"] for r in runs), 2),
    }
    print(
        f"{name:<34} {row['frames']:>6} {row['load_s']:>7.2f} {row['text_s']:>7.3f} {row['sample_s']:>9.2f} {row['best_s']:>7.2f} {row['median_s']:>8.2f} {row['cpu_s']:>7.2f}",
        flush=True,
    )
    return row


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=6.0)
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--device", default="cpu")
    options = parser.parse_args()
    torch.set_num_threads(len(os.sched_getaffinity(0)))
    print(
        f"torch {torch.__version__}, {torch.get_num_threads()} threads, device {options.device}, load {os.getloadavg()[0]:.2f}"
    )
    print(
        f"{'model':<34} {'frames':>6} {'load s':>7} {'text s':>7} {'sample s':>9} {'best s':>7} {'median s':>8} {'cpu s':>7}"
    )
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        clip = write_clip(root)
        for steps, masked in ((50, True), (1000, False)):
            model = write_mdm(root / f"mdm{steps}", steps, masked)

            def make(model=model):
                return MdmGenerator(model=model, clip=clip, device=options.device)

            rows.append(timed(f"MDM trans_enc 512x8, {steps} steps", make, options.seconds, options.repeats))
        checkpoints = write_momask(root / "checkpoints" / "t2m")
        rows.append(
            timed(
                "MoMask 384x8 + RVQ 6x512, 18 steps",
                lambda: MomaskGenerator(checkpoints=checkpoints, clip=clip, device=options.device),
                options.seconds,
                options.repeats,
            )
        )
    print(json.dumps({"device": options.device, "threads": torch.get_num_threads(), "rows": rows}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
