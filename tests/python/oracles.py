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


def area_centroid(points):
    """Area centroid of a closed polygon (N, 2), by the shoelace formula."""
    x, y = points[:, 0], points[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    c = x * yn - xn * y
    a = 0.5 * c.sum()
    return np.array([((x + xn) * c).sum(), ((y + yn) * c).sum()]) / (6.0 * a)


def _axis_rotation(axis, angle):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _contact_gap(a, ca, b, cb):
    """Mean distance between the contact sets of two grasps (relative to their contours'
    centroids), over the three cyclic relabellings, over δ of ``a``."""
    pa = np.asarray(a.contacts) - ca
    pb = np.asarray(b.contacts) - cb
    return min(np.linalg.norm(pa - np.roll(pb, k, axis=0), axis=1).mean() for k in range(3)) / a.delta


def neighbour_drop(mesh, gripper, rotation, grasp, radius_deg=6.0, directions=12, step_deg=1.0):
    """The lowest δ, relative to ``grasp.delta``, of the bowl of ``grasp`` (seen at object →
    gripper ``rotation``) over camera rotations up to ``radius_deg`` about every horizontal
    axis of ``directions`` evenly spread ones: the bowl is followed outward in steps of
    ``step_deg`` by the nearest contact set (its own tracking, not the loop's). Returns
    ``(lowest ratio, (axis angle deg, rotation deg))``."""
    import graspar_rs as gr

    c0 = area_centroid(gr.silhouette(mesh, rotation).contour().sample(512))
    worst = (1.0, None)
    for k in range(directions):
        phi = 2 * np.pi * k / directions
        axis = [np.cos(phi), np.sin(phi), 0.0]
        prev, pc = grasp, c0
        for a in np.arange(step_deg, radius_deg + 1e-9, step_deg):
            r = _axis_rotation(axis, np.radians(a)) @ rotation
            try:
                contour = gr.silhouette(mesh, r).contour()
                plan = gr.plan_2d(contour, gripper)
            except gr.GraspError:
                break
            c = area_centroid(contour.sample(512))
            if not plan.grasps:
                break
            g = min(plan.grasps, key=lambda q: _contact_gap(prev, pc, q, c))
            if _contact_gap(prev, pc, g, c) > 0.5:
                break
            ratio = g.delta / grasp.delta
            if ratio < worst[0]:
                worst = (ratio, (np.degrees(phi), a))
            prev, pc = g, c
    return worst
