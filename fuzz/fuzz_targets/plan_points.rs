//! points -> Contour -> plan_2d. Coordinates are built from small integers times a scale so
//! the fuzzer reaches duplicates, collinear runs, self-intersections and extreme scales, and
//! raw f64 bit patterns (NaN, infinity, subnormals) are mixed in.
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::{plan_2d, Contour, FitOptions, Gripper};
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
    scale_exp: i8,
    raw: bool,
    pts: Vec<(i16, i16)>,
    raw_pts: Vec<(u64, u64)>,
    smoothing: Option<u16>,
    control_points: Option<u8>,
}

fuzz_target!(|inp: Input| {
    if inp.pts.len() > 400 {
        return;
    }
    let scale = 10f64.powi(i32::from(inp.scale_exp % 14));
    let mut pts: Vec<[f64; 2]> = inp
        .pts
        .iter()
        .map(|&(x, y)| [f64::from(x) * scale, f64::from(y) * scale])
        .collect();
    if inp.raw {
        for &(a, b) in inp.raw_pts.iter().take(8) {
            pts.push([f64::from_bits(a), f64::from_bits(b)]);
        }
    }
    let mut opts = FitOptions::default();
    if let Some(s) = inp.smoothing {
        opts.smoothing = Some(f64::from(s) * scale / 100.0);
    }
    if let Some(c) = inp.control_points {
        opts.control_points = Some(usize::from(c));
    }
    if let Ok(c) = Contour::from_points(&pts, &opts) {
        let _ = plan_2d(&c, &Gripper::unlimited());
    }
});
