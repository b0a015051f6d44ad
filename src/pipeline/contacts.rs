//! Three 3D contacts from a 2D grasp planned on a silhouette (design note §4, "Contacts").

use crate::error::{Error, Result};
use crate::geometry::Vec3;
use crate::grasp2d::Grasp2D;
use crate::grasp3d::Contacts3D;
use crate::mesh::Silhouette;

/// Farthest a grasp contact may be from the silhouette's outline, relative to the outline's
/// size (radius of the circle of equal area): beyond it the grasp was not planned on this
/// silhouette's contour. The contour is a spline fit of the outline, so contacts are off the
/// outline by the fit error, far below this.
pub const MAX_CONTACT_OFFSET: f64 = 0.05;

/// Contacts of `grasp` on the object seen in `silhouette`, in finger order F1, F2, F3:
/// points `(x_i, y_i, z_i)` with `(x_i, y_i)` the 2D contact and `z_i` the rim depth at the
/// nearest outline point; horizontal inward normals (the contour's); horizontal unit
/// directions from each finger axis toward the grasp centre. The grasp's centre and δ are
/// kept.
///
/// # Errors
/// [`Error::Contacts`] if a contact is farther than [`MAX_CONTACT_OFFSET`] × size from the
/// outline, and as [`Contacts3D::with_grasp`].
pub fn contacts_3d(grasp: &Grasp2D, silhouette: &Silhouette) -> Result<Contacts3D> {
    let size = silhouette.size();
    let mut depths = [0.0; 3];
    for i in 0..3 {
        let rim = silhouette.rim_point(grasp.contacts[i]);
        if rim.distance.is_nan() || rim.distance > MAX_CONTACT_OFFSET * size {
            return Err(Error::Contacts {
                reason: format!(
                    "contact {i} is {:.3e} from the silhouette's outline (size {size:.3e}): \
                     the grasp was not planned on this silhouette",
                    rim.distance
                ),
            });
        }
        depths[i] = rim.point.z;
    }
    contacts_at_depths(grasp, depths)
}

/// Contacts of `grasp` with the rim depths `z_i` of its three contacts (from a silhouette,
/// or a depth camera), in finger order F1, F2, F3: points `(x_i, y_i, z_i)`, horizontal
/// inward normals (the contour's) and horizontal unit directions from each finger axis
/// toward the grasp centre; the grasp's centre and δ are kept.
///
/// # Errors
/// As [`Contacts3D::with_grasp`] (a NaN or infinite depth is [`Error::NonFinite`]).
pub fn contacts_at_depths(grasp: &Grasp2D, depths: [f64; 3]) -> Result<Contacts3D> {
    let mut points = [Vec3::zeros(); 3];
    let mut normals = [Vec3::zeros(); 3];
    let mut directions = [Vec3::zeros(); 3];
    for i in 0..3 {
        let q = grasp.contacts[i];
        points[i] = Vec3::new(q.x, q.y, depths[i]);
        let n = grasp.normals[i];
        normals[i] = Vec3::new(n.x, n.y, 0.0);
        let d = grasp.center - grasp.fingers[i];
        directions[i] = Vec3::new(d.x, d.y, 0.0);
    }
    Contacts3D::with_grasp(points, normals, directions, grasp.center, grasp.delta)
}
