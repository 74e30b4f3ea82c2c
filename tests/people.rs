//! The subject search on people of every size, and no ghosts, with the data engine: a
//! 0.9 m body crouching beside an adult (both found, two distinct stable tracks, the
//! child boxed to their size and read better so), an adult lying on the floor (keeping
//! the model's box), and a 500-frame held-out run through a hull of two tolerated
//! views (`robust:2`), which leaves components no person makes where views disagree.

use nalgebra::{Point3, Vector3};
use pvhpose::engine::{Engine, EngineOptions, Frame};
use pvhpose::front::{FrontEnd, FrontOptions};
use pvhpose::locate::LocateOptions;
use pvhpose::pvh::Combine;
use pvhpose::skeleton::{Joint, Pose};
use pvhpose::zoom::ZoomOptions;
use pvhpose::{MatteView, Rig};
use pvhpose_synth::body::{BodyModel, PosedBody};
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::makehuman::{MakeHumanBody, Shape};
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, Sample, SampleConfig, SequenceConfig};
use pvhpose_synth::silhouette::RayTable;
use pvhpose_tests::data;

fn v(p: [f32; 3]) -> Vector3<f64> {
    Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)
}

fn put(p: &mut [f32; 3], q: Vector3<f64>) {
    *p = [q.x as f32, q.y as f32, q.z as f32];
}

/// `pose` (standing, z up) scaled by `scale` about its feet and placed with its pelvis
/// over `at`, crouched: the hips lowered until each hip-ankle span is `squat` of the
/// leg's length, the knees bent forward (two-link inverse kinematics), the upper body
/// lowered with the hips and leant forward by `lean` radians.
fn crouched(pose: &Pose, scale: f64, at: Point3<f64>, squat: f64, lean: f64) -> Pose {
    let pelvis = v(pose[0]);
    let floor = Vector3::new(pelvis.x, pelvis.y, 0.0);
    let mut out = *pose;
    for (o, p) in out.iter_mut().zip(pose) {
        put(o, (v(*p) - floor) * scale + Vector3::new(at.x, at.y, 0.0));
    }
    let (lh, rh) = (v(out[Joint::LHip as usize]), v(out[Joint::RHip as usize]));
    let left = Vector3::new(lh.x - rh.x, lh.y - rh.y, 0.0).normalize();
    let forward = left.cross(&Vector3::z());
    let leg = |out: &Pose, hip: Joint, knee: Joint, ankle: Joint| {
        let (h, k, a) = (
            v(out[hip as usize]),
            v(out[knee as usize]),
            v(out[ankle as usize]),
        );
        ((k - h).norm(), (a - k).norm(), a)
    };
    let (l1, l2, la) = leg(&out, Joint::LHip, Joint::LKnee, Joint::LAnkle);
    // How far the hips drop: the left hip ends `squat` of the leg above its ankle.
    let hip_z = la.z + squat * (l1 + l2);
    let drop = lh.z - hip_z;
    let turn = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(left), -lean);
    let new_pelvis = v(out[0]) - Vector3::z() * drop;
    let legs = [18usize, 19, 20, 21, 22, 23, 24, 25];
    for (j, o) in out.iter_mut().enumerate() {
        if legs.contains(&j) {
            continue;
        }
        let p = v(*o) - Vector3::z() * drop - new_pelvis;
        put(o, turn * p + new_pelvis);
    }
    for (hip, knee, ankle) in [
        (Joint::LHip, Joint::LKnee, Joint::LAnkle),
        (Joint::RHip, Joint::RKnee, Joint::RAnkle),
    ] {
        let (l1, l2, a) = leg(&out, hip, knee, ankle);
        let h = v(out[hip as usize]) - Vector3::z() * drop;
        put(&mut out[hip as usize], h);
        let d = (a - h).norm();
        let u = (a - h) / d;
        let along = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
        let off = (l1 * l1 - along * along).max(0.0).sqrt();
        let w = (forward - u * forward.dot(&u)).normalize();
        put(&mut out[knee as usize], h + u * along + w * off);
    }
    out
}

/// Mattes of several posed bodies together: per camera, the largest coverage.
fn film(rig: &Rig, bodies: &[(&MakeHumanBody, Pose)]) -> Vec<Vec<f32>> {
    let posed: Vec<_> = bodies.iter().map(|(b, p)| b.pose(p)).collect();
    rig.cameras()
        .iter()
        .map(|cam| {
            let rays = RayTable::new(cam);
            let n = cam.width() as usize * cam.height() as usize;
            let mut out = vec![0.0f32; n];
            let mut one = vec![0.0f32; n];
            for p in &posed {
                one.fill(0.0);
                p.silhouette(cam, &rays, &mut one);
                for (o, x) in out.iter_mut().zip(&one) {
                    *o = o.max(*x);
                }
            }
            out
        })
        .collect()
}

fn views<'a>(rig: &Rig, mattes: &'a [Vec<f32>]) -> Vec<MatteView<'a>> {
    rig.cameras()
        .iter()
        .zip(mattes)
        .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
        .collect()
}

fn dist(a: [f32; 3], b: Point3<f64>) -> f64 {
    (v(a) - b.coords).norm()
}

/// A held-out walk (test-unseen, ring8 at the data engine's matte scale) as poses.
fn held_out_walk(frames: usize) -> (Generator, Vec<Sample>) {
    pvhpose_tests::held_out_run(21, frames, false)
}

#[test]
fn a_child_crouching_beside_an_adult_both_found_and_tracked() {
    const FRAMES: usize = 10;
    let (gen, samples) = held_out_walk(FRAMES);
    let rig = gen.rig();
    let adult = MakeHumanBody::new(Shape::default()).unwrap();
    let child = MakeHumanBody::new(Shape {
        height: 0.0,
        weight: 0.3,
        ..Shape::default()
    })
    .unwrap();
    // The child: the adult's first pose scaled to 0.55 (0.9 m standing), crouched to
    // about 0.6 m, 0.9 m from the adult's start on the side towards the rig's centre.
    let start = samples[0].joints_world[0];
    let centre = rig.look_at_point();
    let towards = Vector3::new(centre.x - start[0] as f64, centre.y - start[1] as f64, 0.0);
    let side = if towards.norm() > 0.1 {
        towards.normalize()
    } else {
        Vector3::x()
    };
    let at = Point3::new(start[0] as f64, start[1] as f64, 0.0) + side * 0.9;
    let kid = crouched(&samples[0].joints_world, 0.55, at, 0.6, 0.4);
    let kid_top = kid.iter().map(|p| p[2]).fold(f32::MIN, f32::max);
    println!("child: {kid_top:.2} m tall crouching, 0.9 m from the adult");
    assert!((0.5..0.75).contains(&kid_top), "{kid_top}");
    let kid_pelvis = Point3::new(kid[0][0] as f64, kid[0][1] as f64, kid[0][2] as f64);

    // The child's hull is below the 0.03 m^3 floor the finder once had.
    let mut front = FrontEnd::new(rig, FrontOptions::default()).unwrap();
    let mattes = film(rig, &[(&adult, samples[0].joints_world), (&child, kid)]);
    let found = front.find(&views(rig, &mattes)).unwrap();
    for f in found {
        println!(
            "found {:.2} m tall, {:.3} m^3, {}/{} cameras support it",
            f.height, f.volume, f.support.supporting, f.support.seeing
        );
    }
    let small = found.iter().map(|f| f.volume).fold(f64::MAX, f64::min);
    assert!(found.len() == 2 && small < 0.03, "{found:?}");

    let mut engine = Engine::new(rig, EngineOptions::default()).unwrap();
    // The same frames with every box at the model's edge.
    let mut fixed = Engine::new(
        rig,
        EngineOptions {
            zoom: ZoomOptions {
                enabled: false,
                ..Default::default()
            },
            ..Default::default()
        },
    )
    .unwrap();
    let edge = engine.options().locate.box_edge;
    let mpjpe = |p: &Pose| {
        p.iter()
            .zip(&kid)
            .map(|(a, b)| dist(*a, Point3::new(b[0] as f64, b[1] as f64, b[2] as f64)))
            .sum::<f64>()
            / p.len() as f64
    };
    let (mut zoomed_err, mut fixed_err) = (0.0, 0.0);
    let mut tracks: Vec<[u64; 2]> = Vec::new();
    for (k, s) in samples.iter().enumerate() {
        let mattes = film(rig, &[(&adult, s.joints_world), (&child, kid)]);
        let v = views(rig, &mattes);
        let kept = fixed.process(&Frame::new(&v)).unwrap();
        assert!(kept.iter().all(|p| p.grid.edge() == edge));
        let child_kept = kept
            .iter()
            .min_by(|a, b| {
                dist(a.joints_raw[0], kid_pelvis).total_cmp(&dist(b.joints_raw[0], kid_pelvis))
            })
            .unwrap();
        fixed_err += mpjpe(&child_kept.joints_raw);
        let people = engine.process(&Frame::new(&v)).unwrap();
        let adult_pelvis = Point3::new(
            s.joints_world[0][0] as f64,
            s.joints_world[0][1] as f64,
            s.joints_world[0][2] as f64,
        );
        let nearest = |p: Point3<f64>| {
            people
                .iter()
                .min_by(|a, b| dist(a.joints[0], p).total_cmp(&dist(b.joints[0], p)))
                .map(|q| (q.track_id, dist(q.joints[0], p)))
                .unwrap()
        };
        assert_eq!(
            people.len(),
            2,
            "{} people, expected the adult and the child",
            people.len()
        );
        let (ta, da) = nearest(adult_pelvis);
        let (tc, dc) = nearest(kid_pelvis);
        // The adult keeps the model's box; the child's shrinks to their size.
        let box_of = |t: u64| people.iter().find(|q| q.track_id == t).unwrap();
        let (adult_box, child_box) = (box_of(ta).grid.edge(), box_of(tc).grid.edge());
        assert_eq!(adult_box, edge);
        assert!(child_box < 0.87 * edge, "child's box {child_box:.2} m");
        zoomed_err += mpjpe(&box_of(tc).joints_raw);
        println!(
            "frame {k}: pelvis errors {da:.3} m (adult), {dc:.3} m (child); the child's box \
             {child_box:.2} m"
        );
        assert!(
            da < 0.25 && dc < 0.25,
            "pelvis errors {da:.2} m and {dc:.2} m"
        );
        assert_ne!(ta, tc, "one track for both");
        tracks.push([ta, tc]);
    }
    assert!(tracks.iter().all(|t| *t == tracks[0]), "{tracks:?}");
    // The network reads the child better on a box their size.
    let n = samples.len() as f64;
    let (zoomed_err, fixed_err) = (zoomed_err / n, fixed_err / n);
    println!(
        "the child's raw MPJPE: {:.1} mm on a box their size, {:.1} mm on the model's",
        zoomed_err * 1e3,
        fixed_err * 1e3
    );
    assert!(zoomed_err < fixed_err, "{zoomed_err} against {fixed_err}");
}

#[test]
fn an_adult_lying_on_the_floor_is_found() {
    let (gen, samples) = held_out_walk(1);
    let rig = gen.rig();
    let body = MakeHumanBody::new(Shape::default()).unwrap();
    // The pose turned 90 degrees about a horizontal axis, lying 0.15 m above the floor.
    let p = samples[0].joints_world;
    let pelvis = v(p[0]);
    let turn =
        nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    let mut lying = p;
    for (o, q) in lying.iter_mut().zip(&p) {
        put(
            o,
            turn * (v(*q) - pelvis) + Vector3::new(pelvis.x, pelvis.y, 0.0),
        );
    }
    let lowest = lying.iter().map(|q| q[2]).fold(f32::MAX, f32::min);
    for q in lying.iter_mut() {
        q[2] += 0.12 - lowest;
    }
    let mattes = film(rig, &[(&body, lying)]);
    let v = views(rig, &mattes);
    let mut front = FrontEnd::new(rig, FrontOptions::default()).unwrap();
    let found = front.find(&v).unwrap();
    assert_eq!(found.len(), 1, "{found:?}");
    println!(
        "lying: found {:.2} m tall, {:.3} m^3",
        found[0].height, found[0].volume
    );
    assert!(found[0].height < 0.6, "{}", found[0].height);
    // Lying down changes the hull's height, not its volume: the adult keeps the model's
    // box (a box shrunk by height would cut them in half).
    let mut engine = Engine::new(rig, EngineOptions::default()).unwrap();
    let people = engine.process(&Frame::new(&v)).unwrap();
    assert_eq!(people.len(), 1);
    assert_eq!(people[0].grid.edge(), engine.options().locate.box_edge);
}

/// The data engine boxes a person as the engine does: test-hard's children and large
/// adults on held-out walks (the box centre without the training jitter), each frame's
/// mattes through the engine; the engine's box for the person is the sample's, edge and
/// input alike, so that the networks are trained on the boxes they are shown.
#[test]
fn the_data_engine_boxes_small_people_as_the_engine_does() {
    let rig = rigs::preset("ring8").unwrap();
    let clips = dataset::load_clips(&data("mocap"), Split::TestUnseen).unwrap();
    let cfg = SampleConfig {
        truth_res: vec![32],
        jitter: 0.0,
        bodies: Some(pvhpose_synth::subject::Bodies::Hard),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 13, cfg).unwrap();
    let samples = dataset::make_range(&gen, 0..16, true).unwrap();
    let mut engine = Engine::new(gen.rig(), EngineOptions::default()).unwrap();
    let (mut shrunk, mut kept) = (0, 0);
    for (k, s) in samples.iter().enumerate() {
        assert!(s.located, "sample {k}");
        let mattes = s.mattes.as_ref().unwrap();
        let v = pvhpose_synth::sample::views_of(gen.rig(), mattes, &s.absent).unwrap();
        // Independent frames: no track carries over.
        engine.reset();
        let people = engine.process(&Frame::new(&v)).unwrap();
        let pelvis = Point3::from(s.joints_world[0].map(f64::from));
        let p = people
            .iter()
            .min_by(|a, b| {
                let d = |q: &pvhpose::Person| (q.grid.center() - Point3::from(s.center)).norm();
                d(a).total_cmp(&d(b))
            })
            .unwrap();
        assert!(
            (p.grid.center() - Point3::from(s.center)).norm() < 1e-9,
            "sample {k}: the same centre, {} m apart, {} people",
            (p.grid.center() - Point3::from(s.center)).norm(),
            people.len()
        );
        assert!(
            (p.grid.edge() - s.box_edge).abs() < 1e-9,
            "sample {k}: engine {} m, data engine {} m",
            p.grid.edge(),
            s.box_edge
        );
        assert_eq!(p.input_view().unwrap().as_slice().unwrap(), &s.input[..]);
        assert!((p.grid.center() - pelvis).norm() < 0.5, "sample {k}");
        if s.box_edge < 2.2 {
            shrunk += 1;
        } else {
            kept += 1;
        }
    }
    println!("{shrunk} boxes shrank, {kept} kept the model's edge");
    assert!(shrunk >= 3 && kept >= 3, "{shrunk} shrank, {kept} kept");
}

/// Frames with a component that is no person, and frames where the person was missed,
/// over held-out frames through a hull tolerating `tolerate` views, with `min_support`.
fn ghosts(samples: &[Sample], rig: &Rig, tolerate: usize, min_support: f64) -> (usize, usize) {
    let opts = FrontOptions {
        combine: Combine::Robust { tolerate },
        locate: LocateOptions {
            min_support,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut front = FrontEnd::new(rig, opts).unwrap();
    let (mut ghost, mut missed) = (0, 0);
    for s in samples {
        let v = views(rig, s.mattes.as_ref().unwrap());
        let pelvis = Point3::new(
            s.joints_world[0][0] as f64,
            s.joints_world[0][1] as f64,
            s.joints_world[0][2] as f64,
        );
        let found = front.find(&v).unwrap().to_vec();
        let hit = front.matching(found.iter().map(|f| f.center), &pelvis);
        missed += hit.is_none() as usize;
        ghost += (found.len() > hit.is_some() as usize) as usize;
    }
    (ghost, missed)
}

#[test]
fn no_ghost_over_a_held_out_run_with_one_or_two_tolerated_views() {
    const FRAMES: usize = 500;
    let rig = rigs::preset("ring8").unwrap();
    let clips = dataset::load_clips(&data("mocap"), Split::TestUnseen).unwrap();
    let cfg = SampleConfig {
        truth_res: vec![32],
        sequence: Some(SequenceConfig { len: 20, fps: 30.0 }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 5, cfg).unwrap();
    let samples = dataset::make_range(&gen, 0..FRAMES as u64, true).unwrap();
    let on = LocateOptions::default().min_support;
    let (off_ghosts, off_missed) = ghosts(&samples, gen.rig(), 2, 0.0);
    let (on_ghosts, on_missed) = ghosts(&samples, gen.rig(), 2, on);
    let (one_off, _) = ghosts(&samples, gen.rig(), 1, 0.0);
    let (one_on, one_missed) = ghosts(&samples, gen.rig(), 1, on);
    println!(
        "robust:1 (the default) over the same frames: ghosts in {one_off} frames without the \
         check, {one_on} with it; missed {one_missed}"
    );
    assert_eq!(one_on, 0);
    assert!(one_missed <= FRAMES / 100, "missed {one_missed}");
    println!(
        "robust:2 over {FRAMES} held-out frames: ghosts in {off_ghosts} frames without the \
         support check, {on_ghosts} with it; missed {off_missed} / {on_missed}"
    );
    assert!(off_ghosts > 10, "the run should have ghosts to reject");
    assert_eq!(on_ghosts, 0);
    assert!(on_missed <= FRAMES / 100, "missed {on_missed}");
}

/// A matte no person makes (a fine periodic pattern on every camera, as the C ABI fuzz
/// target sends) breaks the coarse hull into dozens of pieces that pass the support
/// check. Only the largest `max_refined` are refined, so such a frame costs a bounded
/// number of box hulls; without the bound the same frame refines every piece.
#[test]
fn a_patterned_matte_refines_at_most_max_refined_pieces() {
    let rig = rigs::preset("ring8").unwrap();
    let mattes: Vec<Vec<f32>> = rig
        .cameras()
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let (w, h) = (c.width() as usize, c.height() as usize);
            (0..w * h)
                .map(|i| (((i % w) / 6 * 31 + (i / w) / 6 * 17 + k) % 7) as f32 / 6.0)
                .collect()
        })
        .collect();
    let v = views(&rig, &mattes);
    let found = |max_refined: usize| {
        let opts = FrontOptions {
            locate: LocateOptions {
                max_refined,
                // Every piece counts, however large: the pieces are what is counted.
                max_volume: 1e3,
                ..Default::default()
            },
            ..Default::default()
        };
        let mut front = FrontEnd::new(&rig, opts).unwrap();
        front.find(&v).unwrap().len()
    };
    let all = found(10_000);
    assert!(
        all > 4,
        "the pattern leaves {all} pieces; the test needs more than 4"
    );
    assert!(found(4) <= 4);
    assert!(found(1) <= 1);
}
