//! The paper's Algorithm 1: a bisection over finger 1's contour parameter using the finger
//! direction FD (from the tangent-line closed form) and the translational-escape test TE.
//! Kept as written for reproduction and comparison; [`super::plan_2d`] is the planner.

use super::escape::translational_escape;
use super::inscribed::{wrap_half, Manifold, SeedFinder, X3};
use super::landscape::{Bowl, Frame};
use super::tangent_lines::min_triangle_on_lines;
use super::triangle::{theta_of, wrap_pi};
use super::Grasp2D;
use crate::contour::Contour;
use crate::error::{Error, Result};
use crate::gripper::Gripper;

/// Finger direction at the triangle with finger 1 at `x1`: +1 when finger 1 moves toward
/// increasing `x` as the grasp moves toward the tangent-line minimum θ*, −1 when it moves
/// toward decreasing `x`, together with the triangle. `None` when no triangle has finger 1
/// there. Among several triangles the first counter-clockwise (smallest `x3 − x1`) is taken,
/// as the paper assumes uniqueness.
fn finger_direction(m: &Manifold<'_>, finder: &mut SeedFinder, x1: f64) -> Option<(i8, X3)> {
    let sols = finder.solutions(m, x1);
    let x = *sols.first()?;
    let e = m.eval(&x);
    let t = Manifold::tangent(&e)?;
    let c = m.contour();
    let normals = x.map(|v| c.normal(v));
    let line = min_triangle_on_lines(&e.p, &normals).ok()?;
    let theta = theta_of(&e.p);
    let toward = wrap_pi(line.theta - theta);
    // dθ/ds along t: θ is the angle of c − P1
    let cen = (e.p[0] + e.p[1] + e.p[2]) / 3.0;
    let w = cen - e.p[0];
    let dp = [0, 1, 2].map(|i| e.d[i] * t[i]);
    let dw = (dp[0] + dp[1] + dp[2]) / 3.0 - dp[0];
    let dtheta = (w.x * dw.y - w.y * dw.x) / w.norm_squared();
    let s = toward * t[0] * dtheta;
    Some((if s >= 0.0 { 1 } else { -1 }, x))
}

/// The paper's Algorithm 1, as we read it: sample FD at 32 equally spaced parameters of
/// finger 1; for each change of FD from +1 to −1 (finger 1 pushed toward the same point from
/// both sides), bisect to width `eps`; the first bottom that passes TE (no translational
/// escape) is returned, else the last trap found, else `None` (FD never changes sign, e.g.
/// on a circle). A bracket whose ends hold different triangles (the first counter-clockwise
/// triangle jumps there, so FD flips without a bottom) is skipped. `basin`, `depth` and
/// `theta_range` of the result are NaN and its `quality` 0: the bisection does not know them.
///
/// # Errors
/// [`Error::Parameter`] for `eps` not in (0, 0.1); errors of the offset contour.
pub fn algorithm1(contour: &Contour, gripper: &Gripper, eps: f64) -> Result<Option<Grasp2D>> {
    if !(eps > 0.0 && eps < 0.1) {
        return Err(Error::param(
            "eps",
            format!("must be in (0, 0.1), got {eps}"),
        ));
    }
    let frame = Frame::new(contour, gripper)?;
    let work = frame.work.as_ref();
    let m = Manifold::new(work);
    let mut finder = SeedFinder::new(work, (4 * work.num_control_points()).max(128));
    let k = 32usize;
    let xs: Vec<f64> = (0..k).map(|i| i as f64 / k as f64).collect();
    let fd: Vec<Option<(i8, X3)>> = xs
        .iter()
        .map(|&x| finger_direction(&m, &mut finder, x))
        .collect();
    let mut trap: Option<Grasp2D> = None;
    let nan = (f64::NAN, f64::NAN);
    for i in 0..k {
        let j = (i + 1) % k;
        let (Some((fa, _)), Some((fb, _))) = (fd[i], fd[j]) else {
            continue;
        };
        if !(fa > 0 && fb < 0) {
            continue;
        }
        let (mut a, mut b) = (xs[i], xs[i] + 1.0 / k as f64);
        // the triangles at both ends of the bracket
        let (mut ta, mut tb) = (fd[i].map(|f| f.1), fd[j].map(|f| f.1));
        let cap = 200;
        let mut it = 0;
        while b - a > eps {
            it += 1;
            if it > cap {
                return Err(Error::iteration_limit("algorithm1 bisection", cap));
            }
            let mid = 0.5 * (a + b);
            match finger_direction(&m, &mut finder, mid) {
                Some((s, x)) => {
                    if s > 0 {
                        a = mid;
                        ta = Some(x);
                    } else {
                        b = mid;
                        tb = Some(x);
                    }
                }
                None => break,
            }
        }
        let (Some(xa), Some(xb)) = (ta, tb) else {
            continue;
        };
        // FD also flips where the first counter-clockwise triangle jumps to another part of
        // the manifold (the paper assumes one triangle per x): such a bracket holds no bottom
        let jump = (0..3)
            .map(|q| wrap_half(xa[q] - xb[q]).abs())
            .fold(0.0f64, f64::max);
        if jump > 1e-3 + 100.0 * (b - a) {
            continue;
        }
        let x = xa;
        let normals = x.map(|v| work.normal(v));
        let bowl = Bowl {
            x,
            basin: nan,
            range: nan,
            depth: f64::NAN,
        };
        let g = frame.grasp(&bowl, 0, gripper)?;
        if !translational_escape(&normals)? {
            return Ok(Some(g));
        }
        trap = Some(g);
    }
    Ok(trap)
}
