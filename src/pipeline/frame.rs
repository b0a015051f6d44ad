//! Every object of a frame planned, each on its own.

use rayon::prelude::*;

use crate::error::Result;
use crate::grasp2d::{plan_2d_with, Plan2D, PlanOptions};
use crate::gripper::Gripper;
use crate::vision::Frame;

/// Plans every object of `frame` for `gripper`, in parallel, in the order of
/// [`Frame::objects`]. An object whose contour could not be fitted gets its fit error, one
/// whose plan fails gets that error; the others are planned regardless.
///
/// # Errors
/// Those of [`PlanOptions::validate`], before any object is planned.
pub fn plan_frame(
    frame: &Frame,
    gripper: &Gripper,
    options: &PlanOptions,
) -> Result<Vec<Result<Plan2D>>> {
    options.validate()?;
    Ok(frame
        .objects
        .par_iter()
        .map(|o| match &o.contour {
            Ok(c) => plan_2d_with(c, gripper, options),
            Err(e) => Err(e.clone()),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    #[test]
    fn bad_options_are_an_error_before_any_object_is_planned() {
        let frame = Frame {
            objects: Vec::new(),
            rejected: Vec::new(),
            levels: None,
            height: 4,
            width: 4,
        };
        let g = Gripper::new(60.0, 5.0, 2.0).unwrap();
        assert_eq!(
            plan_frame(&frame, &g, &PlanOptions::default()),
            Ok(Vec::new())
        );
        let bad = PlanOptions {
            min_depth: -1.0,
            ..PlanOptions::default()
        };
        let e = plan_frame(&frame, &g, &bad).unwrap_err();
        assert!(matches!(e, Error::Parameter { ref name, .. } if name == "min_depth"));
        assert!(e
            .to_string()
            .ends_with("min_depth: must be finite and >= 0, got -1"));
    }
}
