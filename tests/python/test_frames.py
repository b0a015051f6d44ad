"""Whole frames: every object found or rejected with a reason, touching objects split, and
the inputs real cameras and segmenters give (colour, labels, OpenCV contours, short
polygons, (row, col) points).

Oracles: scikit-image and scipy (independent libraries) on a real photograph (the coins of
``skimage.data``), synthetic scenes with known object count and positions drawn here.
"""

import numpy as np
import pytest
from scipy import ndimage as ndi

import graspar_rs as gr

skimage = pytest.importorskip("skimage")
from skimage import data, filters, measure, segmentation  # noqa: E402


def discs_mask(centres, r, h, w, ss=4):
    """Coverage >= 0.5 of a union of discs, by ss x ss supersampling."""
    offs = (np.arange(ss) + 0.5) / ss - 0.5
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    cov = np.zeros((h, w))
    for oy in offs:
        for ox in offs:
            inside = np.zeros((h, w), bool)
            for cx, cy in centres:
                inside |= (xs + ox - cx) ** 2 + (ys + oy - cy) ** 2 < r * r
            cov += inside
    return cov / ss**2 >= 0.5


def object_centre(o):
    b = o.boundary
    return b[:, 0].mean(), b[:, 1].mean()


@pytest.fixture(scope="module")
def coins():
    """The coins photograph and scikit-image's own segmentation of it (the gallery's
    elevation-map watershed): one label per coin."""
    img = data.coins()
    elevation = filters.sobel(img)
    markers = np.zeros_like(img)
    markers[img < 30] = 1
    markers[img > 150] = 2
    seg = ndi.binary_fill_holes(segmentation.watershed(elevation, markers) - 1)
    labels, _ = ndi.label(seg)
    coins = [p for p in measure.regionprops(labels) if p.area > 100]
    assert len(coins) == 24
    return img, labels, coins


def accounted(frame, labels, coins):
    """For each reference coin: the objects centred on it, or the non-speckle rejected regions
    whose box holds its centre."""
    out = []
    for p in coins:
        cy, cx = p.centroid
        mine = [o for o in frame.objects if labels[int(round(object_centre(o)[1])), int(round(object_centre(o)[0]))] == p.label]
        rejected = [
            r for r in frame.rejected
            if r.reason != "too_small" and r.bbox[0] <= cy < r.bbox[2] and r.bbox[1] <= cx < r.bbox[3]
        ]
        out.append((p, mine, rejected))
    return out


def test_every_coin_of_the_photograph_is_accounted_for(coins):
    img, labels, ref = coins
    for kw in ({}, {"adaptive_window": 151}, {"adaptive_window": 151, "split_touching": False}):
        frame = gr.objects_from_image(img, **kw)
        assert frame.bright_object is True
        for p, mine, rejected in accounted(frame, labels, ref):
            # found, or rejected with a reason that names it
            assert mine or rejected, f"{kw}: coin at {p.centroid} neither found nor rejected"
            for r in rejected:
                assert r.reason in ("touches_border", "merged_with_background") and r.message
        # a coin's engravings (the spots, cracks and notches the threshold leaves) never cut
        # it into pieces: every coin is one object (under one threshold, the coin in the lit
        # corner is split off the background it merges with)
        for p, mine, _ in accounted(frame, labels, ref):
            assert len(mine) == 1, f"{kw}: coin at {p.centroid}: {len(mine)} objects"
        assert len(frame) == len(ref), kw
        # every object of the frame lies on a coin (no crevice or shadow taken for one)
        for o in frame.objects:
            cx, cy = object_centre(o)
            assert labels[int(round(cy)), int(round(cx))] > 0
    # with the local threshold and no split: exactly one object per coin, its area within
    # 15 % of scikit-image's (coins with dark engravings lose some rim pixels)
    frame = gr.objects_from_image(img, adaptive_window=151, split_touching=False)
    assert len(frame) == 24
    for p, mine, _ in accounted(frame, labels, ref):
        assert len(mine) == 1
        assert abs(mine[0].pixel_area - p.area) / p.area < 0.15
        assert mine[0].contour is not None
    # and each one plans
    plan = frame.plan(gr.Gripper(60.0, 3.0, 1.5))
    assert len(plan) == 24 and all(e is None for e in plan.errors)
    assert sum(p is not None and p.best is not None for p in plan.plans) >= 20


def test_two_real_coins_touching_are_cut_at_their_neck(coins):
    # each coin of the photograph as the threshold leaves it (its engraving's spots and
    # cracks), against its mirror image: two objects, one on each side of the mirror, each
    # with half of the pair's pixels (the pair is symmetric)
    img, labels, ref = coins
    t = gr.objects_from_image(img).threshold
    for p in ref:
        r0, c0, r1, c1 = p.bbox
        m = (labels[r0:r1, c0:c1] == p.label) & (img[r0:r1, c0:c1] >= t)
        h, w = m.shape
        for q in (0.9, 0.95):
            off = int(round(q * w))
            pair = np.zeros((h + 10, off + w + 10), bool)
            pair[5:5 + h, 5:5 + w] |= m
            pair[5:5 + h, 5 + off:5 + off + w] |= m[:, ::-1]
            assert ndi.label(pair, structure=np.ones((3, 3)))[1] == 1
            frame = gr.objects_from_mask(pair)
            assert len(frame) == 2, f"coin at {p.centroid}, offset {q}: {len(frame)} objects"
            mirror = 5 + 0.5 * (off + w) - 0.5
            assert sorted(object_centre(o)[0] < mirror for o in frame.objects) == [False, True]
            for o in frame.objects:
                assert abs(o.pixel_area / (0.5 * pair.sum()) - 1) < 0.08


def test_a_synthetic_pile_of_touching_discs_splits_into_one_object_per_disc():
    h, w, r = 260, 300, 20.0
    centres = []
    for i in range(4):
        for j in range(5):
            centres.append((50 + j * 2 * r * 0.94 + (r * 0.94 if i % 2 else 0), 50 + i * 2 * r * 0.94 * 0.866))
    mask = discs_mask(centres, r, h, w)
    # scipy sees one region: the discs touch
    assert ndi.label(mask, structure=np.ones((3, 3)))[1] == 1
    frame = gr.objects_from_mask(mask)
    assert len(frame) == len(centres)
    got = np.array([object_centre(o) for o in frame.objects])
    for c in centres:
        assert np.min(np.hypot(*(got - np.asarray(c)).T)) < 2.5
    assert all(o.split for o in frame.objects)
    # without the split: one merged object
    assert len(gr.objects_from_mask(mask, split_touching=False)) == 1
    with pytest.raises(gr.InvalidInputError, match="split_ratio"):
        gr.objects_from_mask(mask, split_ratio=1.5)


def test_rejections_name_their_reason_and_areas_are_in_plane_units():
    h, w = 120, 160
    mask = discs_mask([(40, 60), (0, 30), (120, 60)], 18, h, w)
    mask[100:103, 10:13] = True  # speckle
    frame = gr.objects_from_mask(mask, pixel_size=0.5)
    assert len(frame) == 2
    kinds = sorted(r.reason for r in frame.rejected)
    assert kinds == ["too_small", "touches_border"]
    for r in frame.rejected:
        assert r.area == pytest.approx(0.25 * r.pixel_area)
        assert r.message and repr(r).startswith("Rejected(")
    for o in frame.objects:
        assert o.area == pytest.approx(0.25 * o.pixel_area)
        assert o.contour.area == pytest.approx(o.area, rel=0.03)
    # the single-object function skips the rejected regions: the largest usable disc
    c = gr.Contour.from_mask(mask, pixel_size=0.5)
    assert c.area == pytest.approx(frame[0].contour.area, rel=1e-12)
    assert frame[-1] is not None and "Frame(objects=2" in repr(frame)
    with pytest.raises(IndexError):
        frame[5]


def test_colour_images_give_the_grey_images_plans():
    h, w = 120, 150
    mask = discs_mask([(60, 60)], 30, h, w, ss=8)
    grey = np.where(mask, 200, 40).astype(np.uint8)
    # an RGB image whose luma is the grey image: equal channels
    rgb = np.repeat(grey[:, :, None], 3, axis=2)
    rgba = np.concatenate([rgb, np.full((h, w, 1), 255, np.uint8)], axis=2)
    g = gr.Gripper(60.0, 3.0, 1.0)
    c0, p0 = gr.plan_image(grey, g)
    for img in (rgb, rgba):
        c, p = gr.plan_image(img, g)
        np.testing.assert_allclose(c.control_points, c0.control_points, atol=1e-9)
        assert p.best.delta == pytest.approx(p0.best.delta, rel=1e-12)
    # the luma weights: a pure red object on black is 0.299 * 255 bright
    red = np.zeros((h, w, 3), np.uint8)
    red[mask] = (255, 0, 0)
    t, bright, bg, fg = gr.grey_levels(red)
    assert bright and fg == pytest.approx(0.299 * 255) and bg == 0
    # the threshold is in the image's units
    assert gr.objects_from_image(red, threshold=50.0).threshold == 50.0
    with pytest.raises(gr.InvalidInputError, match=r"\(H, W, 3\)"):
        gr.Contour.from_image(np.zeros((10, 10, 2)))
    with pytest.raises(gr.InvalidInputError, match="mask.any"):
        gr.Contour.from_mask(np.zeros((10, 10, 3), bool))


def test_label_images_keep_the_users_segmentation():
    h, w = 140, 200
    a = discs_mask([(60, 70)], 30, h, w)
    b = discs_mask([(115, 70)], 28, h, w) & ~a  # touching a
    labels = np.zeros((h, w), np.int32)
    labels[a] = 3
    labels[b] = 7
    frame = gr.objects_from_labels(labels)
    assert sorted(o.label for o in frame.objects) == [3, 7]
    for o in frame.objects:
        single = gr.Contour.from_mask(labels == o.label)
        assert o.contour.area == pytest.approx(single.area, rel=1e-12)
        assert o.pixel_area == int((labels == o.label).sum())
    with pytest.raises(gr.InvalidInputError, match="integer"):
        gr.objects_from_labels(labels.astype(float))
    with pytest.raises(gr.InvalidInputError, match="objects_from_mask"):
        gr.objects_from_labels(labels > 0)
    with pytest.raises(gr.ImageError, match="no positive label"):
        gr.objects_from_labels(np.zeros((5, 5), np.uint8))


def test_opencv_contours_short_polygons_and_point_order():
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    pts = np.c_[60 + 30 * np.cos(t), 40 + 18 * np.sin(t)]
    ref = gr.Contour.from_points(pts)
    # OpenCV's (N, 1, 2), integer or float
    cv = pts.reshape(-1, 1, 2)
    np.testing.assert_allclose(gr.Contour.from_points(cv).control_points, ref.control_points)
    # scikit-image's (row, col) order
    rc = pts[:, ::-1].copy()
    np.testing.assert_allclose(gr.Contour.from_points(rc, order="rc").control_points, ref.control_points)
    # without the order argument the transposed outline is a mirror image: other grasps
    assert not np.allclose(gr.Contour.from_points(rc).control_points, ref.control_points)
    with pytest.raises(gr.InvalidInputError, match="order"):
        gr.Contour.from_points(pts, order="yx")
    with pytest.raises(gr.InvalidInputError, match=r"\(N, 1, 2\)"):
        gr.Contour.from_points(np.zeros((10, 2, 2)))
    # a 4-corner box plans like the densely sampled box
    box = np.array([[0.0, 0.0], [40.0, 0.0], [40.0, 24.0], [0.0, 24.0]])
    dense = np.concatenate([np.linspace(box[k], box[(k + 1) % 4], 50, endpoint=False) for k in range(4)])
    g = gr.Gripper(40.0, 2.0, 0.5)
    pb, pd = gr.plan_2d(gr.Contour.from_points(box), g), gr.plan_2d(gr.Contour.from_points(dense), g)
    assert pb.best.delta == pytest.approx(pd.best.delta, rel=0.02)
    assert gr.Contour.from_points(box).area == pytest.approx(40 * 24, rel=0.02)
    # a triangle too
    tri = gr.Contour.from_points([[0, 0], [30, 0], [15, 26]])
    assert tri.area == pytest.approx(0.5 * 30 * 26, rel=0.03)


def test_skimage_find_contours_in_row_col_order_matches_the_mask_contour():
    h, w = 120, 160
    mask = discs_mask([(70, 55)], 35, h, w)
    rc = measure.find_contours(mask.astype(float), 0.5)[0]
    c = gr.Contour.from_points(rc, order="rc")
    m = gr.Contour.from_mask(mask)
    assert c.area == pytest.approx(m.area, rel=0.01)
    np.testing.assert_allclose(np.mean(c.sample(400), axis=0), np.mean(m.sample(400), axis=0), atol=0.2)


def test_plan_frame_plans_every_object():
    h, w = 160, 240
    mask = discs_mask([(50, 60), (150, 60), (200, 120)], 22, h, w)
    img = np.where(mask, 30, 220).astype(np.uint8)  # dark lumps on a bright belt
    fp = gr.plan_frame(img, gr.Gripper(50.0, 3.0, 1.0), pixel_size=0.5)
    assert len(fp) == 3 and len(fp.plans) == 3 and fp.errors == [None] * 3
    assert all(p.best is not None for p in fp.plans)
    assert "FramePlan(objects=3" in repr(fp)
