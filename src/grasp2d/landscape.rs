//! The δ(θ) landscape on every branch: extrema, bowls, their classes and ranking.

use super::escape::translational_escape;
use super::inscribed::{
    relabel_x, trace_branches, wrap_half, Branch, Manifold, Node, TraceOptions, X3,
};
use super::tangent_lines::concurrency;
use super::triangle::{canonical_shift, theta_of, wrap_pi, THETA_PERIOD};
use super::{Grasp2D, GraspKind, Landscape, Plan2D, PlanOptions};
use crate::contour::Contour;
use crate::error::Result;
use crate::geometry::Vec2;
use crate::gripper::Gripper;
use std::borrow::Cow;

/// The planning frame: the contour normalised to size 1 about its centroid, and the contour
/// the finger axes move on (offset outward by the normalised finger radius).
pub(super) struct Frame<'a> {
    pub centre: Vec2,
    pub size: f64,
    /// The contour's area centroid, normalised.
    pub area_centroid: Vec2,
    pub norm: Contour,
    pub work: Cow<'a, Contour>,
    pub offset: bool,
}

impl Frame<'static> {
    pub(super) fn new(contour: &Contour, gripper: &Gripper) -> Result<Frame<'static>> {
        let centre = contour.centroid();
        let size = contour.size();
        let norm = contour.similar(centre, size)?;
        let r = gripper.finger_radius() / size;
        let (work, offset) = if r > 0.0 {
            (Cow::Owned(norm.offset_outward(r)?), true)
        } else {
            (Cow::Owned(norm.clone()), false)
        };
        Ok(Frame {
            centre,
            size,
            area_centroid: (contour.area_centroid() - centre) / size,
            norm,
            work,
            offset,
        })
    }
}

impl Frame<'_> {
    /// Builds the grasp for labelled point `bowl.x` of the work contour's manifold (any
    /// labelling: it is brought to θ ∈ [0, 2π/3) here).
    pub(super) fn grasp(&self, bowl: &Bowl, branch: usize, gripper: &Gripper) -> Result<Grasp2D> {
        let Bowl {
            x,
            basin,
            range,
            depth,
        } = *bowl;
        let w = self.work.as_ref();
        let p_raw = x.map(|v| w.point(v));
        let th_raw = theta_of(&p_raw);
        let (k, theta) = canonical_shift(th_raw);
        let xs = relabel_x(x, k);
        let fingers_n: [Vec2; 3] = xs.map(|v| w.point(v));
        let c = (fingers_n[0] + fingers_n[1] + fingers_n[2]) / 3.0;
        let delta_n = fingers_n.iter().map(|p| (p - c).norm()).sum::<f64>() / 3.0;
        let (params, contacts_n, normals) = if self.offset {
            let samples = 8 * self.norm.num_control_points();
            let prm = fingers_n.map(|q| self.norm.closest_param(q, samples));
            (
                prm,
                prm.map(|v| self.norm.point(v)),
                prm.map(|v| self.norm.normal(v)),
            )
        } else {
            let prm = xs.map(|v| v - v.floor());
            (prm, fingers_n, prm.map(|v| w.normal(v)))
        };
        let escape = translational_escape(&normals)?;
        let conc = concurrency(&contacts_n, &normals, c, delta_n);
        let to_user = |p: Vec2| self.centre + p * self.size;
        let delta = delta_n * self.size;
        let holds_centroid = triangle_contains(&contacts_n, self.area_centroid);
        let quality = if depth > 0.0 {
            (basin.1 - basin.0).min(THETA_PERIOD) / THETA_PERIOD * depth / (depth + 0.01 * delta_n)
        } else {
            0.0
        };
        Ok(Grasp2D {
            center: to_user(c),
            theta,
            delta,
            contacts: contacts_n.map(to_user),
            fingers: fingers_n.map(to_user),
            params,
            normals,
            kind: if escape {
                GraspKind::Trap
            } else {
                GraspKind::Feasible
            },
            escape,
            concurrency: conc,
            basin: (theta + basin.0, theta + basin.1),
            depth: depth * self.size,
            within_limits: gripper.admits(delta),
            branch,
            theta_range: (theta + range.0, theta + range.1),
            holds_centroid,
            quality,
        })
    }
}

/// Whether point `q` lies in the (closed) triangle `p`, in either orientation.
fn triangle_contains(p: &[Vec2; 3], q: Vec2) -> bool {
    let side = |a: Vec2, b: Vec2| (b - a).perp(&(q - a));
    let s = [side(p[0], p[1]), side(p[1], p[2]), side(p[2], p[0])];
    s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
}

/// One bowl of a branch: the bottom `x`, and as offsets from the bottom's θ its basin and
/// the range of equally good orientations; its depth (normalised units).
#[derive(Debug, Clone, Copy)]
pub(super) struct Bowl {
    pub x: X3,
    pub basin: (f64, f64),
    pub range: (f64, f64),
    pub depth: f64,
}

/// An extremum of δ along a branch, between nodes `seg` and `seg + 1`.
#[derive(Debug, Clone, Copy)]
struct Extremum {
    seg: usize,
    is_min: bool,
    value: f64,
    x: Option<X3>,
}

/// Cancels adjacent min–max pairs whose δ differ by less than `tol`, smallest first
/// (persistence simplification on the cyclic sequence of extrema).
fn prune(ext: &mut Vec<Extremum>, tol: f64, cyclic: bool) {
    while ext.len() >= 2 {
        let n = ext.len();
        let pairs = if cyclic { n } else { n - 1 };
        let mut best = (f64::INFINITY, 0usize);
        for i in 0..pairs {
            let d = (ext[i].value - ext[(i + 1) % n].value).abs();
            if d < best.0 {
                best = (d, i);
            }
        }
        if best.0 >= tol {
            break;
        }
        if n == 2 {
            ext.clear();
            break;
        }
        let i = best.1;
        let j = (i + 1) % n;
        let (a, b) = (i.max(j), i.min(j));
        ext.remove(a);
        ext.remove(b);
    }
}

/// Brent's method for a root of `f` in `[a, b]` with `f(a)` and `f(b)` of opposite signs.
fn brent(
    mut f: impl FnMut(f64) -> Option<f64>,
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    mut fb: f64,
    tol: f64,
) -> Option<f64> {
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa * fb > 0.0 {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..100 {
        if fb * fc > 0.0 {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
    }
    Some(b)
}

/// Refines the extremum of δ between two nodes: the root of dδ/ds along the branch,
/// parametrised by the coordinate that changes most between them.
fn refine(m: &Manifold<'_>, a: &Node, b: &Node) -> Option<(X3, f64)> {
    let j = (0..3)
        .max_by(|&p, &q| (b.x[p] - a.x[p]).abs().total_cmp(&(b.x[q] - a.x[q]).abs()))
        .unwrap_or(0);
    let span = b.x[j] - a.x[j];
    if span == 0.0 {
        return None;
    }
    let dir = span.signum();
    let point_at = |tau: f64| -> Option<(X3, f64)> {
        let f = (tau - a.x[j]) / span;
        let mut x = [0, 1, 2].map(|k| a.x[k] + f * (b.x[k] - a.x[k]));
        x[j] = tau;
        if !m.solve_fixed(&mut x, j) {
            return None;
        }
        let e = m.eval(&x);
        let mut t = Manifold::tangent(&e)?;
        if t[j] * dir < 0.0 {
            t = t.map(|v| -v);
        }
        Some((x, Manifold::delta_slope(&e, &t).1))
    };
    let root = brent(
        |tau| point_at(tau).map(|r| r.1),
        a.x[j],
        b.x[j],
        a.slope,
        b.slope,
        1e-15,
    )?;
    let (x, _) = point_at(root)?;
    let e = m.eval(&x);
    Some((x, Manifold::delta_slope(&e, &[0.0, 1.0, 0.0]).0))
}

fn extrema(nodes: &[Node]) -> Vec<Extremum> {
    let mut out = Vec::new();
    for k in 0..nodes.len().saturating_sub(1) {
        let (a, b) = (&nodes[k], &nodes[k + 1]);
        let (sa, sb) = (a.slope >= 0.0, b.slope >= 0.0);
        if sa != sb {
            let is_min = !sa;
            out.push(Extremum {
                seg: k,
                is_min,
                value: if is_min {
                    a.delta.min(b.delta)
                } else {
                    a.delta.max(b.delta)
                },
                x: None,
            });
        }
    }
    out
}

/// Offsets from the bottom's θ of the range of equally good orientations: from the bottom
/// (node segment `seg`, raw θ `th_b`, radius `d_b`) along the branch both ways until δ
/// exceeds `level`, the crossing interpolated between nodes. A range that goes round the
/// whole loop, or reaches a period, is the whole period.
fn equal_range(
    nodes: &[Node],
    cyclic: bool,
    seg: usize,
    th_b: f64,
    d_b: f64,
    level: f64,
) -> (f64, f64) {
    let n = nodes.len();
    let last = n - 1;
    let turn = if cyclic {
        nodes[last].theta - nodes[0].theta
    } else {
        0.0
    };
    // node at a virtual index (whole laps of a closed loop add its θ turn)
    let at = |v: isize| -> Option<(f64, f64)> {
        if cyclic {
            let k = v.rem_euclid(last as isize) as usize;
            let laps = v.div_euclid(last as isize) as f64;
            Some((nodes[k].theta + laps * turn, nodes[k].delta))
        } else if (0..n as isize).contains(&v) {
            Some((nodes[v as usize].theta, nodes[v as usize].delta))
        } else {
            None
        }
    };
    let half = 0.5 * THETA_PERIOD;
    let mut ends = [0.0f64; 2];
    for (side, step) in [(0usize, -1isize), (1, 1)] {
        let mut v = if step > 0 {
            seg as isize + 1
        } else {
            seg as isize
        };
        let (mut th_p, mut d_p) = (th_b, d_b);
        let mut end = None;
        for _ in 0..=last {
            let Some((th, d)) = at(v) else {
                end = Some(th_p);
                break;
            };
            if d > level {
                let f = if d > d_p {
                    (level - d_p) / (d - d_p)
                } else {
                    0.0
                };
                end = Some(th_p + f.clamp(0.0, 1.0) * (th - th_p));
                break;
            }
            (th_p, d_p) = (th, d);
            v += step;
        }
        match end {
            Some(th) => ends[side] = th - th_b,
            // all the way round: the orientation is free
            None => return (-half, half),
        }
    }
    let (lo, hi) = (ends[0].min(ends[1]), ends[0].max(ends[1]));
    if hi - lo >= THETA_PERIOD {
        (-half, half)
    } else {
        (lo.min(0.0), hi.max(0.0))
    }
}

/// Bowls of one branch. `tol` is the persistence below which bowls are merged, `flat` the δ
/// tolerance of the equally good orientations (both normalised). A closed branch whose δ
/// varies by less than `tol`, or by less than `flat`, is one flat grasp: every orientation
/// it reaches is as good (on a circle, every orientation); it is reported at its lowest
/// stationary triangle.
fn bowls(m: &Manifold<'_>, br: &Branch, tol: f64, flat: f64) -> Vec<Bowl> {
    let nodes = &br.nodes;
    let n = nodes.len();
    if n < 3 {
        return Vec::new();
    }
    let mut ext = extrema(nodes);
    let cyclic = br.closed;
    // Every extremum is refined before any is pruned: the coarse value of an extremum is
    // that of a node next to it, and the two extrema of a shallow bowl that falls between
    // three nodes share the middle node's value, so they would cancel however deep it is.
    for e in &mut ext {
        if let Some((x, v)) = refine(m, &nodes[e.seg], &nodes[e.seg + 1]) {
            // a refined extremum is never shallower than its coarse value
            e.value = if e.is_min {
                v.min(e.value)
            } else {
                v.max(e.value)
            };
            e.x = Some(x);
        }
    }
    let refined = ext.clone();
    prune(&mut ext, tol, cyclic);
    let ne = ext.len();
    let half = 0.5 * THETA_PERIOD;
    // A closed branch whose δ stays within the flatness tolerance is one flat grasp, however
    // many shallow bowls it holds: which of them is lowest is below what the outline can
    // tell (and on a symmetric outline a matter of rounding).
    let (lowest, highest) = nodes
        .iter()
        .map(|nd| nd.delta)
        .chain(refined.iter().map(|e| e.value))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let flat_branch = cyclic && highest - lowest < flat;
    if ne < 2 || flat_branch {
        if !cyclic {
            return Vec::new();
        }
        // the lowest refined minimum (a stationary triangle, so Proposition 1 holds), else
        // the lowest node (a circle, where every triangle is stationary)
        let lowest_min = refined
            .iter()
            .filter(|e| e.is_min)
            .filter_map(|e| e.x.map(|x| (x, e.value)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let lowest_node = nodes[..n - 1]
            .iter()
            .min_by(|a, b| a.delta.total_cmp(&b.delta))
            .map(|nd| (nd.x, nd.delta));
        let Some((x, _)) = lowest_min.or(lowest_node) else {
            return Vec::new();
        };
        // every orientation the branch reaches is as good: the whole period on a circle,
        // the few degrees a small island spans
        let p = x.map(|v| m.contour().point(v));
        let th = theta_of(&p);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for nd in nodes {
            lo = lo.min(nd.theta);
            hi = hi.max(nd.theta);
        }
        let span = if hi - lo >= THETA_PERIOD {
            (-half, half)
        } else {
            // offsets from the bottom's θ, taken next to the branch's θ range
            let mid = 0.5 * (lo + hi);
            let th_b = mid + wrap_pi(th - mid);
            ((lo - th_b).min(0.0), (hi - th_b).max(0.0))
        };
        return vec![Bowl {
            x,
            basin: span,
            range: span,
            depth: 0.0,
        }];
    }
    // θ along the loop, continued across the closing node (an open branch never wraps)
    let last = n - 1;
    let turn = if cyclic {
        nodes[last].theta - nodes[0].theta
    } else {
        0.0
    };
    let theta_at = |k: usize| -> f64 {
        let laps = k / last;
        nodes[k % last].theta + laps as f64 * turn
    };
    let mut out = Vec::new();
    for i in 0..ne {
        let e = ext[i];
        if !e.is_min {
            continue;
        }
        // on an open branch, a minimum next to an end has no barrier on that side
        if !cyclic && (i == 0 || i + 1 == ne) {
            continue;
        }
        let left = ext[(i + ne - 1) % ne];
        let right = ext[(i + 1) % ne];
        let x = match e.x {
            Some(x) => x,
            None => nodes[e.seg].x,
        };
        // raw θ of the bottom, unwrapped next to its segment's node
        let p = x.map(|v| m.contour().point(v));
        let th_b = nodes[e.seg].theta + wrap_pi(theta_of(&p) - nodes[e.seg].theta);
        // arc from the left maximum to the right maximum, in node indices (cyclic)
        let start = left.seg + 1;
        let mut end = right.seg;
        let mut bottom_k = e.seg;
        if end < start {
            end += last;
        }
        if bottom_k < start {
            bottom_k += last;
        }
        let mut lo = th_b;
        let mut hi = th_b;
        let base = theta_at(bottom_k) - nodes[e.seg].theta;
        for k in start..=end {
            let th = theta_at(k) - base;
            lo = lo.min(th);
            hi = hi.max(th);
        }
        // the basin reaches the refined maxima, beyond the last nodes inside it
        for (mx, k) in [(left, start.saturating_sub(1)), (right, end)] {
            if let Some(xm) = mx.x {
                let node_th = theta_at(k) - base;
                let pm = xm.map(|v| m.contour().point(v));
                let th = node_th + wrap_pi(theta_of(&pm) - node_th);
                lo = lo.min(th);
                hi = hi.max(th);
            }
        }
        let depth = left.value.min(right.value) - e.value;
        out.push(Bowl {
            x,
            basin: (lo - th_b, hi - th_b),
            range: equal_range(nodes, cyclic, e.seg, th_b, e.value, e.value + flat),
            depth: depth.max(0.0),
        });
    }
    out
}

/// Plans every bowl of the contour for the gripper, with default options.
///
/// # Errors
/// As [`plan_2d_with`].
pub fn plan_2d(contour: &Contour, gripper: &Gripper) -> Result<Plan2D> {
    plan_2d_with(contour, gripper, &PlanOptions::default())
}

/// Plans every bowl of the contour for the gripper: traces every branch of inscribed
/// equilateral triangles (on the contour offset outward by the finger radius), finds the
/// extrema of δ along each, refines every bottom to near machine precision, classifies it
/// by the translational-escape test and ranks the bottoms (see [`Plan2D::grasps`]).
///
/// # Errors
/// [`Error::Parameter`] for bad options ([`PlanOptions::validate`]); [`Error::IterationLimit`]
/// when tracing hits its step cap; [`Error::Numerical`] if the continuation stalls; fit errors
/// from the offset contour when the finger radius is positive.
///
/// [`Error::Parameter`]: crate::Error::Parameter
/// [`Error::IterationLimit`]: crate::Error::IterationLimit
/// [`Error::Numerical`]: crate::Error::Numerical
pub fn plan_2d_with(contour: &Contour, gripper: &Gripper, options: &PlanOptions) -> Result<Plan2D> {
    options.validate()?;
    let frame = Frame::new(contour, gripper)?;
    let delta_tolerance = (options.flat_tolerance * frame.size).max(2.0 * contour.fit_rms());
    let flat = delta_tolerance / frame.size;
    let work = frame.work.as_ref();
    let topts = TraceOptions {
        seed_planes: options.seed_planes,
        seed_samples: 0,
        turn_per_plane: options.turn_per_plane,
        max_steps: options.max_steps,
    };
    let branches = trace_branches(work, &topts)?;
    let m = Manifold::new(work);
    let mut grasps: Vec<Grasp2D> = Vec::new();
    let mut landscape = Landscape::default();
    for (b, br) in branches.iter().enumerate() {
        let upto = br.period.unwrap_or(br.nodes.len().saturating_sub(1)).max(1);
        for node in br.nodes.iter().take(upto) {
            landscape.theta.push(canonical_shift(node.theta).1);
            landscape.delta.push(node.delta * frame.size);
            landscape.branch.push(b);
        }
        for bowl in bowls(&m, br, options.min_depth, flat) {
            let g = frame.grasp(&bowl, b, gripper)?;
            // the same triangle under any labelling
            let dup = grasps.iter().position(|h| {
                (0..3).any(|k| {
                    (0..3).all(|i| wrap_half(h.params[i] - g.params[(i + k) % 3]).abs() < 1e-7)
                })
            });
            match dup {
                // copies of one bowl (a branch that maps to itself, traced in three thirds)
                // agree, unless a copy stepped over a narrow bump: that one is deeper and
                // wider than the truth, so the shallowest copy stands
                Some(i) => {
                    if g.depth < grasps[i].depth {
                        let h = &mut grasps[i];
                        let c = h.theta - g.theta;
                        h.depth = g.depth;
                        h.quality = g.quality;
                        h.basin = (g.basin.0 + c, g.basin.1 + c);
                        h.theta_range = (g.theta_range.0 + c, g.theta_range.1 + c);
                    }
                }
                None => grasps.push(g),
            }
        }
    }
    let class = |g: &Grasp2D| match (g.kind, g.within_limits) {
        (GraspKind::Feasible, true) => 0,
        (GraspKind::Feasible, false) => 1,
        (GraspKind::Trap, true) => 2,
        (GraspKind::Trap, false) => 3,
    };
    grasps.sort_by(|a, b| {
        class(a)
            .cmp(&class(b))
            .then(b.holds_centroid.cmp(&a.holds_centroid))
            .then(b.quality.total_cmp(&a.quality))
            .then(a.delta.total_cmp(&b.delta))
    });
    Ok(Plan2D {
        grasps,
        landscape,
        branches: branches.len(),
        delta_tolerance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_a_root() {
        let r = brent(|x| Some(x * x - 2.0), 0.0, 2.0, -2.0, 2.0, 1e-15).unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn prune_cancels_small_pairs() {
        let mk = |v: f64, is_min: bool| Extremum {
            seg: 0,
            is_min,
            value: v,
            x: None,
        };
        let mut e = vec![
            mk(1.0, true),
            mk(1.0000001, false),
            mk(0.9999999, true),
            mk(2.0, false),
        ];
        prune(&mut e, 1e-6, true);
        assert_eq!(e.len(), 2);
        assert!(e.iter().any(|x| x.is_min && x.value < 1.0));
    }
}
