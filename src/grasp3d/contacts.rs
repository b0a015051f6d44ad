//! Three rim contacts of a grasp in the gripper frame (design note §4, "Contacts").

use crate::error::{Error, Result};
pub use crate::geometry::Vec3;
use nalgebra::Vector2;

/// Three contacts in finger order F1, F2, F3, in the gripper frame (Z_g along the fingers,
/// toward the object): points on the object's rim, horizontal inward unit normals, and
/// horizontal unit directions from each finger toward the grasp centre.
#[derive(Debug, Clone, PartialEq)]
pub struct Contacts3D {
    points: [Vec3; 3],
    normals: [Vec3; 3],
    directions: [Vec3; 3],
    center: Vector2<f64>,
    delta: f64,
}

fn horizontal_unit(v: &Vec3, what: &str, i: usize) -> Result<Vec3> {
    let h = Vector2::new(v.x, v.y).norm();
    if h == 0.0 || !h.is_finite() {
        return Err(Error::Contacts {
            reason: format!("{what} {i} has no horizontal component"),
        });
    }
    if v.z.abs() > 1e-9 * h.max(v.norm()) {
        return Err(Error::Contacts {
            reason: format!("{what} {i} is not horizontal (z = {:e})", v.z),
        });
    }
    Ok(Vec3::new(v.x / h, v.y / h, 0.0))
}

impl Contacts3D {
    /// Validated contacts. Normals and directions are normalised; the grasp centre is the
    /// least-squares meeting point of the three direction lines (in the horizontal plane) and
    /// δ the mean horizontal distance of the points from it.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinity; [`Error::Contacts`] for a zero or
    /// non-horizontal normal or direction, coincident or collinear contacts, direction lines
    /// that do not meet, or a contact at the grasp centre.
    pub fn new(points: [Vec3; 3], normals: [Vec3; 3], directions: [Vec3; 3]) -> Result<Self> {
        for (what, arr) in [
            ("points", &points),
            ("normals", &normals),
            ("directions", &directions),
        ] {
            if let Some(i) = arr.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
                return Err(Error::non_finite(what, i));
            }
        }
        let mut n = [Vec3::zeros(); 3];
        let mut d = [Vec3::zeros(); 3];
        for i in 0..3 {
            n[i] = horizontal_unit(&normals[i], "normal", i)?;
            d[i] = horizontal_unit(&directions[i], "direction", i)?;
        }
        let p2: [Vector2<f64>; 3] = points.map(|p| Vector2::new(p.x, p.y));
        let scale = (p2[0] - p2[1])
            .norm()
            .max((p2[1] - p2[2]).norm())
            .max((p2[2] - p2[0]).norm());
        if scale == 0.0 {
            return Err(Error::Contacts {
                reason: "the contacts coincide".into(),
            });
        }
        for (i, j) in [(0, 1), (1, 2), (2, 0)] {
            if (p2[i] - p2[j]).norm() <= 1e-9 * scale {
                return Err(Error::Contacts {
                    reason: format!("contacts {i} and {j} coincide"),
                });
            }
        }
        let a = p2[1] - p2[0];
        let b = p2[2] - p2[0];
        if (a.x * b.y - a.y * b.x).abs() <= 1e-9 * scale * scale {
            return Err(Error::Contacts {
                reason: "the contacts are collinear in the gripper plane".into(),
            });
        }
        // least-squares meeting point of the lines p_i + t d_i: Σ (I − d dᵀ) c = Σ (I − d dᵀ) p
        let mut m = nalgebra::Matrix2::zeros();
        let mut r = Vector2::zeros();
        for i in 0..3 {
            let di = Vector2::new(d[i].x, d[i].y);
            let proj = nalgebra::Matrix2::identity() - di * di.transpose();
            m += proj;
            r += proj * p2[i];
        }
        let center = m.lu().solve(&r).ok_or_else(|| Error::Contacts {
            reason: "the direction lines are parallel and do not meet".into(),
        })?;
        let dist: [f64; 3] = [0, 1, 2].map(|i| (p2[i] - center).norm());
        for (i, &di) in dist.iter().enumerate() {
            if di <= 1e-9 * scale {
                return Err(Error::Contacts {
                    reason: format!("contact {i} is at the grasp centre"),
                });
            }
            // the direction must point from the contact toward the centre
            let to_c = (center - p2[i]) / di;
            if to_c.dot(&Vector2::new(d[i].x, d[i].y)) <= 0.0 {
                return Err(Error::Contacts {
                    reason: format!("direction {i} points away from the grasp centre"),
                });
            }
        }
        let delta = dist.iter().sum::<f64>() / 3.0;
        Ok(Self {
            points,
            normals: n,
            directions: d,
            center,
            delta,
        })
    }

    /// Contacts with a known grasp centre and finger-axis radius δ (from a 2D plan), which
    /// then replace the derived ones.
    ///
    /// # Errors
    /// As [`Contacts3D::new`], and [`Error::Contacts`] for a non-positive δ or a contact at
    /// the given centre.
    pub fn with_grasp(
        points: [Vec3; 3],
        normals: [Vec3; 3],
        directions: [Vec3; 3],
        center: Vector2<f64>,
        delta: f64,
    ) -> Result<Self> {
        let mut c = Self::new(points, normals, directions)?;
        if !(delta > 0.0 && delta.is_finite() && center.x.is_finite() && center.y.is_finite()) {
            return Err(Error::Contacts {
                reason: format!("grasp radius must be positive and finite, got {delta}"),
            });
        }
        let scale = c.delta.max(delta);
        for (i, p) in c.points.iter().enumerate() {
            if (Vector2::new(p.x, p.y) - center).norm() <= 1e-9 * scale {
                return Err(Error::Contacts {
                    reason: format!("contact {i} is at the grasp centre"),
                });
            }
        }
        c.center = center;
        c.delta = delta;
        Ok(c)
    }

    /// Contacts from what saved ones hold (points, unit normals and directions, centre, δ):
    /// validated as [`Contacts3D::with_grasp`], and the saved unit vectors kept as they are
    /// so that the contacts equal the saved ones bit for bit.
    ///
    /// # Errors
    /// As [`Contacts3D::with_grasp`], and [`Error::Contacts`] for a normal or direction that
    /// is not a horizontal unit vector.
    #[cfg_attr(not(feature = "python"), allow(dead_code))] // restores saved Python objects
    pub(crate) fn from_parts(
        points: [Vec3; 3],
        normals: [Vec3; 3],
        directions: [Vec3; 3],
        center: Vector2<f64>,
        delta: f64,
    ) -> Result<Self> {
        let mut c = Self::with_grasp(points, normals, directions, center, delta)?;
        for (what, saved, unit) in [
            ("normal", &normals, &c.normals),
            ("direction", &directions, &c.directions),
        ] {
            for i in 0..3 {
                if (saved[i] - unit[i]).norm() > 1e-12 {
                    return Err(Error::Contacts {
                        reason: format!("{what} {i} is not a horizontal unit vector"),
                    });
                }
            }
        }
        c.normals = normals;
        c.directions = directions;
        Ok(c)
    }

    /// Contact points on the rim.
    pub fn points(&self) -> &[Vec3; 3] {
        &self.points
    }

    /// Horizontal inward unit normals.
    pub fn normals(&self) -> &[Vec3; 3] {
        &self.normals
    }

    /// Horizontal unit directions toward the grasp centre.
    pub fn directions(&self) -> &[Vec3; 3] {
        &self.directions
    }

    /// Grasp centre in the gripper plane.
    pub fn center(&self) -> Vector2<f64> {
        self.center
    }

    /// Finger-axis radius δ of the grasp.
    pub fn delta(&self) -> f64 {
        self.delta
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(z: [f64; 3]) -> ([Vec3; 3], [Vec3; 3], [Vec3; 3]) {
        let ang = [
            std::f64::consts::PI,
            std::f64::consts::FRAC_PI_3,
            -std::f64::consts::FRAC_PI_3,
        ];
        let p = [0, 1, 2].map(|i| Vec3::new(ang[i].cos(), ang[i].sin(), z[i]));
        let n = [0, 1, 2].map(|i| Vec3::new(-ang[i].cos(), -ang[i].sin(), 0.0));
        (p, n, n)
    }

    #[test]
    fn valid_and_invalid() {
        let (p, n, d) = tri([0.1, 0.2, 0.3]);
        let c = Contacts3D::new(p, n, d).unwrap();
        assert!((c.delta() - 1.0).abs() < 1e-12);
        assert!(c.center().norm() < 1e-12);
        let mut bad = n;
        bad[1] = Vec3::zeros();
        assert!(Contacts3D::new(p, bad, d).is_err());
        let mut q = p;
        q[2] = q[1];
        assert!(Contacts3D::new(q, n, d).is_err());
        let mut nan = p;
        nan[0].x = f64::NAN;
        assert!(matches!(
            Contacts3D::new(nan, n, d),
            Err(Error::NonFinite { .. })
        ));
        let mut tilted = n;
        tilted[0].z = 0.5;
        assert!(Contacts3D::new(p, tilted, d).is_err());
        let out = d.map(|v| -v);
        assert!(Contacts3D::new(p, n, out).is_err());
    }
}
