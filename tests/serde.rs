//! With the `serde` feature, plan results go through JSON and back unchanged.
#![cfg(feature = "serde")]

use graspar_rs::{plan_2d, Contour, FitOptions, Gripper, Mesh, Plan2D};

#[test]
fn plan_round_trips_through_json_exactly() {
    let pts: Vec<[f64; 2]> = (0..120)
        .map(|k| {
            let t = k as f64 / 120.0 * std::f64::consts::TAU;
            [
                2.0 * t.cos() + 0.3 * (2.0 * t).cos(),
                1.4 * t.sin() + 0.1 * (3.0 * t).sin(),
            ]
        })
        .collect();
    let contour = Contour::from_points(&pts, &FitOptions::default()).unwrap();
    let plan = plan_2d(&contour, &Gripper::new(3.0, 0.5, 0.0).unwrap()).unwrap();
    assert!(!plan.grasps.is_empty());
    let text = serde_json::to_string(&plan).unwrap();
    let back: Plan2D = serde_json::from_str(&text).unwrap();
    assert_eq!(back, plan);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["grasps"][0]["kind"], "Feasible");
    assert_eq!(v["grasps"][0]["center"].as_array().unwrap().len(), 2);
}

#[test]
fn contours_grippers_and_meshes_round_trip_exactly_and_are_validated() {
    let pts: Vec<[f64; 2]> = (0..200)
        .map(|k| {
            let t = k as f64 / 200.0 * std::f64::consts::TAU;
            let r = 1.0 + 0.25 * (3.0 * t).cos() + 0.1 * (5.0 * t + 1.0).sin();
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    let contour = Contour::from_points(&pts, &FitOptions::default()).unwrap();
    let back: Contour = serde_json::from_str(&serde_json::to_string(&contour).unwrap()).unwrap();
    assert_eq!(back, contour);
    assert_eq!(back.length().to_bits(), contour.length().to_bits());
    let gripper = Gripper::new(3.0, 0.5, 0.25).unwrap();
    let back: Gripper = serde_json::from_str(&serde_json::to_string(&gripper).unwrap()).unwrap();
    assert_eq!(back, gripper);
    // a mesh that dropped a duplicate triangle keeps its report
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let f = vec![[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2], [2, 1, 0]];
    let mesh = Mesh::new(v, f).unwrap();
    assert_eq!(mesh.report().duplicate_faces, 1);
    let back: Mesh = serde_json::from_str(&serde_json::to_string(&mesh).unwrap()).unwrap();
    assert!(back == mesh);
    // bad layouts are errors, not panics: a reversed gripper, too few control points, a
    // mesh whose counts do not add up
    let bad_gripper = r#"{"open_radius":0.5,"closed_radius":3.0,"finger_radius":0.0}"#;
    assert!(serde_json::from_str::<Gripper>(bad_gripper)
        .unwrap_err()
        .to_string()
        .contains("closed_radius"));
    let bad_contour = r#"{"control_points":[[0,0],[1,0],[0,1]],"fit_rms":0,"smoothing":0}"#;
    assert!(serde_json::from_str::<Contour>(bad_contour)
        .unwrap_err()
        .to_string()
        .contains("8 control points"));
    let mut text = serde_json::to_string(&mesh).unwrap();
    text = text.replace("\"input_faces\":5", "\"input_faces\":7");
    assert!(serde_json::from_str::<Mesh>(&text)
        .unwrap_err()
        .to_string()
        .contains("input_faces"));
}
