"""Ragged outlines of the kinds a camera and a mesh give: every constructor call returns a
simple contour (the fit climbs its smoothing ladder where a plain fit would loop)."""

import numpy as np
import pytest
from matplotlib.path import Path
from scipy import ndimage
from scipy.spatial.transform import Rotation
from shapely.geometry import LinearRing

import graspar_rs as gr
from graspar_rs import shapes

PIXEL = 0.5


def is_simple(contour):
    return LinearRing(contour.sample(2048)).is_simple


def rasterise(poly, px, rng):
    p = (poly - poly.min(0)) / np.ptp(poly, 0).max() * px + 3 + rng.uniform(0, 1, 2)
    h, w = int(p[:, 1].max()) + 4, int(p[:, 0].max()) + 4
    yy, xx = np.mgrid[0:h, 0:w]
    mask = Path(p).contains_points(np.c_[xx.ravel(), yy.ravel()]).reshape(h, w)
    lab, n = ndimage.label(mask)
    return lab == (np.bincount(lab.ravel())[1:].argmax() + 1) if n else None


def blob(rng):
    t = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    r = 1 + sum(rng.uniform(0, 0.3) / (k - 1) * np.cos(k * t + rng.uniform(0, 6)) for k in range(2, 8))
    return np.c_[r * np.cos(t), r * np.sin(t)]


def spiky(rng):
    n = rng.integers(12, 60)
    a = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.7, 1.0, n)
    spikes = rng.random(n) < 0.2
    r[spikes] *= rng.uniform(1.3, 2.5, spikes.sum())
    return np.c_[r * np.cos(a), r * np.sin(a)]


def ragged(mask, rng):
    """Flips boundary pixels at random (a noisy segmentation), keeps the largest blob."""
    edge = mask ^ ndimage.binary_erosion(mask)
    out = ndimage.binary_dilation(mask) & ~mask
    m = (mask & ~(edge & (rng.random(mask.shape) < 0.3))) | (out & (rng.random(mask.shape) < 0.15))
    lab, n = ndimage.label(m)
    return ndimage.binary_fill_holes(lab == (np.bincount(lab.ravel())[1:].argmax() + 1))


def camera_outlines(seed, count):
    rng = np.random.default_rng(seed)
    for i in range(count):
        mask = rasterise(spiky(rng) if i % 2 else blob(rng), rng.uniform(10, 60), rng)
        if mask is None or mask.sum() < 60:
            continue
        noisy = ragged(mask, rng)
        grey = np.pad(40 + 150 * ndimage.gaussian_filter(noisy.astype(float), 0.7), 3, constant_values=40)
        grey += rng.normal(0, 3, grey.shape)
        yield f"mask {i}", lambda m=mask: gr.Contour.from_mask(m, pixel_size=PIXEL)
        yield f"ragged mask {i}", lambda m=noisy: gr.Contour.from_mask(m, pixel_size=PIXEL)
        yield f"ragged image {i}", lambda g=grey: gr.Contour.from_image(g, pixel_size=PIXEL)


def test_camera_outlines_always_fit_simple_contours():
    counts = {"calls": 0, "smoothed": 0}
    for name, make in camera_outlines(11, 200):
        c = make()
        counts["calls"] += 1
        counts["smoothed"] += c.smoothing > 0
        assert is_simple(c), name
        # what was used is reported, within the ladder's bound of 4 px
        assert 0 <= c.smoothing <= 4 * PIXEL + 1e-12
        assert c.fit_rms <= max(2 * c.smoothing, 0.5 * PIXEL), name
    assert counts["calls"] > 550


@pytest.mark.parametrize(
    "mesh",
    [shapes.noisy_sphere(20.0, 10, 0.3, s) for s in range(3)]
    + [shapes.rock(20.0, 12, s) for s in range(3)]
    + [shapes.mineral_cone(20.0, 40.0, 4.0), shapes.cuboid(10.0, 20.0, 30.0)],
)
def test_silhouettes_of_rough_meshes_always_fit(mesh):
    for v in range(25):
        c = gr.silhouette(mesh, Rotation.random(random_state=v).as_matrix()).contour()
        assert is_simple(c)
        assert c.smoothing <= 0.02 * c.size * 2


def test_a_hopeless_polygon_says_what_was_tried():
    # a needle far thinner than 2 % of the outline's size
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    pts = list(np.c_[np.cos(t), np.sin(t)])
    pts[1:1] = [[0.997, 0.0780], [3.0, 0.0785], [0.997, 0.0790]]
    with pytest.raises(gr.ContourError, match="still with smoothing up to .* pass a larger smoothing"):
        gr.Contour.from_points(np.array(pts))
