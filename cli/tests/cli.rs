//! The `pvhpose` tool end to end on the bundled Panoptic fixture.

use std::path::PathBuf;
use std::process::Command;

fn fixture(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(rel)
}

fn pvhpose(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pvhpose"))
        .args(args)
        .output()
        .expect("run pvhpose")
}

#[test]
fn calib_check_prints_every_camera() {
    let calib = fixture("panoptic/calibration_150821_dance1_hd.json");
    let out = pvhpose(&["calib", "check", calib.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("32 cameras, up -y"), "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("hd_00_")).count(), 32);
    assert!(
        text.contains("warning: hd_00_31 do not see the rig centre"),
        "{text}"
    );
    // TotalCapture text with a declared unit.
    let cal = fixture("totalcapture/calibration.cal");
    let out = pvhpose(&["calib", "check", cal.to_str().unwrap(), "--unit", "mm"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("is the unit right?"), "{text}");
    let out = pvhpose(&["calib", "check", "/nonexistent.json"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("error: /nonexistent.json"));
}

#[test]
fn pvh_from_images_writes_npy_json_and_png() {
    let dir = fixture("panoptic");
    let tmp = std::env::temp_dir().join(format!("pvhpose-cli-test-{}", std::process::id()));
    let out = tmp.join("pvh.npy");
    let calib = dir.join("calibration_150821_dance1_hd.json");
    let res = pvhpose(&[
        "pvh",
        "--calib",
        calib.to_str().unwrap(),
        "--images",
        dir.to_str().unwrap(),
        "--pattern",
        "{camera}_frame285",
        "--background",
        dir.to_str().unwrap(),
        "--background-pattern",
        "{camera}_frame0",
        "--combine",
        "robust:3",
        "--res",
        "32",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert!(res.status.success(), "{stderr}");
    assert!(stderr.contains("found 1 person(s)"), "{stderr}");
    let vol: ndarray::Array3<f32> = ndarray_npy::read_npy(&out).unwrap();
    assert_eq!(vol.dim(), (32, 32, 32));
    assert!(vol.iter().filter(|v| **v >= 0.5).count() > 100);
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(meta["res"], 32);
    assert_eq!(meta["up"], "-y");
    assert_eq!(meta["cameras"].as_array().unwrap().len(), 29);
    let png = image::open(out.with_extension("png")).unwrap();
    assert!(png.width() > 4 * 256);
    let _ = std::fs::remove_dir_all(&tmp);

    // Plain product on this rig finds nobody, and says what to do.
    let res = pvhpose(&[
        "pvh",
        "--calib",
        calib.to_str().unwrap(),
        "--images",
        dir.to_str().unwrap(),
        "--pattern",
        "{camera}_frame285",
        "--background",
        dir.to_str().unwrap(),
        "--background-pattern",
        "{camera}_frame0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!res.status.success());
    assert!(String::from_utf8_lossy(&res.stderr).contains("no person found"));
}
