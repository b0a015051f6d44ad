//! Silhouette of lumpy (non-convex) meshes from 1k to 200k triangles, one view each, and
//! mesh construction (validation, edge topology, parry's BVH) for comparison.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspar_rs::mesh::shapes;
use graspar_rs::{silhouette, Mesh};
use nalgebra::{Rotation3, Unit, Vector3};
use std::hint::black_box;

/// Frequencies of the geodesic sphere: 20 f² triangles (980 to 200 000).
const FREQUENCIES: [usize; 6] = [7, 16, 32, 50, 64, 100];

fn lumpy(f: usize) -> Mesh {
    shapes::lumpy_sphere(1.0, f, 12, 0.5, 1).expect("valid parameters")
}

fn bench_silhouette(c: &mut Criterion) {
    let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -0.7, 0.5)), 0.9)
        .into_inner();
    let mut g = c.benchmark_group("silhouette");
    g.sample_size(30);
    for f in FREQUENCIES {
        let mesh = lumpy(f);
        let n = mesh.faces().len();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &mesh, |b, m| {
            b.iter(|| silhouette(black_box(m), black_box(&r)).expect("a silhouette"))
        });
    }
    g.finish();
    // jagged spheres (30 % radial noise per vertex): fold edges everywhere, crossing each
    // other; the cost grows with the number of crossings among candidate edges
    let mut g = c.benchmark_group("silhouette_jagged");
    g.sample_size(20);
    for f in [5, 7, 10, 16] {
        let mesh = shapes::noisy_sphere(1.0, f, 0.3, 1).expect("valid parameters");
        let n = mesh.faces().len();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &mesh, |b, m| {
            b.iter(|| silhouette(black_box(m), black_box(&r)).expect("a silhouette"))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("mesh_new");
    g.sample_size(10);
    for f in FREQUENCIES {
        let mesh = lumpy(f);
        let (v, t) = (mesh.vertices().to_vec(), mesh.faces().to_vec());
        g.throughput(Throughput::Elements(t.len() as u64));
        g.bench_with_input(
            BenchmarkId::from_parameter(t.len()),
            &(v, t),
            |b, (v, t)| b.iter(|| Mesh::new(v.clone(), t.clone()).expect("a mesh")),
        );
    }
    g.finish();
}

criterion_group!(benches, bench_silhouette);
criterion_main!(benches);
