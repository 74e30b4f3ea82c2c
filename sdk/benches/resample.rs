//! Tricubic up-sampling of a 32^3 volume by 2 and by 4, with warm scratch.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use ndarray::Array3;
use pvhpose::resample::{upsample_into, OutputRange, Scratch};

/// Smooth, random-ish occupancy-like data in [0, 1]: a few overlapping soft blobs plus
/// a little deterministic noise.
fn smooth_volume(n: usize) -> Array3<f32> {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut rand = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 40) as f32) / (1u64 << 24) as f32
    };
    let blobs: Vec<[f32; 4]> = (0..6)
        .map(|_| {
            let c = n as f32;
            [rand() * c, rand() * c, rand() * c, 2.0 + rand() * c / 4.0]
        })
        .collect();
    Array3::from_shape_fn((n, n, n), |(k, j, i)| {
        let (x, y, z) = (i as f32, j as f32, k as f32);
        let v: f32 = blobs
            .iter()
            .map(|b| {
                let d2 = (x - b[0]).powi(2) + (y - b[1]).powi(2) + (z - b[2]).powi(2);
                (-d2 / (2.0 * b[3] * b[3])).exp()
            })
            .sum();
        v.min(1.0)
    })
    .mapv(|v| (v + 0.02 * rand()).min(1.0))
}

fn bench_upsample(c: &mut Criterion) {
    let n = 32;
    let input = smooth_volume(n);
    let mut group = c.benchmark_group("upsample_32");
    for factor in [2usize, 4] {
        let m = n * factor;
        let mut out = Array3::<f32>::zeros((m, m, m));
        let mut scratch = Scratch::new();
        // Warm the scratch once outside the timing loop.
        if let Err(e) = upsample_into(
            &input.view(),
            factor,
            OutputRange::Unclamped,
            &mut out.view_mut(),
            &mut scratch,
        ) {
            panic!("warm-up failed: {e}");
        }
        group.throughput(Throughput::Elements((m * m * m) as u64));
        group.bench_function(format!("x{factor}"), |b| {
            b.iter(|| {
                let r = upsample_into(
                    black_box(&input.view()),
                    factor,
                    OutputRange::Unclamped,
                    &mut out.view_mut(),
                    &mut scratch,
                );
                black_box(r.is_ok())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_upsample);
criterion_main!(benches);
