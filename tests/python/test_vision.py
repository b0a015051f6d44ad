"""Vision front end: contours from masks and grey images rendered here with known geometry.

Distances to the true curve are measured with shapely (an independent library); the images
are anti-aliased by supersampling in this file.
"""

import numpy as np
import pytest
import shapely
from shapely.geometry import LinearRing, Point, Polygon

import graspar_rs as gr


def ellipse_inside(cx, cy, a, b, angle):
    def inside(x, y):
        dx, dy = x - cx, y - cy
        u = dx * np.cos(angle) + dy * np.sin(angle)
        v = -dx * np.sin(angle) + dy * np.cos(angle)
        return (u / a) ** 2 + (v / b) ** 2 < 1.0

    def curve(n=20000):
        t = np.linspace(0, 2 * np.pi, n, endpoint=False)
        u, v = a * np.cos(t), b * np.sin(t)
        return np.c_[cx + u * np.cos(angle) - v * np.sin(angle), cy + u * np.sin(angle) + v * np.cos(angle)]

    return inside, curve


def blob_inside(cx, cy, r, phases):
    def radius(phi):
        return r * (1 + 0.1 * np.cos(2 * phi + phases[0]) + 0.06 * np.cos(3 * phi + phases[1]) + 0.02 * np.cos(5 * phi + phases[2]))

    def inside(x, y):
        dx, dy = x - cx, y - cy
        return np.hypot(dx, dy) < radius(np.arctan2(dy, dx))

    def curve(n=20000):
        phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
        rr = radius(phi)
        return np.c_[cx + rr * np.cos(phi), cy + rr * np.sin(phi)]

    return inside, curve


def render(inside, h, w, ss=16):
    """Area coverage by ss x ss supersampling; pixel (r, c) is centred at x = c, y = r."""
    offs = (np.arange(ss) + 0.5) / ss - 0.5
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    cov = np.zeros((h, w))
    for oy in offs:
        for ox in offs:
            cov += inside(xs + ox, ys + oy)
    return cov / ss**2


def rms_to_curve(contour, curve_px, pixel_size=1.0, origin=(0.0, 0.0), n=1500):
    ring = LinearRing(curve_px)
    pts = (contour.sample(n) - np.asarray(origin)) / pixel_size
    d = shapely.distance(ring, shapely.points(pts))
    return float(np.sqrt(np.mean(d**2)))


def shapes(seed, k):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(k):
        cx, cy = 130 + rng.random(), 125 + rng.random()
        if i % 2 == 0:
            a = rng.uniform(95, 105)
            out.append(ellipse_inside(cx, cy, a, a * rng.uniform(0.55, 0.8), rng.uniform(0, np.pi)))
        else:
            out.append(blob_inside(cx, cy, rng.uniform(85, 95), rng.uniform(0, 2 * np.pi, 3)))
    return out


H, W = 260, 270


@pytest.mark.parametrize("k", range(4))
def test_grey_and_mask_accuracy(k):
    inside, curve = shapes(100 + k, 4)[k]
    cov = render(inside, H, W)
    c = gr.Contour.from_image(0.2 + 0.6 * cov)
    assert rms_to_curve(c, curve()) <= 0.05
    g8 = np.round(40 + 170 * cov).astype(np.uint8)
    assert rms_to_curve(gr.Contour.from_image(g8), curve()) <= 0.05
    ys, xs = np.mgrid[0:H, 0:W].astype(float)
    mask = inside(xs, ys)
    assert rms_to_curve(gr.Contour.from_mask(mask), curve()) <= 0.3
    # area against shapely's area of the true curve
    assert abs(c.area - Polygon(curve()).area) / Polygon(curve()).area < 1e-3


def test_noise_and_speckle():
    rng = np.random.default_rng(9)
    for inside, curve in shapes(7, 2):
        cov = render(inside, H, W)
        img = 50 + 150 * cov + rng.normal(0, 5, cov.shape)
        ys, xs = np.mgrid[0:H, 0:W].astype(float)
        far = Polygon(curve()).buffer(4)
        placed = 0
        while placed < 50:
            r, c = rng.integers(0, H - 3), rng.integers(0, W - 3)
            if far.intersects(Point(c, r).buffer(3)):
                continue
            img[r : r + 2, c : c + 2] = 235
            placed += 1
        img = np.clip(np.round(img), 0, 255).astype(np.uint8)
        contour = gr.Contour.from_image(img)
        assert rms_to_curve(contour, curve()) <= 0.3
        assert abs(contour.area - Polygon(curve()).area) / Polygon(curve()).area < 5e-3


def test_axes_orientation_with_an_asymmetric_shape():
    # an L with its foot at the bottom right of the image (large row indices)
    m = np.zeros((110, 130), dtype=bool)
    m[10:90, 20:40] = True
    m[70:90, 40:100] = True
    c = gr.Contour.from_mask(m, pixel_size=0.5, origin=(10.0, -3.0))
    p = c.sample(2000)
    poly = Polygon(p)
    # counter-clockwise in the plane's (x, y): shapely's ring orientation
    assert LinearRing(p).is_ccw
    # pixel (row, col) -> (10 + 0.5 col, -3 + 0.5 row): y grows down the image
    lo, hi = p.min(axis=0), p.max(axis=0)
    np.testing.assert_allclose(lo, [10 + 0.5 * 19.5, -3 + 0.5 * 9.5], atol=0.15)
    np.testing.assert_allclose(hi, [10 + 0.5 * 99.5, -3 + 0.5 * 89.5], atol=0.15)
    rows, cols = np.nonzero(m)
    expect = [10 + 0.5 * cols.mean(), -3 + 0.5 * rows.mean()]
    np.testing.assert_allclose([poly.centroid.x, poly.centroid.y], expect, atol=0.25)


@pytest.mark.parametrize(
    "dtype", [bool, np.uint8, np.uint16, np.int32, np.int64, np.float32, np.float64]
)
def test_mask_dtypes_agree(dtype):
    inside, _ = ellipse_inside(70.2, 60.7, 45, 30, 0.3)
    ys, xs = np.mgrid[0:120, 0:140].astype(float)
    m = inside(xs, ys)
    ref = gr.Contour.from_mask(m)
    got = gr.Contour.from_mask(m.astype(dtype) * (3 if dtype is not bool else 1))
    np.testing.assert_array_equal(got.control_points, ref.control_points)
    # a non-contiguous view reads the same pixels
    big = np.zeros((240, 140), dtype=dtype)
    big[::2] = m.astype(dtype)
    np.testing.assert_array_equal(gr.Contour.from_mask(big[::2]).control_points, ref.control_points)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int32, np.float32, np.float64])
def test_image_dtypes_and_dark_objects(dtype):
    inside, curve = ellipse_inside(70.2, 60.7, 45, 30, 0.3)
    cov = render(inside, 120, 140)
    scale = 60000 if dtype is np.uint16 else 200
    img = (scale * (1 - 0.8 * cov)).astype(dtype)  # dark object on a bright background
    t, bright, bg, fg = gr.grey_levels(img)
    assert not bright and bg > fg
    c = gr.Contour.from_image(img)
    assert rms_to_curve(c, curve()) <= 0.05
    # the explicit polarity and threshold give the same contour
    c2 = gr.Contour.from_image(img, threshold=t, bright_object=False)
    np.testing.assert_allclose(c2.control_points, c.control_points)


def test_bad_input():
    with pytest.raises(gr.ImageError, match="no foreground"):
        gr.Contour.from_mask(np.zeros((30, 30), bool))
    with pytest.raises(gr.ImageError, match="every pixel"):
        gr.Contour.from_mask(np.ones((30, 30), bool))
    edge = np.zeros((40, 40), bool)
    edge[0:10, 5:25] = True
    with pytest.raises(gr.ImageError, match="touches the image border"):
        gr.Contour.from_mask(edge)
    assert gr.Contour.from_mask(edge, allow_border=True).area > 0
    tiny = np.zeros((40, 40), np.uint8)
    tiny[10:14, 10:14] = 1
    with pytest.raises(gr.ImageError, match="at least 20 pixels"):
        gr.Contour.from_mask(tiny)
    nan = np.zeros((40, 40))
    nan[3, 4] = np.nan
    with pytest.raises(gr.InvalidInputError, match="non-finite"):
        gr.Contour.from_image(nan)
    with pytest.raises(gr.InvalidInputError, match="non-finite"):
        gr.Contour.from_mask(nan)
    with pytest.raises(gr.ImageError, match="constant"):
        gr.Contour.from_image(np.full((20, 20), 7, np.uint16))
    with pytest.raises(gr.InvalidInputError, match="2-dimensional"):
        gr.Contour.from_mask(np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(gr.InvalidInputError, match="2-dimensional"):
        gr.Contour.from_image(np.zeros(16))
    with pytest.raises(gr.InvalidInputError, match="dtype"):
        gr.Contour.from_image(np.zeros((8, 8), complex))
    with pytest.raises(gr.InvalidInputError, match="dtype"):
        gr.Contour.from_mask(np.array([["a", "b"], ["c", "d"]]))
    with pytest.raises(gr.ImageError, match="no pixels"):
        gr.Contour.from_mask(np.zeros((0, 5), bool))
    with pytest.raises(gr.InvalidInputError, match="pixel_size"):
        gr.Contour.from_mask(edge, pixel_size=-1.0, allow_border=True)
    with pytest.raises(gr.InvalidInputError, match="min_area"):
        gr.Contour.from_mask(edge, min_area=-3)
    # every error derives from Exception through the package's hierarchy
    assert issubclass(gr.ImageError, ValueError) and issubclass(gr.ImageError, gr.GraspError)


def test_conveyor_frame_objects_largest_first():
    h, w = 300, 420
    rng = np.random.default_rng(4)
    specs = [
        ellipse_inside(80.3, 90.6, 50, 30, 0.4),
        blob_inside(220.7, 150.2, 70, rng.uniform(0, 2 * np.pi, 3)),
        ellipse_inside(350.1, 80.9, 30, 22, 1.2),
        ellipse_inside(340.4, 230.2, 40, 36, 2.0),
        ellipse_inside(10.0, 240.0, 30, 25, 0.0),  # cut by the border
    ]
    cov = np.zeros((h, w))
    for inside, _ in specs:
        cov = np.maximum(cov, render(inside, h, w, ss=8))
    img = 0.9 - 0.7 * cov
    objs = gr.objects_from_image(img)
    assert len(objs) == 4
    assert [o.area for o in objs] == sorted((o.area for o in objs), reverse=True)
    truth_areas = [Polygon(curve()).area for _, curve in specs[:4]]
    for o in objs:
        assert o.contour is not None and o.error is None and not o.touches_border
        # each object matches exactly one true lump
        k = int(np.argmin([abs(o.contour.area - a) for a in truth_areas]))
        assert rms_to_curve(o.contour, specs[k][1]()) <= 0.06
        assert o.boundary.shape[1] == 2
    everything = gr.objects_from_image(img, allow_border=True)
    assert sum(o.touches_border for o in everything) == 1
    empty = gr.objects_from_mask(np.zeros((50, 50), bool))
    assert len(empty) == 0 and empty.objects == [] and empty.rejected == []
    assert "ImageObject(area=" in repr(objs[0])


def test_plan_from_image_matches_the_true_curve():
    inside, curve = blob_inside(130.4, 125.6, 90, [0.3, 2.0, 4.0])
    cov = render(inside, H, W)
    gripper = gr.Gripper(open_radius=200.0, closed_radius=5.0)
    contour, plan = gr.plan_image(0.1 + 0.8 * cov, gripper)
    truth = gr.plan_2d(gr.Contour.from_points(curve(3000)), gripper)
    assert plan.best is not None and truth.best is not None
    assert abs(plan.best.delta - truth.best.delta) / truth.best.delta <= 2e-3
    period = 2 * np.pi / 3
    d = (plan.best.theta - truth.best.theta + period / 2) % period - period / 2
    assert abs(np.degrees(d)) <= 0.5
    assert isinstance(contour, gr.Contour)


def test_camera_model_back_projection():
    cam = gr.CameraModel(900.0, 860.0, 120.3, 101.7)
    depth = 0.6
    uv = np.array([[0.0, 0.0], [120.3, 101.7], [200.0, 50.0]])
    xy = cam.back_project(uv, depth)
    np.testing.assert_allclose(xy[1], [0, 0], atol=1e-15)
    np.testing.assert_allclose(xy[2], [(200 - 120.3) * depth / 900, (50 - 101.7) * depth / 860])
    np.testing.assert_allclose(cam.project(xy, depth), uv, atol=1e-9)
    inside, curve = ellipse_inside(100.4, 90.8, 60, 40, 0.7)
    cov = render(inside, 200, 240)
    metric = gr.Contour.from_image(0.1 + 0.8 * cov, **cam.frame(depth))
    # projected back to pixels, the metric contour lies on the true curve
    pix = cam.project(metric.sample(800), depth)
    d = shapely.distance(LinearRing(curve()), shapely.points(pix))
    assert np.sqrt(np.mean(d**2)) <= 0.05
    assert cam.pixel_size(depth) == pytest.approx((depth / 900, depth / 860))
    with pytest.raises(gr.InvalidInputError, match="depth"):
        cam.frame(-1.0)
    with pytest.raises(gr.InvalidInputError, match="fx"):
        gr.CameraModel(0.0, 1.0, 0.0, 0.0)


def test_negative_adaptive_window_is_refused_by_its_value():
    mask = np.zeros((40, 60), bool)
    mask[10:30, 15:45] = True
    grey = np.where(mask, 200, 30).astype(np.uint8)
    for image in (grey, mask):
        with pytest.raises(gr.InvalidInputError, match="adaptive_window: must be at least 3 pixels, got -4"):
            gr.plan_image(image, gr.Gripper(90.0, 5.0), adaptive_window=-4)
    with pytest.raises(gr.InvalidInputError, match="got -4"):
        gr.grey_levels(grey, adaptive_window=-4)
