//! The three-finger parallel gripper's limits.

use crate::error::{Error, Result};

/// A three-finger parallel gripper: fingers on trails at 120°, all at distance δ from the
/// palm centre, with `closed_radius ≤ δ ≤ open_radius`, and cylindrical fingers of radius
/// `finger_radius`. δ is always the radius of the finger *axes*.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "GripperParts", into = "GripperParts")
)]
pub struct Gripper {
    open_radius: f64,
    closed_radius: f64,
    finger_radius: f64,
}

/// A saved gripper's `serde` layout, read back through [`Gripper::new`] (validated).
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct GripperParts {
    open_radius: f64,
    closed_radius: f64,
    finger_radius: f64,
}

#[cfg(feature = "serde")]
impl From<Gripper> for GripperParts {
    fn from(g: Gripper) -> Self {
        Self {
            open_radius: g.open_radius,
            closed_radius: g.closed_radius,
            finger_radius: g.finger_radius,
        }
    }
}

#[cfg(feature = "serde")]
impl TryFrom<GripperParts> for Gripper {
    type Error = Error;
    fn try_from(p: GripperParts) -> Result<Self> {
        Gripper::new(p.open_radius, p.closed_radius, p.finger_radius)
    }
}

impl Gripper {
    /// A gripper with opening radius `R_o`, closing radius `R_c` and finger radius `r_f`.
    ///
    /// # Errors
    /// [`Error::Parameter`] unless all are finite, `0 ≤ R_c < R_o` and `r_f ≥ 0`.
    pub fn new(open_radius: f64, closed_radius: f64, finger_radius: f64) -> Result<Self> {
        if !open_radius.is_finite() || open_radius <= 0.0 {
            return Err(Error::param(
                "open_radius",
                format!("must be finite and > 0, got {open_radius}"),
            ));
        }
        if !closed_radius.is_finite() || closed_radius < 0.0 {
            return Err(Error::param(
                "closed_radius",
                format!("must be finite and >= 0, got {closed_radius}"),
            ));
        }
        if closed_radius >= open_radius {
            return Err(Error::param(
                "closed_radius",
                format!("must be smaller than open_radius ({open_radius}), got {closed_radius}"),
            ));
        }
        if !finger_radius.is_finite() || finger_radius < 0.0 {
            return Err(Error::param(
                "finger_radius",
                format!("must be finite and >= 0, got {finger_radius}"),
            ));
        }
        Ok(Self {
            open_radius,
            closed_radius,
            finger_radius,
        })
    }

    /// A gripper without limits in practice (`R_c = 0`, `R_o` huge) and point fingers, for
    /// studying a contour's landscape.
    pub fn unlimited() -> Self {
        Self {
            open_radius: f64::MAX,
            closed_radius: 0.0,
            finger_radius: 0.0,
        }
    }

    /// Opening radius `R_o`.
    pub fn open_radius(&self) -> f64 {
        self.open_radius
    }

    /// Closing radius `R_c`.
    pub fn closed_radius(&self) -> f64 {
        self.closed_radius
    }

    /// Finger radius `r_f`.
    pub fn finger_radius(&self) -> f64 {
        self.finger_radius
    }

    /// Whether a finger-axis radius `delta` is reachable: `R_c ≤ δ ≤ R_o`.
    pub fn admits(&self, delta: f64) -> bool {
        delta >= self.closed_radius && delta <= self.open_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation() {
        assert!(Gripper::new(2.0, 1.0, 0.1).is_ok());
        assert!(Gripper::new(1.0, 1.0, 0.0).is_err());
        assert!(Gripper::new(1.0, -0.1, 0.0).is_err());
        assert!(Gripper::new(f64::NAN, 0.0, 0.0).is_err());
        assert!(Gripper::new(1.0, 0.0, -1.0).is_err());
        let g = Gripper::new(2.0, 1.0, 0.0).unwrap();
        assert!(g.admits(1.5) && !g.admits(0.5) && !g.admits(2.5));
    }
}
