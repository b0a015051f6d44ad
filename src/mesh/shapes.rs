//! Procedural test objects, deterministic by seed: the paper's cone-like mineral, spheres and
//! ellipsoids, convex hulls of random points (crushed rock), and noisy, lumpy or spiky
//! spheres (non-convex). All are closed, with triangles counter-clockwise seen from outside.
//!
//! The random generator is a SplitMix64 written here, so that a seed gives the same object
//! on every platform and with every version of the random-number crates.

use super::trimesh::Mesh;
use crate::error::{Error, Result};
use parry3d_f64::math::Point;
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

/// SplitMix64: a small, fast generator with a fixed output sequence per seed.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }

    /// Uniform direction on the unit sphere.
    pub fn direction(&mut self) -> [f64; 3] {
        let z = 2.0 * self.uniform() - 1.0;
        let a = TAU * self.uniform();
        let s = (1.0 - z * z).sqrt();
        [s * a.cos(), s * a.sin(), z]
    }
}

fn positive(name: &str, v: f64) -> Result<()> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::param(
            name,
            format!("must be finite and > 0, got {v}"),
        ))
    }
}

fn frequency_ok(f: usize) -> Result<()> {
    if (1..=400).contains(&f) {
        Ok(())
    } else {
        Err(Error::param(
            "frequency",
            format!("must be between 1 and 400, got {f}"),
        ))
    }
}

/// Unit sphere: an icosahedron with each face cut into `frequency²` triangles, vertices
/// pushed onto the sphere; `20 · frequency²` triangles.
fn unit_geodesic(frequency: usize) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let ico: [[f64; 3]; 12] = [
        [-1.0, phi, 0.0],
        [1.0, phi, 0.0],
        [-1.0, -phi, 0.0],
        [1.0, -phi, 0.0],
        [0.0, -1.0, phi],
        [0.0, 1.0, phi],
        [0.0, -1.0, -phi],
        [0.0, 1.0, -phi],
        [phi, 0.0, -1.0],
        [phi, 0.0, 1.0],
        [-phi, 0.0, -1.0],
        [-phi, 0.0, 1.0],
    ];
    let tris: [[u32; 3]; 20] = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let f = frequency as u32;
    let mut ids: HashMap<[(u32, u32); 3], u32> = HashMap::new();
    let mut verts: Vec<[f64; 3]> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::with_capacity(20 * frequency * frequency);
    for t in &tris {
        // lattice point (i, j): weights (f - i - j, i, j) on corners (t0, t1, t2); the key
        // lists (corner, weight) sorted by corner, so points shared by faces get one id
        let mut vid = |i: u32, j: u32| -> u32 {
            let mut k = [(t[0], f - i - j), (t[1], i), (t[2], j)];
            for e in &mut k {
                if e.1 == 0 {
                    *e = (u32::MAX, 0);
                }
            }
            k.sort_unstable();
            *ids.entry(k).or_insert_with(|| {
                let mut p = [0.0; 3];
                for &(c, w) in &k {
                    if w > 0 {
                        for d in 0..3 {
                            p[d] += ico[c as usize][d] * w as f64;
                        }
                    }
                }
                let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
                verts.push([p[0] / n, p[1] / n, p[2] / n]);
                (verts.len() - 1) as u32
            })
        };
        for i in 0..f {
            for j in 0..f - i {
                let a = vid(i, j);
                let b = vid(i + 1, j);
                let c = vid(i, j + 1);
                faces.push([a, b, c]);
                if i + j + 1 < f {
                    let d = vid(i + 1, j + 1);
                    faces.push([b, d, c]);
                }
            }
        }
    }
    (verts, faces)
}

/// Orients all triangles outward (by the sign of the enclosed volume).
fn outward(mesh: Mesh) -> Result<Mesh> {
    if mesh.signed_volume() >= 0.0 {
        return Ok(mesh);
    }
    let faces = mesh.faces().iter().map(|t| [t[0], t[2], t[1]]).collect();
    Mesh::new(mesh.vertices().to_vec(), faces)
}

/// A sphere of `radius` centred at the origin (geodesic, `20 · frequency²` triangles, all
/// vertices on the sphere).
///
/// # Errors
/// [`Error::Parameter`] for a non-positive radius or `frequency` outside `1..=400`.
pub fn icosphere(radius: f64, frequency: usize) -> Result<Mesh> {
    ellipsoid(radius, radius, radius, frequency)
}

/// The ellipsoid `(x/a)² + (y/b)² + (z/c)² = 1` (a geodesic sphere scaled per axis, all
/// vertices on the surface).
///
/// # Errors
/// [`Error::Parameter`] for non-positive semi-axes or `frequency` outside `1..=400`.
pub fn ellipsoid(a: f64, b: f64, c: f64, frequency: usize) -> Result<Mesh> {
    positive("a", a)?;
    positive("b", b)?;
    positive("c", c)?;
    frequency_ok(frequency)?;
    let (v, f) = unit_geodesic(frequency);
    let v = v.iter().map(|p| [a * p[0], b * p[1], c * p[2]]).collect();
    Mesh::new(v, f)
}

/// A jagged sphere: every vertex of a geodesic sphere moved radially by an independent
/// uniform factor in `[1 − noise, 1 + noise]`. Non-convex for any `noise > 0`.
///
/// # Errors
/// [`Error::Parameter`] for a non-positive radius, `noise` outside `[0, 0.9]` or `frequency`
/// outside `1..=400`.
pub fn noisy_sphere(radius: f64, frequency: usize, noise: f64, seed: u64) -> Result<Mesh> {
    positive("radius", radius)?;
    frequency_ok(frequency)?;
    if !(0.0..=0.9).contains(&noise) {
        return Err(Error::param(
            "noise",
            format!("must be in [0, 0.9], got {noise}"),
        ));
    }
    let mut rng = Rng::new(seed);
    let (v, f) = unit_geodesic(frequency);
    let v = v
        .iter()
        .map(|p| {
            let r = radius * (1.0 + noise * (2.0 * rng.uniform() - 1.0));
            p.map(|c| c * r)
        })
        .collect();
    Mesh::new(v, f)
}

/// A spiky sphere: a geodesic sphere with each vertex, with probability `spikes`, pushed out
/// radially to `radius · (1 + length · u)`, `u` uniform in `[0.5, 1]`. Each such vertex is
/// the tip of a thin needle; seen from the side, needles are long fold edges crossing many
/// others.
///
/// # Errors
/// [`Error::Parameter`] for a non-positive radius, `spikes` outside `[0, 1]`, `length`
/// outside `(0, 10]` or `frequency` outside `1..=400`.
pub fn spiky_sphere(
    radius: f64,
    frequency: usize,
    spikes: f64,
    length: f64,
    seed: u64,
) -> Result<Mesh> {
    positive("radius", radius)?;
    frequency_ok(frequency)?;
    if !(0.0..=1.0).contains(&spikes) {
        return Err(Error::param(
            "spikes",
            format!("must be in [0, 1], got {spikes}"),
        ));
    }
    if !(length > 0.0 && length <= 10.0) {
        return Err(Error::param(
            "length",
            format!("must be in (0, 10], got {length}"),
        ));
    }
    let mut rng = Rng::new(seed);
    let (v, f) = unit_geodesic(frequency);
    let v = v
        .iter()
        .map(|p| {
            let spike = rng.uniform() < spikes;
            let u = 0.5 + 0.5 * rng.uniform();
            let r = if spike {
                radius * (1.0 + length * u)
            } else {
                radius
            };
            p.map(|c| c * r)
        })
        .collect();
    Mesh::new(v, f)
}

/// The most lumps [`lumpy_sphere`] takes (each costs a pass over the vertices).
pub const MAX_LUMPS: usize = 10_000;

/// A lumpy sphere: radius `radius · (1 + Σ a_k exp(−|u − c_k|² / 2σ_k²))` over directions
/// `u`, with `lumps` bumps and dents at random centres `c_k`, widths `σ_k ∈ [0.25, 0.6]` and
/// heights `a_k` uniform in `[−amplitude, amplitude]` (the radius is kept above 0.2 ·
/// radius). Non-convex for large enough amplitudes.
///
/// # Errors
/// [`Error::Parameter`] for a non-positive radius, a negative or non-finite amplitude,
/// `frequency` outside `1..=400`, or more than [`MAX_LUMPS`] lumps.
pub fn lumpy_sphere(
    radius: f64,
    frequency: usize,
    lumps: usize,
    amplitude: f64,
    seed: u64,
) -> Result<Mesh> {
    positive("radius", radius)?;
    frequency_ok(frequency)?;
    if lumps > MAX_LUMPS {
        return Err(Error::param(
            "lumps",
            format!("at most {MAX_LUMPS}, got {lumps}"),
        ));
    }
    if !(amplitude >= 0.0 && amplitude.is_finite()) {
        return Err(Error::param(
            "amplitude",
            format!("must be finite and >= 0, got {amplitude}"),
        ));
    }
    let mut rng = Rng::new(seed);
    let bumps: Vec<([f64; 3], f64, f64)> = (0..lumps)
        .map(|_| {
            let c = rng.direction();
            let s = 0.25 + 0.35 * rng.uniform();
            let a = amplitude * (2.0 * rng.uniform() - 1.0);
            (c, s, a)
        })
        .collect();
    let (v, f) = unit_geodesic(frequency);
    let v = v
        .iter()
        .map(|p| {
            let mut r = 1.0;
            for (c, s, a) in &bumps {
                let d2 = (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2);
                r += a * (-d2 / (2.0 * s * s)).exp();
            }
            let r = radius * r.max(0.2);
            p.map(|c| c * r)
        })
        .collect();
    Mesh::new(v, f)
}

/// A crushed-rock-like convex polyhedron: the convex hull (parry) of `points` random points
/// in a shell `0.75 ≤ ρ ≤ 1` of an ellipsoid with semi-axes `radius · (1, b, c)`, `b ∈ [0.6,
/// 1]`, `c ∈ [0.35, 0.7]` drawn from the seed.
///
/// # Errors
/// [`Error::Parameter`] for a non-positive radius or fewer than 4 points;
/// [`Error::Numerical`] if the hull cannot be built.
pub fn rock(radius: f64, points: usize, seed: u64) -> Result<Mesh> {
    positive("radius", radius)?;
    if !(4..=1_000_000).contains(&points) {
        return Err(Error::param(
            "points",
            format!("must be between 4 and 1000000, got {points}"),
        ));
    }
    let mut rng = Rng::new(seed);
    let b = 0.6 + 0.4 * rng.uniform();
    let c = 0.35 + 0.35 * rng.uniform();
    let pts: Vec<Point<f64>> = (0..points)
        .map(|_| {
            let d = rng.direction();
            let r = radius * (0.75 + 0.25 * rng.uniform());
            Point::new(r * d[0], r * b * d[1], r * c * d[2])
        })
        .collect();
    let (hv, hf) = parry3d_f64::transformation::try_convex_hull(&pts)
        .map_err(|e| Error::numerical("rock", format!("convex hull failed: {e:?}")))?;
    let v = hv.iter().map(|p| [p.x, p.y, p.z]).collect();
    outward(Mesh::new(v, hf)?)
}

/// The paper's cone-like mineral: a cone of base `radius` and `height` standing on the
/// plane z = 0 along +z, with its tip rounded by a sphere of `tip_radius` tangent to the
/// side. `segments` around the axis; the base, the side and the tip get rings in proportion.
///
/// # Errors
/// [`Error::Parameter`] for non-positive sizes, `segments` outside `3..=4096`, or a tip
/// sphere that does not fit in the cone.
pub fn mineral_cone(radius: f64, height: f64, tip_radius: f64, segments: usize) -> Result<Mesh> {
    positive("radius", radius)?;
    positive("height", height)?;
    positive("tip_radius", tip_radius)?;
    if !(3..=4096).contains(&segments) {
        return Err(Error::param(
            "segments",
            format!("must be between 3 and 4096, got {segments}"),
        ));
    }
    let l = (radius * radius + height * height).sqrt();
    let zc = height - tip_radius * l / radius;
    let (tr, tz) = (tip_radius * height / l, zc + tip_radius * radius / l);
    if tr >= radius || tz <= 0.0 {
        return Err(Error::param(
            "tip_radius",
            format!("too large for a cone of radius {radius} and height {height}"),
        ));
    }
    // profile (ρ, z) from the base centre to the apex, both poles
    let n_base = (segments / 8).max(2);
    let n_side = (segments / 2).max(3);
    let n_tip = (segments / 4).max(3);
    let mut prof: Vec<(f64, f64)> = vec![(0.0, 0.0)];
    for k in 1..=n_base {
        prof.push((radius * k as f64 / n_base as f64, 0.0));
    }
    for k in 1..=n_side {
        let t = k as f64 / n_side as f64;
        prof.push((radius + t * (tr - radius), t * tz));
    }
    let beta = radius.atan2(height);
    for k in 1..=n_tip {
        let a = beta + (PI / 2.0 - beta) * k as f64 / n_tip as f64;
        let rho = if k == n_tip {
            0.0
        } else {
            tip_radius * a.cos()
        };
        prof.push((rho, zc + tip_radius * a.sin()));
    }
    // revolve
    let mut v: Vec<[f64; 3]> = vec![[0.0, 0.0, 0.0]];
    let last = prof.len() - 1;
    let ring = |k: usize, j: usize| -> u32 { (1 + (k - 1) * segments + j % segments) as u32 };
    for &(rho, z) in &prof[1..last] {
        for j in 0..segments {
            let a = TAU * j as f64 / segments as f64;
            v.push([rho * a.cos(), rho * a.sin(), z]);
        }
    }
    v.push([0.0, 0.0, prof[last].1]);
    let apex = (v.len() - 1) as u32;
    let mut f: Vec<[u32; 3]> = Vec::new();
    for j in 0..segments {
        f.push([0, ring(1, j + 1), ring(1, j)]);
        for k in 1..last - 1 {
            let (a, b, c, d) = (
                ring(k, j),
                ring(k, j + 1),
                ring(k + 1, j),
                ring(k + 1, j + 1),
            );
            f.push([a, b, d]);
            f.push([a, d, c]);
        }
        f.push([ring(last - 1, j), ring(last - 1, j + 1), apex]);
    }
    outward(Mesh::new(v, f)?)
}

/// A box with edge lengths `a × b × c` centred at the origin, 12 triangles.
///
/// # Errors
/// [`Error::Parameter`] for non-positive sizes.
pub fn cuboid(a: f64, b: f64, c: f64) -> Result<Mesh> {
    positive("a", a)?;
    positive("b", b)?;
    positive("c", c)?;
    let v: Vec<[f64; 3]> = (0..8)
        .map(|k| {
            [
                if k & 1 == 0 { -a / 2.0 } else { a / 2.0 },
                if k & 2 == 0 { -b / 2.0 } else { b / 2.0 },
                if k & 4 == 0 { -c / 2.0 } else { c / 2.0 },
            ]
        })
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let f: Vec<[u32; 3]> = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    outward(Mesh::new(v, f)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lumps_are_capped() {
        assert!(lumpy_sphere(1.0, 2, MAX_LUMPS, 0.1, 0).is_ok());
        let e = lumpy_sphere(1.0, 2, MAX_LUMPS + 1, 0.1, 0).unwrap_err();
        assert!(e.to_string().contains("at most 10000, got 10001"), "{e}");
    }

    #[test]
    fn closed_outward_and_counted() {
        for f in [1, 2, 5] {
            let m = icosphere(2.0, f).unwrap();
            assert_eq!(m.faces().len(), 20 * f * f);
            assert!(m.report().is_closed_manifold(), "{:?}", m.report());
            assert!(m.signed_volume() > 0.0);
            assert_eq!(m.vertices().len(), 10 * f * f + 2);
        }
        let m = icosphere(1.0, 40).unwrap();
        let v = m.signed_volume();
        assert!((v - 4.0 / 3.0 * PI).abs() < 0.01 * v);
        for m in [
            mineral_cone(1.0, 2.0, 0.2, 24).unwrap(),
            rock(1.0, 200, 3).unwrap(),
            noisy_sphere(1.0, 6, 0.2, 1).unwrap(),
            lumpy_sphere(1.0, 8, 6, 0.4, 2).unwrap(),
            spiky_sphere(1.0, 8, 0.1, 1.5, 3).unwrap(),
            cuboid(1.0, 2.0, 3.0).unwrap(),
        ] {
            assert!(m.report().is_closed_manifold(), "{:?}", m.report());
            assert!(m.signed_volume() > 0.0);
        }
        assert!((cuboid(1.0, 2.0, 3.0).unwrap().signed_volume() - 6.0).abs() < 1e-12);
    }

    #[test]
    fn deterministic_by_seed() {
        let a = rock(1.0, 100, 7).unwrap();
        let b = rock(1.0, 100, 7).unwrap();
        let c = rock(1.0, 100, 8).unwrap();
        assert_eq!(a.vertices(), b.vertices());
        assert_ne!(a.vertices(), c.vertices());
        assert!(mineral_cone(1.0, 1.0, 5.0, 16).is_err());
        assert!(icosphere(-1.0, 2).is_err());
        assert!(icosphere(1.0, 0).is_err());
        assert!(spiky_sphere(1.0, 4, 1.5, 1.0, 0).is_err());
        assert!(spiky_sphere(1.0, 4, 0.1, 0.0, 0).is_err());
        assert_eq!(
            spiky_sphere(1.0, 5, 0.1, 1.0, 4).unwrap().vertices(),
            spiky_sphere(1.0, 5, 0.1, 1.0, 4).unwrap().vertices()
        );
    }
}
