//! Times the silhouette of lumpy meshes from 1k to 200k triangles (best of many runs).
//!
//! `cargo run --release --example silhouette_timing`

use graspar_rs::mesh::shapes;
use graspar_rs::silhouette;
use nalgebra::{Rotation3, Unit, Vector3};
use std::time::Instant;

fn main() -> Result<(), graspar_rs::Error> {
    let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -0.7, 0.5)), 0.9)
        .into_inner();
    for (kind, f) in [7, 16, 32, 50, 64, 100]
        .iter()
        .flat_map(|&f| [("lumpy", f), ("jagged", f)])
    {
        let mesh = if kind == "lumpy" {
            shapes::lumpy_sphere(1.0, f, 12, 0.5, 1)?
        } else {
            shapes::noisy_sphere(1.0, f, 0.3, 1)?
        };
        let mut best = f64::INFINITY;
        let mut cand = 0;
        for _ in 0..50 {
            let t = Instant::now();
            let s = silhouette(&mesh, &r)?;
            best = best.min(t.elapsed().as_secs_f64());
            cand = s.candidate_edges();
        }
        println!(
            "{kind:>6} {:>7} triangles: {:8.3} ms  ({cand} candidate edges)",
            mesh.faces().len(),
            best * 1e3
        );
    }
    Ok(())
}
