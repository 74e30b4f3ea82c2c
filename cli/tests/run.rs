//! `pvhpose run` end to end on a recording it has never seen: a held-out clip filmed by
//! the data engine on `ring8`, written as one PNG per camera and frame, with a missing
//! file, a white placeholder and a wrong-size frame among them; the same frames as
//! colour images with clean plates; and every bad input of the command line.

use std::path::{Path, PathBuf};
use std::process::Command;

use pvhpose::skeleton::Pose;
use pvhpose_synth::bvh::Bvh;
use pvhpose_synth::dataset;
use pvhpose_synth::faults::FaultProfile;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, Sample, SampleConfig, SequenceConfig};

const FIRST: u64 = 100;
const FRAMES: usize = 12;

fn pvhpose(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pvhpose"))
        .args(args)
        .output()
        .expect("run pvhpose")
}

/// A fresh folder, removed when the test ends (passed or not).
fn tmp(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("pvhpose-run-{name}-"))
        .tempdir()
        .unwrap()
}

fn recording() -> (Generator, Vec<Sample>) {
    let rig = rigs::preset("ring8").unwrap();
    let mocap = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mocap");
    let clips = dataset::load_clips(&mocap, Split::TestUnseen).unwrap();
    // Clean mattes: the faults are the ones each test puts in.
    let cfg = SampleConfig {
        truth_res: vec![32],
        faults: FaultProfile::none(),
        sequence: Some(SequenceConfig {
            len: FRAMES,
            fps: 30.0,
        }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 41, cfg).unwrap();
    let s = dataset::make_range(&gen, 0..FRAMES as u64, true).unwrap();
    (gen, s)
}

/// The mattes as `{camera}/{frame:06}.png` under `dir`, frames numbered from FIRST; and
/// as colour images on a textured background (and that background, the clean plates) in
/// `dir/images`, `dir/plates`.
fn write(gen: &Generator, samples: &[Sample], dir: &Path) {
    pvhpose::calib::json::save(gen.rig(), dir.join("rig.json")).unwrap();
    for (f, s) in samples.iter().enumerate() {
        for (cam, m) in gen.rig().cameras().iter().zip(s.mattes.as_ref().unwrap()) {
            let (w, h) = (cam.width(), cam.height());
            let grey: Vec<u8> = m.iter().map(|v| (v * 255.0).round() as u8).collect();
            let path = dir.join(format!("mattes/{}/{:06}.png", cam.name(), FIRST + f as u64));
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            image::GrayImage::from_raw(w, h, grey)
                .unwrap()
                .save(&path)
                .unwrap();
            // A wall of soft stripes; the person dark red over it.
            let plate = |x: u32, y: u32| {
                let t = ((x / 7 + y / 5) % 3) as u8;
                [150 + 20 * t, 160 + 10 * t, 170]
            };
            let mut img = image::RgbImage::new(w, h);
            let mut bg = image::RgbImage::new(w, h);
            for y in 0..h {
                for x in 0..w {
                    let a = m[(y * w + x) as usize];
                    let p = plate(x, y);
                    let fg = [90.0, 20.0, 25.0];
                    let c: [u8; 3] = std::array::from_fn(|i| {
                        (p[i] as f32 * (1.0 - a) + fg[i] * a).round() as u8
                    });
                    img.put_pixel(x, y, image::Rgb(c));
                    bg.put_pixel(x, y, image::Rgb(p));
                }
            }
            let ipath = dir.join(format!("images/{}_{}.png", cam.name(), FIRST + f as u64));
            std::fs::create_dir_all(ipath.parent().unwrap()).unwrap();
            img.save(&ipath).unwrap();
            std::fs::create_dir_all(dir.join("plates")).unwrap();
            bg.save(dir.join(format!("plates/{}.png", cam.name())))
                .unwrap();
        }
    }
}

fn mpjpe_mm(a: &Pose, b: &Pose) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| ((0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f32>()).sqrt() as f64)
        .sum::<f64>()
        / 26.0
        * 1000.0
}

fn people_lines(out: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(out.join("people.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn joints(v: &serde_json::Value) -> Pose {
    std::array::from_fn(|j| std::array::from_fn(|a| v[j][a].as_f64().unwrap() as f32))
}

#[test]
fn a_recording_of_mattes_with_faulty_files() {
    let (gen, samples) = recording();
    let scratch = tmp("mattes");
    let dir = scratch.path();
    write(&gen, &samples, dir);
    let names = gen.rig().names();
    let m = dir.join("mattes");
    // Camera 2 lost frame 103; camera 5 sent a white placeholder at 105; camera 6 a
    // thumbnail at 107.
    std::fs::remove_file(m.join(format!("{}/000103.png", names[2]))).unwrap();
    let (w, h) = (
        gen.rig().cameras()[5].width(),
        gen.rig().cameras()[5].height(),
    );
    image::GrayImage::from_pixel(w, h, image::Luma([255]))
        .save(m.join(format!("{}/000105.png", names[5])))
        .unwrap();
    image::GrayImage::new(10, 10)
        .save(m.join(format!("{}/000107.png", names[6])))
        .unwrap();
    let out = dir.join("out");
    let res = pvhpose(&[
        "run",
        "--calib",
        dir.join("rig.json").to_str().unwrap(),
        "--mattes",
        m.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--mesh",
        "every:6",
        "--overlay",
        names[0],
    ]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    let stdout = String::from_utf8_lossy(&res.stdout);
    assert!(res.status.success(), "{stderr}");
    println!("{stdout}{stderr}");
    for (k, f) in [(2, 103), (5, 105), (6, 107)] {
        let want = format!("warning: camera {} is absent from frame {f}", names[k]);
        assert_eq!(stderr.matches(&want).count(), 1, "{want} in {stderr}");
    }
    assert!(stderr.contains("every pixel is foreground"), "{stderr}");
    assert!(stderr.contains("is 10x10; expected"), "{stderr}");
    assert!(stdout.contains("12 frames from 8 cameras"), "{stdout}");
    assert!(stdout.contains("fps per stage: read"), "{stdout}");
    let lines = people_lines(&out);
    assert_eq!(lines.len(), FRAMES);
    let mut tracks = std::collections::BTreeSet::new();
    let mut err = 0.0;
    for (f, (l, s)) in lines.iter().zip(&samples).enumerate() {
        let frame = FIRST + f as u64;
        assert_eq!(l["frame"], frame);
        let absent: Vec<&str> = l["absent"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap())
            .collect();
        let want: Vec<&str> = match frame {
            103 => vec![names[2]],
            105 => vec![names[5]],
            107 => vec![names[6]],
            _ => vec![],
        };
        assert_eq!(absent, want, "frame {frame}");
        let people = l["people"].as_array().unwrap();
        assert_eq!(people.len(), 1, "frame {frame}: {people:?}");
        tracks.insert(people[0]["track"].as_u64().unwrap());
        err += mpjpe_mm(&joints(&people[0]["joints"]), &s.joints_world) / FRAMES as f64;
        assert_eq!(people[0]["box"]["edge_m"], 2.2);
    }
    println!("MPJPE {err:.1} mm over {FRAMES} frames");
    assert!(err < 100.0, "MPJPE {err:.1} mm");
    assert_eq!(tracks.len(), 1, "{tracks:?}");
    let id = tracks.into_iter().next().unwrap();
    let bvh = Bvh::from_path(out.join(format!("track_{id}.bvh"))).unwrap();
    assert_eq!(bvh.num_frames(), FRAMES);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["frames"], FRAMES);
    assert_eq!(summary["tracks"].as_array().unwrap().len(), 1);
    for f in [102, 108] {
        assert!(out
            .join(format!("meshes/frame{f:06}_track{id}.ply"))
            .is_file());
    }
    assert_eq!(std::fs::read_dir(out.join("meshes")).unwrap().count(), 2);
    assert_eq!(
        std::fs::read_dir(out.join("overlays")).unwrap().count(),
        FRAMES
    );
    assert!(out.join("contact.png").is_file());
    assert!(!out.join("people.jsonl.part").exists());
    // The scene for `pvhpose view`: the rig, the inputs' pattern, the meshes; the page.
    let scene: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("scene.json")).unwrap()).unwrap();
    assert_eq!(scene["source"], "run");
    assert_eq!(scene["cameras"].as_array().unwrap().len(), 8);
    assert_eq!(scene["cameras"][0]["name"], names[0]);
    assert_eq!(scene["images"]["pattern"], "{camera}/{frame:06}.png");
    assert_eq!(
        std::path::Path::new(scene["images"]["root"].as_str().unwrap()),
        std::path::absolute(&m).unwrap()
    );
    assert_eq!(scene["meshes"].as_array().unwrap().len(), 2);
    assert!(lines
        .iter()
        .all(|l| l["seconds"].as_f64().is_some_and(|s| s > 0.0)));
    let res = pvhpose(&["view", out.to_str().unwrap()]);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    for f in ["index.html", "data.js", "pvhpose-viewer.js"] {
        assert!(out.join("view").join(f).is_file(), "{f}");
    }
    assert_eq!(
        std::fs::read_dir(out.join("view/meshes")).unwrap().count(),
        2
    );

    // --frames picks a part; the person is the same.
    let part = dir.join("part");
    let res = pvhpose(&[
        "run",
        "--calib",
        dir.join("rig.json").to_str().unwrap(),
        "--mattes",
        m.to_str().unwrap(),
        "--frames",
        "104..106",
        "--scale",
        "1",
        "--out",
        part.to_str().unwrap(),
    ]);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let got: Vec<u64> = people_lines(&part)
        .iter()
        .map(|l| l["frame"].as_u64().unwrap())
        .collect();
    assert_eq!(got, vec![104, 105, 106]);
}

#[test]
fn a_recording_of_images_with_clean_plates() {
    let (gen, samples) = recording();
    let scratch = tmp("images");
    let dir = scratch.path();
    write(&gen, &samples, dir);
    let out = dir.join("out");
    let res = pvhpose(&[
        "run",
        "--calib",
        dir.join("rig.json").to_str().unwrap(),
        "--images",
        dir.join("images").to_str().unwrap(),
        "--pattern",
        "{camera}_{frame}",
        "--background",
        dir.join("plates").to_str().unwrap(),
        "--frames",
        "100..105",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert!(res.status.success(), "{stderr}");
    let lines = people_lines(&out);
    assert_eq!(lines.len(), 6);
    let mut err = 0.0;
    for (l, s) in lines.iter().zip(&samples) {
        let people = l["people"].as_array().unwrap();
        assert_eq!(people.len(), 1, "{l}");
        err += mpjpe_mm(&joints(&people[0]["joints"]), &s.joints_world) / 6.0;
    }
    println!("images with clean plates: MPJPE {err:.1} mm over 6 frames");
    assert!(err < 100.0, "MPJPE {err:.1} mm");
}

#[test]
fn bad_command_lines_are_clear_errors_and_write_nothing() {
    let (gen, samples) = recording();
    let scratch = tmp("bad");
    let dir = scratch.path();
    write(&gen, &samples[..1], dir);
    let rig = dir.join("rig.json");
    let m = dir.join("mattes");
    let out = dir.join("out");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "run",
            "--calib",
            rig.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let res = pvhpose(&args);
        assert!(!res.status.success(), "{extra:?} should fail");
        assert!(!out.exists(), "{extra:?} wrote {}", out.display());
        String::from_utf8_lossy(&res.stderr).into_owned()
    };
    let e = run(&["--mattes", m.to_str().unwrap(), "--pattern", "{frame:06}"]);
    assert!(
        e.contains("does not name the camera; expected `{camera}`"),
        "{e}"
    );
    let e = run(&[
        "--mattes",
        m.to_str().unwrap(),
        "--pattern",
        "{camera}/frame{frame:04}",
    ]);
    assert!(
        e.contains("no file matches --pattern `{camera}/frame{frame:04}`"),
        "{e}"
    );
    assert!(e.contains("expected for example"), "{e}");
    assert!(e.contains("the closest name there is `000100.png`"), "{e}");
    let e = run(&["--mattes", dir.join("nowhere").to_str().unwrap()]);
    assert!(e.contains("no such folder"), "{e}");
    let e = run(&["--mattes", m.to_str().unwrap(), "--frames", "500..600"]);
    assert!(e.contains("within --frames 500..600"), "{e}");
    let e = run(&["--mattes", m.to_str().unwrap(), "--frames", "9..3"]);
    assert!(e.contains("the first frame is after the last"), "{e}");
    let e = run(&["--mattes", m.to_str().unwrap(), "--scale", "3"]);
    assert!(e.contains("scale"), "{e}");
    let e = run(&["--mattes", m.to_str().unwrap(), "--overlay", "nobody"]);
    assert!(e.contains("--overlay nobody: no such camera"), "{e}");
    let e = run(&[
        "--images",
        dir.join("images").to_str().unwrap(),
        "--pattern",
        "{camera}_{frame}",
    ]);
    assert!(
        e.contains("usable frames to estimate the background from"),
        "{e}"
    );
}

fn has_ffmpeg() -> bool {
    let ok = |p: &str| {
        Command::new(p)
            .arg("-version")
            .output()
            .is_ok_and(|o| o.status.success())
    };
    let found = ok("ffmpeg") && ok("ffprobe");
    if !found {
        assert!(
            std::env::var_os("PVHPOSE_REQUIRE_FFMPEG").is_none(),
            "ffmpeg is required (PVHPOSE_REQUIRE_FFMPEG) but not installed"
        );
        eprintln!("skipped: ffmpeg is not installed (test.sh installs it)");
    }
    found
}

/// The same mattes as one lossless video per camera (`{camera}.mkv`, FFV1), read through
/// ffmpeg; without ffmpeg on the PATH, an error that names the package.
#[test]
fn a_recording_of_videos_through_ffmpeg() {
    let (gen, samples) = recording();
    let scratch = tmp("video");
    let dir = scratch.path();
    write(&gen, &samples, dir);
    let vids = dir.join("videos");
    std::fs::create_dir_all(&vids).unwrap();
    let rig = dir.join("rig.json");
    // Without ffmpeg on the PATH: a clear error, nothing written.
    let out = dir.join("out");
    std::fs::write(
        vids.join(format!("{}.mkv", gen.rig().names()[0])),
        b"not yet",
    )
    .unwrap();
    let res = Command::new(env!("CARGO_BIN_EXE_pvhpose"))
        .args([
            "run",
            "--calib",
            rig.to_str().unwrap(),
            "--mattes",
            vids.to_str().unwrap(),
        ])
        .args(["--pattern", "{camera}.mkv", "--out", out.to_str().unwrap()])
        .env("PATH", "/nonexistent")
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&res.stderr);
    assert!(!res.status.success());
    assert!(
        e.contains("needs the `ffprobe` program") && e.contains("apt install ffmpeg"),
        "{e}"
    );
    assert!(!out.exists());
    let e = String::from_utf8_lossy(
        &pvhpose(&[
            "run",
            "--calib",
            rig.to_str().unwrap(),
            "--mattes",
            vids.to_str().unwrap(),
            "--pattern",
            "{camera}_{frame}.mkv",
        ])
        .stderr,
    )
    .into_owned();
    assert!(e.contains("leave `{frame}` out"), "{e}");
    if !has_ffmpeg() {
        return;
    }
    for name in gen.rig().names() {
        let st = Command::new("ffmpeg")
            .args(["-v", "error", "-y", "-framerate", "30", "-start_number"])
            .arg(FIRST.to_string())
            .arg("-i")
            .arg(dir.join(format!("mattes/{name}/%06d.png")))
            .args(["-c:v", "ffv1", "-pix_fmt", "gray"])
            .arg(vids.join(format!("{name}.mkv")))
            .status()
            .unwrap();
        assert!(st.success());
    }
    let res = pvhpose(&[
        "run",
        "--calib",
        rig.to_str().unwrap(),
        "--mattes",
        vids.to_str().unwrap(),
        "--pattern",
        "{camera}.mkv",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert!(res.status.success(), "{stderr}");
    let lines = people_lines(&out);
    assert_eq!(lines.len(), FRAMES, "{stderr}");
    let mut err = 0.0;
    for (f, (l, s)) in lines.iter().zip(&samples).enumerate() {
        assert_eq!(l["frame"], f as u64);
        let people = l["people"].as_array().unwrap();
        assert_eq!(people.len(), 1, "{l}");
        err += mpjpe_mm(&joints(&people[0]["joints"]), &s.joints_world) / FRAMES as f64;
    }
    println!("videos through ffmpeg: MPJPE {err:.1} mm over {FRAMES} frames");
    assert!(err < 100.0, "MPJPE {err:.1} mm");
}
