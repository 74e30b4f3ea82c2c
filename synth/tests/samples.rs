//! The data engine end to end on the repository's motion clips: samples are
//! consistent (joints inside the silhouettes), deterministic (same seed, same bytes),
//! and bad input fails cleanly without leaving a half-written shard.

use std::path::{Path, PathBuf};

use nalgebra::Point3;
use pvhpose_synth::dataset::{self, DatasetOptions};
use pvhpose_synth::faults::FaultProfile;
use pvhpose_synth::library::{self, Split};
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};

fn mocap() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mocap")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pvhpose-synth-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn options(out: &Path, split: Split, seed: u64) -> DatasetOptions {
    DatasetOptions {
        sources: library::Sources::one(&mocap()),
        rig: "ring8".into(),
        split,
        frames: 12,
        seed,
        out: out.to_path_buf(),
        shard_size: 5,
        config: SampleConfig::default(),
    }
}

#[test]
fn repository_clips_cover_every_split_but_validation() {
    let clips = library::catalogue(&mocap()).unwrap();
    let count = |s: Split| clips.iter().filter(|c| c.split == s).count();
    assert!(count(Split::Train) >= 7, "{clips:#?}");
    assert_eq!(
        count(Split::TestUnseen),
        2,
        "the tired walk and CMU subject 94"
    );
    for c in &clips {
        library::load(c).unwrap();
    }
}

#[test]
fn joints_project_inside_the_silhouettes() {
    let rig = rigs::preset("ring8").unwrap();
    for split in [Split::Train, Split::TestUnseen] {
        let clips = dataset::load_clips(&mocap(), split).unwrap();
        let cfg = SampleConfig {
            faults: FaultProfile::none(),
            ..Default::default()
        };
        let gen = Generator::new(&rig, clips, split, 3, cfg).unwrap();
        let samples = dataset::make_range(&gen, 0..6, true).unwrap();
        for s in &samples {
            assert!(s.located, "the subject finder must find a clean body");
            let mattes = s.mattes.as_ref().unwrap();
            for (cam, m) in gen.rig().cameras().iter().zip(mattes) {
                for (j, p) in s.joints_world.iter().enumerate() {
                    let px = cam
                        .project(&Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
                        .filter(|px| cam.contains_pixel(*px))
                        .unwrap_or_else(|| panic!("joint {j} not in {}'s image", cam.name()));
                    // Joints on the surface (crown, fingertips) sit on the silhouette's
                    // edge: inside means within two pixels (2.6 cm here) of a pixel that
                    // is at least half covered.
                    let (w, h) = (cam.width() as i64, cam.height() as i64);
                    let (x, y) = (px.x.round() as i64, px.y.round() as i64);
                    let v = (-2..=2)
                        .flat_map(|dy| (-2..=2).map(move |dx| (x + dx, y + dy)))
                        .filter(|(x, y)| *x >= 0 && *y >= 0 && *x < w && *y < h)
                        .map(|(x, y)| m[(y * w + x) as usize])
                        .fold(0.0f32, f32::max);
                    assert!(
                        v >= 0.5,
                        "joint {j} projects outside {}'s silhouette ({v})",
                        cam.name()
                    );
                }
            }
            // The joints lie inside the box, and the input hull holds the truth's body.
            let half = gen.config().edge as f32 / 2.0;
            assert!(s.joints.iter().all(|p| p.iter().all(|c| c.abs() < half)));
            let occupied = s.truth[0].iter().filter(|v| **v > 0.5).count();
            assert!(occupied > 500, "truth has {occupied} voxels");
            assert!(s.input.iter().filter(|v| **v > 0.5).count() > 50);
        }
    }
}

fn read_tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    for p in names {
        if p.is_dir() {
            for (n, b) in read_tree(&p) {
                out.push((
                    format!("{}/{n}", p.file_name().unwrap().to_string_lossy()),
                    b,
                ));
            }
        } else {
            out.push((
                p.file_name().unwrap().to_string_lossy().to_string(),
                std::fs::read(&p).unwrap(),
            ));
        }
    }
    out
}

#[test]
fn same_seed_same_bytes_other_seed_other_bytes() {
    let (a, b, c) = (tmp("a"), tmp("b"), tmp("c"));
    let sa = dataset::generate(&options(&a, Split::Train, 11), &|_, _| {}).unwrap();
    assert_eq!(sa.samples, 12);
    assert_eq!(sa.shards.len(), 3);
    dataset::generate(&options(&b, Split::Train, 11), &|_, _| {}).unwrap();
    dataset::generate(&options(&c, Split::Train, 12), &|_, _| {}).unwrap();
    let (ta, tb, tc) = (read_tree(&a), read_tree(&b), read_tree(&c));
    assert_eq!(
        ta.len(),
        1 + 3 * 14,
        "manifest + 14 arrays per shard: {:?}",
        ta.iter().map(|x| &x.0).collect::<Vec<_>>()
    );
    assert!(ta == tb, "same seed must give byte-identical output");
    let differ = ta
        .iter()
        .zip(&tc)
        .filter(|(x, y)| x.0.ends_with("input.npy") && x.1 != y.1)
        .count();
    assert_eq!(differ, 3, "another seed must change every shard's input");
    let manifest: serde_json::Value = serde_json::from_slice(&ta[0].1).unwrap();
    assert_eq!(manifest["seed"], 11);
    assert_eq!(manifest["split"], "train");
    assert!(manifest["licences"]
        .as_array()
        .unwrap()
        .iter()
        .any(|l| l.as_str().unwrap().contains("CC BY-NC")));
    for d in [a, b, c] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn bad_input_fails_cleanly() {
    let out = tmp("bad");
    let mut o = options(&out, Split::Train, 1);
    o.rig = "ring9".into();
    let e = dataset::generate(&o, &|_, _| {}).unwrap_err();
    assert!(e.to_string().contains("`ring9` is not a preset"), "{e}");

    // An output "folder" that is a file.
    let file = tmp("file");
    std::fs::write(&file, b"x").unwrap();
    let e = dataset::generate(&options(&file, Split::Train, 1), &|_, _| {}).unwrap_err();
    assert!(
        e.to_string().starts_with(&file.display().to_string()),
        "{e}"
    );
    let _ = std::fs::remove_file(&file);

    // A truncated BVH in the library: a clear error, and nothing written.
    let lib = tmp("lib");
    std::fs::create_dir_all(&lib).unwrap();
    let good = std::fs::read_to_string(mocap().join("bandai1_walk_normal_001_60f.bvh")).unwrap();
    std::fs::write(
        lib.join("bandai1_walk_normal_001_60f.bvh"),
        &good[..good.len() / 2],
    )
    .unwrap();
    let mut o = options(&out, Split::Train, 1);
    o.sources = library::Sources::one(&lib);
    let e = dataset::generate(&o, &|_, _| {}).unwrap_err();
    assert!(
        e.to_string().contains("bandai1_walk_normal_001_60f.bvh"),
        "{e}"
    );
    let left: Vec<_> = std::fs::read_dir(&out)
        .map(|r| r.count())
        .into_iter()
        .collect();
    assert!(left.iter().all(|n| *n == 0), "no shard may be left behind");
    // A rig that is not z-up, and a configuration that cannot work.
    let yup = pvhpose::Rig::new(
        rigs::preset("ring8").unwrap().cameras().to_vec(),
        pvhpose::UpAxis::Declared(pvhpose::Axis::NegY),
    )
    .unwrap();
    let clips = dataset::load_clips(&mocap(), Split::Train).unwrap();
    let e = Generator::new(
        &yup,
        clips.clone(),
        Split::Train,
        1,
        SampleConfig::default(),
    )
    .err()
    .unwrap();
    assert!(
        e.to_string().contains("expected a rig whose up is +z"),
        "{e}"
    );
    // A configuration that cannot work: the generator's error.
    let refused = |bad: SampleConfig| {
        Generator::new(
            &rigs::preset("ring8").unwrap(),
            clips.clone(),
            Split::Train,
            1,
            bad,
        )
        .err()
        .unwrap()
    };
    let e = refused(SampleConfig {
        jitter: f64::NAN,
        ..Default::default()
    });
    assert!(e.to_string().starts_with("invalid `jitter`: NaN"), "{e}");
    let e = refused(SampleConfig {
        native_res: vec![64, 96],
        ..Default::default()
    });
    assert!(
        e.to_string()
            .contains("expected resolutions among 64 and 128"),
        "{e}"
    );
    // A split file that names no clip: refused before anything is written.
    let mut o = options(&out, Split::Train, 1);
    o.sources.rules.push_arg("nothing/*.bvh=train").unwrap();
    let e = dataset::generate(&o, &|_, _| {}).unwrap_err();
    assert!(e.to_string().contains("matches no clip"), "{e}");
    assert!(std::fs::read_dir(&out).map(|r| r.count()).unwrap_or(0) == 0);
    assert!("tall".parse::<pvhpose_synth::subject::Bodies>().is_err());
    // A split with no clips in the library.
    let mut o = options(&out, Split::Validation, 1);
    o.sources = library::Sources::one(&mocap());
    let e = dataset::generate(&o, &|_, _| {}).unwrap_err();
    assert!(
        e.to_string()
            .contains("no clip of the library belongs to `validation`"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&lib);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn sequences_are_consecutive_frames_of_one_clip_and_subject() {
    let rig = rigs::preset("ring8").unwrap();
    let clips = dataset::load_clips(&mocap(), Split::TestUnseen).unwrap();
    let cfg = SampleConfig {
        faults: FaultProfile::none(),
        truth_res: vec![32],
        sequence: Some(SequenceConfig { len: 4, fps: 30.0 }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 5, cfg).unwrap();
    let samples = dataset::make_range(&gen, 0..8, false).unwrap();
    let mut runs_differ = false;
    for run in samples.chunks(4) {
        let clip = &gen.clips()[run[0].clip as usize];
        let step = clip.fps / 30.0;
        for (k, s) in run.iter().enumerate() {
            assert_eq!(
                (s.clip, s.subject, s.yaw),
                (run[0].clip, run[0].subject, run[0].yaw)
            );
            let want = run[0].frame + (k as f64 * step).round() as u32;
            assert_eq!(s.frame, want.min(clip.frames.len() as u32 - 1));
        }
        // Motion between frames a 30th of a second apart: a few centimetres, not a jump.
        for w in run.windows(2) {
            let d = (0..3)
                .map(|a| (w[1].joints_world[0][a] - w[0].joints_world[0][a]).powi(2))
                .sum::<f32>()
                .sqrt();
            assert!(d < 0.2, "pelvis moved {d} m in one frame");
        }
        runs_differ |= run[0].clip != samples[0].clip
            || run[0].frame != samples[0].frame
            || run[0].yaw != samples[0].yaw;
    }
    assert!(runs_differ, "the second run must be a new draw");
    let bad = SampleConfig {
        sequence: Some(SequenceConfig { len: 0, fps: 30.0 }),
        ..Default::default()
    };
    let clips = dataset::load_clips(&mocap(), Split::TestUnseen).unwrap();
    let e = Generator::new(&rig, clips, Split::TestUnseen, 5, bad)
        .err()
        .unwrap();
    assert!(e.to_string().contains("sequence.len"), "{e}");
}
