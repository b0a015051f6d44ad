//! points -> Contour -> plan_2d (and algorithm1). Two kinds of input: free points built
//! from small integers times a scale (duplicates, collinear runs, self-intersections,
//! extreme scales) with raw f64 bit patterns mixed in (NaN, infinity, subnormals); and
//! star-shaped polygons from fuzzed radii, which always fit, so that the planner itself is
//! exercised on arbitrary bowl landscapes, with fuzzed gripper limits and finger radius.
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::{algorithm1, plan_2d_with, Contour, FitOptions, Gripper, PlanOptions};
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
enum Input {
    Free {
        scale_exp: i8,
        raw: bool,
        pts: Vec<(i16, i16)>,
        raw_pts: Vec<(u64, u64)>,
        smoothing: Option<u16>,
        control_points: Option<u8>,
    },
    Radial {
        radii: Vec<u8>,
        amplitude: u8,
        scale_exp: i8,
        offset: (i16, i16),
        rotation: u16,
        finger: u8,
        limits: Option<(u8, u8)>,
        min_depth_exp: u8,
        run_algorithm1: bool,
    },
}

fuzz_target!(|inp: Input| {
    match inp {
        Input::Free {
            scale_exp,
            raw,
            pts,
            raw_pts,
            smoothing,
            control_points,
        } => {
            if pts.len() > 400 {
                return;
            }
            let scale = 10f64.powi(i32::from(scale_exp % 14));
            let mut p: Vec<[f64; 2]> = pts
                .iter()
                .map(|&(x, y)| [f64::from(x) * scale, f64::from(y) * scale])
                .collect();
            if raw {
                for &(a, b) in raw_pts.iter().take(8) {
                    p.push([f64::from_bits(a), f64::from_bits(b)]);
                }
            }
            let mut opts = FitOptions::default();
            if let Some(s) = smoothing {
                opts.smoothing = Some(f64::from(s) * scale / 100.0);
            }
            if let Some(c) = control_points {
                opts.control_points = Some(usize::from(c));
            }
            if let Ok(c) = Contour::from_points(&p, &opts) {
                let _ = plan_2d_with(&c, &Gripper::unlimited(), &PlanOptions::default());
            }
        }
        Input::Radial {
            radii,
            amplitude,
            scale_exp,
            offset,
            rotation,
            finger,
            limits,
            min_depth_exp,
            run_algorithm1,
        } => {
            let n = radii.len();
            if !(8..=600).contains(&n) {
                return;
            }
            let scale = 10f64.powi(i32::from(scale_exp % 13));
            let amp = f64::from(amplitude) / 255.0 * 0.9;
            let rot = f64::from(rotation) / 65536.0 * std::f64::consts::TAU;
            let p: Vec<[f64; 2]> = radii
                .iter()
                .enumerate()
                .map(|(k, &r)| {
                    let t = k as f64 / n as f64 * std::f64::consts::TAU + rot;
                    let rr = scale * (1.0 - amp * f64::from(r) / 255.0);
                    [
                        rr * t.cos() + f64::from(offset.0) * scale,
                        rr * t.sin() + f64::from(offset.1) * scale,
                    ]
                })
                .collect();
            let Ok(c) = Contour::from_points(&p, &FitOptions::default()) else {
                return;
            };
            let fr = scale * f64::from(finger) / 255.0 * 0.5;
            let g = match limits {
                Some((lo, hi)) => Gripper::new(
                    scale * (0.05 + f64::from(hi.max(lo)) / 64.0),
                    scale * f64::from(hi.min(lo)) / 64.0,
                    fr,
                ),
                None => Gripper::new(1e9 * scale, 0.0, fr),
            };
            let Ok(g) = g else {
                return;
            };
            let o = PlanOptions {
                min_depth: 10f64.powi(-i32::from(min_depth_exp % 16)),
                ..PlanOptions::default()
            };
            let _ = plan_2d_with(&c, &g, &o);
            if run_algorithm1 {
                let _ = algorithm1(&c, &g, 1e-9);
            }
        }
    }
});
