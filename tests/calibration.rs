//! Calibration loaders on real and specified files, the rig JSON round trip, and every
//! validation error.

use std::path::Path;

use nalgebra::{Point2, Point3};
use pvhpose::calib::{self, LoadOptions, Unit};
use pvhpose::{Axis, Error, UpAxis};
use pvhpose_tests::data;
use serde_json::Value;

fn panoptic_path() -> std::path::PathBuf {
    data("panoptic/calibration_150821_dance1_hd.json")
}

fn panoptic_text() -> String {
    std::fs::read_to_string(panoptic_path()).unwrap()
}

fn parse_str(text: &str) -> pvhpose::Result<pvhpose::Rig> {
    calib::parse(text, Path::new("<test>"), &LoadOptions::default())
}

#[test]
fn panoptic_real_file_loads_in_metres() {
    let rig = calib::load(panoptic_path(), &LoadOptions::default()).unwrap();
    let raw: Value = serde_json::from_str(&panoptic_text()).unwrap();
    let hd: Vec<&Value> = raw["cameras"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["type"] == "hd")
        .collect();
    assert_eq!(rig.len(), hd.len());
    assert_eq!(rig.len(), 31 + 1, "HD panels 00_00 to 00_31");
    assert_eq!(rig.up(), Axis::NegY);
    for c in &hd {
        let name = format!("hd_{}", c["name"].as_str().unwrap());
        let cam = rig.camera(&name).unwrap();
        let r: Vec<Vec<f64>> = (0..3)
            .map(|i| (0..3).map(|j| c["R"][i][j].as_f64().unwrap()).collect())
            .collect();
        let t: Vec<f64> = (0..3).map(|i| c["t"][i][0].as_f64().unwrap()).collect();
        // Centre = -R^T t, converted from centimetres, computed by hand.
        let centre: Vec<f64> = (0..3)
            .map(|j| -(0..3).map(|i| r[i][j] * t[i]).sum::<f64>() / 100.0)
            .collect();
        let got = cam.center();
        for j in 0..3 {
            assert!(
                (got[j] - centre[j]).abs() < 1e-4,
                "{name} centre {got} vs {centre:?}"
            );
        }
        assert_eq!(cam.intrinsics().fx, c["K"][0][0].as_f64().unwrap());
        assert_eq!(cam.intrinsics().skew, c["K"][0][1].as_f64().unwrap());
        assert_eq!(cam.distortion().k3, c["distCoef"][4].as_f64().unwrap());
        assert_eq!((cam.width(), cam.height()), (1920, 1080));
        // The dome: every HD camera is 2-6 m from where the rig looks, and sees it.
        let look = rig.look_at_point();
        let d = (cam.center() - look).norm();
        assert!((2.0..6.0).contains(&d), "{name} is {d} m from the centre");
        // hd_00_31 sits apart, 5 m out and below the floor, looking past the centre (no
        // images of it are published for this sequence); every dome camera sees it.
        assert_eq!(cam.sees(&look), name != "hd_00_31", "{name}");
        // Round trip through a real, distorted lens.
        for px in [
            Point2::new(10.0, 20.0),
            Point2::new(1900.0, 1070.0),
            Point2::new(960.0, 540.0),
        ] {
            let back = cam.project(&cam.pixel_to_ray(px).unwrap().at(3.0)).unwrap();
            assert!((back - px).norm() < 1e-6, "{name}: {px} -> {back}");
        }
    }
    // Other sensor types load on request, and an absent one is a clear error.
    let vga = calib::load(
        panoptic_path(),
        &LoadOptions {
            panoptic_type: Some("vga".into()),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        vga.to_string()
            .contains("no cameras of type `vga`; the file has types [hd]"),
        "{vga}"
    );
}

#[test]
fn totalcapture_file_from_the_spec() {
    let path = data("totalcapture/calibration.cal");
    let rig = calib::load(&path, &LoadOptions::default()).unwrap();
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(data("totalcapture/expected.json")).unwrap())
            .unwrap();
    assert_eq!(rig.up(), Axis::PosY, "inferred from the upright cameras");
    let cams = expected["cameras"].as_array().unwrap();
    assert_eq!(rig.len(), cams.len());
    for e in cams {
        let cam = rig.camera(e["name"].as_str().unwrap()).unwrap();
        assert_eq!((cam.width(), cam.height()), (1920, 1080));
        let c: Vec<f64> = (0..3).map(|i| e["center"][i].as_f64().unwrap()).collect();
        assert!((cam.center() - Point3::new(c[0], c[1], c[2])).norm() < 1e-9);
        for (p, px) in e["points"]
            .as_array()
            .unwrap()
            .iter()
            .zip(e["pixels"].as_array().unwrap())
        {
            let p = Point3::new(
                p[0].as_f64().unwrap(),
                p[1].as_f64().unwrap(),
                p[2].as_f64().unwrap(),
            );
            let want = Point2::new(px[0].as_f64().unwrap(), px[1].as_f64().unwrap());
            let got = cam.project(&p).unwrap();
            assert!(
                (got - want).norm() < 1e-6,
                "{}: {got} vs {want}",
                cam.name()
            );
        }
    }
    // The same file declared in millimetres puts the cameras 1000x closer.
    let mm = calib::load(
        &path,
        &LoadOptions {
            unit: Some(Unit::Millimetre),
            up: UpAxis::Declared(Axis::PosY),
            ..Default::default()
        },
    )
    .unwrap();
    let a = rig.cameras()[0].center().coords.norm();
    let b = mm.cameras()[0].center().coords.norm();
    assert!((a / b - 1000.0).abs() < 1e-6);
}

#[test]
fn totalcapture_malformed() {
    let good = std::fs::read_to_string(data("totalcapture/calibration.cal")).unwrap();
    let lines: Vec<&str> = good.lines().collect();
    let cases: Vec<(String, &str)> = vec![
        (
            lines[..16].join("\n"),
            "ended early: expected cam3 intrinsics",
        ),
        (
            good.replacen("1500.0 1498.5", "1500.0 x", 1),
            "line 3: `1500.0 x 959.5 539.5`",
        ),
        (
            good.replacen("8 1", "8 7", 1),
            "distortion order 7; expected 0, 1, 2 or 3",
        ),
        (
            good.replacen("0 1079 0 1919", "0 1079 0", 1),
            "line 2: 3 numbers; expected cam1 image bounds",
        ),
        (format!("{good}1 2 3\n"), "after the last of 8 cameras"),
    ];
    for (text, want) in cases {
        let e = parse_str(&text).unwrap_err();
        assert!(matches!(e, Error::Calibration { .. }), "{e}");
        assert!(
            e.to_string().contains(want),
            "`{e}` should contain `{want}`"
        );
    }
    let e = parse_str(&good.replacen("1500.0 1498.5", "-1500.0 1498.5", 1)).unwrap_err();
    assert!(
        matches!(e, Error::InvalidCamera { ref camera, field: "fx", .. } if camera == "cam1"),
        "{e}"
    );
    let e = parse_str(&good.replacen("0 1079 0 1919", "0 -1 0 1919", 1)).unwrap_err();
    assert!(e.to_string().contains("cam1 image bounds"), "{e}");
}

#[test]
fn totalcapture_comments_and_cropped_bounds() {
    let good = std::fs::read_to_string(data("totalcapture/calibration.cal")).unwrap();
    let rig = parse_str(&format!("# written by hand\n\n{good}")).unwrap();
    assert_eq!(rig.len(), 8);
    // A crop starting at row 40, column 100 moves the principal point with it.
    let cropped = good.replacen("0 1079 0 1919", "40 1079 100 1919", 1);
    let c = parse_str(&cropped).unwrap();
    let (a, b) = (rig.cameras()[0].intrinsics(), c.cameras()[0].intrinsics());
    assert_eq!(
        (c.cameras()[0].width(), c.cameras()[0].height()),
        (1820, 1040)
    );
    assert_eq!((b.cx, b.cy), (a.cx - 100.0, a.cy - 40.0));
}

#[test]
fn rig_json_round_trips_exactly() {
    let rig = calib::load(panoptic_path(), &LoadOptions::default()).unwrap();
    let text = calib::json::to_string(&rig);
    let back = parse_str(&text).unwrap();
    assert_eq!(rig, back);
    assert_eq!(calib::json::to_string(&back), text);
    // With a capture volume, and declared in centimetres.
    let vol = pvhpose::Aabb {
        min: [-1.0, -2.5, -1.0],
        max: [1.0, 0.5, 1.0],
    };
    let rig = rig.with_capture_volume(vol).unwrap();
    let text = calib::json::to_string(&rig);
    assert_eq!(parse_str(&text).unwrap(), rig);
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["unit"] = "cm".into();
    v["cameras"][0]["t"][2] = (rig.cameras()[0].translation().z * 100.0).into();
    let cm = parse_str(&v.to_string()).unwrap();
    assert!((cm.cameras()[0].translation().z - rig.cameras()[0].translation().z).abs() < 1e-12);
    assert!(
        (cm.cameras()[1].translation().z - rig.cameras()[1].translation().z / 100.0).abs() < 1e-12
    );
}

/// Edit the first HD camera of the Panoptic fixture and expect an error.
fn panoptic_with(edit: impl FnOnce(&mut Value)) -> Error {
    let mut v: Value = serde_json::from_str(&panoptic_text()).unwrap();
    let cam = v["cameras"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|c| c["name"] == "00_03")
        .unwrap();
    edit(cam);
    parse_str(&v.to_string()).unwrap_err()
}

#[test]
fn validation_names_camera_and_field() {
    let check = |e: Error, field: &str, text: &str| {
        match &e {
            Error::InvalidCamera {
                camera, field: f, ..
            } => {
                assert_eq!(camera, "hd_00_03");
                assert_eq!(*f, field);
            }
            other => panic!("expected InvalidCamera, got {other:?}"),
        }
        assert!(
            e.to_string().contains(text),
            "`{e}` should contain `{text}`"
        );
    };
    check(
        panoptic_with(|c| c["R"][0][0] = 2.0.into()),
        "R",
        "not a rotation",
    );
    check(
        panoptic_with(|c| c["K"][1][1] = 0.0.into()),
        "fy",
        "0; expected a focal length of 19.2 to 1920000 pixels",
    );
    check(
        panoptic_with(|c| c["resolution"][0] = 0.into()),
        "width",
        "0 pixels; expected 1..=32768",
    );
    check(
        panoptic_with(|c| c["resolution"][1] = 100000.into()),
        "height",
        "100000 pixels",
    );
    check(
        panoptic_with(|c| c["distCoef"] = serde_json::json!([0.1, 0.2])),
        "distCoef",
        "2 coefficients",
    );
    check(
        panoptic_with(|c| c["K"][1][0] = 3.0.into()),
        "K",
        "upper-triangular",
    );
    // JSON has no NaN: our own format and the TotalCapture text do.
    let rig = calib::load(panoptic_path(), &LoadOptions::default()).unwrap();
    let text = calib::json::to_string(&rig);
    // A number too large for f64 is rejected by the parser with its position.
    let e = parse_str(&text.replacen("\"t\": [", "\"t\": [1e400, ", 1)).unwrap_err();
    assert!(matches!(e, Error::Calibration { .. }), "{e}");
    assert!(e.to_string().contains("line "), "{e}");
    let good = std::fs::read_to_string(data("totalcapture/calibration.cal")).unwrap();
    let e = parse_str(&good.replacen("959.5 539.5", "NaN 539.5", 1)).unwrap_err();
    assert!(
        matches!(e, Error::InvalidCamera { ref camera, field: "cx", .. } if camera == "cam1"),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("NaN; expected a finite principal point"),
        "{e}"
    );
    let e = parse_str(&good.replacen("-0.12", "inf", 1)).unwrap_err();
    assert!(matches!(e, Error::InvalidCamera { field: "k1", .. }), "{e}");
}

#[test]
fn duplicate_names_and_unknown_formats() {
    let rig = calib::load(panoptic_path(), &LoadOptions::default()).unwrap();
    let mut v: Value = serde_json::from_str(&calib::json::to_string(&rig)).unwrap();
    v["cameras"][1]["name"] = v["cameras"][0]["name"].clone();
    let e = parse_str(&v.to_string()).unwrap_err();
    assert!(matches!(e, Error::InvalidRig(_)), "{e}");
    assert!(
        e.to_string().contains("duplicate camera name `hd_00_00`"),
        "{e}"
    );

    let e = parse_str("{\"hello\": 1}").unwrap_err();
    assert!(
        e.to_string()
            .contains("not a calibration format pvhpose knows"),
        "{e}"
    );
    let e = parse_str("{\"format\": \"pvhpose-rig\", \"version\": 2}").unwrap_err();
    assert!(e.to_string().contains("missing field"), "{e}");
    let mut v: Value = serde_json::from_str(&calib::json::to_string(&rig)).unwrap();
    v["version"] = 2.into();
    let e = parse_str(&v.to_string()).unwrap_err();
    assert!(
        e.to_string()
            .contains("version 2; this build reads version 1"),
        "{e}"
    );
    v["version"] = 1.into();
    v["up"] = "sideways".into();
    let e = parse_str(&v.to_string()).unwrap_err();
    assert!(e.to_string().contains("unknown variant `sideways`"), "{e}");
    let e = calib::load("/nonexistent/calib.json", &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, Error::Io { .. }), "{e}");
    assert!(
        e.to_string().starts_with("/nonexistent/calib.json: "),
        "{e}"
    );
}

#[test]
fn resized_rig_projects_consistently() {
    let rig = calib::load(panoptic_path(), &LoadOptions::default()).unwrap();
    let q = rig.resized(0.25).unwrap();
    let p = rig.look_at_point();
    for (a, b) in rig.cameras().iter().zip(q.cameras()) {
        assert_eq!((b.width(), b.height()), (480, 270));
        let pa = a.project(&p).unwrap();
        let pb = b.project(&p).unwrap();
        assert!(((pa.x + 0.5) * 0.25 - 0.5 - pb.x).abs() < 1e-9);
        assert!(((pa.y + 0.5) * 0.25 - 0.5 - pb.y).abs() < 1e-9);
    }
    let e = rig.resized(0.0).unwrap_err();
    assert!(
        e.to_string().contains("expected a finite factor > 0"),
        "{e}"
    );
}
