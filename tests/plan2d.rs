//! The 2D planner against oracles that share no code with it (design note §6).

mod common;

use common::*;
use graspar_rs::{
    algorithm1, plan_2d, plan_2d_with, Contour, FitOptions, Grasp2D, GraspKind, Gripper,
    PlanOptions, Vec2, THETA_PERIOD,
};
use nalgebra::Matrix3;
use std::f64::consts::{FRAC_PI_3, PI, TAU};

const FINGERS: [f64; 3] = [PI, FRAC_PI_3, -FRAC_PI_3];

fn u(theta: f64, i: usize) -> Vec2 {
    let a = theta + FINGERS[i];
    Vec2::new(a.cos(), a.sin())
}

fn unlimited() -> Gripper {
    Gripper::new(1e9, 0.0, 0.0).unwrap()
}

/// Minimum equilateral triangle on three labelled lines, by a dense scan of θ and a linear
/// solve at each θ, then golden-section refinement: an oracle for the closed form.
fn line_minimum_by_scan(p: &[Vec2; 3], n: &[Vec2; 3], theta0: f64) -> (f64, f64) {
    let solve = |th: f64| -> f64 {
        let mut m = Matrix3::zeros();
        let mut r = nalgebra::Vector3::zeros();
        for i in 0..3 {
            let ui = u(th, i);
            m[(i, 0)] = n[i].x;
            m[(i, 1)] = n[i].y;
            m[(i, 2)] = n[i].dot(&ui);
            r[i] = n[i].dot(&p[i]);
        }
        match m.lu().solve(&r) {
            Some(s) if s[2] > 0.0 => s[2],
            _ => f64::INFINITY,
        }
    };
    let (mut a, mut b) = (theta0 - 0.05, theta0 + 0.05);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let x1 = b - g * (b - a);
        let x2 = a + g * (b - a);
        if solve(x1) < solve(x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    let th = 0.5 * (a + b);
    (th, solve(th))
}

fn check_grasp(c: &Contour, g: &Grasp2D, name: &str) {
    let size = (c.area() / PI).sqrt();
    assert!(
        (0.0..TAU / 3.0).contains(&g.theta),
        "{name}: theta {}",
        g.theta
    );
    for i in 0..3 {
        // contacts on the contour, by an independent nearest-point search
        let d = distance_to_contour(c, g.contacts[i]);
        assert!(
            d < 1e-9 * size,
            "{name}: contact {i} off the contour by {d:e}"
        );
        // equilateral with circumradius δ at orientation θ, finger order F1, F2, F3
        let q = g.center + u(g.theta, i) * g.delta;
        assert!(
            (q - g.contacts[i]).norm() < 1e-9 * size,
            "{name}: finger {i} misplaced"
        );
        // params and normals are the contour's
        assert!((c.point(g.params[i]) - g.contacts[i]).norm() < 1e-9 * size);
        let t = c.derivative(g.params[i]).normalize();
        let n = Vec2::new(-t.y, t.x);
        assert!((n - g.normals[i]).norm() < 1e-9, "{name}: normal {i}");
    }
    // Proposition 1: the normal lines are concurrent (det Z with rows (n, n × p))
    let mut z = Matrix3::zeros();
    for i in 0..3 {
        let n = g.normals[i];
        let p = (g.contacts[i] - g.center) / g.delta;
        z[(i, 0)] = n.x;
        z[(i, 1)] = n.y;
        z[(i, 2)] = n.y * p.x - n.x * p.y;
    }
    assert!(
        z.determinant().abs() < 1e-7,
        "{name}: det Z = {:e}",
        z.determinant()
    );
    assert!(
        g.concurrency < 1e-7,
        "{name}: concurrency {:e}",
        g.concurrency
    );
    // tangent-line minimum equals the grasp itself
    let (th, dl) = line_minimum_by_scan(&g.contacts, &g.normals, g.theta);
    assert!(
        wrap_angle(th - g.theta).abs() < 1e-6,
        "{name}: θ* {th} vs θ {}",
        g.theta
    );
    assert!(
        (dl - g.delta).abs() < 1e-9 * g.delta,
        "{name}: δ* {dl} vs δ {}",
        g.delta
    );
    // the class is the translational-escape test
    let escape = largest_gap(&g.normals) >= PI;
    assert_eq!(escape, g.escape, "{name}: TE");
    assert_eq!(g.kind == GraspKind::Trap, escape, "{name}: kind");
    assert!(
        g.basin.0 <= g.theta + 1e-12 && g.theta <= g.basin.1 + 1e-12,
        "{name}: basin"
    );
    assert!(g.depth >= 0.0);
}

#[test]
fn circle_has_one_grasp_at_every_orientation() {
    for r in [0.5, 3.0] {
        let c = circle(r).contour(256);
        let plan = plan_2d(&c, &unlimited()).unwrap();
        assert!(!plan.landscape.delta.is_empty());
        for d in &plan.landscape.delta {
            assert!(
                (d - r).abs() < 1e-6 * r,
                "δ = {d} on a circle of radius {r}"
            );
        }
        // no strict bowl, but a grasp: δ = r, the contact normals meet at the centre, and
        // every orientation is as good
        assert_eq!(plan.grasps.len(), 1, "circle r={r}");
        let g = plan.best().expect("a circle is graspable");
        assert!((g.delta - r).abs() < 1e-6 * r);
        assert!(g.orientation_free());
        assert!((g.theta_range_width() - THETA_PERIOD).abs() < 1e-12);
        assert_eq!(g.depth, 0.0);
        assert_eq!(g.kind, GraspKind::Feasible);
        assert!(g.holds_centroid);
        assert!(g.center.norm() < 1e-6 * r);
        for (p, n) in g.contacts.iter().zip(&g.normals) {
            // the inward normal points at the centre
            // (to the fit's precision: 256 points of the circle)
            assert!((n + p / p.norm()).norm() < 1e-5, "normal {n} at {p}");
        }
    }
}

#[test]
fn every_grasp_satisfies_the_invariants() {
    for shape in battery() {
        let c = shape.contour(300);
        let plan = plan_2d(&c, &unlimited()).unwrap();
        assert!(!plan.grasps.is_empty(), "{}: no bowl", shape.name);
        for g in &plan.grasps {
            check_grasp(&c, g, &shape.name);
        }
        // the landscape arrays are parallel and θ is reduced
        let l = &plan.landscape;
        assert_eq!(l.theta.len(), l.delta.len());
        assert_eq!(l.theta.len(), l.branch.len());
        assert!(l.theta.iter().all(|t| (0.0..TAU / 3.0).contains(t)));
        // every bottom is no higher than the landscape around it
        let dmin = l.delta.iter().cloned().fold(f64::INFINITY, f64::min);
        let gmin = plan
            .grasps
            .iter()
            .map(|g| g.delta)
            .fold(f64::INFINITY, f64::min);
        assert!(
            gmin <= dmin + 1e-12,
            "{}: a traced triangle is below every bottom",
            shape.name
        );
    }
}

// ---------------------------------------------------------------------------------------
// Brute force: dense sampling of the first vertex, 60° rotation and polyline intersection,
// Newton refinement; independent of the planner's tracer.

fn rot60(v: Vec2) -> Vec2 {
    let (c, s) = (0.5, 3f64.sqrt() / 2.0);
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

fn cyc(d: f64) -> f64 {
    d - (d + 0.5).floor()
}

/// Newton on (x2, x3) with x1 fixed for C(x2) = C(x1) + R(C(x3) − C(x1)).
fn newton_fixed_x1(c: &Contour, x1: f64, mut x2: f64, mut x3: f64) -> Option<(f64, f64)> {
    let p1 = c.point(x1);
    for _ in 0..50 {
        let g = c.point(x2) - p1 - rot60(c.point(x3) - p1);
        if g.norm() < 1e-14 {
            return Some((x2, x3));
        }
        let a = c.derivative(x2);
        let b = -rot60(c.derivative(x3));
        let det = a.x * b.y - a.y * b.x;
        if det.abs() < 1e-300 {
            return None;
        }
        let d2 = -(g.x * b.y - g.y * b.x) / det;
        let d3 = -(a.x * g.y - a.y * g.x) / det;
        let s = d2.abs().max(d3.abs());
        let sc = if s > 0.01 { 0.01 / s } else { 1.0 };
        x2 += d2 * sc;
        x3 += d3 * sc;
    }
    let g = c.point(x2) - p1 - rot60(c.point(x3) - p1);
    (g.norm() < 1e-11).then_some((x2, x3))
}

struct BruteBottom {
    x: [f64; 3],
    delta: f64,
    depth: f64,
}

fn seg_cross(p: Vec2, p2: Vec2, q: Vec2, q2: Vec2) -> Option<(f64, f64)> {
    let r = p2 - p;
    let s = q2 - q;
    let den = r.x * s.y - r.y * s.x;
    if den == 0.0 {
        return None;
    }
    let qp = q - p;
    let t = (qp.x * s.y - qp.y * s.x) / den;
    let uu = (qp.x * r.y - qp.y * r.x) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&uu)).then_some((t, uu))
}

fn brute_force_bottoms(c: &Contour, k1: usize, n: usize) -> Vec<BruteBottom> {
    let pts: Vec<Vec2> = (0..n).map(|j| c.point(j as f64 / n as f64)).collect();
    // y-sorted bands of the polyline for intersection candidates
    let bands = 64usize;
    let (ymin, ymax) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
        (a.0.min(p.y), a.1.max(p.y))
    });
    let h = (ymax - ymin) / bands as f64 + 1e-12;
    let band_of = |y: f64| (((y - ymin) / h).floor().max(0.0) as usize).min(bands - 1);
    let mut band_segs: Vec<Vec<usize>> = vec![Vec::new(); bands];
    for i in 0..n {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        for bnd in band_of(a.y.min(b.y))..=band_of(a.y.max(b.y)) {
            band_segs[bnd].push(i);
        }
    }
    // solutions per sample of x1: (x2, x3, δ)
    let mut sols: Vec<Vec<(f64, f64, f64)>> = Vec::with_capacity(k1);
    for i in 0..k1 {
        let x1 = i as f64 / k1 as f64;
        let p1 = c.point(x1);
        let mut here: Vec<(f64, f64, f64)> = Vec::new();
        for j in 0..n {
            let a = p1 + rot60(pts[j] - p1);
            let b = p1 + rot60(pts[(j + 1) % n] - p1);
            if a.y.max(b.y) < ymin || a.y.min(b.y) > ymax {
                continue;
            }
            let lo = band_of(a.y.min(b.y).max(ymin));
            let hi = band_of(a.y.max(b.y).min(ymax));
            let mut seen: Vec<usize> = Vec::new();
            for bnd in lo..=hi {
                for &s in &band_segs[bnd] {
                    if seen.contains(&s) {
                        continue;
                    }
                    seen.push(s);
                    if let Some((t, uu)) = seg_cross(a, b, pts[s], pts[(s + 1) % n]) {
                        let x3 = (j as f64 + t) / n as f64;
                        let x2 = (s as f64 + uu) / n as f64;
                        if cyc(x3 - x1).abs() < 3.0 / n as f64
                            && cyc(x2 - x1).abs() < 3.0 / n as f64
                        {
                            continue;
                        }
                        if let Some((y2, y3)) = newton_fixed_x1(c, x1, x2, x3) {
                            let d = (c.point(y2) - p1).norm() / 3f64.sqrt();
                            if d < 1e-3 {
                                continue;
                            }
                            if !here
                                .iter()
                                .any(|q| cyc(q.0 - y2).abs() < 1e-9 && cyc(q.1 - y3).abs() < 1e-9)
                            {
                                here.push((y2, y3, d));
                            }
                        }
                    }
                }
            }
        }
        sols.push(here);
    }
    // link each solution to its neighbours in the adjacent samples
    let link = |i: usize, s: &(f64, f64, f64)| -> Option<(f64, f64, f64)> {
        sols[i % k1]
            .iter()
            .filter(|q| {
                cyc(q.0 - s.0).abs() < 30.0 / k1 as f64 && cyc(q.1 - s.1).abs() < 30.0 / k1 as f64
            })
            .min_by(|p, q| {
                let dp = cyc(p.0 - s.0).abs() + cyc(p.1 - s.1).abs();
                let dq = cyc(q.0 - s.0).abs() + cyc(q.1 - s.1).abs();
                dp.partial_cmp(&dq).unwrap()
            })
            .copied()
    };
    let mut out = Vec::new();
    for i in 0..k1 {
        for s in &sols[i] {
            let (Some(prev), Some(next)) = (link(i + k1 - 1, s), link(i + 1, s)) else {
                continue;
            };
            if !(s.2 < prev.2 && s.2 <= next.2) {
                continue;
            }
            // depth: walk the chain both ways while δ rises
            let walk = |dir: isize| -> f64 {
                let mut cur = *s;
                let mut hi = s.2;
                let mut idx = i as isize;
                for _ in 0..k1 / 3 {
                    idx += dir;
                    let Some(nx) = link(idx.rem_euclid(k1 as isize) as usize, &cur) else {
                        break;
                    };
                    if nx.2 < hi - 1e-15 && nx.2 < cur.2 {
                        break;
                    }
                    hi = hi.max(nx.2);
                    cur = nx;
                }
                hi
            };
            let depth = walk(-1).min(walk(1)) - s.2;
            // golden-section refinement of δ along the branch, x1 as parameter
            let x1c = i as f64 / k1 as f64;
            let track = |x1: f64| -> Option<(f64, f64, f64)> {
                let (y2, y3) = newton_fixed_x1(c, x1, s.0, s.1)?;
                Some((y2, y3, (c.point(y2) - c.point(x1)).norm() / 3f64.sqrt()))
            };
            let (mut a, mut b) = (x1c - 1.0 / k1 as f64, x1c + 1.0 / k1 as f64);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            let mut ok = true;
            for _ in 0..60 {
                let xa = b - g * (b - a);
                let xb = a + g * (b - a);
                match (track(xa), track(xb)) {
                    (Some(ra), Some(rb)) => {
                        if ra.2 < rb.2 {
                            b = xb;
                        } else {
                            a = xa;
                        }
                    }
                    _ => {
                        ok = false;
                        break;
                    }
                }
            }
            let x1 = 0.5 * (a + b);
            if let (true, Some(r)) = (ok, track(x1)) {
                out.push(BruteBottom {
                    x: [x1, r.0, r.1],
                    delta: r.2,
                    depth,
                });
            }
        }
    }
    out
}

fn same_triangle(a: &[f64; 3], b: &[f64; 3], tol: f64) -> bool {
    (0..3).any(|k| (0..3).all(|i| cyc(a[i] - b[(i + k) % 3]).abs() < tol))
}

#[test]
fn brute_force_finds_no_bottom_the_planner_misses() {
    // the default options: the seed planes that follow the contour's turning find the
    // islands of small triangles near sharp corners
    let options = PlanOptions::default();
    for shape in battery() {
        let c = shape.contour(300);
        let size = (c.area() / PI).sqrt();
        let plan = plan_2d_with(&c, &unlimited(), &options).unwrap();
        let brute = brute_force_bottoms(&c, 1500, 1500);
        let significant: Vec<&BruteBottom> =
            brute.iter().filter(|b| b.depth > 1e-4 * size).collect();
        assert!(
            !significant.is_empty(),
            "{}: brute force found nothing",
            shape.name
        );
        for b in &significant {
            let found = plan
                .grasps
                .iter()
                .find(|g| same_triangle(&g.params, &b.x, 2e-4));
            let Some(g) = found else {
                panic!(
                    "{}: planner misses the bottom at {:?} (δ = {}, depth {:e})",
                    shape.name, b.x, b.delta, b.depth
                );
            };
            // the planner's bottom is the refined minimum: equal within the golden-section
            // precision, never higher
            assert!(
                g.delta <= b.delta + 1e-12 * size,
                "{}: {} vs {}",
                shape.name,
                g.delta,
                b.delta
            );
            assert!(
                (g.delta - b.delta).abs() < 1e-9 * size,
                "{}: {} vs {}",
                shape.name,
                g.delta,
                b.delta
            );
        }
        // and every clearly significant planner bottom is seen by the brute force
        for g in plan.grasps.iter().filter(|g| g.depth > 1e-3 * size) {
            assert!(
                brute.iter().any(|b| same_triangle(&g.params, &b.x, 2e-4)),
                "{}: planner bottom θ={} δ={} not confirmed by brute force",
                shape.name,
                g.theta,
                g.delta
            );
        }
    }
}

// ---------------------------------------------------------------------------------------

fn transform(points: &[[f64; 2]], scale: f64, rot: f64, t: [f64; 2]) -> Vec<[f64; 2]> {
    points
        .iter()
        .map(|p| {
            let (x, y) = (
                p[0] * rot.cos() - p[1] * rot.sin(),
                p[0] * rot.sin() + p[1] * rot.cos(),
            );
            [scale * x + t[0], scale * y + t[1]]
        })
        .collect()
}

fn match_plans(
    a: &[Grasp2D],
    b: &[Grasp2D],
    map: impl Fn(Vec2) -> Vec2,
    scale: f64,
    rot: f64,
    tol: f64,
    name: &str,
) {
    assert_eq!(a.len(), b.len(), "{name}: number of bowls");
    // a bottom's position is less determined than its δ (the bowl is flat to first order)
    let tol_pos = tol.sqrt().min(1e3 * tol);
    for g in a {
        let c = map(g.center);
        let h = b
            .iter()
            .filter(|h| {
                (h.center - c).norm() < tol_pos * scale
                    && (h.delta - scale * g.delta).abs() < tol * scale
            })
            .min_by(|p, q| (p.center - c).norm().total_cmp(&(q.center - c).norm()))
            .unwrap_or_else(|| panic!("{name}: no image of the grasp at δ={}", g.delta));
        let dth = wrap_angle(3.0 * (h.theta - g.theta - rot)) / 3.0;
        assert!(
            dth.abs() < tol_pos * 10.0,
            "{name}: θ {} vs {} (rot {rot})",
            h.theta,
            g.theta
        );
        // the class may flip only where the escape test is on its boundary (gap = π)
        if (largest_gap(&g.normals) - PI).abs() > 1e2 * tol_pos {
            assert_eq!(g.kind, h.kind, "{name}");
        }
    }
}

#[test]
fn equivariant_under_similarity_and_reversal() {
    let cases = [
        (2.5, 0.7, [3.0, -1.0]),
        (1e-3, -2.0, [1e-3, 5e-4]),
        (1e4, 3.0, [-2e4, 7e4]),
    ];
    for shape in battery().into_iter().step_by(2) {
        let pts = shape.points(300);
        let base = plan_2d(
            &Contour::from_points(&pts, &FitOptions::default()).unwrap(),
            &unlimited(),
        )
        .unwrap();
        for (s, r, t) in cases {
            let q = transform(&pts, s, r, t);
            let plan = plan_2d(
                &Contour::from_points(&q, &FitOptions::default()).unwrap(),
                &unlimited(),
            )
            .unwrap();
            let map = |p: Vec2| {
                let (x, y) = (p.x * r.cos() - p.y * r.sin(), p.x * r.sin() + p.y * r.cos());
                Vec2::new(s * x + t[0], s * y + t[1])
            };
            match_plans(&base.grasps, &plan.grasps, map, s, r, 1e-8, &shape.name);
        }
        // reversed order and another starting point: a slightly different fit, same grasps
        let mut rev = pts.clone();
        rev.reverse();
        rev.rotate_left(37);
        let c0 = Contour::from_points(&pts, &FitOptions::default()).unwrap();
        let c1 = Contour::from_points(&rev, &FitOptions::default()).unwrap();
        let plan = plan_2d(&c1, &unlimited()).unwrap();
        let deep: Vec<Grasp2D> = base
            .grasps
            .iter()
            .filter(|g| g.depth > 1e-3)
            .cloned()
            .collect();
        let deep2: Vec<Grasp2D> = plan
            .grasps
            .iter()
            .filter(|g| g.depth > 1e-3)
            .cloned()
            .collect();
        // the fits differ (their knots start elsewhere); bottoms move by a few tens of times
        // the fit residual
        let tol = 50.0 * (c0.fit_rms() + c1.fit_rms()) / c0.size() + 1e-9;
        match_plans(
            &deep,
            &deep2,
            |p| p,
            1.0,
            0.0,
            tol,
            &format!("{} reversed", shape.name),
        );
    }
}

#[test]
fn gripper_limits_and_ranking() {
    let c = fourier_blob(11, 0.45).contour(300);
    let all = plan_2d(&c, &unlimited()).unwrap();
    assert!(all.grasps.len() >= 2);
    // ranking: usable first, then grasps holding the centroid, then by quality
    let class = |g: &Grasp2D| (g.kind == GraspKind::Trap) as u8 * 2 + (!g.within_limits) as u8;
    for w in all.grasps.windows(2) {
        assert!(class(&w[0]) <= class(&w[1]));
        if class(&w[0]) == class(&w[1]) {
            assert!(w[0].holds_centroid >= w[1].holds_centroid);
            if w[0].holds_centroid == w[1].holds_centroid {
                assert!(w[0].quality >= w[1].quality);
            }
        }
    }
    // quality as documented, from the grasp's own basin, depth and δ
    for g in &all.grasps {
        let share = (g.basin_width() / THETA_PERIOD).min(1.0);
        let want = share * g.depth / (g.depth + 0.01 * g.delta);
        assert!((g.quality - want).abs() < 1e-12, "{} vs {want}", g.quality);
    }
    // limits that exclude the smallest feasible δ
    let feasible: Vec<f64> = all
        .grasps
        .iter()
        .filter(|g| g.kind == GraspKind::Feasible)
        .map(|g| g.delta)
        .collect();
    let dmin = feasible.iter().cloned().fold(f64::INFINITY, f64::min);
    let dmax = feasible.iter().cloned().fold(0.0, f64::max);
    let g = Gripper::new(dmax * 2.0, dmin * 1.0001, 0.0).unwrap();
    let plan = plan_2d(&c, &g).unwrap();
    for gr in &plan.grasps {
        assert_eq!(
            gr.within_limits,
            gr.delta >= dmin * 1.0001 && gr.delta <= dmax * 2.0
        );
    }
    if let Some(b) = plan.best() {
        assert!(b.delta > dmin * 1.0001);
    }
    // limits that exclude everything: no best grasp, and that is an answer
    let g = Gripper::new(dmin * 0.5, dmin * 0.1, 0.0).unwrap();
    let plan = plan_2d(&c, &g).unwrap();
    assert!(plan.best().is_none());
    assert_eq!(plan.grasps.len(), all.grasps.len());
}

#[test]
fn algorithm1_returns_a_bottom_of_the_landscape_on_convex_contours() {
    for shape in battery().into_iter().filter(|s| s.convex) {
        let c = shape.contour(300);
        let plan = plan_2d(&c, &unlimited()).unwrap();
        let Some(g) = algorithm1(&c, &unlimited(), 1e-10).unwrap() else {
            panic!("{}: algorithm 1 found nothing", shape.name);
        };
        assert!(
            plan.grasps
                .iter()
                .any(|h| (h.delta - g.delta).abs() < 1e-6 * h.delta
                    && same_triangle(&h.params, &g.params, 1e-5)),
            "{}: algorithm 1 bottom δ={} θ={} not among the planner's",
            shape.name,
            g.delta,
            g.theta
        );
    }
}

#[test]
fn finger_radius_plans_on_the_outward_offset() {
    // circle: every triangle of the offset has δ = r + r_f
    let c = circle(1.0).contour(256);
    let g = Gripper::new(10.0, 0.0, 0.2).unwrap();
    let plan = plan_2d(&c, &g).unwrap();
    for d in &plan.landscape.delta {
        assert!((d - 1.2).abs() < 1e-6, "{d}");
    }
    // ellipse: same as planning on the analytic offset curve with point fingers
    let (a, b, rf) = (2.0, 1.0, 0.15);
    let e = ellipse(a, b, 0.0).contour(400);
    let off: Vec<[f64; 2]> = (0..2000)
        .map(|k| {
            let t = k as f64 / 2000.0 * TAU;
            let (x, y) = (a * t.cos(), b * t.sin());
            let n = Vec2::new(b * t.cos(), a * t.sin()).normalize();
            [x + rf * n.x, y + rf * n.y]
        })
        .collect();
    let plan_f = plan_2d(&e, &Gripper::new(10.0, 0.0, rf).unwrap()).unwrap();
    let plan_o = plan_2d(
        &Contour::from_points(&off, &FitOptions::default()).unwrap(),
        &unlimited(),
    )
    .unwrap();
    assert_eq!(plan_f.grasps.len(), plan_o.grasps.len());
    for g in &plan_f.grasps {
        assert!(plan_o
            .grasps
            .iter()
            .any(|h| (h.delta - g.delta).abs() < 1e-5 && (h.center - g.center).norm() < 1e-4));
        // contacts lie on the object, at distance r_f from the finger axes, along the normal
        for i in 0..3 {
            assert!(distance_to_contour(&e, g.contacts[i]) < 1e-8);
            assert!(((g.fingers[i] - g.contacts[i]).norm() - rf).abs() < 1e-5);
            assert!((g.contacts[i] - g.normals[i] * rf - g.fingers[i]).norm() < 1e-4);
        }
    }
}
