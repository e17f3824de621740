"""MDM's diffusion tables for 50, 1000 and 10 steps, single reverse steps, and respacing."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.motion.generators.learned.diffusion import make_schedule, named_betas, reverse_step, spaced_steps
from tests.learned_cases import FORWARD, TABLE, assert_close, mdm_cases, tensor

TABLES = (
    "betas",
    "alphas_cumprod",
    "alphas_cumprod_prev",
    "sqrt_alphas_cumprod",
    "sqrt_one_minus_alphas_cumprod",
    "sqrt_recip_alphas_cumprod",
    "sqrt_recipm1_alphas_cumprod",
    "posterior_variance",
    "posterior_log_variance_clipped",
    "posterior_mean_coef1",
    "posterior_mean_coef2",
)


@pytest.mark.parametrize("steps", [50, 1000, 10])
def test_cosine_schedule_tables_equal_the_reference(steps):
    c, prefix = mdm_cases(), f"sched{steps}_"
    np.testing.assert_allclose(named_betas("cosine", steps), c[prefix + "betas_named"], rtol=TABLE, atol=0)
    schedule = make_schedule("cosine", steps)
    assert np.array_equal(schedule.timestep_map, c[prefix + "timestep_map"])
    for name in TABLES:
        np.testing.assert_allclose(schedule[name], c[prefix + name], rtol=TABLE, atol=0, err_msg=name)


@pytest.mark.parametrize("steps", [50, 1000, 10])
def test_one_reverse_step_with_injected_noise_equals_the_reference(steps):
    c, p = mdm_cases(), f"sched{steps}_psample_"
    step = reverse_step(
        make_schedule("cosine", steps),
        tensor(c[p + "x_t"]),
        tensor(c[p + "t"]),
        tensor(c[p + "model_output"]),
        tensor(c[p + "noise"]),
    )
    assert_close(step.mean, c[p + "mean"], FORWARD)
    assert_close(step.log_variance, c[p + "log_variance"], FORWARD)
    assert_close(step.x_prev, c[p + "x_prev"], FORWARD)
    if 0 in c[p + "t"]:  # no noise is added at the last step
        last = int(np.flatnonzero(c[p + "t"] == 0)[0])
        assert_close(step.x_prev[last], c[p + "mean"][last], 0.0)


def test_respacing_keeps_first_and_last_step_and_recomputes_betas():
    kept = spaced_steps(1000, 50)
    assert len(kept) == 50 and kept[0] == 0 and kept[-1] == 999
    respaced = make_schedule("cosine", 1000, 50)
    full = make_schedule("cosine", 1000)
    np.testing.assert_allclose(respaced["alphas_cumprod"], full["alphas_cumprod"][kept], rtol=1e-9, atol=1e-15)
    assert np.array_equal(respaced.timestep_map, kept)
    assert np.array_equal(spaced_steps(10, 10), np.arange(10))


def test_linear_schedule_and_bad_step_counts():
    betas = named_betas("linear", 1000)
    assert betas[0] == pytest.approx(1e-4) and betas[-1] == pytest.approx(0.02)
    with pytest.raises(InputError, match="between 1 and the checkpoint's 50"):
        spaced_steps(50, 51)
    with pytest.raises(InputError, match="unknown schedule 'sqrt'"):
        named_betas("sqrt", 10)
