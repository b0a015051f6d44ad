//! One full viewpoint iteration (issue target: under 2 ms for a 20k-triangle mesh) and its
//! stages measured on the same views: silhouette, contour fit, `plan_2d`, `contacts_3d`,
//! `rotation_step` (reused solver). Meshes of 1k to 80k triangles show how the iteration
//! grows; point fingers and fingers of radius 0.05 (the planner then also fits the offset
//! contour).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use graspar_rs::{
    contacts_3d, plan_2d, silhouette, FitOptions, Gripper, RotationOptions, RotationSolver,
};
use std::hint::black_box;

#[path = "common/iteration.rs"]
mod iteration;
use iteration::{iterate, lumpy_mesh, views};

const VIEWS: usize = 16;

fn full(c: &mut Criterion) {
    let opts = RotationOptions::default();
    let grippers = [
        ("point_fingers", Gripper::unlimited()),
        (
            "finger_radius_0.05",
            Gripper::new(10.0, 0.0, 0.05).expect("valid gripper"),
        ),
    ];
    let vs = views(VIEWS);
    let mut g = c.benchmark_group("iteration");
    g.sample_size(30);
    for f in [7usize, 16, 32, 64] {
        let mesh = lumpy_mesh(f);
        let n = mesh.faces().len();
        for (name, gripper) in &grippers {
            if *name != "point_fingers" && f != 32 {
                continue;
            }
            let mut solver = RotationSolver::new();
            let mut k = 0;
            g.bench_function(BenchmarkId::new(*name, n), |b| {
                b.iter(|| {
                    k = (k + 1) % vs.len();
                    black_box(
                        iterate(&mesh, &vs[k], gripper, &mut solver, &opts).expect("an iteration"),
                    )
                })
            });
        }
    }
    g.finish();
}

fn stages(c: &mut Criterion) {
    let mesh = lumpy_mesh(32);
    let vs = views(VIEWS);
    let gripper = Gripper::unlimited();
    let opts = RotationOptions::default();
    let sil: Vec<_> = vs
        .iter()
        .map(|r| silhouette(&mesh, r).expect("a silhouette"))
        .collect();
    let contours: Vec<_> = sil
        .iter()
        .map(|s| s.contour(&FitOptions::default()).expect("a contour"))
        .collect();
    let plans: Vec<_> = contours
        .iter()
        .map(|c| plan_2d(c, &gripper).expect("a plan"))
        .collect();
    let grasps: Vec<_> = plans
        .iter()
        .map(|p| p.best().or(p.grasps.first()).expect("a bowl").clone())
        .collect();
    let contacts: Vec<_> = grasps
        .iter()
        .zip(&sil)
        .map(|(g, s)| contacts_3d(g, s).expect("contacts"))
        .collect();
    let outline: usize = sil.iter().map(|s| s.outline().len()).sum::<usize>() / VIEWS;
    let ctrl: usize = contours
        .iter()
        .map(|c| c.num_control_points())
        .sum::<usize>()
        / VIEWS;
    eprintln!("20k-triangle lumpy mesh: {outline} outline vertices and {ctrl} control points per view on average");
    let mut g = c.benchmark_group("iteration_stages_20k");
    g.sample_size(30);
    let mut k = 0;
    g.bench_function("silhouette", |b| {
        b.iter(|| {
            k = (k + 1) % VIEWS;
            black_box(silhouette(&mesh, &vs[k]).expect("a silhouette"))
        })
    });
    g.bench_function("fit", |b| {
        b.iter(|| {
            k = (k + 1) % VIEWS;
            black_box(sil[k].contour(&FitOptions::default()).expect("a contour"))
        })
    });
    g.bench_function("plan_2d", |b| {
        b.iter(|| {
            k = (k + 1) % VIEWS;
            black_box(plan_2d(&contours[k], &gripper).expect("a plan"))
        })
    });
    g.bench_function("contacts_3d", |b| {
        b.iter(|| {
            k = (k + 1) % VIEWS;
            black_box(contacts_3d(&grasps[k], &sil[k]).expect("contacts"))
        })
    });
    let mut solver = RotationSolver::new();
    g.bench_function("rotation_step_reused_solver", |b| {
        b.iter(|| {
            k = (k + 1) % VIEWS;
            black_box(solver.solve(&contacts[k], &opts).expect("a step"))
        })
    });
    g.finish();
}

criterion_group!(benches, full, stages);
criterion_main!(benches);
