"""``shifted-plan`` (matsmi.policies.planners.shifted_plan): the optimized plan moved with the
drift the AUVs measure, in the hand-written grid case of tests/case_helpers.py with the
measured currents (its tracks known exactly, no OpenDrift needed)."""

from __future__ import annotations

import numpy as np
import pytest
from case_helpers import DATA, case_doc, plant

from matsmi.cases.case_file import case_from_dict
from matsmi.cases.scenario import case_world
from matsmi.config import load_scenario
from matsmi.errors import ConfigError
from matsmi.policies.planners.shifted_plan import ShiftedPlan
from matsmi.policies.registry import make_policy, planner_names
from matsmi.sim.world import World


@pytest.fixture(scope="module")
def measured(cache):
    case = case_from_dict(case_doc(), "case.yaml", DATA)
    plant(case)
    return case_world(case, progress=False, current_error=True, measure_currents=True).config


def _paths(config, policy_of, steps=12, num_envs=3, seed=7):
    """[steps + 1, B, N, 2] the AUVs' true positions under the policy ``policy_of(world)``."""
    world = World(config, num_envs=num_envs, seed=seed)
    obs = world.reset()
    policy = policy_of(world)
    policy.reset(np.ones(num_envs, dtype=bool))
    out = [world.pos_m.copy()]
    for _ in range(steps):
        obs = world.step(policy.act(obs))[0]
        out.append(world.pos_m.copy())
    return np.stack(out)


def test_with_a_forecast_that_is_the_truth_it_flies_the_optimized_plan(measured):
    """Error std 0: the measurements say the forecast is right, so the plan is not shifted
    and every episode's AUVs fly where the open-loop plan flies them (with exact observed
    positions: the shifted plan steers from them, the open-loop plan flies its commands)."""
    quiet = measured.replace(current_error_std_mps=0.0, position_noise_m=0.0)
    plan = _paths(quiet, lambda w: make_policy("optimized", quiet, w.num_envs, 7))
    shifted = _paths(quiet, lambda w: make_policy("shifted-plan", quiet, w.num_envs, 7))
    np.testing.assert_allclose(shifted, plan, rtol=0, atol=1e-3)


def test_with_an_error_the_plan_moves_and_the_informed_variant_reads_the_truth(measured):
    plan = _paths(measured, lambda w: make_policy("optimized", measured, w.num_envs, 7))
    shifted = _paths(measured, lambda w: ShiftedPlan(measured, w.num_envs, 7))
    informed = _paths(measured, lambda w: ShiftedPlan(measured, w.num_envs, 7, world=w))
    assert np.abs(shifted - plan).max() > 10.0  # metres: the plan moved
    assert np.abs(informed - shifted).max() > 10.0  # the truth is not the estimate
    lead = _paths(measured, lambda w: ShiftedPlan(measured, w.num_envs, 7, w, False))
    assert np.abs(lead - shifted).max() > 10.0  # the true lead is not its estimate
    world = World(measured, num_envs=1, seed=7)
    names = [ShiftedPlan(measured, 1, 7, world, true).name for true in (True, False)]
    assert names == ["shifted-plan-informed", "shifted-plan-true-lead"]
    assert ShiftedPlan(measured, 1, 7, world, False).privileged
    assert not ShiftedPlan(measured, 1, 7).privileged


def test_it_is_a_planner_of_measured_currents_in_a_case_only(measured, cache):
    assert "shifted-plan" in planner_names(measured)
    assert "shifted-plan" not in planner_names(measured.replace(measure_currents=False))
    paper = load_scenario("measured-currents")
    assert "shifted-plan" not in planner_names(paper) and "replan" in planner_names(paper)
    with pytest.raises(ConfigError, match=r"it needs drift: particles .* use replan"):
        ShiftedPlan(paper, 1, 0)
    plain = measured.replace(measure_currents=False)
    with pytest.raises(ConfigError, match="shifted-plan in the measured-currents world needs"):
        ShiftedPlan(plain, 1, 0)
