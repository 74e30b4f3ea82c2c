//! The motion library beyond the bundled layouts: a user's folder of BVH files with any
//! names (the family from the skeleton), the user's split rules, the new data sets
//! (karate, the iClone re-export), and what a degenerate skeleton is warned of.

use std::path::{Path, PathBuf};

use pvhpose::skeleton::Joint;
use pvhpose_synth::bvh::{Bvh, Units};
use pvhpose_synth::library::{self, Sources, Split, SplitRules};
use pvhpose_synth::retarget::{retarget_bvh, Family};

fn data(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(p)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pvhpose-library-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn copy(from: &Path, to: &Path) {
    std::fs::create_dir_all(to.parent().unwrap()).unwrap();
    std::fs::copy(from, to).unwrap();
}

#[test]
fn a_folder_of_bvh_files_is_read_whatever_their_names() {
    let root = tmp("user");
    copy(
        &data("mocap/cmu_fairmotion_01_01_60f.bvh"),
        &root.join("walks/my first walk.bvh"),
    );
    copy(
        &data("mocap/bandai1_walk_normal_001_60f.bvh"),
        &root.join("walks/b.bvh"),
    );
    // A skeleton no family knows: skipped, with the reason.
    let text = std::fs::read_to_string(data("mocap/cmu_fairmotion_01_01_60f.bvh")).unwrap();
    let renamed = text
        .replace("LeftUpLeg", "A1")
        .replace("RightUpLeg", "A2")
        .replace("LeftArm", "A3")
        .replace("RightArm", "A4")
        .replace("Spine", "A5")
        .replace("LeftLeg", "A6")
        .replace("RightLeg", "A7")
        .replace("LeftFoot", "A8")
        .replace("RightFoot", "A9")
        .replace("Hips", "A0");
    std::fs::write(root.join("walks/robot.bvh"), renamed).unwrap();
    std::fs::write(root.join("notes.txt"), "not motion").unwrap();

    let cat = Sources::one(&root).catalogue().unwrap();
    let paths: Vec<String> = cat
        .clips
        .iter()
        .map(|c| c.path.display().to_string())
        .collect();
    assert_eq!(paths, ["walks/b.bvh", "walks/my first walk.bvh"]);
    for c in &cat.clips {
        assert_eq!(c.dataset, "user");
        assert_eq!(c.actor, "walks");
        // Never trained on unless the user says so.
        assert_eq!(c.split, Split::TestUnseen);
        let m = library::load(c).unwrap();
        assert_eq!(m.frames.len(), 60);
    }
    let families: Vec<Family> = cat
        .clips
        .iter()
        .map(|c| library::load(c).unwrap().family)
        .collect();
    assert_eq!(families, [Family::Bandai, Family::CmuMotionBuilder]);
    assert_eq!(cat.skipped.len(), 1, "{:?}", cat.skipped);
    assert!(cat.skipped[0].contains("robot.bvh"), "{}", cat.skipped[0]);
    assert!(
        cat.skipped[0].contains("match none of the supported skeletons"),
        "{}",
        cat.skipped[0]
    );

    // The user names the split of their clips: a rule file, and rules on the command line.
    let mut rules = SplitRules::new();
    rules.push_arg("walks/b.bvh=train").unwrap();
    rules.extend(SplitRules::parse("# mine\n\n*walk*.bvh  validation\n", "splits.txt").unwrap());
    let cat = Sources {
        roots: vec![root.clone()],
        rules,
    }
    .catalogue()
    .unwrap();
    let splits: Vec<Split> = cat.clips.iter().map(|c| c.split).collect();
    assert_eq!(splits, [Split::Train, Split::Validation]);

    // A rule must match something.
    let mut rules = SplitRules::new();
    rules.push_arg("runs/*.bvh=train").unwrap();
    let e = Sources {
        roots: vec![root.clone()],
        rules,
    }
    .catalogue()
    .unwrap_err()
    .to_string();
    assert!(e.contains("`runs/*.bvh` matches no clip"), "{e}");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn split_files_with_mistakes_are_refused_with_the_line() {
    let e = SplitRules::parse("a.bvh train\nb.bvh\n", "s.txt")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("s.txt: line 2:"), "{e}");
    assert!(e.contains("expected `PATTERN SPLIT`"), "{e}");
    let e = SplitRules::parse("a.bvh trian\n", "s.txt")
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 1") && e.contains("`trian`"), "{e}");
    let e = SplitRules::parse("[a.bvh train\n", "s.txt")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 1") && e.contains("pattern `[a.bvh`"),
        "{e}"
    );
    let mut r = SplitRules::new();
    let e = r.push_arg("walks").unwrap_err().to_string();
    assert!(e.contains("expected PATTERN=SPLIT"), "{e}");
    let e = SplitRules::from_path(Path::new("/no/such/splits.txt"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("/no/such/splits.txt"), "{e}");
    assert!(Sources {
        roots: vec![],
        rules: SplitRules::new()
    }
    .catalogue()
    .is_err());
}

#[test]
fn the_new_data_sets_are_named_split_and_loaded() {
    let cat = library::catalogue(&data("mocap-extra")).unwrap();
    let got: Vec<(&str, &str, Split, u32)> = cat
        .iter()
        .map(|c| (c.dataset.as_str(), c.action.as_str(), c.split, c.skip))
        .collect();
    assert_eq!(
        got,
        [
            ("cmu-iclone", "02_05", Split::Train, 1),
            ("cmu-martial", "martial_09", Split::TestHard, 0)
        ]
    );
    // The iClone T-pose (frame 0) is dropped and the times start at 0.
    let m = library::load(&cat[0]).unwrap();
    assert_eq!(m.frames.len(), 59);
    assert_eq!(m.times[0], 0.0);
    assert!((m.fps() - 60.0).abs() < 0.1, "{}", m.fps());
    let full = retarget_bvh(
        &Bvh::from_path(data("mocap-extra/cmu_iclone_s01-07/002_05_60f.bvh")).unwrap(),
        Units::Centimetres,
    )
    .unwrap();
    let turn = library::clip_turn();
    let first: [f32; 3] = (turn * nalgebra::Vector3::from(full.frames[1][0])).into();
    assert_eq!(m.frames[0][0], first);
    // Whole clips are held out: every rule names an iClone clip id.
    for a in library::ICLONE_HARD
        .iter()
        .chain(library::ICLONE_VALIDATION)
    {
        assert!(a.len() == 5 && a.as_bytes()[2] == b'_', "{a}");
        assert_ne!(*a, "05_20", "the same take as training's CMU 05_20");
    }
}

/// A skeleton whose `Head` end site has zero length, or whose hands have no fingers, is
/// retargeted with a warning that says what was assumed, and the assumed joints are
/// where a whole skeleton puts them (within a few centimetres).
#[test]
fn degenerate_skeletons_are_warned_of() {
    let path = data("mocap/cmu_fairmotion_01_01_60f.bvh");
    let text = std::fs::read_to_string(&path).unwrap();
    let whole = retarget_bvh(&Bvh::parse(&text).unwrap(), Units::Cmu).unwrap();
    assert!(whole.warnings.is_empty(), "{:?}", whole.warnings);

    // The Head end site's offset zeroed.
    let site = "OFFSET 0.03720 1.77044 -0.06241";
    assert!(text.contains(site));
    let flat = text.replace(site, "OFFSET 0.00000 0.00000 0.00000");
    let m = retarget_bvh(&Bvh::parse_named(&flat, "flat.bvh").unwrap(), Units::Cmu).unwrap();
    assert_eq!(m.warnings.len(), 1, "{:?}", m.warnings);
    assert!(
        m.warnings[0].starts_with("flat.bvh: the `Head` end site is zero-length"),
        "{}",
        m.warnings[0]
    );
    let crown = |p: &pvhpose::skeleton::Pose| p[Joint::HeadTop as usize];
    for (a, b) in whole.frames.iter().zip(&m.frames) {
        let d: f32 = (0..3)
            .map(|k| (crown(a)[k] - crown(b)[k]).powi(2))
            .sum::<f32>()
            .sqrt();
        assert!(d < 0.02, "crown {d} m from the end site's");
        // The rest is untouched.
        assert_eq!(a[Joint::Head as usize], b[Joint::Head as usize]);
    }
    // Taken at the zero-length site, the crown was the head joint itself: 10 cm short.
    // The fallback keeps the head's height (crown above the neck) within 2 cm.
    let top =
        |p: &pvhpose::skeleton::Pose| p[Joint::HeadTop as usize][2] - p[Joint::Neck as usize][2];
    assert!((top(&whole.frames[0]) - top(&m.frames[0])).abs() < 0.02);

    // No fingers on the left hand.
    let fingerless = text.replace("JOINT LFingers", "JOINT LDigits");
    let m = retarget_bvh(
        &Bvh::parse_named(&fingerless, "hands.bvh").unwrap(),
        Units::Cmu,
    )
    .unwrap();
    assert_eq!(m.warnings.len(), 1, "{:?}", m.warnings);
    assert!(
        m.warnings[0].contains("`LFingers` or `LeftHandIndex1`")
            && m.warnings[0].contains("`l_hand_tip` assumed straight along the forearm"),
        "{}",
        m.warnings[0]
    );
    let tip = |p: &pvhpose::skeleton::Pose| p[Joint::LHandTip as usize];
    let d: f32 = (0..3)
        .map(|k| (tip(&whole.frames[0])[k] - tip(&m.frames[0])[k]).powi(2))
        .sum::<f32>()
        .sqrt();
    assert!(d < 0.12, "hand tip {d} m away");
}
