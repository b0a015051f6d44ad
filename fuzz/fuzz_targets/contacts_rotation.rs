//! contacts -> rotation_step and delta_gradient, on any 27 floats (points, normals,
//! directions), with horizontal normals and directions most of the time.
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::grasp3d::contacts::Vec3;
use graspar_rs::{delta_gradient, rotation_step, Contacts3D, RotationOptions};
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
    small: [i16; 27],
    raw: Option<[u64; 4]>,
    horizontal: bool,
    weight_length: Option<i16>,
}

fuzz_target!(|inp: Input| {
    let mut x: Vec<f64> = inp.small.iter().map(|&a| f64::from(a) / 64.0).collect();
    if let Some(raw) = inp.raw {
        for (k, &b) in raw.iter().enumerate() {
            x[(k * 7) % 27] = f64::from_bits(b);
        }
    }
    let v = |i: usize, zero_z: bool| Vec3::new(x[i], x[i + 1], if zero_z { 0.0 } else { x[i + 2] });
    let points = [v(0, false), v(3, false), v(6, false)];
    let h = inp.horizontal;
    let normals = [v(9, h), v(12, h), v(15, h)];
    let dirs = [v(18, h), v(21, h), v(24, h)];
    let Ok(c) = Contacts3D::new(points, normals, dirs) else {
        return;
    };
    let opts = RotationOptions {
        weight_length: inp.weight_length.map(|w| f64::from(w) / 16.0),
        ..RotationOptions::default()
    };
    let _ = rotation_step(&c, &opts);
    let _ = delta_gradient(&c);
});
