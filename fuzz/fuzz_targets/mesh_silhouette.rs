//! mesh -> silhouette -> contour. Vertices on a small integer lattice (so faces coincide,
//! degenerate and overlap often), indices that may be out of range, any rotation.
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::{silhouette, FitOptions, Mesh};
use libfuzzer_sys::fuzz_target;
use nalgebra::{Matrix3, Rotation3, Vector3};

#[derive(Arbitrary, Debug)]
struct Input {
    verts: Vec<(i8, i8, i8)>,
    faces: Vec<(u8, u8, u8)>,
    axis: (i8, i8, i8),
    angle: i16,
    raw_rotation: Option<[u64; 9]>,
}

fuzz_target!(|inp: Input| {
    if inp.verts.len() > 64 || inp.faces.len() > 128 {
        return;
    }
    let v: Vec<[f64; 3]> = inp
        .verts
        .iter()
        .map(|&(x, y, z)| [f64::from(x) / 8.0, f64::from(y) / 8.0, f64::from(z) / 8.0])
        .collect();
    let f: Vec<[u32; 3]> = inp
        .faces
        .iter()
        .map(|&(a, b, c)| [u32::from(a), u32::from(b), u32::from(c)])
        .collect();
    let Ok(mesh) = Mesh::new(v, f) else {
        return;
    };
    let r = match inp.raw_rotation {
        Some(bits) => Matrix3::from_iterator(bits.iter().map(|&b| f64::from_bits(b))),
        None => {
            let axis = Vector3::new(
                f64::from(inp.axis.0),
                f64::from(inp.axis.1),
                f64::from(inp.axis.2) + 0.5,
            );
            let angle = f64::from(inp.angle) / 1000.0;
            Rotation3::from_scaled_axis(axis.normalize() * angle).into_inner()
        }
    };
    if let Ok(s) = silhouette(&mesh, &r) {
        let _ = s.depth_at(&[[0.0, 0.0]]);
        let _ = s.contour(&FitOptions::default());
    }
});
