//! Forward kinematics checked by hand on `tests/data/mocap/handcheck.bvh`, and bad input:
//! every error says what and where, and nothing panics.

mod common;

use common::repo_mocap;
use nalgebra::Point3;
use pvhpose::Axis;
use pvhpose_synth::bvh::{Bvh, Channel, FkOptions, Units};
use pvhpose_synth::retarget::{
    retarget_bvh, retarget_deepmimic, BvhRetarget, DeepMimicCharacter, DeepMimicMotion,
};
use pvhpose_synth::Error;

fn handcheck_text() -> String {
    std::fs::read_to_string(repo_mocap().join("handcheck.bvh")).expect("handcheck.bvh")
}

fn assert_close(got: Point3<f64>, want: [f64; 3], what: &str) {
    for k in 0..3 {
        assert!(
            (got[k] - want[k]).abs() < 1e-9,
            "{what}: got {got:?}, want {want:?}"
        );
    }
}

/// The arithmetic, with `R0 = Rz(90) = [[0,-1,0],[1,0,0],[0,0,1]]` (columns: images of
/// x, y, z) and `c = cos 30 = sqrt(3)/2`, `s = sin 30 = 1/2`. Frame 0:
///
/// - Hips: position channels `(1, 2, 3)`; `Zrotation Xrotation Yrotation = 90 0 0`, so
///   `R0 = Rz(90)`. Position `(1, 2, 3)`.
/// - Chest: `OFFSET 0 10 0`: `R0 (0, 10, 0) = (-10, 0, 0)`, position `(-9, 2, 3)`.
///   `Xrotation Yrotation Zrotation = 90 90 0`: local `Rx(90) Ry(90) = [[0,0,1],[1,0,0],
///   [0,1,0]]` (listed order; `Ry Rx` would be `[[0,1,0],[0,0,-1],[-1,0,0]]`), world
///   `R1 = R0 Rx Ry = [[-1,0,0],[0,0,1],[0,1,0]]`.
/// - Arm: `OFFSET 3 0 0`: `R1 (3, 0, 0) = (-3, 0, 0)`, position `(-12, 2, 3)`.
///   `Zrotation Yrotation Xrotation = 30 0 0`: `R2 = R1 Rz(30)`, whose first column is
///   `R1 (c, s, 0) = (-c, 0, s)`.
/// - Arm's end site: `OFFSET 4 0 0`: `R2 (4, 0, 0) = (-4c, 0, 4s) = (-2 sqrt 3, 0, 2)`,
///   position `(-12 - 2 sqrt 3, 2, 5)`.
/// - Leg (position channels on a non-root joint, interleaved with rotations): `Zrotation
///   Yposition Xrotation Xposition Yrotation Zposition = 180 -1 0 2 0 0`. The position
///   channels replace the `OFFSET 7 7 7`: local translation `(2, -1, 0)`, `R0 (2, -1, 0) =
///   (1, 2, 0)`, position `(2, 4, 3)`. `R4 = R0 Rz(180) = Rz(270) = [[0,1,0],[-1,0,0],
///   [0,0,1]]`.
/// - Leg's end site: `OFFSET 0 -5 0`: `R4 (0, -5, 0) = (-5, 0, 0)`, position `(-3, 4, 3)`.
///
/// Frame 1 (all zeros): Hips at the origin, Chest `(0, 10, 0)`, Arm `(3, 10, 0)`, its end
/// `(7, 10, 0)`, Leg at the origin (its zero position channels replace the offset), its
/// end `(0, -5, 0)`.
#[test]
fn handcheck_fk() {
    let bvh = Bvh::parse(&handcheck_text()).expect("parse");
    assert_eq!(
        bvh.joint_names(),
        ["Hips", "Chest", "Arm", "Arm/end", "Leg", "Leg/end"]
    );
    assert_eq!(bvh.num_frames(), 2);
    assert_eq!(bvh.num_channels(), 18);
    assert!((bvh.fps() - 25.0).abs() < 1e-12);
    assert_eq!(bvh.offsets()[4], nalgebra::Vector3::new(7.0, 7.0, 7.0));
    assert_eq!(
        bvh.joints()[4].channels,
        [
            Channel::Zrotation,
            Channel::Yposition,
            Channel::Xrotation,
            Channel::Xposition,
            Channel::Yrotation,
            Channel::Zposition
        ]
    );
    assert_eq!(bvh.joints()[2].parent, Some(1));
    assert!(bvh.joints()[3].end_site);
    assert_eq!(bvh.end_site_of(2), Some(3));

    let raw = FkOptions::raw();
    let r3 = 3f64.sqrt();
    let want0 = [
        [1.0, 2.0, 3.0],
        [-9.0, 2.0, 3.0],
        [-12.0, 2.0, 3.0],
        [-12.0 - 2.0 * r3, 2.0, 5.0],
        [2.0, 4.0, 3.0],
        [-3.0, 4.0, 3.0],
    ];
    let got0 = bvh.positions(0, &raw).expect("fk");
    for (j, (g, w)) in got0.iter().zip(want0.iter()).enumerate() {
        assert_close(*g, *w, &format!("frame 0 joint {j}"));
    }
    let want1 = [
        [0.0, 0.0, 0.0],
        [0.0, 10.0, 0.0],
        [3.0, 10.0, 0.0],
        [7.0, 10.0, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, -5.0, 0.0],
    ];
    let got1 = bvh.positions(1, &raw).expect("fk");
    for (j, (g, w)) in got1.iter().zip(want1.iter()).enumerate() {
        assert_close(*g, *w, &format!("frame 1 joint {j}"));
    }

    // World rotation of Chest in frame 0.
    let mut poses = Vec::new();
    bvh.fk_into(0, &raw, &mut poses).expect("fk");
    let r1 = [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]];
    for (i, want) in r1.iter().enumerate() {
        for (j, w) in want.iter().enumerate() {
            let got = poses[1].rotation[(i, j)];
            assert!((got - w).abs() < 1e-12, "R1[{i}][{j}]: got {got}, want {w}");
        }
    }

    // Centimetres and the BVH's y up, brought to z up as the SDK takes a y-up rig's
    // world into its grid frame: (x, y, z) -> 0.01 (z, x, y).
    let m = bvh
        .positions(0, &FkOptions::new(Units::Centimetres))
        .expect("fk");
    for (g, w) in m.iter().zip(want0.iter()) {
        assert_close(*g, [0.01 * w[2], 0.01 * w[0], 0.01 * w[1]], "y-up cm");
    }
    // Declaring z up keeps the axes.
    let m = bvh
        .positions(0, &FkOptions::new(Units::Centimetres).with_up(Axis::PosZ))
        .expect("fk");
    for (g, w) in m.iter().zip(want0.iter()) {
        assert_close(*g, [0.01 * w[0], 0.01 * w[1], 0.01 * w[2]], "z-up cm");
    }
    // All frames at once, frame-major.
    let all = bvh.all_positions(&raw).expect("fk");
    assert_eq!(all.len(), 12);
    assert_close(all[6 + 3], want1[3], "all_positions");
}

#[test]
fn partial_position_channels_and_rotation_only_root() {
    // A root with one position channel keeps the other offset components; a joint with no
    // channels at all is a fixed offset.
    let text = "HIERARCHY\nROOT r\n{\n OFFSET 1 5 2\n CHANNELS 2 Yposition Yrotation\n \
                JOINT fixed\n {\n  OFFSET 0 0 3\n  End Site\n  {\n   OFFSET 1 0 0\n  }\n }\n}\n\
                MOTION\nFrames: 1\nFrame Time: 0.5\n7 90\n";
    let bvh = Bvh::parse(text).expect("parse");
    let p = bvh.positions(0, &FkOptions::raw()).expect("fk");
    assert_close(p[0], [1.0, 7.0, 2.0], "root");
    // Ry(90) maps z to x and x to -z.
    assert_close(p[1], [4.0, 7.0, 2.0], "fixed");
    assert_close(p[2], [4.0, 7.0, 1.0], "end");
    // Lower-case channel names and `{` on the JOINT line are accepted.
    let text = text
        .replace("Yrotation", "yROTATION")
        .replace(" JOINT fixed\n {", " JOINT fixed {");
    let bvh2 = Bvh::parse(&text).expect("parse variant");
    assert_eq!(bvh2.positions(0, &FkOptions::raw()).expect("fk"), p);
}

fn err(text: &str) -> String {
    match Bvh::parse(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn truncated_files() {
    let t = handcheck_text();
    // Inside the hierarchy: Arm is open.
    let cut = &t[..t.find("      End Site").expect("marker")];
    let e = err(cut);
    assert!(e.contains("truncated file"), "{e}");
    assert!(e.contains("joint `Arm` (line 10) is not closed"), "{e}");
    // No MOTION.
    let e = err(&t[..t.find("MOTION").expect("marker")]);
    assert!(e.contains("truncated file: no MOTION section"), "{e}");
    // MOTION without Frame Time.
    let e = err(&t[..t.find("Frame Time").expect("marker")]);
    assert!(
        e.contains("truncated file: the MOTION section ends before `Frame Time: t`"),
        "{e}"
    );
    // One frame line missing.
    let last = t.trim_end().rfind('\n').expect("lines");
    let e = err(&t[..last]);
    assert!(
        e.contains(
            "line 32: truncated file: `Frames: 2` declared but the file ends after 1 frame lines"
        ),
        "{e}"
    );
    assert!(matches!(
        Bvh::parse(&t[..last]),
        Err(Error::Truncated { line: 32, .. })
    ));
    // Empty file.
    let e = err("");
    assert!(e.contains("truncated file"), "{e}");
}

#[test]
fn malformed_numbers() {
    let t = handcheck_text();
    let e = err(&t.replace("OFFSET 3 0 0", "OFFSET 3 O 0"));
    assert_eq!(
        e,
        "<memory>: line 12: OFFSET of `Arm`: `O`; expected a finite number within +-1000000"
    );
    let e = err(&t.replace("1 2 3 90 0 0", "1 2 3 9O 0 0"));
    assert_eq!(
        e,
        "<memory>: line 32: frame 0, value 4 (channel Zrotation of joint `Hips`): `9O`; expected a finite number within +-1000000"
    );
    let e = err(&t.replace("1 2 3 90 0 0", "1 2 nan 90 0 0"));
    assert!(e.contains("`nan`; expected a finite number"), "{e}");
    // Values no body or motion can have (an outside probe's 1e20 and 1e308).
    for huge in ["1e20", "1e308", "-2e6"] {
        let e = err(&t.replace("OFFSET 3 0 0", &format!("OFFSET {huge} 0 0")));
        assert!(
            e.contains("expected a finite number within +-1000000"),
            "{e}"
        );
        let e = err(&t.replace("1 2 3 90 0 0", &format!("1 2 {huge} 90 0 0")));
        assert!(
            e.contains("expected a finite number within +-1000000"),
            "{e}"
        );
    }
    let e = err(&t.replace("Frame Time: 0.04", "Frame Time: 1e-300"));
    assert!(e.contains("must be 0.0001 to 10 seconds"), "{e}");
    let e = err(&t.replace("Frames: 2", "Frames: two"));
    assert!(
        e.contains("line 30: `Frames:` must be followed by a whole number of frames, found `two`"),
        "{e}"
    );
    let e = err(&t.replace("Frame Time: 0.04", "Frame Time: -1"));
    assert!(
        e.contains("`Frame Time:` must be 0.0001 to 10 seconds"),
        "{e}"
    );
}

#[test]
fn frame_with_missing_values() {
    let t = handcheck_text();
    let bad = t.replace(
        "0 0 0 0 0 0   0 0 0   0 0 0   0 0 0 0 0 0",
        "0 0 0 0 0 0   0 0 0   0 0 0   0 0 0 0 0",
    );
    let e = err(&bad);
    assert_eq!(
        e,
        "<memory>: line 33: frame 1 has 17 values, expected 18 (one per channel declared in the HIERARCHY)"
    );
    assert!(matches!(
        Bvh::parse(&bad),
        Err(Error::FrameLength {
            line: 33,
            frame: 1,
            got: 17,
            expected: 18,
            ..
        })
    ));
    let e = err(&format!("{t}0 0 0\n"));
    assert!(
        e.contains("line 34: more frame lines than the 2 declared"),
        "{e}"
    );
}

#[test]
fn unknown_channel_and_structure() {
    let t = handcheck_text();
    let e = err(&t.replace(
        "Zrotation Yrotation Xrotation",
        "Zrotation Wrotation Xrotation",
    ));
    assert!(
        e.starts_with(
            "<memory>: line 13: joint `Arm`: unknown channel `Wrotation`; expected one of"
        ),
        "{e}"
    );
    let e = err(&t.replace("HIERARCHY", "HIERARCHIE"));
    assert!(e.contains("line 1: expected `HIERARCHY`"), "{e}");
    let e = err(&t.replace("JOINT Leg", "JOINT Chest"));
    assert!(
        e.contains("joint name `Chest` is used twice (lines 6 and 20)"),
        "{e}"
    );
    let e = err(&t.replace("    OFFSET 0 10 0\n", ""));
    assert!(e.contains("`Chest` (line 6) has no OFFSET"), "{e}");
    let e = err(&t.replacen("CHANNELS 3", "CHANNELS 9", 1));
    assert!(
        e.contains("expected a channel count 0 to 6, found `9`"),
        "{e}"
    );
}

#[test]
fn skeleton_lacking_a_needed_joint() {
    let path = repo_mocap().join("bandai1_walk_normal_001_60f.bvh");
    let t = std::fs::read_to_string(&path).expect("fixture");
    let bvh = Bvh::parse_named(&t.replace("JOINT Toes_L", "JOINT ToesL"), "bandai.bvh")
        .expect("still a valid BVH");
    let e = retarget_bvh(&bvh, Units::Centimetres).expect_err("no Toes_L");
    assert_eq!(
        e.to_string(),
        "bandai.bvh: skeleton `Bandai-Namco (22 joints)` has no joint `Toes_L`, needed for canonical joint `l_toe`"
    );
    // CMU MotionBuilder: either finger name will do; neither is an error naming both.
    let path = repo_mocap().join("cmu_fairmotion_01_01_60f.bvh");
    let t = std::fs::read_to_string(&path).expect("fixture");
    // Without fingers the hand is assumed along the forearm, with a warning naming both.
    let bvh = Bvh::parse(&t.replace("JOINT RFingers", "JOINT RFinger")).expect("valid");
    let rt = BvhRetarget::new(&bvh).expect("retargets without fingers");
    assert_eq!(
        rt.warnings(),
        ["<memory>: no `RFingers` or `RightHandIndex1`: `r_hand_tip` assumed straight along the forearm"]
    );
    // Not a known skeleton at all.
    let bvh = Bvh::parse(&handcheck_text()).expect("parse");
    let e = BvhRetarget::new(&bvh).expect_err("unknown").to_string();
    assert!(e.contains("match none of the supported skeletons"), "{e}");
    assert!(e.contains("Hips, Chest, Arm, Leg"), "{e}");
}

#[test]
fn deepmimic_bad_input() {
    let dir = repo_mocap();
    let ch = DeepMimicCharacter::from_path(dir.join("deepmimic_humanoid3d_character.txt"))
        .expect("character");
    assert_eq!(ch.frame_len(), 44);
    let text = std::fs::read_to_string(dir.join("deepmimic_humanoid3d_walk.txt")).expect("walk");
    // Drop the last value of the third keyframe.
    let mut starts = text.match_indices("\n[").map(|(i, _)| i);
    // The first match opens the `Frames` array, the next ones open keyframes 0, 1, 2.
    let third = starts.nth(3).expect("3 frames");
    let end = third + text[third..].find(']').expect("]");
    let comma = third + text[third..end].rfind(',').expect(",");
    let bad = format!("{}{}", &text[..comma], &text[end..]);
    let mo = DeepMimicMotion::parse_named(&bad, "walk.txt").expect("valid JSON");
    let e = retarget_deepmimic(&ch, &mo)
        .expect_err("43 values")
        .to_string();
    let line = 1 + bad[..third + 1].matches('\n').count();
    assert_eq!(
        e,
        format!("walk.txt: line {line}: frame 2 has 43 values, expected 44 (one per channel declared in the HIERARCHY)")
    );
    // Truncated JSON.
    let e = DeepMimicMotion::parse_named(&text[..text.len() / 2], "walk.txt")
        .expect_err("truncated")
        .to_string();
    assert!(e.contains("truncated file: JSON ends early"), "{e}");
    // A character without the head sphere the crown rule needs.
    let ctext = std::fs::read_to_string(dir.join("deepmimic_humanoid3d_character.txt")).expect("c");
    let bad = ctext.replacen(
        "\"Name\": \"neck\",\n\t\t\t\"Shape\": \"sphere\"",
        "\"Name\": \"neck\",\n\t\t\t\"Shape\": \"box\"",
        1,
    );
    assert_ne!(
        bad, ctext,
        "the fixture's neck body is no longer where the test expects it"
    );
    let e = DeepMimicCharacter::parse_named(&bad, "c.txt")
        .expect_err("no head")
        .to_string();
    assert!(e.contains("no joint `BodyDefs `neck` (sphere)`"), "{e}");
}

/// DeepMimic FK by hand: identity rotations except the right knee at -90 degrees. The
/// humanoid is y up with x forward and z to the right; the world is z up, `(x, y, z) ->
/// (z, x, y)` (the SDK's rotation, as for BVH): forward is world +y, right is world +x.
/// Root at height 0.9; chest 0.236151 above it, neck 0.223894 above that; right hip at
/// z = +0.084887 (to the right, so world x = +0.084887); right knee 0.421546 below the hip;
/// the ankle's offset `(0, -0.40987, 0)` turned by `Rz(-90)` is `(-0.40987, 0, 0)`: straight
/// back, world `(0, -0.40987, 0)`. The right ball of the foot, `(0.0857, -0.0225, 0)` in the
/// ankle frame (73 % of the 0.177 m foot box from the heel), turned by `Rz(-90)`, is
/// `(-0.0225, -0.0857, 0)`: world `(0, -0.0225, -0.0857)` from the ankle. The crown is
/// `0.175 + 0.205 / 2 = 0.2775` above the neck.
#[test]
fn deepmimic_fk_by_hand() {
    let dir = repo_mocap();
    let ch = DeepMimicCharacter::from_path(dir.join("deepmimic_humanoid3d_character.txt"))
        .expect("character");
    let q = [1.0, 0.0, 0.0, 0.0];
    let mut f = vec![0.1, 0.0, 0.9, 0.0];
    f.extend(q); // root
    f.extend(q); // chest
    f.extend(q); // neck
    f.extend(q); // right hip
    f.push(-std::f64::consts::FRAC_PI_2); // right knee
    f.extend(q); // right ankle
    f.extend(q); // right shoulder
    f.push(0.0); // right elbow
    f.extend(q); // left hip
    f.push(0.0); // left knee
    f.extend(q); // left ankle
    f.extend(q); // left shoulder
    f.push(0.0); // left elbow
    assert_eq!(f.len(), 44);
    let mut poses = Vec::new();
    ch.fk_into(&f, &mut poses).expect("fk");
    let names: Vec<_> = ch.joints().iter().map(|j| j.name.as_str()).collect();
    let at = |n: &str| poses[names.iter().position(|m| *m == n).expect(n)].position;
    assert_close(at("root"), [0.0, 0.0, 0.9], "root");
    assert_close(at("neck"), [0.0, 0.0, 0.9 + 0.236151 + 0.223894], "neck");
    assert_close(at("right_hip"), [0.084887, 0.0, 0.9], "right_hip");
    assert_close(
        at("right_knee"),
        [0.084887, 0.0, 0.9 - 0.421546],
        "right_knee",
    );
    assert_close(
        at("right_ankle"),
        [0.084887, -0.40987, 0.9 - 0.421546],
        "right_ankle",
    );
    assert_close(
        at("left_ankle"),
        [-0.084887, 0.0, 0.9 - 0.421546 - 0.40987],
        "left_ankle",
    );
    let text = format!("{{\"Loop\": \"none\", \"Frames\": [{f:?}, {f:?}]}}");
    let mo = DeepMimicMotion::parse_named(&text, "hand").expect("motion");
    let m = retarget_deepmimic(&ch, &mo).expect("retarget");
    assert_eq!(m.times, [0.0, 0.1]);
    let p = m.frames[0];
    let g = |j: pvhpose::skeleton::Joint| {
        let v = p[j.index()];
        [v[0] as f64, v[1] as f64, v[2] as f64]
    };
    use pvhpose::skeleton::Joint as J;
    let tol = |a: [f64; 3], b: [f64; 3], w: &str| {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-6, "{w}: {a:?} vs {b:?}");
        }
    };
    // 73 % of the 0.177 m foot box (centred 0.045 ahead of the ankle) from the heel.
    let ball = 0.045 - 0.5 * 0.177 + 0.73 * 0.177;
    tol(g(J::Pelvis), [0.0, 0.0, 0.9], "pelvis");
    tol(
        g(J::HeadTop),
        [0.0, 0.0, 0.9 + 0.460045 + 0.2775],
        "head_top",
    );
    tol(
        g(J::RToe),
        [0.084887, -0.40987 - 0.0225, 0.9 - 0.421546 - ball],
        "r_toe",
    );
}

/// Every prefix of a valid file, and many single-byte corruptions of it, give `Ok` or a
/// typed error: never a panic.
#[test]
fn no_panic_on_damaged_input() {
    let t = handcheck_text();
    for cut in 0..t.len() {
        let _ = Bvh::parse(&t[..cut]).map(|b| b.all_positions(&FkOptions::raw()));
    }
    let bytes = t.as_bytes();
    let alphabet = b" \n{}-.e0123456789xXOFSETCHANLJIMWROTDnai";
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..4000 {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        let mut b = bytes.to_vec();
        let i = (seed % b.len() as u64) as usize;
        b[i] = alphabet[((seed >> 32) % alphabet.len() as u64) as usize];
        let s = String::from_utf8_lossy(&b);
        if let Ok(bvh) = Bvh::parse(&s) {
            let _ = bvh.all_positions(&FkOptions::new(Units::Cmu));
            let _ = BvhRetarget::new(&bvh);
        }
    }
    // Out-of-range frame and a bad scale are errors too.
    let bvh = Bvh::parse(&t).expect("parse");
    let e = bvh
        .positions(2, &FkOptions::raw())
        .expect_err("frame 2")
        .to_string();
    assert!(
        e.contains("2 is out of range; `<memory>` has 2 frames"),
        "{e}"
    );
    let e = bvh
        .positions(0, &FkOptions::new(Units::Scale(0.0)))
        .expect_err("scale 0")
        .to_string();
    assert!(e.contains("invalid `scale`"), "{e}");
}
