//! Whole frames against synthetic conveyor scenes rendered here (known object count, centres
//! and areas): touching lumps, lumps cut by the border, uneven light and noise, dense piles,
//! label images. Nothing here calls the front end's internals.

mod common;

use common::StarLump;
use graspar_rs::vision::{
    objects_from_image, objects_from_labels, objects_from_mask, Frame, ImageView, Rejection,
    Segmentation, VisionOptions,
};
use graspar_rs::{Contour, Error, Gripper, PlanOptions};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// The frames' lumps; `Lump::rock` is a harmonic lump with amplitudes 0.08, 0.05, 0.02.
type Lump = StarLump;

fn rock(centre: [f64; 2], radius: f64, rng: &mut ChaCha8Rng) -> Lump {
    StarLump::harmonic(centre, radius, [0.08, 0.05, 0.02], rng)
}

/// Pixel coverage of the union of the lumps, 8 x 8 supersampled near their edges.
fn coverage(lumps: &[Lump], h: usize, w: usize) -> Vec<f64> {
    const SS: usize = 8;
    let mut out = vec![0.0f64; h * w];
    for l in lumps {
        let m = l.max_r() + 2.0;
        let (r0, r1) = (
            (l.centre[1] - m).floor().max(0.0) as usize,
            ((l.centre[1] + m).ceil() as usize).min(h - 1),
        );
        let (c0, c1) = (
            (l.centre[0] - m).floor().max(0.0) as usize,
            ((l.centre[0] + m).ceil() as usize).min(w - 1),
        );
        for r in r0..=r1 {
            for c in c0..=c1 {
                let mut n = 0;
                for i in 0..SS {
                    for j in 0..SS {
                        let x = c as f64 - 0.5 + (j as f64 + 0.5) / SS as f64;
                        let y = r as f64 - 0.5 + (i as f64 + 0.5) / SS as f64;
                        n += l.inside(x, y) as usize;
                    }
                }
                let v = n as f64 / (SS * SS) as f64;
                out[r * w + c] = out[r * w + c].max(v);
            }
        }
    }
    out
}

fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random());
    (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
}

/// The object nearest to a point (pixel coordinates), by its bounding-box centre.
fn nearest(frame: &Frame, p: [f64; 2]) -> (&graspar_rs::ImageObject, f64) {
    frame
        .objects
        .iter()
        .map(|o| {
            let [r0, c0, r1, c1] = o.bbox;
            let c = [0.5 * (c0 + c1) as f64 - 0.5, 0.5 * (r0 + r1) as f64 - 0.5];
            (o, (c[0] - p[0]).hypot(c[1] - p[1]))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap()
}

/// A conveyor frame: lumps inside, pairs touching, two cut by the border; light falling off
/// across the image, noise.
fn conveyor(rng: &mut ChaCha8Rng) -> (Vec<Lump>, Vec<Lump>, usize, usize) {
    let (h, w) = (360, 480);
    let inside = vec![
        Lump::ellipse([80.0, 80.0], 38.0, 24.0, 0.3),
        rock([200.0, 90.0], 32.0, rng),
        // a touching pair
        Lump::disc([330.0, 100.0], 30.0),
        Lump::disc([385.0, 104.0], 28.0),
        rock([110.0, 230.0], 36.0, rng),
        // a touching triple
        Lump::disc([240.0, 250.0], 26.0),
        Lump::disc([286.0, 262.0], 24.5),
        Lump::ellipse([262.0, 212.0], 26.0, 20.0, 1.0),
        rock([400.0, 260.0], 30.0, rng),
    ];
    let cut = vec![
        Lump::disc([10.0, 180.0], 25.0),
        Lump::ellipse([300.0, 352.0], 30.0, 20.0, 0.0),
    ];
    (inside, cut, h, w)
}

fn opts() -> VisionOptions {
    VisionOptions::default()
}

#[test]
fn conveyor_frame_every_lump_found_touching_ones_split_cut_ones_listed() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (inside, cut, h, w) = conveyor(&mut rng);
    let all: Vec<Lump> = inside.iter().chain(&cut).cloned().collect();
    let cov = coverage(&all, h, w);
    // bright lumps on a dark belt, light falling off by 30 % across the frame, noise
    let img: Vec<f64> = cov
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let x = (i % w) as f64 / w as f64;
            let light = 1.0 - 0.3 * x;
            light * (40.0 + 160.0 * c) + 2.0 * gauss(&mut rng)
        })
        .collect();
    let view = ImageView::new(&img, h, w).unwrap();
    for seg in [
        Segmentation::default(),
        Segmentation {
            adaptive_window: Some(201),
            ..Segmentation::default()
        },
    ] {
        let f = objects_from_image(&view, &seg, &opts()).unwrap();
        assert!(f.levels.unwrap().bright_object);
        assert_eq!(f.objects.len(), inside.len(), "{seg:?}: {:?}", f.rejected);
        let border: Vec<_> = f
            .rejected
            .iter()
            .filter(|r| r.reason == Rejection::TouchesBorder)
            .collect();
        assert_eq!(border.len(), cut.len(), "{:?}", f.rejected);
        // everything else rejected is speckle
        assert!(f
            .rejected
            .iter()
            .all(|r| r.reason == Rejection::TouchesBorder
                || matches!(r.reason, Rejection::TooSmall { .. })));
        for l in &inside {
            let (o, d) = nearest(&f, l.centre);
            assert!(
                d < 0.25 * l.radius,
                "{seg:?}: lump at {:?} found {d} px off",
                l.centre
            );
            let truth = l.area();
            let c = o.contour.as_ref().unwrap();
            assert!(
                (o.area - truth).abs() / truth < 0.04,
                "{seg:?}: lump at {:?}: area {} vs {truth}",
                l.centre,
                o.area
            );
            assert!(
                (c.area() - truth).abs() / truth < 0.04,
                "{} vs {truth}",
                c.area()
            );
        }
        // the touching ones were split, the lone ones not
        assert_eq!(f.objects.iter().filter(|o| o.split).count(), 5);
    }
    // without splitting, the pair and the triple stay merged
    let f = objects_from_image(
        &view,
        &Segmentation::default(),
        &VisionOptions {
            split_touching: Some(false),
            ..opts()
        },
    )
    .unwrap();
    assert_eq!(f.objects.len(), inside.len() - 3);
}

#[test]
fn a_pile_of_touching_discs_splits_into_one_object_per_disc() {
    // a hexagonal pile of equal discs, each overlapping its neighbours a little
    let (h, w) = (300, 300);
    let r = 22.0;
    let mut discs = Vec::new();
    for i in 0..5 {
        for j in 0..5 {
            let x = 60.0 + j as f64 * 2.0 * r * 0.95 + if i % 2 == 1 { r * 0.95 } else { 0.0 };
            let y = 60.0 + i as f64 * 2.0 * r * 0.95 * 0.866;
            discs.push(Lump::disc([x, y], r));
        }
    }
    let cov = coverage(&discs, h, w);
    let mask: Vec<u8> = cov.iter().map(|&c| (c >= 0.5) as u8).collect();
    let f = objects_from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap();
    assert_eq!(f.objects.len(), discs.len(), "{:?}", f.rejected.len());
    for d in &discs {
        let (o, dist) = nearest(&f, d.centre);
        assert!(
            dist < 3.0,
            "disc at {:?}: nearest object {dist} px off",
            d.centre
        );
        // each piece: the disc minus half of its lenses with the neighbours
        assert!(
            (o.area - d.area()).abs() / d.area() < 0.06,
            "{} vs {}",
            o.area,
            d.area()
        );
    }
}

#[test]
fn specks_inside_a_pile_of_touching_discs_do_not_move_the_cuts() {
    // the pile of the test above, with 2 % of its pixels dropped at random (threshold noise):
    // the specks are not gaps between discs
    let (h, w) = (300, 300);
    let r = 22.0;
    let mut discs = Vec::new();
    for i in 0..5 {
        for j in 0..5 {
            let x = 60.0 + j as f64 * 2.0 * r * 0.95 + if i % 2 == 1 { r * 0.95 } else { 0.0 };
            let y = 60.0 + i as f64 * 2.0 * r * 0.95 * 0.866;
            discs.push(Lump::disc([x, y], r));
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let cov = coverage(&discs, h, w);
    let mask: Vec<u8> = cov
        .iter()
        .map(|&c| (c >= 0.5 && !rng.random_bool(0.02)) as u8)
        .collect();
    let f = objects_from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap();
    assert_eq!(f.objects.len(), discs.len());
    for d in &discs {
        let (o, dist) = nearest(&f, d.centre);
        assert!(
            dist < 3.0,
            "disc at {:?}: nearest object {dist} px off",
            d.centre
        );
        assert!(
            (o.area - d.area()).abs() / d.area() < 0.08,
            "{} vs {}",
            o.area,
            d.area()
        );
    }
}

#[test]
fn a_dense_pile_covering_the_border_keeps_the_stones_bright() {
    // bright stones cover the whole frame, dark crevices between them
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let (h, w) = (260, 260);
    let mut stones = Vec::new();
    for i in 0..7 {
        for j in 0..7 {
            let x = j as f64 * 40.0 + 10.0 + rng.random_range(-3.0..3.0);
            let y = i as f64 * 40.0 + 10.0 + rng.random_range(-3.0..3.0);
            stones.push(rock([x, y], 21.0, &mut rng));
        }
    }
    let cov = coverage(&stones, h, w);
    let img: Vec<u8> = cov
        .iter()
        .map(|&c| (30.0 + 190.0 * c + 3.0 * gauss(&mut rng)).clamp(0.0, 255.0) as u8)
        .collect();
    let view = ImageView::new(&img, h, w).unwrap();
    let f = objects_from_image(&view, &Segmentation::default(), &opts()).unwrap();
    assert!(
        f.levels.unwrap().bright_object,
        "the crevices were taken for the objects"
    );
    // every stone wholly inside the frame is found
    let whole: Vec<&Lump> = stones
        .iter()
        .filter(|s| {
            let m = s.max_r() + 1.0;
            s.centre[0] > m
                && s.centre[1] > m
                && s.centre[0] < w as f64 - 1.0 - m
                && s.centre[1] < h as f64 - 1.0 - m
        })
        .collect();
    for s in &whole {
        let (_, d) = nearest(&f, s.centre);
        assert!(d < 6.0, "stone at {:?} missed ({d} px)", s.centre);
    }
    assert!(f.objects.len() >= whole.len());
    // explicit polarity still wins
    let dark = objects_from_image(
        &view,
        &Segmentation {
            bright_object: Some(false),
            ..Segmentation::default()
        },
        &opts(),
    )
    .unwrap();
    assert!(!dark.levels.unwrap().bright_object);
}

#[test]
fn a_bright_corner_merges_under_one_threshold_and_separates_under_the_adaptive_one() {
    let (h, w) = (240, 320);
    let lumps = vec![
        Lump::disc([60.0, 60.0], 22.0), // in the lit corner
        Lump::disc([200.0, 120.0], 25.0),
        Lump::ellipse([120.0, 170.0], 28.0, 18.0, 0.5),
    ];
    let cov = coverage(&lumps, h, w);
    let img: Vec<f64> = cov
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let (x, y) = ((i % w) as f64, (i / w) as f64);
            // a bright corner at the top left
            let glare = 150.0 * (-((x * x + y * y).sqrt() / 90.0).powi(2)).exp();
            (50.0 + 120.0 * c + glare).min(255.0)
        })
        .collect();
    let view = ImageView::new(&img, h, w).unwrap();
    let global = objects_from_image(&view, &Segmentation::default(), &opts()).unwrap();
    // the lump in the corner is lost to the glare, but the frame says so
    assert!(global.objects.len() < 3);
    assert!(global.rejected.iter().any(|r| matches!(
        r.reason,
        Rejection::MergedWithBackground { .. } | Rejection::TouchesBorder
    )));
    let local = objects_from_image(
        &view,
        &Segmentation {
            adaptive_window: Some(151),
            ..Segmentation::default()
        },
        &opts(),
    )
    .unwrap();
    assert_eq!(local.objects.len(), 3, "{:?}", local.rejected);
    for l in &lumps {
        let (o, d) = nearest(&local, l.centre);
        assert!(d < 3.0);
        assert!(
            (o.area - l.area()).abs() / l.area() < 0.06,
            "{} vs {}",
            o.area,
            l.area()
        );
    }
}

#[test]
fn labels_give_the_contours_of_their_masks() {
    let (h, w) = (200, 260);
    let lumps = [
        Lump::disc([60.0, 70.0], 30.0),
        Lump::disc([115.0, 70.0], 26.0), // touches the first: the labels keep them apart
        Lump::ellipse([190.0, 120.0], 40.0, 25.0, 0.7),
        Lump::disc([5.0, 150.0], 20.0), // cut by the border
    ];
    let mut labels = vec![0i32; h * w];
    let covs: Vec<Vec<f64>> = lumps
        .iter()
        .map(|l| coverage(std::slice::from_ref(l), h, w))
        .collect();
    for (k, cov) in covs.iter().enumerate() {
        for i in 0..h * w {
            if cov[i] >= 0.5 && labels[i] == 0 {
                labels[i] = 10 * (k as i32 + 1);
            }
        }
    }
    // a stray pixel of label 30 away from its lump, and OpenCV-style -1 boundaries
    labels[5 * w + 250] = 30;
    labels[150 * w + 20] = -1;
    let f = objects_from_labels(&ImageView::new(&labels, h, w).unwrap(), &opts()).unwrap();
    assert_eq!(f.objects.len(), 3);
    let mut got: Vec<i64> = f.objects.iter().map(|o| o.label.unwrap()).collect();
    got.sort_unstable();
    assert_eq!(got, vec![10, 20, 30]);
    assert!(f
        .rejected
        .iter()
        .any(|r| r.label == Some(40) && r.reason == Rejection::TouchesBorder));
    assert!(f
        .rejected
        .iter()
        .any(|r| r.label == Some(30) && r.reason == Rejection::DetachedPiece { label: 30 }));
    // each label's contour is that of its own mask
    for o in &f.objects {
        let l = o.label.unwrap();
        let mask: Vec<u8> = labels.iter().map(|&v| (v as i64 == l) as u8).collect();
        let c = Contour::from_mask(
            &ImageView::new(&mask, h, w).unwrap(),
            &VisionOptions {
                allow_border: true,
                ..opts()
            },
        )
        .unwrap();
        let mine = o.contour.as_ref().unwrap();
        assert!((mine.area() - c.area()).abs() < 1e-9 * c.area());
    }
    // float labels and images without labels are refused with a reason
    let fl = vec![1.0f64; 16];
    assert!(matches!(
        objects_from_labels(&ImageView::new(&fl, 4, 4).unwrap(), &opts()),
        Err(Error::Parameter { .. })
    ));
    let zero = vec![0u8; 16];
    assert!(matches!(
        objects_from_labels(&ImageView::new(&zero, 4, 4).unwrap(), &opts()),
        Err(Error::Image { .. })
    ));
}

#[test]
fn planning_a_frame_plans_every_object_even_when_one_is_bad() {
    let (h, w) = (200, 300);
    let lumps = vec![
        Lump::ellipse([70.0, 100.0], 40.0, 25.0, 0.2),
        Lump::disc([200.0, 90.0], 30.0),
        Lump::ellipse([220.0, 160.0], 30.0, 14.0, 2.0),
    ];
    let cov = coverage(&lumps, h, w);
    let mask: Vec<u8> = cov.iter().map(|&c| (c >= 0.5) as u8).collect();
    let mut f = objects_from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap();
    assert_eq!(f.objects.len(), 3);
    // an object whose outline could not be fitted carries its error into the plan
    f.objects[1].contour = Err(Error::ZeroArea);
    let g = Gripper::new(60.0, 5.0, 2.0).unwrap();
    let plans = graspar_rs::plan_frame(&f, &g, &PlanOptions::default()).unwrap();
    assert_eq!(plans.len(), 3);
    assert_eq!(plans[1], Err(Error::ZeroArea));
    for k in [0, 2] {
        let p = plans[k].as_ref().unwrap();
        assert!(p.best().is_some());
    }
}

#[test]
fn single_object_functions_skip_a_rejected_largest_region() {
    // the largest region touches the border; the next one is the object
    let (h, w) = (120, 160);
    let lumps = vec![
        Lump::disc([0.0, 60.0], 45.0),
        Lump::disc([110.0, 60.0], 25.0),
    ];
    let cov = coverage(&lumps, h, w);
    let mask: Vec<u8> = cov.iter().map(|&c| (c >= 0.5) as u8).collect();
    let c = Contour::from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap();
    let truth = lumps[1].area();
    assert!((c.area() - truth).abs() / truth < 0.02);
    // with only the cut one, the error says why
    let lumps = vec![Lump::disc([0.0, 60.0], 45.0)];
    let cov = coverage(&lumps, h, w);
    let mask: Vec<u8> = cov.iter().map(|&c| (c >= 0.5) as u8).collect();
    let e = Contour::from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap_err();
    assert!(e.to_string().contains("touches the image border"), "{e}");
}

/// Clears the pixels of `mask` within `half_width` of the segment `a`–`b` (pixel
/// coordinates, x the column).
fn carve(mask: &mut [u8], w: usize, a: [f64; 2], b: [f64; 2], half_width: f64) {
    let h = mask.len() / w;
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    for r in 0..h {
        for c in 0..w {
            let (px, py) = (c as f64 - a[0], r as f64 - a[1]);
            let t = if len2 > 0.0 {
                ((px * dx + py * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            if (px - t * dx).hypot(py - t * dy) <= half_width {
                mask[r * w + c] = 0;
            }
        }
    }
}

/// Dark marks on the lump `l` of `mask`: `spots` round spots 1.6 to 4.4 px across and,
/// with `crack`, a crack 1 px wide running in from the rim, 0.3 to 0.9 of the radius deep.
fn engrave(mask: &mut [u8], w: usize, l: &Lump, spots: usize, crack: bool, rng: &mut ChaCha8Rng) {
    for _ in 0..spots {
        let rho = l.radius * rng.random_range(0.0..0.85);
        let phi: f64 = rng.random_range(0.0..TAU);
        let p = [l.centre[0] + rho * phi.cos(), l.centre[1] + rho * phi.sin()];
        carve(mask, w, p, p, rng.random_range(0.8..2.2));
    }
    if crack {
        let phi: f64 = rng.random_range(0.0..TAU);
        let a = [
            l.centre[0] + 1.1 * l.radius * phi.cos(),
            l.centre[1] + 1.1 * l.radius * phi.sin(),
        ];
        // inward, up to 0.4 rad off the radius
        let turn = phi + std::f64::consts::PI + rng.random_range(-0.4..0.4);
        let length = l.radius * rng.random_range(0.4..1.0);
        let b = [a[0] + length * turn.cos(), a[1] + length * turn.sin()];
        carve(mask, w, a, b, 0.6);
    }
}

#[test]
fn engraved_coins_with_cracks_are_one_object_each_and_touching_ones_two() {
    // coins whose threshold leaves dark spots (an engraving) and a crack running in from the
    // rim: the watershed sees maxima between the spots and a notch; none of it is a neck
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let (h, w) = (330, 560);
    let mut coins = Vec::new();
    for i in 0..2 {
        for j in 0..4 {
            let r = rng.random_range(26.0..32.0);
            coins.push(Lump::disc(
                [75.0 + 130.0 * j as f64, 80.0 + 150.0 * i as f64],
                r,
            ));
        }
    }
    // and a touching pair with a few dark spots
    let pair = [
        Lump::disc([210.0, 165.0], 24.0),
        Lump::disc([255.6, 165.0], 24.0),
    ];
    let all: Vec<Lump> = coins.iter().chain(&pair).cloned().collect();
    let cov = coverage(&all, h, w);
    let mut mask: Vec<u8> = cov.iter().map(|&c| (c >= 0.5) as u8).collect();
    for l in &coins {
        engrave(&mut mask, w, l, 14, true, &mut rng);
    }
    for l in &pair {
        engrave(&mut mask, w, l, 5, false, &mut rng);
    }
    let f = objects_from_mask(&ImageView::new(&mask, h, w).unwrap(), &opts()).unwrap();
    assert_eq!(f.objects.len(), all.len(), "{:?}", f.rejected);
    for l in &all {
        let (_, d) = nearest(&f, l.centre);
        assert!(
            d < 0.3 * l.radius,
            "coin at {:?}: nearest object {d} px off",
            l.centre
        );
    }
    assert!(f
        .rejected
        .iter()
        .all(|r| matches!(r.reason, Rejection::TooSmall { .. })));
    // only the pair was split
    assert_eq!(f.objects.iter().filter(|o| o.split).count(), 2);
}
