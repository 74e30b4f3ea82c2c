//! Shared checks for the mocap tests: does a retargeted motion look like a human body?
#![allow(dead_code)]

use std::path::PathBuf;

use pvhpose::skeleton::{Joint, Pose};
use pvhpose_synth::retarget::Motion26;

/// The repository's fixtures, `tests/data/mocap`.
pub fn repo_mocap() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mocap")
}

/// The shared data set, `/work/shared/data/mocap` on the development machines: present or not.
pub fn shared_mocap() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/data/mocap"
    ))
}

fn d(p: &Pose, a: Joint, b: Joint) -> f64 {
    let (a, b) = (p[a.index()], p[b.index()]);
    (0..3)
        .map(|k| (a[k] as f64 - b[k] as f64).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// What [`check_motion`] measured.
#[derive(Debug, Clone, Copy)]
pub struct Stats {
    pub upper_arm: f64,
    pub forearm: f64,
    pub thigh: f64,
    pub shin: f64,
    /// Max over frames of `head_top.z - lowest foot joint z`.
    pub height: f64,
    /// Min over frames of the lowest foot joint's z.
    pub floor: f64,
    /// Posture-free height: the crown-to-ankle chain (head_top, head, neck, chest, spine,
    /// pelvis, thigh, shin) plus the lowest ankle height above the lowest foot point.
    pub chain_height: f64,
    /// Knee-axis chirality in [-1, 1]: `sum k . w / sum |k| |w|` over frames and legs,
    /// with `k = thigh x shin` (a flexed knee's axis points to the subject's left) and
    /// `w = l_hip - r_hip`. Near 1 when the `l_` joints are on the subject's left,
    /// whatever the facing or posture.
    pub chirality: f64,
}

/// Checks a motion against human ranges; `Err` says which check failed and by how much.
pub fn check_motion(m: &Motion26, stand_range: (f64, f64)) -> Result<Stats, String> {
    use Joint::*;
    if m.frames.is_empty() {
        return Err("no frames".into());
    }
    for (f, p) in m.frames.iter().enumerate() {
        for (j, q) in p.iter().enumerate() {
            if !q.iter().all(|v| v.is_finite()) {
                return Err(format!("frame {f}: joint {j} is not finite: {q:?}"));
            }
        }
    }
    let p0 = &m.frames[0];
    let pairs = [
        (
            "upper arm",
            LShoulder,
            LElbow,
            RShoulder,
            RElbow,
            0.22,
            0.40,
        ),
        ("forearm", LElbow, LWrist, RElbow, RWrist, 0.12, 0.35),
        ("thigh", LHip, LKnee, RHip, RKnee, 0.30, 0.55),
        ("shin", LKnee, LAnkle, RKnee, RAnkle, 0.30, 0.55),
    ];
    let mut lens = [0.0; 4];
    for (k, (name, a, b, c, e, lo, hi)) in pairs.iter().enumerate() {
        let (l, r) = (d(p0, *a, *b), d(p0, *c, *e));
        if !(l >= *lo && l <= *hi && r >= *lo && r <= *hi) {
            return Err(format!(
                "{name}: left {l:.3} m, right {r:.3} m; expected {lo}-{hi} m"
            ));
        }
        if (l - r).abs() > 0.03 {
            return Err(format!(
                "{name}: left {l:.3} m vs right {r:.3} m differ by > 3 cm"
            ));
        }
        for (f, p) in m.frames.iter().enumerate() {
            let (lf, rf) = (d(p, *a, *b), d(p, *c, *e));
            if (lf - l).abs() > 0.005 || (rf - r).abs() > 0.005 {
                return Err(format!(
                    "{name}: frame {f} length {lf:.4}/{rf:.4} m vs {l:.4}/{r:.4} m in frame 0: not rigid"
                ));
            }
        }
        lens[k] = 0.5 * (l + r);
    }
    let mut height = f64::MIN;
    let mut floor = f64::MAX;
    let (mut chir, mut chir_w) = (0.0, 0.0);
    let mut ankle_h = f64::MAX;
    for p in &m.frames {
        let low = [LAnkle, RAnkle, LToe, RToe]
            .iter()
            .map(|j| p[j.index()][2] as f64)
            .fold(f64::MAX, f64::min);
        floor = floor.min(low);
        height = height.max(p[HeadTop.index()][2] as f64 - low);
        let ankle_low = (p[LAnkle.index()][2] as f64).min(p[RAnkle.index()][2] as f64);
        ankle_h = ankle_h.min(ankle_low - low);
        let g = |j: Joint| {
            let q = p[j.index()];
            [q[0] as f64, q[1] as f64, q[2] as f64]
        };
        let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
        let w = sub(g(LHip), g(RHip));
        let wn = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        for (hip, knee, ankle) in [(LHip, LKnee, LAnkle), (RHip, RKnee, RAnkle)] {
            let t = sub(g(knee), g(hip));
            let s = sub(g(ankle), g(knee));
            let k = [
                t[1] * s[2] - t[2] * s[1],
                t[2] * s[0] - t[0] * s[2],
                t[0] * s[1] - t[1] * s[0],
            ];
            chir += k[0] * w[0] + k[1] * w[1] + k[2] * w[2];
            chir_w += (k[0] * k[0] + k[1] * k[1] + k[2] * k[2]).sqrt() * wn;
        }
    }
    let chir = if chir_w > 0.0 { chir / chir_w } else { 0.0 };
    let chain_height = [
        (HeadTop, Head),
        (Head, Neck),
        (Neck, Chest),
        (Chest, Spine),
        (Spine, Pelvis),
    ]
    .iter()
    .map(|(a, b)| d(p0, *a, *b))
    .sum::<f64>()
        + lens[2]
        + lens[3]
        + ankle_h;
    let stats = Stats {
        upper_arm: lens[0],
        forearm: lens[1],
        thigh: lens[2],
        shin: lens[3],
        height,
        floor,
        chain_height,
        chirality: chir,
    };
    if !(height >= stand_range.0 && height <= stand_range.1) {
        return Err(format!(
            "standing height (max over frames of head_top z - lowest foot z) {height:.3} m; expected {}-{} m ({stats:?})",
            stand_range.0, stand_range.1
        ));
    }
    if !(1.3..=2.1).contains(&chain_height) {
        return Err(format!(
            "crown-to-floor chain length {chain_height:.3} m; expected 1.3-2.1 m ({stats:?})"
        ));
    }
    if floor.abs() > 0.2 {
        return Err(format!(
            "lowest foot joint at z = {floor:.3} m; expected within 0.2 m of the floor z = 0"
        ));
    }
    if chir <= 0.5 {
        return Err(format!(
            "left/right: knee-axis chirality {chir:.2}; expected > 0.5 (l_ joints on the subject's left)"
        ));
    }
    Ok(stats)
}

/// The new motion of the shared data set, `shared/data/mocap-extra`: present or not.
pub fn shared_mocap_extra() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/data/mocap-extra"
    ))
}
