//! A validated triangle mesh on parry's [`TriMesh`], with the edge topology the silhouette
//! needs.
//!
//! Construction drops degenerate triangles (two corners at one position, or three collinear
//! corners) and duplicate triangles (the same three positions, in any order), and reports how
//! many went; bad coordinates or indices are errors. Vertices at bit-identical positions are
//! treated as one vertex for adjacency (STL files repeat them), without changing the arrays
//! the caller gave.
//!
//! Construction is linear in the size of the mesh (hashing and counting sorts); the parry
//! mesh, whose bounding-volume tree costs more than everything else together, is built on
//! the first call that needs it ([`Mesh::trimesh`], [`Mesh::distance`]): the silhouette never
//! does.

use crate::error::{Error, Result};
use parry3d_f64::math::Point;
use parry3d_f64::shape::TriMesh;
use std::sync::OnceLock;

/// A hash of a position's bit pattern for the vertex table: multiply-rotate rounds and a
/// final avalanche (MurmurHash3's), so that the table's low bits depend on every input bit.
/// (The standard SipHash is several times slower and its protection against chosen
/// collisions is not needed for a one-off table.)
#[inline]
fn hash_key(k: [u64; 3]) -> u64 {
    let mut h = 0u64;
    for c in k {
        h = (h.rotate_left(5) ^ c).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
    h ^= h >> 33;
    h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
    h ^= h >> 33;
    h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
    h ^ (h >> 33)
}

/// What [`Mesh::new`] found and dropped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MeshReport {
    /// Triangles given.
    pub input_faces: usize,
    /// Triangles dropped as degenerate: two corners at the same position or collinear corners.
    pub degenerate_faces: usize,
    /// Triangles dropped because an earlier triangle has the same three corner positions.
    pub duplicate_faces: usize,
    /// Vertices at the same position as an earlier vertex (merged for adjacency only).
    pub merged_vertices: usize,
    /// Edges with one adjacent triangle (zero for a closed mesh).
    pub boundary_edges: usize,
    /// Edges with more than two adjacent triangles.
    pub non_manifold_edges: usize,
}

impl MeshReport {
    /// Whether every edge has exactly two adjacent triangles.
    pub fn is_closed_manifold(&self) -> bool {
        self.boundary_edges == 0 && self.non_manifold_edges == 0
    }
}

/// Undirected edges between merged vertices and their triangles: edges of two triangles as
/// one flat list, the others (boundary, non-manifold) with compressed rows of triangles.
#[derive(Debug, Clone, Default)]
pub(crate) struct EdgeTopology {
    /// Edge end points as merged vertex ids, `a < b`, sorted.
    pub(crate) ends: Vec<[u32; 2]>,
    /// The edges with exactly two triangles, `[edge, first, second]`, each triangle as
    /// `face << 1 | forward` (`forward` when the triangle runs from `a` to `b`), contiguous
    /// for the per-view candidate test. On a closed mesh these are all the edges.
    pub(crate) pairs: Vec<[u32; 3]>,
    /// The other edges (one triangle, or more than two): `others[k]`'s triangles, encoded as
    /// in `pairs`, are `other_faces[other_offsets[k]..other_offsets[k + 1]]`.
    pub(crate) others: Vec<u32>,
    pub(crate) other_offsets: Vec<u32>,
    pub(crate) other_faces: Vec<u32>,
}

/// A triangle mesh: vertices `(V, 3)`, triangles `(F, 3)` of vertex indices.
#[derive(Clone)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "MeshParts", into = "MeshParts")
)]
pub struct Mesh {
    vertices: Vec<[f64; 3]>,
    faces: Vec<[u32; 3]>,
    topology: EdgeTopology,
    report: MeshReport,
    /// per vertex (merged id): which set of triangles joined by shared corners it belongs to
    /// (`u32::MAX` for a vertex of no kept triangle), ids `0..components`
    vertex_component: Vec<u32>,
    components: u32,
    /// per vertex: the first vertex at its position (the id used for adjacency)
    merged: Vec<u32>,
    /// parry's mesh, built when first needed
    trimesh: OnceLock<TriMesh>,
    size: f64,
}

/// A saved mesh's `serde` layout: the vertices, the kept triangles and the counts of
/// triangles construction was given and dropped; read back through [`Mesh::from_parts`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct MeshParts {
    vertices: Vec<[f64; 3]>,
    faces: Vec<[u32; 3]>,
    input_faces: usize,
    degenerate_faces: usize,
    duplicate_faces: usize,
}

#[cfg(feature = "serde")]
impl From<Mesh> for MeshParts {
    fn from(m: Mesh) -> Self {
        Self {
            input_faces: m.report.input_faces,
            degenerate_faces: m.report.degenerate_faces,
            duplicate_faces: m.report.duplicate_faces,
            vertices: m.vertices,
            faces: m.faces,
        }
    }
}

#[cfg(feature = "serde")]
impl TryFrom<MeshParts> for Mesh {
    type Error = Error;
    fn try_from(p: MeshParts) -> Result<Self> {
        Mesh::from_parts(
            p.vertices,
            p.faces,
            p.input_faces,
            p.degenerate_faces,
            p.duplicate_faces,
        )
    }
}

impl std::fmt::Debug for Mesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mesh")
            .field("vertices", &self.vertices.len())
            .field("faces", &self.faces.len())
            .field("report", &self.report)
            .finish()
    }
}

/// Meshes are equal when their arrays and reports are (the parry structures follow from them).
impl PartialEq for Mesh {
    fn eq(&self, other: &Self) -> bool {
        self.vertices == other.vertices && self.faces == other.faces && self.report == other.report
    }
}

/// Bit pattern of a position, with -0.0 read as 0.0.
fn key(p: &[f64; 3]) -> [u64; 3] {
    p.map(|c| (c + 0.0).to_bits())
}

impl Mesh {
    /// A validated mesh.
    ///
    /// # Errors
    /// [`Error::Mesh`] for no vertices, no triangles, or no triangle left after dropping the
    /// degenerate and duplicate ones; [`Error::NonFinite`] for a NaN or infinite coordinate;
    /// [`Error::FaceIndex`] for an index that is not a vertex.
    pub fn new(vertices: Vec<[f64; 3]>, faces: Vec<[u32; 3]>) -> Result<Self> {
        if vertices.is_empty() {
            return Err(Error::Mesh {
                reason: "no vertices".into(),
            });
        }
        if faces.is_empty() {
            return Err(Error::Mesh {
                reason: "no triangles".into(),
            });
        }
        if let Some(i) = vertices
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(Error::non_finite("vertices", i));
        }
        let nv = vertices.len();
        for (f, tri) in faces.iter().enumerate() {
            if let Some(&i) = tri.iter().find(|&&i| i as usize >= nv) {
                return Err(Error::FaceIndex {
                    face: f,
                    index: i as i64,
                    vertices: nv,
                });
            }
        }
        // merge bit-identical positions
        let (merged, merged_vertices) = merge_positions(&vertices);
        // drop degenerate and duplicate triangles; duplicates are found by bucketing the
        // sorted corner triples by their first corner (a counting sort), keeping the first
        // of each in input order
        let input_faces = faces.len();
        let mut degenerate = 0;
        let mut bad = vec![false; faces.len()];
        let sorted = |tri: &[u32; 3]| {
            let mut s = tri.map(|i| merged[i as usize]);
            s.sort_unstable();
            s
        };
        let mut start = vec![0u32; nv + 1];
        for (f, tri) in faces.iter().enumerate() {
            let s = sorted(tri);
            if s[0] == s[1] || s[1] == s[2] || collinear(&vertices, tri) {
                degenerate += 1;
                bad[f] = true;
            } else {
                start[s[0] as usize + 1] += 1;
            }
        }
        for v in 0..nv {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut bucket: Vec<(u32, u32, u32)> = vec![(0, 0, 0); start[nv] as usize];
        for (f, tri) in faces.iter().enumerate() {
            if !bad[f] {
                let s = sorted(tri);
                bucket[fill[s[0] as usize] as usize] = (s[1], s[2], f as u32);
                fill[s[0] as usize] += 1;
            }
        }
        let mut duplicate = 0;
        for v in 0..nv {
            let b = &mut bucket[start[v] as usize..start[v + 1] as usize];
            small_sort(b);
            for k in 1..b.len() {
                if (b[k].0, b[k].1) == (b[k - 1].0, b[k - 1].1) {
                    bad[b[k].2 as usize] = true;
                    duplicate += 1;
                }
            }
        }
        drop(bucket);
        let mut kept = faces;
        let mut f = 0;
        kept.retain(|_| {
            f += 1;
            !bad[f - 1]
        });
        if kept.is_empty() {
            return Err(Error::Mesh {
                reason: format!(
                    "no usable triangle ({degenerate} degenerate, {duplicate} duplicate)"
                ),
            });
        }
        let topology = edge_topology(&kept, &merged);
        let (vertex_component, components) = vertex_components(nv, &kept, &merged, |_| true);
        let (mut boundary, mut non_manifold) = (0, 0);
        for w in topology.other_offsets.windows(2) {
            if w[1] - w[0] == 1 {
                boundary += 1;
            } else {
                non_manifold += 1;
            }
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let size = 0.5 * (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt();
        Ok(Self {
            vertices,
            faces: kept,
            topology,
            report: MeshReport {
                input_faces,
                degenerate_faces: degenerate,
                duplicate_faces: duplicate,
                merged_vertices,
                boundary_edges: boundary,
                non_manifold_edges: non_manifold,
            },
            vertex_component,
            components,
            merged,
            trimesh: OnceLock::new(),
            size,
        })
    }

    /// A mesh from signed indices (as they come from numpy).
    ///
    /// # Errors
    /// As [`Mesh::new`]; a negative index or one beyond `u32` is an [`Error::FaceIndex`].
    pub fn from_signed(vertices: Vec<[f64; 3]>, faces: &[[i64; 3]]) -> Result<Self> {
        let nv = vertices.len();
        let mut out = Vec::with_capacity(faces.len());
        for (f, tri) in faces.iter().enumerate() {
            let mut t = [0u32; 3];
            for k in 0..3 {
                let i = tri[k];
                if i < 0 || i as u64 >= nv as u64 || i > u32::MAX as i64 {
                    return Err(Error::FaceIndex {
                        face: f,
                        index: i,
                        vertices: nv,
                    });
                }
                t[k] = i as u32;
            }
            out.push(t);
        }
        Self::new(vertices, out)
    }

    /// A mesh from what a saved one holds: its vertices, its kept triangles and the counts of
    /// triangles its construction was given and dropped ([`MeshReport`]); equal to the saved
    /// mesh.
    ///
    /// # Errors
    /// As [`Mesh::new`], and [`Error::Mesh`] when the triangles are not all kept (they are not
    /// a saved mesh's) or the counts do not add up.
    #[cfg_attr(not(any(feature = "python", feature = "serde")), allow(dead_code))] // restores saved objects
    pub(crate) fn from_parts(
        vertices: Vec<[f64; 3]>,
        faces: Vec<[u32; 3]>,
        input_faces: usize,
        degenerate_faces: usize,
        duplicate_faces: usize,
    ) -> Result<Self> {
        let kept = faces.len();
        let mut mesh = Self::new(vertices, faces)?;
        if mesh.faces.len() != kept {
            return Err(Error::Mesh {
                reason: format!(
                    "{} of the {kept} saved triangles are degenerate or repeated",
                    kept - mesh.faces.len()
                ),
            });
        }
        if kept
            .checked_add(degenerate_faces)
            .and_then(|n| n.checked_add(duplicate_faces))
            != Some(input_faces)
        {
            return Err(Error::Mesh {
                reason: format!(
                    "input_faces ({input_faces}) is not the {kept} kept triangles plus the \
                     {degenerate_faces} degenerate and {duplicate_faces} duplicate ones"
                ),
            });
        }
        mesh.report.input_faces = input_faces;
        mesh.report.degenerate_faces = degenerate_faces;
        mesh.report.duplicate_faces = duplicate_faces;
        Ok(mesh)
    }

    /// Vertex positions as given.
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// The triangles kept (degenerate and duplicate ones dropped), in input order.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// What construction found and dropped.
    pub fn report(&self) -> &MeshReport {
        &self.report
    }

    /// The parry mesh (for point and ray queries), built on the first call (its
    /// bounding-volume tree costs several times the rest of construction).
    pub fn trimesh(&self) -> &TriMesh {
        self.trimesh.get_or_init(|| {
            let points: Vec<Point<f64>> = self
                .vertices
                .iter()
                .map(|p| Point::new(p[0], p[1], p[2]))
                .collect();
            match TriMesh::new(points, self.faces.clone()) {
                Ok(t) => t,
                // parry refuses only an empty index list, and construction keeps at least one
                // triangle
                Err(e) => unreachable!("parry rejected a non-empty triangle list: {e:?}"),
            }
        })
    }

    /// Half the diagonal of the bounding box.
    pub fn size(&self) -> f64 {
        self.size
    }

    /// Distance from a point to the mesh surface (parry's point query).
    pub fn distance(&self, p: [f64; 3]) -> f64 {
        use parry3d_f64::query::PointQuery;
        self.trimesh()
            .distance_to_local_point(&Point::new(p[0], p[1], p[2]), false)
    }

    /// Signed volume enclosed (positive when the triangles are counter-clockwise seen from
    /// outside; meaningful for closed meshes only).
    pub fn signed_volume(&self) -> f64 {
        let o = self.vertices[self.faces[0][0] as usize];
        self.faces
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| {
                    let p = self.vertices[i as usize];
                    [p[0] - o[0], p[1] - o[1], p[2] - o[2]]
                });
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            })
            .sum::<f64>()
            / 6.0
    }

    pub(crate) fn topology(&self) -> &EdgeTopology {
        &self.topology
    }

    /// Per merged vertex id, its set of triangles joined by shared corners, and the number
    /// of such sets.
    pub(crate) fn vertex_components(&self) -> (&[u32], u32) {
        (&self.vertex_component, self.components)
    }

    /// As [`Mesh::vertex_components`], over the triangles `use_face` accepts.
    pub(crate) fn vertex_components_of(
        &self,
        use_face: impl FnMut(usize) -> bool,
    ) -> (Vec<u32>, u32) {
        vertex_components(self.vertices.len(), &self.faces, &self.merged, use_face)
    }
}

/// The sets of triangles joined by shared corners (merged vertex ids), over the triangles
/// `use_face` accepts: a compact set id per merged vertex (`u32::MAX` for a vertex of no such
/// triangle) and the number of sets. Union-find with path halving.
pub(crate) fn vertex_components(
    nv: usize,
    faces: &[[u32; 3]],
    merged: &[u32],
    mut use_face: impl FnMut(usize) -> bool,
) -> (Vec<u32>, u32) {
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    // union by size keeps the trees shallow
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    let mut size = vec![1u32; nv];
    let mut used = vec![false; nv];
    for (f, t) in faces.iter().enumerate() {
        if !use_face(f) {
            continue;
        }
        let m = t.map(|i| merged[i as usize]);
        for &v in &m {
            used[v as usize] = true;
        }
        for k in 1..3 {
            let (a, b) = (find(&mut parent, m[0]), find(&mut parent, m[k]));
            if a != b {
                let (big, small) = if size[a as usize] >= size[b as usize] {
                    (a, b)
                } else {
                    (b, a)
                };
                parent[small as usize] = big;
                size[big as usize] += size[small as usize];
            }
        }
    }
    let mut id = vec![u32::MAX; nv];
    let mut n = 0;
    for v in 0..nv as u32 {
        if !used[v as usize] {
            continue;
        }
        let r = find(&mut parent, v);
        if id[r as usize] == u32::MAX {
            id[r as usize] = n;
            n += 1;
        }
        id[v as usize] = id[r as usize];
    }
    (id, n)
}

/// For each vertex, the first vertex at the same position (bit-identical, -0.0 read as 0.0),
/// and how many vertices were merged into an earlier one.
///
/// An open-addressing table of vertex numbers (4 bytes a slot, positions compared in the
/// vertex array): a map keyed by the 24-byte positions holds six times the memory, and on
/// large meshes its cache misses made it the slowest step of construction.
fn merge_positions(vertices: &[[f64; 3]]) -> (Vec<u32>, usize) {
    let n = vertices.len();
    let slots = (2 * n).next_power_of_two().max(16);
    let mask = slots - 1;
    let mut table = vec![u32::MAX; slots];
    let mut merged = Vec::with_capacity(n);
    let mut dup = 0;
    for (i, p) in vertices.iter().enumerate() {
        let k = key(p);
        let mut slot = hash_key(k) as usize & mask;
        loop {
            let j = table[slot];
            if j == u32::MAX {
                table[slot] = i as u32;
                merged.push(i as u32);
                break;
            }
            if key(&vertices[j as usize]) == k {
                merged.push(j);
                dup += 1;
                break;
            }
            slot = (slot + 1) & mask;
        }
    }
    (merged, dup)
}

/// Sorts a slice that is usually a handful of entries long (a vertex's bucket): insertion
/// sort, which beats the general sort's set-up there; long slices go to the general sort.
fn small_sort<T: Ord + Copy>(v: &mut [T]) {
    if v.len() > 24 {
        v.sort_unstable();
        return;
    }
    for i in 1..v.len() {
        let x = v[i];
        let mut j = i;
        while j > 0 && v[j - 1] > x {
            v[j] = v[j - 1];
            j -= 1;
        }
        v[j] = x;
    }
}

/// Corners on one line: the cross product of two sides is below rounding of their lengths.
fn collinear(v: &[[f64; 3]], t: &[u32; 3]) -> bool {
    let [a, b, c] = t.map(|i| v[i as usize]);
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let x = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    let n2 = x.iter().map(|c| c * c).sum::<f64>();
    let l2 = u.iter().map(|c| c * c).sum::<f64>() * w.iter().map(|c| c * c).sum::<f64>();
    n2 <= 1e-24 * l2
}

fn edge_topology(faces: &[[u32; 3]], merged: &[u32]) -> EdgeTopology {
    // half edges (hi, face << 1 | forward) bucketed by their lower end (a counting sort:
    // linear, where sorting all of them was the slowest step of construction), each bucket
    // then sorted (a few entries) and read off in one pass: a closed mesh's edges all go to
    // `pairs`, with no per-edge list of triangles
    let nv = merged.len();
    let mut start = vec![0u32; nv + 1];
    for t in faces {
        let m = t.map(|i| merged[i as usize]);
        for k in 0..3 {
            start[m[k].min(m[(k + 1) % 3]) as usize + 1] += 1;
        }
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut by_lo: Vec<(u32, u32)> = vec![(0, 0); faces.len() * 3];
    for (f, t) in faces.iter().enumerate() {
        let m = t.map(|i| merged[i as usize]);
        for k in 0..3 {
            let (a, b) = (m[k], m[(k + 1) % 3]);
            let (lo, hi, fwd) = if a < b { (a, b, 1) } else { (b, a, 0) };
            by_lo[fill[lo as usize] as usize] = (hi, ((f as u32) << 1) | fwd);
            fill[lo as usize] += 1;
        }
    }
    drop(fill);
    let n = by_lo.len();
    let mut topo = EdgeTopology {
        ends: Vec::with_capacity(n / 2 + 1),
        pairs: Vec::with_capacity(n / 2),
        others: Vec::new(),
        other_offsets: vec![0],
        other_faces: Vec::new(),
    };
    for lo in 0..nv {
        let bucket = &mut by_lo[start[lo] as usize..start[lo + 1] as usize];
        small_sort(bucket);
        let mut i = 0;
        while i < bucket.len() {
            let hi = bucket[i].0;
            let mut j = i + 1;
            while j < bucket.len() && bucket[j].0 == hi {
                j += 1;
            }
            let e = topo.ends.len() as u32;
            topo.ends.push([lo as u32, hi]);
            if j - i == 2 {
                topo.pairs.push([e, bucket[i].1, bucket[i + 1].1]);
            } else {
                topo.others.push(e);
                topo.other_faces.extend(bucket[i..j].iter().map(|h| h.1));
                topo.other_offsets.push(topo.other_faces.len() as u32);
            }
            i = j;
        }
    }
    topo
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        (
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
    }

    #[test]
    fn tetrahedron_is_closed_and_has_positive_volume() {
        let (v, f) = tetra();
        let m = Mesh::new(v, f).unwrap();
        assert!(m.report().is_closed_manifold());
        assert_eq!(m.topology().ends.len(), 6);
        assert!((m.signed_volume() - 1.0 / 6.0).abs() < 1e-15);
        assert!(m.distance([0.2, 0.2, 0.0]) < 1e-15);
        assert!((m.distance([0.2, 0.2, -0.5]) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn drops_and_errors() {
        let (v, mut f) = tetra();
        f.push([0, 0, 1]); // repeated index
        f.push([1, 0, 2]); // duplicate of [0, 2, 1], other orientation
        let mut v2 = v.clone();
        v2.push([2.0, 0.0, 0.0]);
        f.push([0, 1, 4]); // collinear
        let m = Mesh::new(v2, f).unwrap();
        assert_eq!(m.report().degenerate_faces, 2);
        assert_eq!(m.report().duplicate_faces, 1);
        assert_eq!(m.faces().len(), 4);
        assert!(matches!(
            Mesh::new(v.clone(), vec![[0, 1, 9]]),
            Err(Error::FaceIndex {
                face: 0,
                index: 9,
                ..
            })
        ));
        assert!(matches!(
            Mesh::from_signed(v.clone(), &[[0, -1, 2]]),
            Err(Error::FaceIndex { index: -1, .. })
        ));
        let mut nan = v.clone();
        nan[2][1] = f64::NAN;
        assert!(matches!(
            Mesh::new(nan, vec![[0, 1, 2]]),
            Err(Error::NonFinite { index: 2, .. })
        ));
        assert!(matches!(Mesh::new(vec![], vec![]), Err(Error::Mesh { .. })));
        assert!(matches!(
            Mesh::new(v.clone(), vec![]),
            Err(Error::Mesh { .. })
        ));
        assert!(matches!(
            Mesh::new(v, vec![[0, 0, 1]]),
            Err(Error::Mesh { .. })
        ));
    }

    #[test]
    fn parry_mesh_is_built_when_first_needed() {
        let (v, f) = tetra();
        let m = Mesh::new(v, f).unwrap();
        assert!(m.trimesh.get().is_none());
        let c = m.clone();
        assert!((m.distance([0.2, 0.2, -0.5]) - 0.5).abs() < 1e-12);
        assert!(m.trimesh.get().is_some() && c.trimesh.get().is_none());
        assert_eq!(c.trimesh().num_triangles(), 4);
        // two tetrahedra apart are two components; a vertex of no triangle is in none
        let (mut v, mut f) = tetra();
        v.extend([
            [5.0, 0.0, 0.0],
            [6.0, 0.0, 0.0],
            [5.0, 1.0, 0.0],
            [5.0, 0.0, 1.0],
            [9.0; 3],
        ]);
        f.extend([[4, 6, 5], [4, 5, 7], [5, 6, 7], [4, 7, 6]]);
        let m = Mesh::new(v, f).unwrap();
        let (comp, n) = m.vertex_components();
        assert_eq!(n, 2);
        assert_eq!(comp[..4], [comp[0]; 4]);
        assert_eq!(comp[4..8], [comp[4]; 4]);
        assert_ne!(comp[0], comp[4]);
        assert_eq!(comp[8], u32::MAX);
    }

    #[test]
    fn unwelded_copies_share_edges() {
        // two triangles of a square with separate corner copies (as in STL)
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let m = Mesh::new(v, vec![[0, 1, 2], [3, 4, 5]]).unwrap();
        assert_eq!(m.report().merged_vertices, 2);
        assert_eq!(m.topology().ends.len(), 5);
        assert_eq!(m.report().boundary_edges, 4);
    }
}
