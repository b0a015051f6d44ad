"""Oracles shared by the Python tests, computed with numpy alone (no graspar_rs code)."""

import numpy as np


def polygon_area(p):
    """Signed (shoelace) area of a closed polygon given as an (N, 2) array."""
    x, y = p[:, 0], p[:, 1]
    return 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def largest_gap(normals):
    """Largest angular gap between the directions of (k, 2) vectors; above π they fit in a
    half-plane (translational escape)."""
    a = np.sort(np.arctan2(normals[:, 1], normals[:, 0]))
    return max(np.max(np.diff(a), initial=0.0), a[0] + 2 * np.pi - a[-1])


def nearest_distance(contour, p, n=20000):
    """Distance from point p to the contour, by its dense sample refined on the neighbouring
    chords."""
    s = contour.sample(n)
    i = np.argmin(((s - p) ** 2).sum(1))
    best = np.inf
    for j in (i - 1, i):
        a, b = s[j % n], s[(j + 1) % n]
        t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
        best = min(best, np.linalg.norm(a + t * (b - a) - p))
    return best
