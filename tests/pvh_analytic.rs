//! The PVH on analytic scenes: a sphere seen by a ring of distorted cameras, whose
//! visual hull is known in closed form (the intersection of the cameras' tangent cones).

use nalgebra::Point3;
use pvhpose::pvh::{Combine, PvhBuilder, PvhOptions};
use pvhpose::{Error, Grid, Matte, MatteView, Rig, Volume};
use pvhpose_tests::{angle_between, cone_half_angle, ring, sphere_matte};

const R: f64 = 0.43;

fn sphere_center() -> Point3<f64> {
    Point3::new(0.05, -0.03, 1.02)
}

fn scene() -> (Rig, Vec<Matte>) {
    let rig = ring(8, 4.0, 2.2, 960, 540, true);
    let mattes = rig
        .cameras()
        .iter()
        .map(|c| sphere_matte(c, &sphere_center(), R))
        .collect();
    (rig, mattes)
}

fn grid(rig: &Rig, res: usize) -> Grid {
    Grid::for_rig(rig, Point3::new(0.0, 0.0, 1.0), 1.2, res).unwrap()
}

fn build(rig: &Rig, mattes: &[MatteView<'_>], grid: &Grid, combine: Combine) -> Volume {
    let opts = PvhOptions {
        combine,
        ..PvhOptions::default()
    };
    PvhBuilder::new(rig, opts)
        .unwrap()
        .build(grid, mattes)
        .unwrap()
}

/// How many cameras' tangent cones a ball of radius `d` around `p` lies entirely
/// outside. One is enough to put the ball outside the visual hull; with `tolerate`
/// views dropped, `tolerate + 1` are needed.
fn cones_excluding_ball(rig: &Rig, p: &Point3<f64>, d: f64) -> usize {
    rig.cameras()
        .iter()
        .filter(|c| {
            let eye = c.center();
            let dist = (p - eye).norm();
            let ball = (d / dist).min(1.0).asin();
            angle_between(&eye, p, &sphere_center()) - ball
                > cone_half_angle(&eye, &sphere_center(), R)
        })
        .count()
}

/// Checks the hull against the analytic sphere and returns (voxels checked inside,
/// voxels checked outside). Inside: every voxel whose centre lies inside the sphere by
/// more than two pixel footprints (where the anti-aliased silhouette edge and bilinear
/// sampling are grey) has occupancy > 0.5. Outside: every voxel further than one voxel
/// diagonal from the hull is exactly 0.
fn check_sphere(rig: &Rig, v: &Volume, tolerate: usize) -> (usize, usize) {
    let g = v.grid;
    let n = g.res();
    let diag = g.voxel_size() * 3f64.sqrt();
    let (mut inside, mut outside, mut band) = (0, 0, 0);
    let f = rig.cameras()[0].intrinsics().fx;
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let p = g.voxel_center(i, j, k);
                let occ = v.data[[k, j, i]];
                let r = (p - sphere_center()).norm();
                let footprint = rig
                    .cameras()
                    .iter()
                    .map(|c| (p - c.center()).norm() / f)
                    .fold(0.0, f64::max);
                if r < R && r >= R - 2.0 * footprint {
                    band += 1;
                }
                if r < R - 2.0 * footprint {
                    inside += 1;
                    assert!(
                        occ > 0.5,
                        "voxel {i},{j},{k} inside the sphere has occupancy {occ}"
                    );
                }
                if cones_excluding_ball(rig, &p, diag) > tolerate {
                    outside += 1;
                    assert_eq!(
                        occ, 0.0,
                        "voxel {i},{j},{k} is > 1 diagonal outside the hull"
                    );
                }
            }
        }
    }
    // The grey band is a shell two pixel footprints (about 12 mm) thick: its share of
    // the interior is about 3 * 12 / 430 = 8 %.
    assert!(
        band * 100 < inside * 12,
        "{band} voxels in the edge band vs {inside} inside"
    );
    (inside, outside)
}

#[test]
fn sphere_hull_contains_sphere_and_nothing_far_outside() {
    let (rig, mattes) = scene();
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    for res in [32, 48] {
        let v = build(&rig, &views, &grid(&rig, res), Combine::Product);
        let (inside, outside) = check_sphere(&rig, &v, 0);
        assert!(
            inside > 1000 && outside > 10_000,
            "{inside} inside, {outside} outside"
        );
    }
}

#[test]
fn u8_and_f32_mattes_agree() {
    let (rig, mattes) = scene();
    let f32_views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    let bytes: Vec<Vec<u8>> = mattes.iter().map(|m| m.to_u8()).collect();
    let u8_views: Vec<_> = bytes
        .iter()
        .zip(&mattes)
        .map(|(b, m)| MatteView::u8(b, m.width(), m.height(), m.width() as usize).unwrap())
        .collect();
    let g = grid(&rig, 32);
    let a = build(&rig, &f32_views, &g, Combine::Product);
    let b = build(&rig, &u8_views, &g, Combine::Product);
    let max = a
        .data
        .iter()
        .zip(b.data.iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max);
    // 8 views, each quantised to 1/510 at worst.
    assert!(max < 8.0 / 510.0 + 1e-6, "u8 and f32 differ by {max}");
    check_sphere(&rig, &b, 0);
}

#[test]
fn robust_combination_survives_a_bad_view_that_product_does_not() {
    let (rig, mut mattes) = scene();
    // Camera 3's matte is empty (a dropped or mis-exposed view): it carves everything.
    mattes[3].data_mut().fill(0.0);
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    let g = grid(&rig, 32);
    let plain = build(&rig, &views, &g, Combine::Product);
    assert!(
        plain.data.iter().all(|v| *v == 0.0),
        "product keeps nothing"
    );
    let robust = build(&rig, &views, &g, Combine::Robust { tolerate: 1 });
    // The robust hull is the hull of the 7 good views: it still holds the whole sphere,
    // and stays empty wherever the good views exclude it.
    let good: Vec<String> = rig
        .names()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != 3)
        .map(|(_, n)| n.to_string())
        .collect();
    check_sphere(&rig.subset(&good).unwrap(), &robust, 0);
}

#[test]
fn robust_with_good_views_is_the_product_of_the_best_views() {
    let (rig, mattes) = scene();
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    let g = grid(&rig, 24);
    let plain = build(&rig, &views, &g, Combine::Product);
    let r0 = build(&rig, &views, &g, Combine::Robust { tolerate: 0 });
    let r2 = build(&rig, &views, &g, Combine::Robust { tolerate: 2 });
    for ((p, a), b) in plain.data.iter().zip(r0.data.iter()).zip(r2.data.iter()) {
        assert!(
            (p - a).abs() <= 1e-6 * p.max(1e-30),
            "tolerate 0 must equal the product"
        );
        assert!(b >= p, "dropping views can only raise occupancy");
    }
    check_sphere(&rig, &r2, 2);
}

#[test]
fn cameras_that_do_not_see_a_voxel_abstain() {
    let (rig, mattes) = scene();
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    let g = grid(&rig, 32);
    let base = build(&rig, &views, &g, Combine::Product);
    // Add a ninth camera that looks away from the scene: it sees none of the voxels.
    let away = pvhpose::Camera::look_at(
        "away",
        960,
        540,
        pvhpose::Intrinsics::new(720.0, 720.0, 480.0, 270.0),
        pvhpose::Distortion::default(),
        Point3::new(0.0, 6.0, 1.0),
        Point3::new(0.0, 12.0, 1.0),
        nalgebra::Vector3::z(),
    )
    .unwrap();
    let mut cams = rig.cameras().to_vec();
    cams.push(away);
    let rig9 = Rig::new(cams, pvhpose::UpAxis::Infer).unwrap();
    let zero = Matte::zeros(960, 540);
    let mut views9 = views.clone();
    views9.push(zero.view());
    let with_away = build(&rig9, &views9, &g, Combine::Product);
    assert_eq!(base.data, with_away.data);
}

#[test]
fn bad_mattes_are_errors() {
    let (rig, mut mattes) = scene();
    let b = PvhBuilder::new(&rig, PvhOptions::default()).unwrap();
    let g = grid(&rig, 16);
    let views: Vec<_> = mattes.iter().take(7).map(|m| m.view()).collect();
    let e = b.build(&g, &views).unwrap_err();
    assert!(
        matches!(
            e,
            Error::MatteCount {
                expected: 8,
                got: 7
            }
        ),
        "{e}"
    );
    assert_eq!(
        e.to_string(),
        "expected 8 mattes (one per rig camera, in rig order), got 7"
    );

    let small = Matte::zeros(480, 270);
    let mut views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    views[2] = small.view();
    let e = b.build(&g, &views).unwrap_err();
    assert!(matches!(e, Error::InvalidMatte { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("camera `cam2`: 480x270 pixels; expected the camera's 960x540"),
        "{e}"
    );

    // NaN where the sphere projects in camera 5.
    mattes[5].data_mut().iter_mut().for_each(|v| {
        if *v > 0.5 {
            *v = f32::NAN
        }
    });
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();
    let e = b.build(&g, &views).unwrap_err();
    assert!(
        matches!(e, Error::InvalidMatte { ref camera, .. } if camera == "cam5"),
        "{e}"
    );
    assert!(e.to_string().contains("outside [0, 1]"), "{e}");

    let e = PvhBuilder::new(
        &rig,
        PvhOptions {
            min_views: 9,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("expected 1..=8"), "{e}");
    let e = PvhBuilder::new(
        &rig,
        PvhOptions {
            combine: Combine::Robust { tolerate: 99 },
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("at most 8"), "{e}");
}
