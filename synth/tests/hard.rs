//! The hard cases: augmented poses and the checks that keep them human, props in the
//! mattes, absent cameras, children and large adults, the test-hard split.

use std::path::PathBuf;

use pvhpose::skeleton::{Joint, Pose};
use pvhpose_synth::augment::{self, Implausible};
use pvhpose_synth::dataset::{self, load_sources};
use pvhpose_synth::faults::FaultProfile;
use pvhpose_synth::library::{Sources, Split};
use pvhpose_synth::rigs;
use pvhpose_synth::rng::rng_for;
use pvhpose_synth::sample::{Generator, SampleConfig, Scene, SequenceConfig};
use pvhpose_synth::subject::{
    Bodies, Subject, HARD_BASE, HARD_CHILDREN, HARD_SUBJECTS, SEEN_HARD_BASE, SEEN_HARD_CHILDREN,
    SEEN_HARD_SUBJECTS,
};

fn data(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(p)
}

fn frames(split: Split) -> Vec<Pose> {
    let s = Sources {
        roots: vec![data("mocap"), data("mocap-extra")],
        rules: Default::default(),
    };
    load_sources(&s, split)
        .unwrap()
        .clips
        .into_iter()
        .flat_map(|c| c.frames)
        .collect()
}

fn j(p: &Pose, j: Joint) -> [f32; 3] {
    p[j as usize]
}

#[test]
fn real_frames_pass_the_plausibility_checks() {
    let mut all = frames(Split::Train);
    all.extend(frames(Split::TestUnseen));
    all.extend(frames(Split::TestHard));
    let failed: Vec<Implausible> = all
        .iter()
        .filter_map(|p| {
            let mut q = *p;
            augment::floor(&mut q);
            augment::check(&q).err()
        })
        .collect();
    println!(
        "{} of {} real frames fail: {:?}",
        failed.len(),
        all.len(),
        &failed[..failed.len().min(5)]
    );
    assert!(all.len() > 300);
    assert!(
        failed.len() * 50 < all.len(),
        "{} of {} real frames judged implausible",
        failed.len(),
        all.len()
    );
}

#[test]
fn implausible_poses_are_rejected() {
    let base = {
        let mut p = frames(Split::TestUnseen)[10];
        augment::floor(&mut p);
        p
    };
    augment::check(&base).expect("a walking frame is plausible");

    // Through the floor: the whole body lowered 10 cm.
    let mut p = base;
    p.iter_mut().for_each(|q| q[2] -= 0.1);
    assert!(matches!(
        augment::check(&p),
        Err(Implausible::ThroughFloor { .. })
    ));

    // The left shin through the right one: the left knee and ankle moved onto the right
    // leg's line.
    let mut p = base;
    p[Joint::LKnee as usize] = j(&base, Joint::RKnee);
    p[Joint::LAnkle as usize] = j(&base, Joint::RAnkle);
    p[Joint::LKnee as usize][1] += 0.01;
    match augment::check(&p) {
        Err(Implausible::Crossing { a, b, .. }) => {
            assert!(a.contains("knee") || b.contains("knee"), "{a} {b}")
        }
        e => panic!("{e:?}"),
    }

    // A forearm through the trunk: the left wrist put beyond the trunk's axis, so that
    // the forearm passes through the middle of the pelvis-to-neck line.
    let mut p = base;
    let (pelvis, neck, elbow) = (
        j(&base, Joint::Pelvis),
        j(&base, Joint::Neck),
        j(&base, Joint::LElbow),
    );
    p[Joint::LWrist as usize] = [0, 1, 2].map(|k| pelvis[k] + neck[k] - elbow[k]);
    assert!(
        matches!(augment::check(&p), Err(Implausible::Crossing { .. })),
        "{:?}",
        augment::check(&p)
    );

    // A knee bent forwards: the shin swung to the front by 60 degrees about the knee's
    // side axis.
    let mut p = base;
    let fwd = {
        let l = j(&base, Joint::LHip);
        let r = j(&base, Joint::RHip);
        let across = nalgebra::Vector3::new(l[0] - r[0], l[1] - r[1], l[2] - r[2]);
        across.cross(&nalgebra::Vector3::z()).normalize()
    };
    let knee = nalgebra::Vector3::from(j(&base, Joint::LKnee));
    let hip = nalgebra::Vector3::from(j(&base, Joint::LHip));
    let down = (knee - hip).normalize();
    let shin = (down * 60f32.to_radians().cos() + fwd * 60f32.to_radians().sin()) * 0.42;
    p[Joint::LAnkle as usize] = (knee + shin).into();
    p[Joint::LToe as usize] = (knee + shin + fwd * 0.12).into();
    augment::floor(&mut p);
    assert!(
        matches!(
            augment::check(&p),
            Err(Implausible::JointRange {
                joint: "l_knee",
                ..
            })
        ),
        "{:?}",
        augment::check(&p)
    );
    // The same swing backwards is a normal knee bend.
    let mut q = base;
    q[Joint::LAnkle as usize] = (knee + down * 0.42 * 60f32.to_radians().cos()
        - fwd * 0.42 * 60f32.to_radians().sin())
    .into();
    q[Joint::LToe as usize] =
        (nalgebra::Vector3::from(q[Joint::LAnkle as usize]) + fwd * 0.12).into();
    augment::floor(&mut q);
    assert_eq!(augment::check(&q), Ok(()));

    let mut p = base;
    p[3][0] = f32::NAN;
    assert_eq!(augment::check(&p), Err(Implausible::NotFinite));
}

#[test]
fn augmented_poses_are_plausible_and_differ() {
    let all = frames(Split::Train);
    let mut kept = 0;
    let mut lying = 0;
    for i in 0..200u64 {
        let mut rng = rng_for(7, &[i]);
        let (a, b) = (
            &all[(i as usize * 37) % all.len()],
            &all[(i as usize * 91) % all.len()],
        );
        if let Some(p) = augment::augment(&mut rng, a, b) {
            augment::check(&p).expect("augment returns only plausible poses");
            kept += 1;
            let up = j(&p, Joint::Neck)[2] - j(&p, Joint::Pelvis)[2];
            if up < 0.2 {
                lying += 1;
            }
        }
    }
    println!("{kept} of 200 augmented, {lying} lying");
    assert!(kept > 150, "{kept}");
    assert!(lying > 5, "{lying} lying poses");
}

#[test]
fn hard_subjects_are_children_and_large_adults_with_their_own_skeletons() {
    own_skeletons(Bodies::Hard, HARD_SUBJECTS, HARD_BASE, HARD_CHILDREN);
}

#[test]
fn training_has_children_and_large_adults_of_its_own() {
    let seen = own_skeletons(
        Bodies::SeenHard,
        SEEN_HARD_SUBJECTS,
        SEEN_HARD_BASE,
        SEEN_HARD_CHILDREN,
    );
    let hard = own_skeletons(Bodies::Hard, HARD_SUBJECTS, HARD_BASE, HARD_CHILDREN);
    // Other bodies than test-hard's, so that test-hard stays held out.
    for (s, _) in &seen {
        assert!(!Bodies::Hard.ids().contains(&s.id));
        assert!(hard.iter().all(|(h, _)| h.body_kind != s.body_kind));
    }
    // Children smaller than test-hard's smallest too (down to the 0.9 m child of
    // tests/people.rs, whose joints span 0.83 m standing).
    let child = |v: &[(Subject, f32)]| {
        v.iter()
            .filter(|(s, _)| s.body_kind.contains("child"))
            .map(|(_, h)| *h)
            .collect::<Vec<_>>()
    };
    let smallest = |v: &[f32]| v.iter().copied().fold(f32::MAX, f32::min);
    assert!(smallest(&child(&seen)) < 0.83, "{:?}", child(&seen));
    assert!(smallest(&child(&seen)) < smallest(&child(&hard)));
    assert_eq!("seen-hard".parse::<Bodies>().unwrap(), Bodies::SeenHard);
}

/// Checks `bodies` are `n` subjects from `base`, `children` children then large adults,
/// each posed with its own bone lengths; returns each with its standing height.
fn own_skeletons(bodies: Bodies, n: u32, base: u32, children: u32) -> Vec<(Subject, f32)> {
    let ids = bodies.ids();
    assert_eq!(ids.len(), n as usize);
    assert_eq!(ids[0], base);
    let mut out = Vec::new();
    let pose = frames(Split::TestUnseen)[5];
    let leg = |p: &Pose| {
        let d = |a: Joint, b: Joint| {
            let (x, y) = (j(p, a), j(p, b));
            ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt()
        };
        d(Joint::LHip, Joint::LKnee) + d(Joint::LKnee, Joint::LAnkle)
    };
    let height =
        |p: &Pose| j(p, Joint::HeadTop)[2] - j(p, Joint::LAnkle)[2].min(j(p, Joint::RAnkle)[2]);
    for &id in &ids {
        let s = Subject::new(id).unwrap();
        let bones = s.bones.expect("own skeleton");
        let posed = s.apply(&pose);
        // The posed skeleton has the body's own bone lengths.
        for (c, &len) in bones.iter().enumerate().skip(1) {
            let p = pvhpose::skeleton::PARENTS[c].unwrap();
            let d: f32 = (0..3)
                .map(|a| (posed[c][a] - posed[p][a]).powi(2))
                .sum::<f32>()
                .sqrt();
            assert!(
                (d - len).abs() < 1e-4,
                "subject {id} bone {c}: {d} vs {len}"
            );
        }
        let child = id - base < children;
        println!(
            "{id}: {} standing {:.2} m, leg {:.2}",
            s.body_kind,
            height(&posed),
            leg(&posed)
        );
        if child {
            assert!(s.body_kind.contains("child"));
            assert!(height(&posed) < 1.45, "a child's stature");
            assert!(
                leg(&posed) < 0.9 * leg(&pose),
                "a child's legs: {} of {}",
                leg(&posed),
                leg(&pose)
            );
        } else {
            assert!(s.body_kind.contains("large adult"));
            assert!(height(&posed) > 1.6, "a large adult's stature");
        }
        let h = height(&posed);
        out.push((s, h));
    }
    out
}

#[test]
fn test_hard_samples_have_props_absent_cameras_and_stay_deterministic() {
    let rig = rigs::preset("ring8").unwrap();
    let sources = Sources {
        roots: vec![data("mocap"), data("mocap-extra")],
        rules: Default::default(),
    };
    let clips = load_sources(&sources, Split::TestHard).unwrap().clips;
    let cfg = |scene: Scene| SampleConfig {
        truth_res: vec![32],
        faults: FaultProfile::none(),
        sequence: Some(SequenceConfig { len: 4, fps: 30.0 }),
        scene,
        ..Default::default()
    };
    let make = |scene: Scene| {
        let gen = Generator::new(&rig, clips.clone(), Split::TestHard, 3, cfg(scene)).unwrap();
        dataset::make_range(&gen, 0..24, true).unwrap()
    };
    let hard = make(Scene::hard());
    let again = make(Scene::hard());
    assert!(hard == again, "same seed, same samples");
    let bare = make(Scene {
        augment: true,
        ..Scene::default()
    });
    let mut with_props = 0;
    let mut absent_frames = 0;
    for (h, b) in hard.iter().zip(&bare) {
        // The same person in the same pose: props and absent cameras have streams of
        // their own.
        assert_eq!(h.joints_world, b.joints_world);
        assert!(h.subject >= HARD_BASE);
        let absent = h.absent.iter().filter(|a| **a).count();
        assert!(absent <= 2 && rig.len() - absent >= 3);
        absent_frames += usize::from(absent > 0);
        if !h.props.is_empty() {
            with_props += 1;
            // The props add foreground to some matte and take none away.
            let (hm, bm) = (h.mattes.as_ref().unwrap(), b.mattes.as_ref().unwrap());
            let extra: f32 = hm
                .iter()
                .flatten()
                .zip(bm.iter().flatten())
                .map(|(x, y)| {
                    assert!(x >= y);
                    x - y
                })
                .sum();
            assert!(extra > 50.0, "props cover {extra} pixels");
        }
    }
    println!("{with_props} of 24 frames with props, {absent_frames} with absent cameras");
    assert!(with_props >= 4 && absent_frames >= 4);
    // Props stay put during a run.
    for run in hard.chunks(4) {
        assert!(run.iter().all(|s| s.props == run[0].props));
    }
}

/// The native PVH: built on the sample's own box from its mattes at 64^3, written to the
/// shard as a sparse volume that decodes to the sample's, and closer to the body than
/// the 32^3 input is (a finer hull of the same views).
#[test]
fn the_native_pvh_is_written_beside_the_truth() {
    let rig = rigs::preset("ring8").unwrap();
    let out = std::env::temp_dir().join(format!("pvhpose-native-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let opts = dataset::DatasetOptions {
        sources: Sources::one(&data("mocap")),
        rig: "ring8".into(),
        split: Split::TestUnseen,
        frames: 6,
        seed: 9,
        out: out.clone(),
        shard_size: 6,
        config: SampleConfig {
            truth_res: vec![64],
            native_res: vec![64],
            ..Default::default()
        },
    };
    dataset::generate(&opts, &|_, _| {}).unwrap();
    let clips = load_sources(&opts.sources, Split::TestUnseen)
        .unwrap()
        .clips;
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 9, opts.config.clone()).unwrap();
    let samples = dataset::make_range(&gen, 0..6, false).unwrap();
    let shard = out.join("shard-00000");
    let read = |n: &str| shard.join(n);
    let o: ndarray::Array1<i64> = ndarray_npy::read_npy(read("native64_offsets.npy")).unwrap();
    let ix: ndarray::Array1<u32> = ndarray_npy::read_npy(read("native64_index.npy")).unwrap();
    let v: ndarray::Array1<u8> = ndarray_npy::read_npy(read("native64_value.npy")).unwrap();
    assert!(
        !read("absent.npy").exists(),
        "a plain set's shards are as before"
    );
    let iou = |a: &[f32], b: &[f32]| {
        let (mut i, mut u) = (0, 0);
        for (x, y) in a.iter().zip(b) {
            let (x, y) = (*x >= 0.5, *y >= 0.5);
            i += usize::from(x && y);
            u += usize::from(x || y);
        }
        i as f64 / u.max(1) as f64
    };
    for (k, s) in samples.iter().enumerate() {
        let mut vol = vec![0u8; 64 * 64 * 64];
        for e in o[k] as usize..o[k + 1] as usize {
            vol[ix[e] as usize] = v[e];
        }
        let want: Vec<u8> = s.native[0]
            .iter()
            .map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect();
        assert!(
            vol == want,
            "sample {k}: the shard's native PVH is the sample's"
        );
        // The input at 32^3, each voxel repeated 2x2x2, against the native 64^3.
        let coarse: Vec<f32> = (0..64 * 64 * 64)
            .map(|i| {
                let (x, y, z) = (i % 64 / 2, i / 64 % 64 / 2, i / 4096 / 2);
                s.input[z * 1024 + y * 32 + x]
            })
            .collect();
        let (fine, blocky) = (iou(&s.native[0], &s.truth[0]), iou(&coarse, &s.truth[0]));
        assert!(
            fine > blocky,
            "sample {k}: native {fine:.3} vs 32^3 {blocky:.3}"
        );
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// The native PVH from the cameras' full resolution: the scene filmed again at 1920x1080
/// with the same faults, the engine's own film (input, truth, joints) unchanged; each
/// full-resolution matte, averaged back to the engine's 480x270, is the engine's matte
/// (the faults landed in the same place), the views the engine left out are left out,
/// and the hull built from the finer mattes is the same hull with a sharper rim.
#[test]
fn the_native_pvh_films_the_scene_again_at_full_resolution() {
    let rig = rigs::preset("ring8").unwrap();
    let s = Sources {
        roots: vec![data("mocap"), data("mocap-extra")],
        rules: Default::default(),
    };
    let clips = load_sources(&s, Split::TestHard).unwrap().clips;
    let config = SampleConfig {
        truth_res: vec![128],
        native_res: vec![128],
        scene: Scene::hard(),
        ..Default::default()
    };
    let full = SampleConfig {
        native_matte_scale: Some(1.0),
        ..config.clone()
    };
    let quarter = Generator::new(&rig, clips.clone(), Split::TestHard, 2, config).unwrap();
    let gen = Generator::new(&rig, clips, Split::TestHard, 2, full).unwrap();
    let native_rig = gen.native_rig().expect("a native film");
    assert_eq!(native_rig.cameras()[0].width(), 1920);
    let (mut sq, mut sf) = (quarter.scratch(), gen.scratch());
    let iou = |a: &[f32], b: &[f32]| {
        let (mut i, mut u) = (0, 0);
        for (x, y) in a.iter().zip(b) {
            let (x, y) = (*x >= 0.5, *y >= 0.5);
            i += usize::from(x && y);
            u += usize::from(x || y);
        }
        i as f64 / u.max(1) as f64
    };
    let (mut iou_q, mut iou_f, mut iou_qf, mut left_out) = (0.0, 0.0, 0.0, 0);
    let (mut solid_q, mut solid_f) = (0, 0);
    let n = 8;
    for i in 0..n {
        let q = quarter.make(i, &mut sq, true).unwrap();
        let f = gen.make(i, &mut sf, true).unwrap();
        assert!(q.native_mattes.is_none());
        assert!(
            q.input == f.input && q.truth == f.truth && q.mattes == f.mattes,
            "sample {i}: the engine's film is unchanged"
        );
        assert_eq!(q.left_out, f.left_out);
        let (small, big) = (q.mattes.unwrap(), f.native_mattes.unwrap());
        for (k, cam) in gen.rig().cameras().iter().enumerate() {
            let (w, h) = (cam.width() as usize, cam.height() as usize);
            let b = &big[k];
            assert_eq!(b.len(), w * h * 16);
            if f.left_out[k] {
                left_out += 1;
                assert!(b.iter().all(|v| *v == 0.0), "a left-out view is not filmed");
                continue;
            }
            let mut diff = 0.0f64;
            for y in 0..h {
                for x in 0..w {
                    let mut s = 0.0f32;
                    for dy in 0..4 {
                        s += b[(4 * y + dy) * 4 * w + 4 * x..][..4].iter().sum::<f32>();
                    }
                    diff += (s / 16.0 - small[k][y * w + x]).abs() as f64;
                }
            }
            let diff = diff / (w * h) as f64;
            // The silhouettes' edges and the per-pixel noise (averaged over 16 pixels
            // at full resolution) are all that differ.
            assert!(
                diff < 0.03,
                "sample {i} camera {k}: mean |difference| {diff:.4}"
            );
        }
        iou_q += iou(&q.native[0], &q.truth[0]) / n as f64;
        iou_f += iou(&f.native[0], &f.truth[0]) / n as f64;
        iou_qf += iou(&q.native[0], &f.native[0]) / n as f64;
        let solid = |v: &[f32]| v.iter().filter(|x| **x >= 0.5).count();
        solid_q += solid(&q.native[0]);
        solid_f += solid(&f.native[0]);
    }
    println!(
        "at 128^3: IoU with the body of the native PVH from 480x270 {iou_q:.4}, from \
         1920x1080 {iou_f:.4}, with each other {iou_qf:.4}; voxels >= 0.5: {solid_q} and \
         {solid_f}; {left_out} views left out"
    );
    assert!(left_out > 0, "test-hard leaves views out");
    // The same hull, drawn more sharply: a soft 480x270 edge (each pixel 4x4 of the
    // camera's) multiplied over the views erodes the hull's rim, the sharp one does not.
    assert!(iou_qf > 0.85, "{iou_qf}");
    assert!(solid_f > solid_q, "{solid_f} vs {solid_q}");
}

/// A small person's box shrinks as the engine's does ([`SampleConfig::zoom`]): on
/// test-hard's bodies with zoom on and off (the same seed, so the same scene, mattes and
/// centre), children get smaller boxes and large adults keep the full edge; the joints
/// stay metres in the box frame; the input is the hull of the kept mattes on a box of
/// `box_edge` about the centre, rebuilt here from its parts, and holds about
/// `(2.2 / box_edge)^3` times the voxels of the full box's.
#[test]
fn small_peoples_boxes_shrink_as_the_engines_do() {
    let rig = rigs::preset("ring8").unwrap();
    let sources = Sources {
        roots: vec![data("mocap"), data("mocap-extra")],
        rules: Default::default(),
    };
    let clips = load_sources(&sources, Split::TestHard).unwrap().clips;
    let make = |enabled: bool| {
        let cfg = SampleConfig {
            truth_res: vec![32],
            zoom: pvhpose::zoom::ZoomOptions {
                enabled,
                ..Default::default()
            },
            ..Default::default()
        };
        let gen = Generator::new(&rig, clips.clone(), Split::TestHard, 7, cfg).unwrap();
        let samples = dataset::make_range(&gen, 0..40, true).unwrap();
        (gen.rig().clone(), samples)
    };
    let ((filmed, on), (_, off)) = (make(true), make(false));
    let pvh = pvhpose::PvhBuilder::new(
        &filmed,
        pvhpose::PvhOptions {
            combine: pvhpose::Combine::Robust { tolerate: 1 },
            min_views: 2,
            threads: 1,
        },
    )
    .unwrap();
    let occupied = |v: &[f32]| v.iter().filter(|x| **x >= 0.5).count() as f64;
    let (mut children, mut shrunk) = (0, 0);
    for (k, (z, f)) in on.iter().zip(&off).enumerate() {
        assert_eq!(z.mattes, f.mattes, "sample {k}: the same scene");
        assert_eq!(z.center, f.center, "sample {k}: the same centre");
        for (a, b) in z.joints.iter().flatten().zip(f.joints.iter().flatten()) {
            assert!(
                (a - b).abs() < 1e-5,
                "sample {k}: joints in metres either way"
            );
        }
        assert_eq!(f.box_edge, 2.2, "sample {k}: zoom off keeps the edge");
        let child = z.subject - HARD_BASE < HARD_CHILDREN;
        if !child {
            assert_eq!(z.box_edge, 2.2, "sample {k}: a large adult keeps the edge");
            assert_eq!(z.input, f.input);
            continue;
        }
        children += 1;
        assert!(
            (0.55 * 2.2 - 1e-9..=2.2).contains(&z.box_edge),
            "sample {k}: {}",
            z.box_edge
        );
        if z.box_edge == 2.2 {
            continue;
        }
        shrunk += 1;
        let c = nalgebra::Point3::from(z.center);
        let grid = pvhpose::Grid::for_rig(&filmed, c, z.box_edge, 32).unwrap();
        let mattes = z.mattes.as_ref().unwrap();
        let views = pvhpose_synth::sample::views_of(&filmed, mattes, &z.left_out).unwrap();
        let mut want = vec![0.0; grid.len()];
        pvh.build_into(&grid, &views, &mut want).unwrap();
        assert_eq!(z.input, want, "sample {k}: the hull on the smaller box");
        let ratio = occupied(&z.input) / occupied(&f.input);
        let expect = (2.2 / z.box_edge).powi(3);
        assert!(
            (ratio / expect - 1.0).abs() < 0.3,
            "sample {k}: {ratio:.2} times the voxels, expected about {expect:.2}"
        );
    }
    println!("{shrunk} of {children} children's boxes shrank");
    assert!(
        children >= 8 && shrunk * 4 >= children * 3,
        "{shrunk} of {children}"
    );
}
