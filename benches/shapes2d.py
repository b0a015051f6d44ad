"""Closed outlines shared by the 2D benchmarks and the reference planner's test: each maps a
point count n to an (n, 2) counter-clockwise array (about unit size)."""

import numpy as np


def _t(n):
    return np.arange(n) / n * 2 * np.pi


def ellipse(n):
    t = _t(n)
    return np.c_[1.5 * np.cos(t), np.sin(t)]


def lump(n):
    """The lump of benches/plan2d.rs."""
    t = _t(n)
    r = 1 + 0.25 * np.cos(3 * t) + 0.1 * np.sin(5 * t + 1)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def mineral(n, seed=7):
    """graspar_rs.examples.mineral_outline at unit size."""
    rng = np.random.default_rng(seed)
    t = _t(n)
    r = np.ones_like(t)
    for k in range(2, 7):
        r += rng.uniform(0.03, 0.16) / (k - 1) * np.cos(k * t + rng.uniform(0, 2 * np.pi))
    r -= 0.12 * np.exp(-(((t - 2.2 + np.pi) % (2 * np.pi) - np.pi) ** 2) / 0.08)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def pebble(n):
    return mineral(n, seed=3)


def kidney(n):
    t = _t(n)
    r = 1 - 0.3 * np.cos(2 * t) + 0.15 * np.cos(t)
    return np.c_[1.3 * r * np.cos(t), r * np.sin(t)]


def bean(n):
    t = _t(n)
    r = 1 + 0.35 * np.cos(2 * t) + 0.3 * np.sin(t) ** 3
    return np.c_[r * np.cos(t), 0.8 * r * np.sin(t)]


def star5(n):
    t = _t(n)
    r = 1 + 0.3 * np.cos(5 * t)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def star7(n):
    t = _t(n)
    r = 1 + 0.25 * np.cos(7 * t)
    return np.c_[r * np.cos(t), r * np.sin(t)]


SHAPES = {
    "ellipse": ellipse,
    "lump": lump,
    "mineral": mineral,
    "pebble": pebble,
    "kidney": kidney,
    "bean": bean,
    "star5": star5,
    "star7": star7,
}

#: convex or mildly non-convex outlines with one branch of inscribed triangles
SIMPLE = {"ellipse", "lump", "mineral", "pebble", "kidney", "bean"}
