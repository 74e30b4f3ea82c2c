//! PVH and subject-finding cost for 8 HD cameras (1920x1080, u8 mattes) on a ring,
//! with a person-sized blob in view: 32^3 (the network's input) and 128^3 (the
//! resolution of the x4 ground truth), plain and robust, and the coarse search.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Point3, Vector3};
use pvhpose::locate::{LocateOptions, Locator};
use pvhpose::pvh::{Combine, PvhBuilder, PvhOptions};
use pvhpose::{Camera, Distortion, Grid, Intrinsics, MatteView, Rig, UpAxis};

fn rig() -> Rig {
    let cams = (0..8)
        .map(|i| {
            let a = i as f64 / 8.0 * std::f64::consts::TAU;
            Camera::look_at(
                format!("c{i}"),
                1920,
                1080,
                Intrinsics::new(1400.0, 1400.0, 960.0, 540.0),
                Distortion::from_opencv([-0.28, 0.18, 0.0, 0.0, -0.05]),
                Point3::new(4.0 * a.cos(), 4.0 * a.sin(), 2.0),
                Point3::new(0.0, 0.0, 1.0),
                Vector3::z(),
            )
            .unwrap()
        })
        .collect();
    Rig::new(cams, UpAxis::Infer).unwrap()
}

/// A standing-person-sized silhouette: the projection of a vertical capsule (radius
/// 0.25 m, from 0.1 to 1.8 m) drawn as the union of discs.
fn mattes(rig: &Rig) -> Vec<Vec<u8>> {
    rig.cameras()
        .iter()
        .map(|c| {
            let mut m = vec![0u8; 1920 * 1080];
            for s in 0..40 {
                let z = 0.1 + 1.7 * s as f64 / 39.0;
                let p = Point3::new(0.0, 0.0, z);
                let Some(px) = c.project(&p) else { continue };
                let r = 1400.0 * 0.25 / (p - c.center()).norm();
                let (x0, x1) = (
                    (px.x - r).max(0.0) as usize,
                    (px.x + r).min(1919.0) as usize,
                );
                let (y0, y1) = (
                    (px.y - r).max(0.0) as usize,
                    (px.y + r).min(1079.0) as usize,
                );
                for y in y0..=y1 {
                    for x in x0..=x1 {
                        let d2 = (x as f64 - px.x).powi(2) + (y as f64 - px.y).powi(2);
                        if d2 <= r * r {
                            m[y * 1920 + x] = 255;
                        }
                    }
                }
            }
            m
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let rig = rig();
    let data = mattes(&rig);
    let views: Vec<MatteView> = data
        .iter()
        .map(|d| MatteView::u8(d, 1920, 1080, 1920).unwrap())
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    for (combine, tag) in [
        (Combine::Product, "product"),
        (Combine::Robust { tolerate: 1 }, "robust1"),
    ] {
        for threads in [1, 2] {
            let b = PvhBuilder::new(
                &rig,
                PvhOptions {
                    combine,
                    min_views: 2,
                    threads,
                },
            )
            .unwrap();
            for res in [32, 128] {
                let g = Grid::for_rig(&rig, Point3::new(0.0, 0.0, 1.0), 2.2, res).unwrap();
                let mut out = vec![0.0f32; g.len()];
                c.bench_function(&format!("pvh_{tag}_{res}^3_8xHD_{threads}t"), |bch| {
                    bch.iter(|| pool.install(|| b.build_into(&g, &views, &mut out).unwrap()))
                });
            }
        }
    }
    let b = PvhBuilder::new(&rig, PvhOptions::default()).unwrap();
    let mut loc = Locator::new(&rig, b, LocateOptions::default()).unwrap();
    let mut found = Vec::with_capacity(8);
    c.bench_function("locate_capture_volume_8xHD_2t", |bch| {
        bch.iter(|| pool.install(|| loc.find(&views, &mut found).unwrap()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
