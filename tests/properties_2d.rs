//! Property tests over random contours: the invariants of design note §6 hold for every
//! reported grasp, and planning commutes with similarities.

use graspar_rs::{plan_2d, Contour, FitOptions, GraspKind, Gripper, Vec2};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_3, PI, TAU};

/// Radial Fourier contour r(t) = 1 + Σ a_k cos(k t + φ_k), k = 2..=5, kept star-shaped.
fn contour_points(coef: &[(f64, f64)], n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|j| {
            let t = j as f64 / n as f64 * TAU;
            let r = 1.0
                + coef
                    .iter()
                    .enumerate()
                    .map(|(i, (a, p))| a * ((i + 2) as f64 * t + p).cos())
                    .sum::<f64>();
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

fn coefficients() -> impl Strategy<Value = Vec<(f64, f64)>> {
    prop::collection::vec((-0.12f64..0.12, 0.0f64..TAU), 4)
}

fn gap(normals: &[Vec2; 3]) -> f64 {
    let mut a: Vec<f64> = normals.iter().map(|n| n.y.atan2(n.x)).collect();
    a.sort_by(|p, q| p.partial_cmp(q).unwrap());
    (a[1] - a[0]).max(a[2] - a[1]).max(a[0] + TAU - a[2])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    #[test]
    fn every_grasp_is_an_inscribed_stationary_triangle(coef in coefficients()) {
        let c = Contour::from_points(&contour_points(&coef, 200), &FitOptions::default()).unwrap();
        let plan = plan_2d(&c, &Gripper::unlimited()).unwrap();
        let size = c.size();
        for g in &plan.grasps {
            prop_assert!((0.0..TAU / 3.0).contains(&g.theta));
            for i in 0..3 {
                let a = g.theta + [PI, FRAC_PI_3, -FRAC_PI_3][i];
                let f = g.center + Vec2::new(a.cos(), a.sin()) * g.delta;
                prop_assert!((f - g.contacts[i]).norm() < 1e-9 * size);
                prop_assert!((c.point(g.params[i]) - g.contacts[i]).norm() < 1e-9 * size);
            }
            prop_assert!(g.concurrency < 1e-7, "det Z = {}", g.concurrency);
            let trap = gap(&g.normals) >= PI;
            prop_assert_eq!(trap, g.kind == GraspKind::Trap);
            prop_assert!(g.depth >= 0.0 && g.basin.0 <= g.theta && g.theta <= g.basin.1);
        }
    }

    #[test]
    fn planning_commutes_with_similarities(coef in coefficients(), rot in 0.0f64..TAU, scale in 0.01f64..100.0, tx in -10.0f64..10.0, ty in -10.0f64..10.0) {
        let pts = contour_points(&coef, 200);
        let moved: Vec<[f64; 2]> = pts.iter().map(|p| {
            let (x, y) = (p[0] * rot.cos() - p[1] * rot.sin(), p[0] * rot.sin() + p[1] * rot.cos());
            [scale * x + tx, scale * y + ty]
        }).collect();
        let a = plan_2d(&Contour::from_points(&pts, &FitOptions::default()).unwrap(), &Gripper::unlimited()).unwrap();
        let b = plan_2d(&Contour::from_points(&moved, &FitOptions::default()).unwrap(), &Gripper::unlimited()).unwrap();
        prop_assert_eq!(a.grasps.len(), b.grasps.len());
        for g in &a.grasps {
            let c = g.center;
            let mc = Vec2::new(scale * (c.x * rot.cos() - c.y * rot.sin()) + tx, scale * (c.x * rot.sin() + c.y * rot.cos()) + ty);
            let h = b.grasps.iter().min_by(|p, q| (p.center - mc).norm().total_cmp(&(q.center - mc).norm())).unwrap();
            prop_assert!((h.center - mc).norm() < 1e-6 * scale);
            prop_assert!((h.delta - scale * g.delta).abs() < 1e-8 * scale);
        }
    }
}

/// |det Z| with rows (n_x, n_y, n_y p_x − n_x p_y), p relative to the centre over δ:
/// Proposition 1, computed here from the reported contacts and normals only.
fn det_z(g: &graspar_rs::Grasp2D) -> f64 {
    let r: Vec<[f64; 3]> = (0..3)
        .map(|i| {
            let n = g.normals[i];
            let q = (g.contacts[i] - g.center) / g.delta;
            [n.x, n.y, n.y * q.x - n.x * q.y]
        })
        .collect();
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
}

/// Whether some direction v has n_i · v ≥ 0 for all i, by testing the candidate directions
/// perpendicular to each normal (the extreme rays of the cone of such v).
fn escapes_by_definition(normals: &[Vec2; 3]) -> bool {
    normals.iter().any(|n| {
        [Vec2::new(-n.y, n.x), Vec2::new(n.y, -n.x)]
            .iter()
            .any(|v| normals.iter().all(|m| m.dot(v) >= -1e-12))
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    #[test]
    fn proposition_1_and_the_tangent_line_minimum_hold_at_every_bottom(coef in coefficients()) {
        let c = Contour::from_points(&contour_points(&coef, 200), &FitOptions::default()).unwrap();
        let plan = plan_2d(&c, &Gripper::unlimited()).unwrap();
        for g in &plan.grasps {
            prop_assert!(det_z(g).abs() < 1e-6, "det Z = {}", det_z(g));
            let t = graspar_rs::min_triangle_on_lines(&g.contacts, &g.normals).unwrap();
            prop_assert!((t.delta - g.delta).abs() < 1e-7 * g.delta);
            prop_assert!((t.center - g.center).norm() < 1e-6 * g.delta);
            // classification against the half-plane definition (not the gap formula)
            prop_assert_eq!(escapes_by_definition(&g.normals), g.kind == GraspKind::Trap);
            prop_assert_eq!(g.escape, g.kind == GraspKind::Trap);
        }
    }

    #[test]
    fn reversing_the_points_changes_nothing(coef in coefficients()) {
        let pts = contour_points(&coef, 200);
        let rev: Vec<[f64; 2]> = pts.iter().rev().copied().collect();
        let a = plan_2d(&Contour::from_points(&pts, &FitOptions::default()).unwrap(), &Gripper::unlimited()).unwrap();
        let b = plan_2d(&Contour::from_points(&rev, &FitOptions::default()).unwrap(), &Gripper::unlimited()).unwrap();
        prop_assert_eq!(a.grasps.len(), b.grasps.len());
        for g in &a.grasps {
            let h = b.grasps.iter().min_by(|p, q| (p.center - g.center).norm().total_cmp(&(q.center - g.center).norm())).unwrap();
            prop_assert!((h.center - g.center).norm() < 1e-6);
            prop_assert!((h.delta - g.delta).abs() < 1e-8);
            prop_assert_eq!(h.kind, g.kind);
        }
    }

    #[test]
    fn planning_is_deterministic_serial_and_batch(coefs in prop::collection::vec(coefficients(), 3)) {
        let cs: Vec<Contour> = coefs.iter().map(|k| Contour::from_points(&contour_points(k, 160), &FitOptions::default()).unwrap()).collect();
        let o = graspar_rs::PlanOptions::default();
        let g = Gripper::unlimited();
        let serial: Vec<_> = cs.iter().map(|c| graspar_rs::plan_2d_with(c, &g, &o)).collect();
        let again: Vec<_> = cs.iter().map(|c| graspar_rs::plan_2d_with(c, &g, &o)).collect();
        let one = graspar_rs::plan_2d_batch_with_threads(&cs, &g, &o, 1).unwrap();
        let two = graspar_rs::plan_2d_batch_with_threads(&cs, &g, &o, 2).unwrap();
        // PartialEq on f64 fields: bit-identical up to the sign of zero, and NaN-free results
        prop_assert_eq!(&serial, &again);
        prop_assert_eq!(&serial, &one);
        prop_assert_eq!(&serial, &two);
    }
}
