"""The 2D planner on outlines segmented from real photographs (regression fixtures)."""

from pathlib import Path

import numpy as np
import pytest

import graspar_rs as gr

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
STONES = np.load(FIXTURES / "stone_masks_no_bowl.npz")
GRIPPER = gr.Gripper(open_radius=45.0, closed_radius=2.0)


@pytest.mark.parametrize("key", sorted(STONES.keys()))
@pytest.mark.parametrize("quarter_turns", [0, 1, 2, 3])
def test_stone_masks_have_a_feasible_bowl(key, quarter_turns):
    mask = np.rot90(STONES[key], quarter_turns)
    contour = gr.Contour.from_mask(mask, pixel_size=0.5)
    plan = gr.plan_2d(contour, GRIPPER)
    feasible = [g for g in plan.grasps if g.kind == "feasible"]
    assert feasible, f"{key} turned {90 * quarter_turns}°: no feasible bowl"
    # the landscape is traced whole, not stopped after a step or two
    assert len(plan.landscape[0]) > 20
    a1 = gr.algorithm1(contour, GRIPPER)
    if a1 is not None and a1.kind == "feasible":
        assert min(g.delta for g in feasible) <= a1.delta * (1 + 1e-9)


@pytest.mark.parametrize("key", sorted(STONES.keys()))
def test_stone_masks_plan_the_same_at_every_quarter_turn(key):
    plans = [gr.plan_2d(gr.Contour.from_mask(np.rot90(STONES[key], q), pixel_size=0.5), GRIPPER) for q in range(4)]
    first = sorted(g.delta for g in plans[0].grasps)
    for plan in plans[1:]:
        assert sorted(g.delta for g in plan.grasps) == pytest.approx(first, rel=1e-6)
