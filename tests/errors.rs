//! Error paths not covered next to their features: each checks the error kind and that
//! the message says what was wrong and what was expected.

use std::path::Path;

use nalgebra::{Matrix3, Point3, Vector3};
use pvhpose::calib::{self, LoadOptions, Unit};
use pvhpose::locate::{LocateOptions, Locator};
use pvhpose::pvh::{PvhBuilder, PvhOptions};
use pvhpose::{Aabb, Axis, Camera, Distortion, Error, Grid, Intrinsics};
use pvhpose_tests::ring;

fn k() -> Intrinsics {
    Intrinsics::new(500.0, 500.0, 320.0, 240.0)
}

#[test]
fn camera_construction() {
    let e = Camera::new(
        "",
        640,
        480,
        k(),
        Distortion::default(),
        Matrix3::identity(),
        Vector3::zeros(),
    )
    .unwrap_err();
    assert!(
        matches!(e, Error::InvalidCamera { field: "name", .. }),
        "{e}"
    );
    assert!(e.to_string().contains("unique, non-empty name"), "{e}");
    let e = Camera::new(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        Matrix3::identity(),
        Vector3::new(0.0, f64::NAN, 0.0),
    )
    .unwrap_err();
    assert!(matches!(e, Error::InvalidCamera { field: "t", .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "camera `c`: t: contains NaN or infinity; expected a finite translation in metres"
    );
    let reflect = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
    let e = Camera::new(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        reflect,
        Vector3::zeros(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("det R = -1.000000"), "{e}");
    let mut inf = Matrix3::identity();
    inf[(1, 2)] = f64::INFINITY;
    let e = Camera::new(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        inf,
        Vector3::zeros(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("R: contains NaN or infinity"), "{e}");
    let e = Camera::look_at(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        Point3::origin(),
        Point3::origin(),
        Vector3::z(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("eye and target coincide"), "{e}");
    let e = Camera::look_at(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        Point3::origin(),
        Point3::new(0.0, 0.0, 1.0),
        Vector3::z(),
    )
    .unwrap_err();
    assert!(matches!(e, Error::InvalidCamera { field: "up", .. }), "{e}");
    let cam = Camera::look_at(
        "c",
        640,
        480,
        k(),
        Distortion::default(),
        Point3::new(3.0, 0.0, 1.0),
        Point3::origin(),
        Vector3::z(),
    )
    .unwrap();
    let e = cam.resized(1e6).unwrap_err();
    assert!(
        e.to_string().contains("expected 1..=32768 pixels per side"),
        "{e}"
    );
}

#[test]
fn axes_and_units_parse_or_say_what_they_accept() {
    assert_eq!("-y".parse::<Axis>().unwrap(), Axis::NegY);
    let e = "up".parse::<Axis>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid `up`: `up`; expected one of +x -x +y -y +z -z"
    );
    assert_eq!("cm".parse::<Unit>().unwrap(), Unit::Centimetre);
    let e = "inch".parse::<Unit>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid `unit`: `inch`; expected m, cm or mm"
    );
}

#[test]
fn capture_volume_and_locator_options() {
    let rig = ring(6, 4.0, 2.0, 320, 240, false);
    let e = rig
        .clone()
        .with_capture_volume(Aabb {
            min: [0.0, 0.0, 0.0],
            max: [1.0, -1.0, 1.0],
        })
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("expected finite corners with min < max"),
        "{e}"
    );
    let e = rig
        .clone()
        .with_capture_volume(Aabb {
            min: [-1.0, -1.0, 49.0],
            max: [1.0, 1.0, 51.0],
        })
        .unwrap_err();
    assert!(matches!(e, Error::InvalidRig(_)), "{e}");
    assert!(e.to_string().contains("is seen by no camera"), "{e}");
    let b = PvhBuilder::new(&rig, PvhOptions::default()).unwrap();
    let bad = [
        (
            LocateOptions {
                voxel: 0.0,
                ..Default::default()
            },
            "invalid `voxel`: 0; expected a size > 0",
        ),
        (
            LocateOptions {
                threshold: 1.5,
                ..Default::default()
            },
            "invalid `threshold`: 1.5; expected an occupancy in (0, 1]",
        ),
        (
            LocateOptions {
                min_volume: -1.0,
                ..Default::default()
            },
            "invalid `min_volume`",
        ),
        (
            LocateOptions {
                box_edge: f64::NAN,
                ..Default::default()
            },
            "invalid `box_edge`",
        ),
        (
            LocateOptions {
                max_res: 2,
                ..Default::default()
            },
            "invalid `max_res`: 2; expected 4..=512",
        ),
        (
            LocateOptions {
                max_volume: 0.001,
                ..Default::default()
            },
            "invalid `max_volume`: 0.001; expected cubic metres above min_volume (0.008)",
        ),
        (
            LocateOptions {
                min_support: 1.5,
                ..Default::default()
            },
            "invalid `min_support`: 1.5; expected a share of the cameras in [0, 1]",
        ),
    ];
    for (opts, want) in bad {
        let e = Locator::new(&rig, b.clone(), opts).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { .. }), "{e}");
        assert!(
            e.to_string().contains(want),
            "`{e}` should contain `{want}`"
        );
    }
}

#[test]
fn pvh_builder_arguments() {
    let rig = ring(6, 4.0, 2.0, 320, 240, false);
    let e = PvhBuilder::new(
        &rig,
        PvhOptions {
            threads: 0,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "invalid `threads`: 0; expected at least 1");
    let b = PvhBuilder::new(&rig, PvhOptions::default()).unwrap();
    let g = Grid::for_rig(&rig, Point3::new(0.0, 0.0, 1.0), 2.0, 8).unwrap();
    let m = pvhpose::Matte::zeros(320, 240);
    let views = vec![m.view(); 6];
    let mut out = vec![0.0; 10];
    let e = b.build_into(&g, &views, &mut out).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid `out`: 10 values; expected 512 for a 8^3 grid"
    );
}

#[test]
fn calibration_files_that_are_not_quite_right() {
    let parse =
        |t: &str| calib::parse(t, Path::new("x.json"), &LoadOptions::default()).unwrap_err();
    let e = parse(
        "{\"calibDataSource\": \"x\", \"cameras\": [{\"name\": \"00_00\", \"type\": \"hd\"}]}",
    );
    assert!(matches!(e, Error::Calibration { .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("calibration x.json: line 1, column"),
        "{e}"
    );
    assert!(e.to_string().contains("missing field `resolution`"), "{e}");
    let e = parse("0 1\n");
    assert!(
        e.to_string()
            .contains("line 1: 0 cameras; expected a whole number from 1 to 1024"),
        "{e}"
    );
    let e = parse("");
    assert!(
        e.to_string()
            .contains("not a calibration format pvhpose knows"),
        "{e}"
    );
}
