//! BVH export (`pvhpose::bvh`) read back by the project's own BVH reader
//! (`pvhpose_synth::bvh`, an independent implementation of the format) and its forward
//! kinematics: a held-out clip's true joints come back within 1 cm, in a z-up and in a
//! y-down world; the engine's estimates of the same clip come back but for their bone
//! lengths changing from frame to frame, which a BVH's fixed offsets cannot follow.

use nalgebra::{Point3, Vector3};
use pvhpose::engine::{Engine, EngineOptions, Frame};
use pvhpose::rig::{grid_rotation_for, Axis};
use pvhpose::skeleton::{Pose, JOINTS, PARENTS};
use pvhpose::MatteView;
use pvhpose_synth::bvh::{Bvh, FkOptions, Units};
use pvhpose_synth::sample::{Generator, Sample};

fn clip(frames: usize, mattes: bool) -> (Generator, Vec<Sample>) {
    pvhpose_tests::held_out_run(31, frames, mattes)
}

/// Write `poses` (a world with `up`), read the file back, and return every joint's
/// error in metres (per frame) against the poses in the rig's z-up frame.
fn errors(poses: &[Pose], up: Axis, name: &str) -> Vec<[f64; 26]> {
    let path = std::env::temp_dir().join(format!("pvhpose-bvh-{}-{name}.bvh", std::process::id()));
    pvhpose::bvh::write(&path, poses, 30.0, up).unwrap();
    let bvh = Bvh::from_path(&path).unwrap();
    assert_eq!(bvh.num_frames(), poses.len());
    assert!((bvh.fps() - 30.0).abs() < 1e-4, "{} fps", bvh.fps());
    let index: Vec<usize> = JOINTS.iter().map(|n| bvh.find(n).unwrap()).collect();
    let to_zup = grid_rotation_for(up).inverse();
    let out = poses
        .iter()
        .enumerate()
        .map(|(f, pose)| {
            let got = bvh.positions(f, &FkOptions::new(Units::Metres)).unwrap();
            std::array::from_fn(|j| {
                let p = pose[j];
                let want = to_zup * Point3::new(p[0] as f64, p[1] as f64, p[2] as f64);
                (got[index[j]] - want).norm()
            })
        })
        .collect();
    let _ = std::fs::remove_file(&path);
    out
}

/// The largest and the mean of [`errors`].
fn round_trip(poses: &[Pose], up: Axis, name: &str) -> (f64, f64) {
    let e = errors(poses, up, name);
    let all: Vec<f64> = e.iter().flatten().copied().collect();
    (
        all.iter().copied().fold(0.0, f64::max),
        all.iter().sum::<f64>() / all.len() as f64,
    )
}

#[test]
fn true_joints_come_back_within_a_centimetre() {
    let (_, samples) = clip(60, false);
    let poses: Vec<Pose> = samples.iter().map(|s| s.joints_world).collect();
    // For the Blender check (tests/blender_bvh_check.py): the file and the joints it
    // should give, into the folder PVHPOSE_BVH_KEEP names.
    if let Some(dir) = std::env::var_os("PVHPOSE_BVH_KEEP") {
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        pvhpose::bvh::write(&dir.join("truth.bvh"), &poses, 30.0, Axis::PosZ).unwrap();
        let json = serde_json::json!({"joints": JOINTS, "frames": poses});
        std::fs::write(dir.join("truth.json"), json.to_string()).unwrap();
    }
    let (worst, mean) = round_trip(&poses, Axis::PosZ, "truth");
    println!(
        "held-out clip, z up: worst {:.2} mm, mean {:.3} mm",
        worst * 1e3,
        mean * 1e3
    );
    assert!(worst < 0.01, "worst {worst} m");
    // The same motion in a world whose up is -y (CMU Panoptic's), moved off the origin.
    let r = grid_rotation_for(Axis::NegY);
    let shift = Vector3::new(0.4, -1.0, 2.5);
    let turned: Vec<Pose> = poses
        .iter()
        .map(|p| {
            p.map(|q| {
                let w = r * Vector3::new(q[0] as f64, q[1] as f64, q[2] as f64) + shift;
                [w.x as f32, w.y as f32, w.z as f32]
            })
        })
        .collect();
    let (worst_y, _) = round_trip(&turned, Axis::NegY, "negy");
    println!("held-out clip, -y up: worst {:.2} mm", worst_y * 1e3);
    assert!(worst_y < 0.01, "worst {worst_y} m");
}

/// The engine's bones change length from frame to frame, a BVH's do not: each joint
/// may be off by how much the bones above it (up to the pelvis or the chest, whose
/// children carry positions) differ from their median lengths in that frame, and by
/// no more.
#[test]
fn the_engines_estimates_come_back_but_for_their_bone_length_changes() {
    let (gen, samples) = clip(30, true);
    let mut engine = Engine::new(gen.rig(), EngineOptions::default()).unwrap();
    let mut poses = Vec::new();
    for s in &samples {
        let views: Vec<MatteView> = gen
            .rig()
            .cameras()
            .iter()
            .zip(s.mattes.as_ref().unwrap())
            .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
            .collect();
        let people = engine.process(&Frame::new(&views)).unwrap();
        poses.push(people[0].joints);
    }
    let e = errors(&poses, Axis::PosZ, "engine");
    let len = |p: &Pose, j: usize| {
        let q = PARENTS[j].unwrap();
        (0..3)
            .map(|a| ((p[j][a] - p[q][a]) as f64).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let median: Vec<f64> = (0..26)
        .map(|j| {
            if j == 0 {
                return 0.0;
            }
            let mut l: Vec<f64> = poses.iter().map(|p| len(p, j)).collect();
            l.sort_by(f64::total_cmp);
            l[l.len() / 2]
        })
        .collect();
    let carries_position = |j: usize| matches!(PARENTS[j], None | Some(0) | Some(2));
    let (mut worst_excess, mut sum, mut n) = (f64::MIN, 0.0, 0);
    for (p, err) in poses.iter().zip(&e) {
        let mut bound = [0.0f64; 26];
        for j in 1..26 {
            let q = PARENTS[j].unwrap();
            bound[j] = bound[q]
                + if carries_position(j) {
                    0.0
                } else {
                    (len(p, j) - median[j]).abs()
                };
            worst_excess = worst_excess.max(err[j] - bound[j]);
        }
        worst_excess = worst_excess.max(err[0]);
        sum += err.iter().sum::<f64>();
        n += 26;
    }
    println!(
        "engine's estimates of the clip: mean {:.1} mm from the BVH, at most {:.2} mm beyond \
         their bone length changes",
        sum / n as f64 * 1e3,
        worst_excess * 1e3
    );
    assert!(worst_excess < 0.002, "{worst_excess} m beyond the bound");
}
