//! Fits and plans the lump of `benches/plan2d.rs` at a given point count many times; a target
//! for `valgrind --tool=callgrind` (with `--toggle-collect` on `plan_2d` or `from_points`).
//!
//! `cargo run --release --example plan_profile -- [points] [repeats]`

use graspar_rs::{plan_2d, Contour, FitOptions, Gripper};
use std::f64::consts::TAU;
use std::time::Instant;

fn main() -> Result<(), graspar_rs::Error> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(4096);
    let reps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(50);
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let t = k as f64 / n as f64 * TAU;
            let r = 1.0 + 0.25 * (3.0 * t).cos() + 0.1 * (5.0 * t + 1.0).sin();
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    let (mut fit, mut plan) = (0.0, 0.0);
    let mut ctrl = 0;
    for _ in 0..reps {
        let t = Instant::now();
        let c = Contour::from_points(&pts, &FitOptions::default())?;
        fit += t.elapsed().as_secs_f64();
        ctrl = c.num_control_points();
        let t = Instant::now();
        let p = plan_2d(&c, &Gripper::unlimited())?;
        plan += t.elapsed().as_secs_f64();
        std::hint::black_box(p);
    }
    println!(
        "{n} points, {ctrl} control points: fit {:.3} ms, plan_2d {:.3} ms (means of {reps})",
        fit / reps as f64 * 1e3,
        plan / reps as f64 * 1e3
    );
    Ok(())
}
