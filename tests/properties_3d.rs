//! Property tests in 3D: silhouettes of random convex rocks and random triangle soups against
//! oracles written here (a 2D convex hull, triangle areas), and the rotation programme's
//! constraints recomputed from the twist it returns.

mod common;

use common::shoelace;
use graspar_rs::grasp3d::contacts::Vec3;
use graspar_rs::mesh::shapes;
use graspar_rs::{rotation_step, silhouette, Contacts3D, Mesh, RotationOptions, Vec2};
use nalgebra::{Matrix3, Rotation3, Vector2, Vector3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_3, PI};

fn rotation() -> impl Strategy<Value = Matrix3<f64>> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, 0.0f64..PI).prop_filter_map(
        "axis",
        |(x, y, z, a)| {
            let v = Vector3::new(x, y, z);
            (v.norm() > 1e-3).then(|| Rotation3::from_scaled_axis(v.normalize() * a).into_inner())
        },
    )
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Area of the convex hull of points (Andrew's monotone chain).
fn hull_area(mut p: Vec<[f64; 2]>) -> f64 {
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut h: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let it: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in it {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    let n = h.len();
    (0..n)
        .map(|i| h[i][0] * h[(i + 1) % n][1] - h[(i + 1) % n][0] * h[i][1])
        .sum::<f64>()
        / 2.0
}

fn project(m: &Mesh, r: &Matrix3<f64>) -> Vec<[f64; 2]> {
    m.vertices()
        .iter()
        .map(|v| {
            let q = r * Vector3::new(v[0], v[1], v[2]);
            [q.x, q.y]
        })
        .collect()
}

/// Whether two closed segments properly cross (interiors meet at one point). Every end point
/// must lie off the other segment's line by more than rounding: two pieces of one line (an
/// outline runs along an edge, leaves it round a vertex poking out and comes back to it)
/// have orientations of ±1e-17 whose signs mean nothing.
fn proper_cross(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let o = |p: Vec2, q: Vec2, r: Vec2| (q - p).perp(&(r - p));
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    let off = 1e-12 * (b - a).norm() * (d - c).norm();
    d1 * d2 < 0.0 && d3 * d4 < 0.0 && [d1, d2, d3, d4].iter().all(|x| x.abs() > off)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    #[test]
    fn silhouette_of_a_convex_rock_is_the_hull_of_its_projection(seed in 0u64..1_000_000, n in 8usize..80, r in rotation()) {
        let m = shapes::rock(1.0, n, seed).unwrap();
        let s = silhouette(&m, &r).unwrap();
        let hull = hull_area(project(&m, &r));
        prop_assert!((s.area() - hull).abs() < 1e-9 * hull, "{} vs {}", s.area(), hull);
        prop_assert!((shoelace(s.outline()) - s.area()).abs() < 1e-9 * hull);
        prop_assert_eq!(s.pieces(), 1);
        // spinning about the view axis turns the outline in the plane: same area
        let spun = silhouette(&m, &(Rotation3::from_axis_angle(&Vector3::z_axis(), 0.7).into_inner() * r)).unwrap();
        prop_assert!((spun.area() - s.area()).abs() < 1e-9 * hull);
    }

    #[test]
    fn silhouette_of_a_triangle_soup_is_bounded_by_its_triangles(seed in 0u64..1_000_000, nv in 4usize..30, nf in 1usize..40, r in rotation()) {
        let mut rng = shapes::Rng::new(seed);
        let v: Vec<[f64; 3]> = (0..nv).map(|_| [rng.uniform() * 2.0 - 1.0, rng.uniform() * 2.0 - 1.0, rng.uniform() * 2.0 - 1.0]).collect();
        let f: Vec<[u32; 3]> = (0..nf).map(|_| [0, 1, 2].map(|_| (rng.next_u64() % nv as u64) as u32)).collect();
        let Ok(m) = Mesh::new(v, f) else { return Ok(()); };
        let Ok(s) = silhouette(&m, &r) else { return Ok(()); };
        let p = project(&m, &r);
        let areas: Vec<f64> = m.faces().iter().map(|t| cross(p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]).abs() / 2.0).collect();
        let total: f64 = areas.iter().sum();
        let largest = areas.iter().copied().fold(0.0, f64::max);
        // the outline fills holes the triangles enclose, so the bound above is the convex
        // hull of the projected vertices (not the sum of the triangle areas)
        let used: Vec<[f64; 2]> = m.faces().iter().flat_map(|t| t.map(|i| p[i as usize])).collect();
        prop_assert!(s.area() <= hull_area(used) * (1.0 + 1e-9) + 1e-12);
        prop_assert!(s.area() >= largest * (1.0 - 1e-9) - 1e-12);
        // a simple counter-clockwise polygon
        let o = s.outline();
        prop_assert!((shoelace(o) - s.area()).abs() < 1e-9 * total.max(1e-12));
        for i in 0..o.len() {
            for j in i + 2..o.len() {
                if i == 0 && j == o.len() - 1 { continue; }
                prop_assert!(!proper_cross(o[i], o[(i + 1) % o.len()], o[j], o[(j + 1) % o.len()]), "outline crosses itself");
            }
        }
        // deterministic
        let again = silhouette(&m, &r).unwrap();
        prop_assert_eq!(again.outline(), s.outline());
    }

    #[test]
    fn rotation_step_meets_its_constraints(cx in -2.0f64..2.0, cy in -2.0f64..2.0, th in 0.0f64..PI, d in 0.3f64..2.0,
                                           z in prop::array::uniform3(-1.0f64..1.0), tilt in prop::array::uniform3(-0.8f64..0.8)) {
        let a = [PI, FRAC_PI_3, -FRAC_PI_3].map(|x| x + th);
        let u = a.map(|t| Vec3::new(t.cos(), t.sin(), 0.0));
        let p = [0, 1, 2].map(|i| Vec3::new(cx + d * u[i].x, cy + d * u[i].y, z[i] * d));
        let n = [0, 1, 2].map(|i| { let b = a[i] + PI + tilt[i]; Vec3::new(b.cos(), b.sin(), 0.0) });
        let c = Contacts3D::with_grasp(p, n, u.map(|v| -v), Vector2::new(cx, cy), d).unwrap();
        let st = rotation_step(&c, &RotationOptions::default()).unwrap();
        if !matches!(st.status.as_str(), "optimal" | "stationary") { return Ok(()); }
        let o = Vec3::from(st.origin);
        let (v, w) = (Vec3::new(st.twist[0], st.twist[1], st.twist[2]), Vec3::new(st.twist[3], st.twist[4], st.twist[5]));
        for i in 0..3 {
            let vel = v + w.cross(&(p[i] - o));
            prop_assert!((vel.dot(&-u[i]) - st.rate).abs() < 1e-6 * st.rate.abs().max(1.0), "speed {i}");
            prop_assert!(vel.dot(&n[i]) >= -1e-6, "penetration at {i}");
        }
        prop_assert!(st.rate >= -1e-9);
        let again = rotation_step(&c, &RotationOptions::default()).unwrap();
        prop_assert_eq!(again.twist, st.twist);
    }
}
