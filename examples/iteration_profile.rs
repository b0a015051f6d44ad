//! Runs the full viewpoint iteration (silhouette of a 20k-triangle lumpy mesh, fit, plan_2d,
//! contacts, rotation step) many times and prints the time per iteration and per stage; a
//! target for `valgrind --tool=callgrind` (instruction counts do not depend on the machine's
//! load).
//!
//! `cargo run --release --example iteration_profile -- [iterations] [frequency]`

use graspar_rs::{
    contacts_3d, plan_2d, silhouette, FitOptions, Gripper, RotationOptions, RotationSolver,
};
use std::time::Instant;

#[path = "../benches/common/iteration.rs"]
mod iteration;
use iteration::{iterate, lumpy_mesh, views};

fn main() -> Result<(), graspar_rs::Error> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(200);
    let f: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(32);
    let mesh = lumpy_mesh(f);
    let vs = views(16);
    let gripper = Gripper::unlimited();
    let opts = RotationOptions::default();
    let mut solver = RotationSolver::new();
    let mut per = Vec::with_capacity(n);
    let mut stage = [0f64; 5];
    let mut bowls = 0;
    for k in 0..n {
        let r = &vs[k % vs.len()];
        let t = Instant::now();
        let out = iterate(&mesh, r, &gripper, &mut solver, &opts)?;
        per.push(t.elapsed().as_secs_f64());
        bowls += out.plan.grasps.len();
        // the same stages once more, timed one by one
        let t = Instant::now();
        let s = silhouette(&mesh, r)?;
        stage[0] += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let c = s.contour(&FitOptions::default())?;
        stage[1] += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let p = plan_2d(&c, &gripper)?;
        stage[2] += t.elapsed().as_secs_f64();
        if let Some(g) = p.best().or(p.grasps.first()) {
            let t = Instant::now();
            let cs = contacts_3d(g, &s)?;
            stage[3] += t.elapsed().as_secs_f64();
            let t = Instant::now();
            solver.solve(&cs, &opts)?;
            stage[4] += t.elapsed().as_secs_f64();
        }
    }
    per.sort_by(f64::total_cmp);
    println!(
        "{} triangles, {n} iterations: median {:.3} ms, best {:.3} ms, mean bowls {:.1}",
        mesh.faces().len(),
        per[n / 2] * 1e3,
        per[0] * 1e3,
        bowls as f64 / n as f64
    );
    let total: f64 = stage.iter().sum();
    for (name, t) in [
        "silhouette",
        "fit",
        "plan_2d",
        "contacts_3d",
        "rotation_step",
    ]
    .iter()
    .zip(stage)
    {
        println!(
            "  {name:14} {:8.3} ms mean  {:5.1} %",
            t / n as f64 * 1e3,
            100.0 * t / total
        );
    }
    Ok(())
}
