"""The NumPy/SciPy reference planner reaches the same answer as graspar_rs.plan_2d on the
benchmark shapes: the same bowls (kind and δ within 1e-6 relative), the same best grasp.

    python -m pytest -q benches/test_reference_planner.py

A bench-side check (the comparison in compare.py is only meaningful if both compute the same
thing); it is not part of the main test suite and needs the `bench` extra.
"""

import numpy as np
import pytest

import graspar_rs as gr

from reference_planner import plan_reference
from shapes2d import SHAPES, SIMPLE

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")


def plans(name, open_radius=1e9, closed_radius=0.0):
    contour = gr.Contour.from_points(SHAPES[name](512))
    ours = gr.plan_2d(contour, gr.Gripper(open_radius, closed_radius, 0.0))
    ref = plan_reference(contour.sample(2048), open_radius=open_radius, closed_radius=closed_radius)
    return ours, ref


def match(ours, ref, rel=1e-6):
    """Pairs every bowl of one plan with a bowl of the other of the same kind and δ."""
    left = list(ref.grasps)
    unmatched = []
    for g in ours.grasps:
        k = next(
            (i for i, h in enumerate(left) if h.kind == g.kind and abs(h.delta - g.delta) <= rel * g.delta),
            None,
        )
        if k is None:
            unmatched.append(g)
        else:
            left.pop(k)
    return unmatched, left


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_every_bowl_is_found_by_both(name):
    ours, ref = plans(name)
    missing, extra = match(ours, ref)
    assert not missing, f"reference misses {[(g.kind, g.delta) for g in missing]}"
    assert not extra, f"reference finds more: {[(g.kind, g.delta) for g in extra]}"


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_same_best_grasp(name):
    ours, ref = plans(name)
    assert (ours.best is None) == (ref.best is None)
    if ours.best is None:
        return
    assert ref.best.delta == pytest.approx(ours.best.delta, rel=1e-6)
    if name in SIMPLE:
        d = (ref.best.theta - ours.best.theta + np.pi / 3) % (2 * np.pi / 3) - np.pi / 3
        assert abs(d) < 1e-5
        assert np.allclose(ref.best.center, ours.best.center, atol=1e-5)


@pytest.mark.parametrize("name", sorted(SIMPLE))
def test_same_bowl_count_depth_and_basin_on_simple_shapes(name):
    ours, ref = plans(name)
    assert len(ref.grasps) == len(ours.grasps)
    for g in ours.grasps:
        h = min(ref.grasps, key=lambda h: abs(h.delta - g.delta))
        assert h.depth == pytest.approx(g.depth, rel=1e-5, abs=1e-9)
        # basins agree to the resolution of the traced branches
        assert h.basin_width == pytest.approx(g.basin[1] - g.basin[0], abs=0.02)


def test_gripper_limits_change_the_best_grasp_alike():
    ours, ref = plans("mineral")
    deltas = sorted(g.delta for g in ours.grasps)
    cut = 0.5 * (deltas[0] + deltas[1])
    # the smaller bowl is now below the closed radius: the other becomes the best
    ours, ref = plans("mineral", open_radius=10.0, closed_radius=cut)
    assert ours.best is not None and ref.best is not None
    assert ref.best.delta == pytest.approx(ours.best.delta, rel=1e-6)
    assert ref.best.delta > cut
