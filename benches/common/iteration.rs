//! One viewpoint iteration — silhouette of a mesh in a view, contour fit, `plan_2d`, the three
//! 3D contacts of the tracked grasp, one rotation step — shared by `benches/iteration.rs` and
//! the examples that profile it (`examples/iteration_profile.rs`, `examples/memory.rs`).

#![allow(dead_code)]

use graspar_rs::mesh::shapes;
use graspar_rs::{
    contacts_3d, plan_2d, silhouette, Contour, FitOptions, Gripper, Mesh, Plan2D, Result,
    RotationOptions, RotationSolver, RotationStep, Silhouette,
};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

/// The lumpy sphere of the silhouette bench: `20 f²` triangles (f = 32: 20 480).
pub fn lumpy_mesh(frequency: usize) -> Mesh {
    shapes::lumpy_sphere(1.0, frequency, 12, 0.5, 1).expect("valid parameters")
}

/// `count` views, deterministic: rotations by 0.9 rad about axes spread over the sphere, then
/// 9° steps about a fixed axis (as the viewpoint loop moves the camera).
pub fn views(count: usize) -> Vec<Matrix3<f64>> {
    let base = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -0.7, 0.5)), 0.9);
    let step = Rotation3::from_axis_angle(
        &Unit::new_normalize(Vector3::new(1.0, 0.4, 0.0)),
        9f64.to_radians(),
    );
    let mut r = base;
    (0..count)
        .map(|_| {
            let out = r.into_inner();
            r = step * r;
            out
        })
        .collect()
}

/// Everything one iteration produces, for inspection.
pub struct Outcome {
    pub silhouette: Silhouette,
    pub contour: Contour,
    pub plan: Plan2D,
    pub step: Option<RotationStep>,
}

/// One iteration: observe, fit, plan, take the best usable grasp (else the first bowl),
/// contacts from the rim, rotation step with a reused solver. `step` is `None` when the
/// plan has no bowl at all.
pub fn iterate(
    mesh: &Mesh,
    view: &Matrix3<f64>,
    gripper: &Gripper,
    solver: &mut RotationSolver,
    options: &RotationOptions,
) -> Result<Outcome> {
    let silhouette = silhouette(mesh, view)?;
    let contour = silhouette.contour(&FitOptions::default())?;
    let plan = plan_2d(&contour, gripper)?;
    let step = match plan.best().or(plan.grasps.first()) {
        Some(g) => {
            let contacts = contacts_3d(g, &silhouette)?;
            Some(solver.solve(&contacts, options)?)
        }
        None => None,
    };
    Ok(Outcome {
        silhouette,
        contour,
        plan,
        step,
    })
}
