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

/// Mattes of the first `n` cameras of `rig` (those that see its centre) at 1/8 size, a
/// disc where the centre projects, in `dir` as `<camera>.<ext(k)>`; their names.
fn disc_mattes(
    rig: &pvhpose::Rig,
    n: usize,
    dir: &std::path::Path,
    ext: impl Fn(usize) -> &'static str,
) -> Vec<String> {
    let centre = rig.look_at_point();
    let mut names = Vec::new();
    for cam in rig.cameras().iter().take(n) {
        let small = cam.resized(0.125).unwrap();
        let Some(c) = small.project(&centre) else {
            continue;
        };
        let img = image::GrayImage::from_fn(small.width(), small.height(), |x, y| {
            let d = ((x as f64 - c.x).powi(2) + (y as f64 - c.y).powi(2)).sqrt();
            image::Luma([if d < 12.0 { 255 } else { 0 }])
        });
        img.save(dir.join(format!("{}.{}", cam.name(), ext(names.len()))))
            .unwrap();
        names.push(cam.name().to_string());
    }
    names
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

#[test]
fn pvh_from_a_folder_of_mattes_and_calib_convert() {
    let tmp = std::env::temp_dir().join(format!("pvhpose-cli-mattes-{}", std::process::id()));
    let mattes = tmp.join("mattes");
    std::fs::create_dir_all(&mattes).unwrap();
    // A rig JSON from the Panoptic file, then mattes named after its cameras: a disc
    // where the rig's centre projects, in every camera.
    let calib = fixture("panoptic/calibration_150821_dance1_hd.json");
    let rig_json = tmp.join("rig.json");
    let out = pvhpose(&[
        "calib",
        "convert",
        calib.to_str().unwrap(),
        "--out",
        rig_json.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rig = pvhpose::calib::load(&rig_json, &Default::default()).unwrap();
    let centre = rig.look_at_point();
    disc_mattes(&rig, 8, &mattes, |_| "png");
    let npy = tmp.join("pvh.npy");
    let res = pvhpose(&[
        "pvh",
        "--calib",
        rig_json.to_str().unwrap(),
        "--mattes",
        mattes.to_str().unwrap(),
        "--center",
        &format!("{},{},{}", centre.x, centre.y, centre.z),
        "--edge",
        "1.0",
        "--res",
        "16",
        "--out",
        npy.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&res.stdout);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    assert!(stdout.contains("16^3 PVH from 8 cameras"), "{stdout}");
    let vol: ndarray::Array3<f32> = ndarray_npy::read_npy(&npy).unwrap();
    // The voxel at the centre is seen inside every disc.
    assert!(
        vol[[8, 8, 8]] > 0.5 || vol[[7, 7, 7]] > 0.5,
        "{}",
        vol[[8, 8, 8]]
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn synth_writes_a_data_set_and_a_preview() {
    let tmp = std::env::temp_dir().join(format!("pvhpose-cli-synth-{}", std::process::id()));
    let mocap = fixture("mocap");
    let res = pvhpose(&[
        "synth",
        "--mocap",
        mocap.to_str().unwrap(),
        "--rig",
        "ring8",
        "--split",
        "test-unseen",
        "--frames",
        "6",
        "--shard-size",
        "4",
        "--seed",
        "9",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&res.stdout);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    assert!(
        stdout.contains("6 test-unseen samples on ring8 in 2 shards"),
        "{stdout}"
    );
    assert!(tmp.join("shard-00001/input.npy").is_file());
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["samples"], 6);
    let res = pvhpose(&[
        "synth",
        "--mocap",
        mocap.to_str().unwrap(),
        "--preview",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let png = image::open(tmp.join("preview.png")).unwrap();
    assert!(png.width() > 8 * 200 && png.height() > 4 * 200);
    let res = pvhpose(&[
        "synth",
        "--mocap",
        "/nonexistent",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(
        String::from_utf8_lossy(&res.stderr).contains("no motion-capture folder at /nonexistent")
    );
    let res = pvhpose(&[
        "synth",
        "--mocap",
        mocap.to_str().unwrap(),
        "--faults",
        "mild",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&res.stderr).contains("unknown fault profile `mild`"));
    let _ = std::fs::remove_dir_all(&tmp);
}

/// The data engine's new options end to end: two motion folders, test-hard (props,
/// absent cameras, augmented poses, children and large adults), the native PVH, and a
/// user's split rule putting a bundled train clip into test-hard.
#[test]
fn synth_makes_test_hard_from_two_folders_with_a_split_rule() {
    let tmp = std::env::temp_dir().join(format!("pvhpose-cli-hard-{}", std::process::id()));
    let (a, b) = (fixture("mocap"), fixture("mocap-extra"));
    let res = pvhpose(&[
        "synth",
        "--mocap",
        a.to_str().unwrap(),
        "--mocap",
        b.to_str().unwrap(),
        "--clip-split",
        "cmu_bvh11_131_01_60f.bvh=test-hard",
        "--split",
        "test-hard",
        "--frames",
        "8",
        "--shard-size",
        "8",
        "--sequence",
        "4",
        "--native",
        "64",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.join("manifest.json")).unwrap()).unwrap();
    let clips: Vec<&str> = m["clips"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["action"].as_str().unwrap())
        .collect();
    assert_eq!(clips, ["131_01", "martial_09"], "{}", m["clips"]);
    assert_eq!(m["bodies"], "hard");
    assert_eq!(m["scene"]["props"], 2);
    assert_eq!(m["native_res"][0], 64);
    assert_eq!(
        m["native_matte_scale"], 1.0,
        "the cameras' full resolution by default"
    );
    for f in [
        "native64_index.npy",
        "absent.npy",
        "props.npy",
        "augmented.npy",
    ] {
        assert!(tmp.join("shard-00000").join(f).is_file(), "{f}");
    }
    let res = pvhpose(&[
        "synth",
        "--mocap",
        a.to_str().unwrap(),
        "--clip-split",
        "no-such-clip.bvh=train",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(
        String::from_utf8_lossy(&res.stderr).contains("`no-such-clip.bvh` matches no clip"),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let res = pvhpose(&[
        "synth",
        "--mocap",
        a.to_str().unwrap(),
        "--bodies",
        "tall",
        "--out",
        tmp.to_str().unwrap(),
    ]);
    assert!(
        String::from_utf8_lossy(&res.stderr).contains("expected seen, unseen, hard or seen-hard"),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let fresh = tmp.join("not-made");
    let res = pvhpose(&[
        "synth",
        "--mocap",
        a.to_str().unwrap(),
        "--native",
        "64",
        "--native-scale",
        "0",
        "--out",
        fresh.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&res.stderr);
    assert!(
        !res.status.success() && err.contains("native_matte_scale") && err.contains("(0, 4]"),
        "{err}"
    );
    assert!(!fresh.exists(), "nothing written");
    let _ = std::fs::remove_dir_all(&tmp);
}

/// What `pvhpose pvh` is pointed at is checked (issue 17): an output folder that does not
/// exist is not made, a pattern may not leave its folder, PGM mattes decode, and a camera
/// whose file is a folder or a truncated JPEG is an error naming it, not a camera quietly
/// left out or a half-grey matte used.
#[test]
fn pvh_checks_the_files_it_reads_and_writes() {
    let tmp = std::env::temp_dir().join(format!("pvhpose-cli-files-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let mattes = tmp.join("mattes");
    std::fs::create_dir_all(&mattes).unwrap();
    let calib = fixture("panoptic/calibration_150821_dance1_hd.json");
    let rig = pvhpose::calib::load(&calib, &Default::default()).unwrap();
    let centre = rig.look_at_point();
    // Every other one as PGM (advertised, and now decoded).
    let names = disc_mattes(&rig, 6, &mattes, |k| if k % 2 == 0 { "pgm" } else { "png" });
    let center = format!("{},{},{}", centre.x, centre.y, centre.z);
    let pvh = |out: &std::path::Path, extra: &[&str]| {
        let mut args = vec![
            "pvh",
            "--calib",
            calib.to_str().unwrap(),
            "--mattes",
            mattes.to_str().unwrap(),
            "--center",
            &center,
            "--edge",
            "2.0",
            "--res",
            "16",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        pvhpose(&args)
    };
    let ok = pvh(&tmp.join("pvh.npy"), &[]);
    let stdout = String::from_utf8_lossy(&ok.stdout);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(
        stdout.contains(&format!("from {} cameras", names.len())),
        "{stdout}"
    );

    // A missing folder above the output is refused, and not made.
    let deep = tmp.join("no/such/pvh.npy");
    let e = pvh(&deep, &[]);
    let err = String::from_utf8_lossy(&e.stderr);
    assert!(
        !e.status.success() && err.contains("makes the output folder, not its parents"),
        "{err}"
    );
    assert!(!tmp.join("no").exists());
    // A pattern that leaves the folder.
    let e = pvh(&tmp.join("p.npy"), &["--pattern", "../{camera}"]);
    let err = String::from_utf8_lossy(&e.stderr);
    assert!(err.contains("leaves the folder"), "{err}");
    // A camera's file that is a folder: named, not skipped.
    let first = &names[0];
    std::fs::remove_file(mattes.join(format!("{first}.pgm"))).unwrap();
    std::fs::create_dir(mattes.join(format!("{first}.png"))).unwrap();
    let e = pvh(&tmp.join("d.npy"), &[]);
    let err = String::from_utf8_lossy(&e.stderr);
    assert!(err.contains("a folder; expected a regular file"), "{err}");
    std::fs::remove_dir(mattes.join(format!("{first}.png"))).unwrap();
    // A truncated JPEG: refused, naming the file.
    let img = image::GrayImage::from_pixel(240, 135, image::Luma([200]));
    let jpg = mattes.join(format!("{first}.jpg"));
    img.save(&jpg).unwrap();
    let bytes = std::fs::read(&jpg).unwrap();
    std::fs::write(&jpg, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let e = pvh(&tmp.join("j.npy"), &[]);
    let err = String::from_utf8_lossy(&e.stderr);
    assert!(
        err.contains("truncated JPEG") && err.contains(".jpg"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}
