//! Memory of planning, measured with a counting global allocator:
//!
//! 1. peak heap in use while fitting and planning a 4096-point contour (target < 10 MB);
//! 2. heap in use after N repeated viewpoint iterations on a 20k-triangle mesh — what is
//!    retained must not grow with the number of views — and the peak within one iteration.
//!
//! `cargo run --release --example memory -- [views]`

use graspar_rs::{plan_2d, Contour, FitOptions, Gripper, RotationOptions, RotationSolver};
use std::alloc::{GlobalAlloc, Layout, System};
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

#[path = "../benches/common/iteration.rs"]
mod iteration;
use iteration::{iterate, lumpy_mesh, views};

struct Counting;

static IN_USE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static CALLS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = IN_USE.fetch_add(layout.size(), Relaxed) + layout.size();
            PEAK.fetch_max(now, Relaxed);
            CALLS.fetch_add(1, Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        IN_USE.fetch_sub(layout.size(), Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            if new_size >= layout.size() {
                let now =
                    IN_USE.fetch_add(new_size - layout.size(), Relaxed) + new_size - layout.size();
                PEAK.fetch_max(now, Relaxed);
            } else {
                IN_USE.fetch_sub(layout.size() - new_size, Relaxed);
            }
            CALLS.fetch_add(1, Relaxed);
        }
        p
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Heap in use now; resets the peak to it.
fn mark() -> usize {
    let now = IN_USE.load(Relaxed);
    PEAK.store(now, Relaxed);
    now
}

fn mib(b: usize) -> f64 {
    b as f64 / (1024.0 * 1024.0)
}

fn lump(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let t = k as f64 / n as f64 * TAU;
            let r = 1.0 + 0.25 * (3.0 * t).cos() + 0.1 * (5.0 * t + 1.0).sin();
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

fn main() -> Result<(), graspar_rs::Error> {
    let n_views: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1000);

    // 1. a 4096-point contour
    for n in [256usize, 1024, 4096] {
        let pts = lump(n);
        let base = mark();
        let contour = Contour::from_points(&pts, &FitOptions::default())?;
        let fit_peak = PEAK.load(Relaxed) - base;
        let kept = IN_USE.load(Relaxed) - base;
        let base2 = mark();
        let calls = CALLS.load(Relaxed);
        let plan = plan_2d(&contour, &Gripper::unlimited())?;
        let plan_peak = PEAK.load(Relaxed) - base2;
        let plan_calls = CALLS.load(Relaxed) - calls;
        let result = IN_USE.load(Relaxed) - base2;
        let base3 = mark();
        let plan_r = plan_2d(&contour, &Gripper::new(10.0, 0.0, 0.05)?)?;
        let plan_r_peak = PEAK.load(Relaxed) - base3;
        println!(
            "{n:5} points: fit peak {:.3} MiB (contour {:.3} MiB, {} control points); plan_2d peak {:.3} MiB \
             in {plan_calls} allocations (result {:.3} MiB, {} bowls, {} landscape points); \
             with finger radius 0.05: peak {:.3} MiB",
            mib(fit_peak),
            mib(kept),
            contour.num_control_points(),
            mib(plan_peak),
            mib(result),
            plan.grasps.len(),
            plan.landscape.theta.len(),
            mib(plan_r_peak),
        );
        drop(plan_r);
    }

    // 2. repeated iterations: heap retained must not grow with the number of views
    let mesh = lumpy_mesh(32);
    let vs = views(16);
    let gripper = Gripper::unlimited();
    let opts = RotationOptions::default();
    let mut solver = RotationSolver::new();
    // the records are allocated before the baseline, so that they do not count
    let mut retained = Vec::with_capacity(64 + n_views / 250);
    let mut changes = Vec::with_capacity(1024);
    let mut last = 0isize;
    let start = mark();
    let mut worst_peak = 0usize;
    for k in 0..n_views {
        let before = mark();
        let out = iterate(&mesh, &vs[k % vs.len()], &gripper, &mut solver, &opts)?;
        drop(out);
        worst_peak = worst_peak.max(PEAK.load(Relaxed) - before);
        let now = IN_USE.load(Relaxed) as isize - start as isize;
        if now != last && changes.len() < changes.capacity() {
            changes.push((k + 1, now - last));
            last = now;
        }
        if k + 1 == 16 || k + 1 == 100 || k + 1 == n_views || (k + 1) % 250 == 0 {
            retained.push((k + 1, IN_USE.load(Relaxed) as isize - start as isize));
        }
    }
    println!(
        "{} triangles (mesh {:.2} MiB in use before the loop), {n_views} views: peak within one iteration {:.3} MiB",
        mesh.faces().len(),
        mib(start),
        mib(worst_peak)
    );
    println!(
        "  changes of the retained heap (view: bytes): {}",
        changes
            .iter()
            .map(|(k, d)| format!("{k}: {d:+}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (k, bytes) in retained {
        println!("  heap retained after {k:5} views: {bytes} bytes");
    }

    // 3. the same, stage by stage, to see which one holds on to memory
    let sil: Vec<_> = vs
        .iter()
        .map(|r| graspar_rs::silhouette(&mesh, r))
        .collect::<Result<_, _>>()?;
    let contours: Vec<_> = sil
        .iter()
        .map(|s| s.contour(&FitOptions::default()))
        .collect::<Result<_, _>>()?;
    let plans: Vec<_> = contours
        .iter()
        .map(|c| plan_2d(c, &gripper))
        .collect::<Result<_, _>>()?;
    let contacts: Vec<_> = plans
        .iter()
        .zip(&sil)
        .filter_map(|(p, s)| {
            p.best()
                .or(p.grasps.first())
                .map(|g| graspar_rs::contacts_3d(g, s))
        })
        .collect::<Result<_, _>>()?;
    type Stage<'a> = Box<dyn FnMut(usize) + 'a>;
    let mut solver2 = RotationSolver::new();
    let stages: Vec<(&str, Stage)> = vec![
        (
            "silhouette",
            Box::new(|k| drop(graspar_rs::silhouette(&mesh, &vs[k % 16]))),
        ),
        (
            "fit",
            Box::new(|k| drop(sil[k % 16].contour(&FitOptions::default()))),
        ),
        (
            "plan_2d",
            Box::new(|k| drop(plan_2d(&contours[k % 16], &gripper))),
        ),
        (
            "contacts_3d",
            Box::new(|k| {
                let p = &plans[k % 16];
                if let Some(g) = p.best().or(p.grasps.first()) {
                    drop(graspar_rs::contacts_3d(g, &sil[k % 16]))
                }
            }),
        ),
        (
            "rotation_step (reused solver)",
            Box::new(|k| drop(solver2.solve(&contacts[k % contacts.len()], &opts))),
        ),
        (
            "rotation_step (fresh solver)",
            Box::new(|k| {
                drop(graspar_rs::rotation_step(
                    &contacts[k % contacts.len()],
                    &opts,
                ))
            }),
        ),
    ];
    for (name, mut f) in stages {
        f(0);
        let mut changes = Vec::with_capacity(1024);
        let start = mark();
        let mut last = 0isize;
        for k in 0..n_views {
            f(k);
            let now = IN_USE.load(Relaxed) as isize - start as isize;
            if now != last && changes.len() < changes.capacity() {
                changes.push((k + 1, now - last));
                last = now;
            }
        }
        println!(
            "  {name:30} retained after {n_views} calls: {last:+} bytes; changes (call: bytes): {}",
            changes
                .iter()
                .take(12)
                .map(|(k, d)| format!("{k}: {d:+}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    // the process as the kernel sees it (code, the mesh, the allocator's own overhead)
    if let Ok(status) = std::fs::read_to_string("/proc/self/status") {
        for line in status
            .lines()
            .filter(|l| l.starts_with("VmHWM") || l.starts_with("VmRSS"))
        {
            println!("  {line}");
        }
    }
    Ok(())
}
