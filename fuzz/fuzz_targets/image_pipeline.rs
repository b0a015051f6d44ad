//! The whole pipeline on fuzzed grey images and meshes: grey image -> plan_image, and mesh ->
//! silhouette -> contour -> plan_2d -> contacts_3d -> rotation_step / delta_gradient.
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::mesh::shapes;
use graspar_rs::{
    contacts_3d, delta_gradient, plan_2d, plan_image, rotation_step, silhouette, FitOptions,
    Gripper, ImageView, PlanOptions, RotationOptions, Segmentation, VisionOptions,
};
use libfuzzer_sys::fuzz_target;
use nalgebra::{Rotation3, Vector3};

#[derive(Arbitrary, Debug)]
enum Input {
    Grey {
        width: u8,
        pixels: Vec<u8>,
        threshold: Option<u8>,
        bright: Option<bool>,
        allow_border: bool,
    },
    Mesh {
        shape: u8,
        seed: u16,
        axis: (i8, i8, i8),
        angle: i16,
        finger: u8,
    },
}

fuzz_target!(|inp: Input| {
    match inp {
        Input::Grey {
            width,
            pixels,
            threshold,
            bright,
            allow_border,
        } => {
            let w = usize::from(width % 48) + 1;
            let h = pixels.len() / w;
            if h == 0 || h > 48 {
                return;
            }
            let data = &pixels[..h * w];
            let Ok(view) = ImageView::new(data, h, w) else {
                return;
            };
            let seg = Segmentation {
                threshold: threshold.map(f64::from),
                bright_object: bright,
            };
            let opts = VisionOptions {
                allow_border,
                min_area: 4,
                ..VisionOptions::default()
            };
            let _ = plan_image(&view, &seg, &opts, &Gripper::unlimited(), &PlanOptions::default());
        }
        Input::Mesh {
            shape,
            seed,
            axis,
            angle,
            finger,
        } => {
            let m = match shape % 4 {
                0 => shapes::rock(1.0, 8 + usize::from(seed % 64), u64::from(seed)),
                1 => shapes::noisy_sphere(1.0, 3, 0.3, u64::from(seed)),
                2 => shapes::lumpy_sphere(1.0, 6, 5, 0.5, u64::from(seed)),
                _ => shapes::mineral_cone(1.0, 2.0, 0.2, 24),
            };
            let Ok(m) = m else {
                return;
            };
            let ax = Vector3::new(f64::from(axis.0), f64::from(axis.1), f64::from(axis.2) + 0.5);
            let r = Rotation3::from_scaled_axis(ax.normalize() * (f64::from(angle) / 1000.0)).into_inner();
            let Ok(s) = silhouette(&m, &r) else {
                return;
            };
            let Ok(c) = s.contour(&FitOptions::default()) else {
                return;
            };
            let Ok(g) = Gripper::new(10.0, 0.0, f64::from(finger) / 255.0 * 0.3) else {
                return;
            };
            let Ok(plan) = plan_2d(&c, &g) else {
                return;
            };
            for grasp in plan.grasps.iter().take(3) {
                if let Ok(k) = contacts_3d(grasp, &s) {
                    let _ = rotation_step(&k, &RotationOptions::default());
                    let _ = delta_gradient(&k);
                }
            }
        }
    }
});
