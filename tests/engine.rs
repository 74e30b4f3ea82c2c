//! The engine end to end: a held-out motion clip (a subject and a performance no model
//! saw in training) filmed by the data engine on `ring8` with realistic matte faults, run
//! frame by frame through the bundled models; and every kind of bad input, after which the
//! engine must still work; and the native and tract backends giving the same people.

use nalgebra::Point3;
use pvhpose::backend::{BackendKind, BackendOptions};
use pvhpose::engine::{Engine, EngineOptions, Frame};
use pvhpose::facing::swap_sides;
use pvhpose::skeleton::Pose;
use pvhpose::{Error, MatteView};
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, Sample, SampleConfig, SequenceConfig};
use pvhpose_tests::data;

/// The model card's bound for test-unseen (onnx/README.md), with room for a short clip.
const MPJPE_BOUND_MM: f64 = 100.0;

fn clip_frames(frames: usize) -> (Generator, Vec<Sample>) {
    pvhpose_tests::held_out_run(11, frames, true)
}

fn views<'a>(gen: &Generator, s: &'a Sample) -> Vec<MatteView<'a>> {
    gen.rig()
        .cameras()
        .iter()
        .zip(s.mattes.as_ref().unwrap())
        .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
        .collect()
}

fn mpjpe_mm(a: &Pose, b: &Pose) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt() as f64
        })
        .sum::<f64>()
        / a.len() as f64
        * 1000.0
}

/// The data engine on `ring8` over the held-out clips (test-unseen), with the 32^3 truth:
/// runs of `sequence` frames at 30 fps (independent frames for `None`), poses augmented
/// (bent, tilted, lying) when asked.
fn held_out_generator(seed: u64, sequence: Option<usize>, augment: bool) -> Generator {
    let rig = rigs::preset("ring8").unwrap();
    let clips = dataset::load_clips(&data("mocap"), Split::TestUnseen).unwrap();
    let cfg = SampleConfig {
        truth_res: vec![32],
        sequence: sequence.map(|len| SequenceConfig { len, fps: 30.0 }),
        scene: pvhpose_synth::sample::Scene {
            augment,
            ..Default::default()
        },
        ..Default::default()
    };
    Generator::new(&rig, clips, Split::TestUnseen, seed, cfg).unwrap()
}

#[test]
fn held_out_clip_within_the_model_card_bound_with_stable_tracks() {
    let (gen, samples) = clip_frames(16);
    let mut engine = Engine::new(gen.rig(), EngineOptions::default()).unwrap();
    let (mut raw, mut smooth, mut ids) = (0.0, 0.0, Vec::new());
    for s in &samples {
        let v = views(&gen, s);
        let people = engine.process(&Frame::new(&v)).unwrap();
        assert_eq!(people.len(), 1, "one person in the scene");
        let p = &people[0];
        raw += mpjpe_mm(&p.joints_raw, &s.joints_world);
        smooth += mpjpe_mm(p.joints_smoothed.as_ref().unwrap(), &s.joints_world);
        assert_eq!(p.joints, p.joints_smoothed.unwrap());
        ids.push(p.track_id);
        // The volume lies in the box the pose came from, at 64^3.
        assert_eq!(p.volume_grid.res(), 64);
        assert_eq!(p.volume().len(), 64 * 64 * 64);
        let occupied: f32 = p.volume().iter().sum::<f32>() / p.volume().len() as f32;
        assert!(
            occupied > 0.002 && occupied < 0.2,
            "mean occupancy {occupied}"
        );
        let pelvis = Point3::new(
            p.joints_raw[0][0] as f64,
            p.joints_raw[0][1] as f64,
            p.joints_raw[0][2] as f64,
        );
        assert!(p.grid.contains(&pelvis));
    }
    let n = samples.len() as f64;
    let (raw, smooth) = (raw / n, smooth / n);
    println!("held-out clip, {n} frames: MPJPE raw {raw:.1} mm, smoothed {smooth:.1} mm");
    assert!(raw < MPJPE_BOUND_MM, "raw MPJPE {raw:.1} mm");
    assert!(smooth < MPJPE_BOUND_MM, "smoothed MPJPE {smooth:.1} mm");
    assert!(
        ids.iter().all(|&i| i == ids[0]),
        "track id changed: {ids:?}"
    );
    // A cut: after reset the same person is a new track.
    engine.reset();
    let v = views(&gen, &samples[0]);
    let p = engine.process(&Frame::new(&v)).unwrap();
    assert_ne!(p[0].track_id, ids[0]);
    assert_eq!(p[0].frames_tracked, 1);
}

#[test]
fn each_track_keeps_its_left_and_right_and_a_clip_read_right_is_left_as_read() {
    let (gen, samples) = clip_frames(10);
    let opts = EngineOptions {
        smoothing: false,
        keep_facing: true,
        ..EngineOptions::default()
    };
    let mut on = Engine::new(gen.rig(), opts.clone()).unwrap();
    let mut off = Engine::new(
        gen.rig(),
        EngineOptions {
            keep_facing: false,
            ..opts
        },
    )
    .unwrap();
    for (t, s) in samples.iter().enumerate() {
        let v = views(&gen, s);
        let a = on.process(&Frame::new(&v)).unwrap()[0].clone();
        let b = &off.process(&Frame::new(&v)).unwrap()[0];
        assert_eq!(
            a.joints_raw, b.joints_raw,
            "frame {t}: the same network pose"
        );
        assert_eq!(
            a.joints, a.joints_tracked,
            "smoothing off: the tracked pose"
        );
        let expect = if a.sides_swapped {
            swap_sides(&a.joints_raw)
        } else {
            a.joints_raw
        };
        assert_eq!(a.joints_tracked, expect, "frame {t}");
        assert!(!b.sides_swapped && b.joints_tracked == b.joints_raw && b.joints == b.joints_raw);
        // The network reads this held-out clip the right way round in every frame
        // (its error is within the model card's bound): nothing is swapped.
        assert!(!a.sides_swapped, "frame {t}");
        assert!(mpjpe_mm(&a.joints, &s.joints_world) < 2.0 * MPJPE_BOUND_MM);
    }
}

#[test]
fn bad_input_is_an_error_and_the_engine_carries_on() {
    let (gen, samples) = clip_frames(2);
    let opts = EngineOptions {
        scale: 1,
        ..Default::default()
    };
    let mut engine = Engine::new(gen.rig(), opts).unwrap();
    let good = views(&gen, &samples[0]);
    let first = engine.process(&Frame::new(&good)).unwrap()[0].track_id;
    let check_good = |engine: &mut Engine| {
        let p = engine.process(&Frame::new(&good)).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].track_id, first, "the track survives a bad frame");
    };

    // Wrong number of mattes.
    let e = engine.process(&Frame::new(&good[..3])).unwrap_err();
    assert!(
        matches!(
            e,
            Error::MatteCount {
                expected: 8,
                got: 3
            }
        ),
        "{e}"
    );
    assert!(engine.people().is_empty());
    check_good(&mut engine);

    // A matte of the wrong size, and one whose stride does not hold its rows.
    let cam = &gen.rig().cameras()[2];
    let small = vec![0.0f32; 10 * 10];
    let mut wrong = good.clone();
    wrong[2] = MatteView::f32(&small, 10, 10, 10).unwrap();
    let e = engine.process(&Frame::new(&wrong)).unwrap_err();
    assert!(
        matches!(&e, Error::InvalidMatte { camera, .. } if camera == cam.name()),
        "{e}"
    );
    assert!(e.to_string().contains("10x10"), "{e}");
    let short = vec![0.0f32; (cam.width() * cam.height()) as usize - 1];
    assert!(
        MatteView::f32(&short, cam.width(), cam.height(), cam.width() as usize).is_err(),
        "a buffer one value short of its rows"
    );
    check_good(&mut engine);

    // NaN where the person is.
    let mut nan = samples[0].mattes.as_ref().unwrap()[4].clone();
    nan.iter_mut()
        .filter(|v| **v > 0.5)
        .for_each(|v| *v = f32::NAN);
    let cam4 = &gen.rig().cameras()[4];
    let mut bad = good.clone();
    bad[4] = MatteView::f32(&nan, cam4.width(), cam4.height(), cam4.width() as usize).unwrap();
    let e = engine.process(&Frame::new(&bad)).unwrap_err();
    assert!(
        matches!(&e, Error::InvalidMatte { camera, problem } if camera == cam4.name() && problem.contains("NaN")),
        "{e}"
    );
    check_good(&mut engine);

    // An empty scene: nobody, no error; the track ends.
    let zeros: Vec<Vec<f32>> = gen
        .rig()
        .cameras()
        .iter()
        .map(|c| vec![0.0; (c.width() * c.height()) as usize])
        .collect();
    let empty: Vec<MatteView> = gen
        .rig()
        .cameras()
        .iter()
        .zip(&zeros)
        .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
        .collect();
    assert!(engine.process(&Frame::new(&empty)).unwrap().is_empty());
    let p = engine.process(&Frame::new(&good)).unwrap();
    assert_ne!(
        p[0].track_id, first,
        "a person after an empty frame is a new track"
    );

    // Boxes from the caller: one outside the capture volume, one not finite, one where
    // nobody is (a box partly outside every camera's view still gives a result).
    let far = [Point3::new(40.0, 0.0, 1.0)];
    let e = engine
        .process(&Frame::new(&good).with_subjects(&far))
        .unwrap_err();
    assert!(e.to_string().contains("outside the capture volume"), "{e}");
    let nan_box = [Point3::new(f64::NAN, 0.0, 1.0)];
    assert!(engine
        .process(&Frame::new(&good).with_subjects(&nan_box))
        .is_err());
    let vol = gen.rig().capture_volume();
    let corner = [Point3::new(vol.max[0], vol.max[1], vol.max[2])];
    let p = engine
        .process(&Frame::new(&good).with_subjects(&corner))
        .unwrap();
    assert_eq!(p.len(), 1);
    assert!(p[0].joints_raw.iter().flatten().all(|v| v.is_finite()));
    // More boxes than max_people (4): an error, not a silent cut.
    let five = [Point3::from(samples[0].center); 5];
    let e = engine
        .process(&Frame::new(&good).with_subjects(&five))
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("5 box centres; expected at most max_people (4)"),
        "{e}"
    );
    let given = [Point3::from(samples[0].center)];
    let p = engine
        .process(&Frame::new(&good).with_subjects(&given))
        .unwrap();
    assert!(mpjpe_mm(&p[0].joints_raw, &samples[0].joints_world) < 2.0 * MPJPE_BOUND_MM);
}

#[test]
fn options_that_do_not_fit_are_refused() {
    let rig = rigs::preset("ring8").unwrap();
    for (opts, what) in [
        (
            EngineOptions {
                scale: 3,
                ..Default::default()
            },
            "scale",
        ),
        (
            EngineOptions {
                max_people: 0,
                ..Default::default()
            },
            "max_people",
        ),
        (
            EngineOptions {
                threads: 0,
                ..Default::default()
            },
            "threads",
        ),
    ] {
        let e = Engine::new(&rig, opts).err().unwrap();
        assert!(e.to_string().contains(what), "{e}");
    }
    // A box edge the models were not trained for.
    let mut opts = EngineOptions::default();
    opts.locate.box_edge = 3.0;
    let e = Engine::new(&rig, opts).err().unwrap();
    assert!(e.to_string().contains("2.2"), "{e}");
}

/// Two people in the scene: two held-out sequences placed apart, their mattes joined
/// (a segmentation's foreground is the union of both silhouettes). Each must be found,
/// tracked under its own stable id, and posed within the bound.
/// A camera absent from a frame abstains: k absent cameras give the people a rig built
/// without them gives (the same capture volume: it is the rig's, declared or derived),
/// joints raw and smoothed within 1 mm, and the same tracks, for k = 1..3.
#[test]
fn absent_cameras_give_the_rig_without_them() {
    const FRAMES: usize = 6;
    let (gen, samples) = clip_frames(FRAMES);
    let rig = gen.rig();
    let names = rig.names();
    for absent in [&[3][..], &[1, 5], &[0, 2, 6]] {
        let kept: Vec<&str> = (0..rig.len())
            .filter(|k| !absent.contains(k))
            .map(|k| names[k])
            .collect();
        let smaller = rig
            .subset(&kept)
            .unwrap()
            .with_capture_volume(rig.capture_volume())
            .unwrap();
        let mut full = Engine::new(rig, EngineOptions::default()).unwrap();
        let mut cut = Engine::new(&smaller, EngineOptions::default()).unwrap();
        let mut worst = 0.0f64;
        for s in &samples {
            let mut v = views(&gen, s);
            for &k in absent {
                v[k] = MatteView::absent();
            }
            let present: Vec<MatteView> = v.iter().copied().filter(|m| !m.is_absent()).collect();
            let a = full.process(&Frame::new(&v)).unwrap().to_vec();
            let b = cut.process(&Frame::new(&present)).unwrap().to_vec();
            assert_eq!(a.len(), b.len(), "cameras {absent:?} absent");
            assert!(!a.is_empty(), "nobody found with cameras {absent:?} absent");
            for (p, q) in a.iter().zip(&b) {
                assert_eq!(p.track_id, q.track_id);
                for (x, y) in [(&p.joints_raw, &q.joints_raw), (&p.joints, &q.joints)] {
                    for (u, w) in x.iter().zip(y.iter()) {
                        let d = (0..3).map(|i| (u[i] - w[i]).powi(2)).sum::<f32>().sqrt();
                        worst = worst.max(d as f64);
                    }
                }
            }
        }
        println!(
            "cameras {absent:?} absent: joints within {:.4} mm of the rig without them",
            worst * 1e3
        );
        assert!(worst < 1e-3, "{worst} m with cameras {absent:?} absent");
    }
    // Every camera absent: nobody, and no error.
    let s = &samples[0];
    let mut e = Engine::new(rig, EngineOptions::default()).unwrap();
    let none = vec![MatteView::absent(); rig.len()];
    assert!(e.process(&Frame::new(&none)).unwrap().is_empty());
    assert!(!e.process(&Frame::new(&views(&gen, s))).unwrap().is_empty());
}

/// A camera that fails for a frame (its matte lit all over, or dark while the others see
/// the person) is dropped for that frame: the engine gives what it gives with that camera
/// absent, bit for bit, and says which camera it dropped. Lit all over, the robust hull
/// (which tolerates one camera) would otherwise make phantom people of the metres of hull
/// that camera alone cannot carve. A matte holding NaN stays the caller's error, named.
#[test]
fn a_failed_view_is_dropped_for_the_frame_not_made_into_phantoms() {
    const FRAMES: usize = 8;
    let (gen, samples) = clip_frames(FRAMES);
    let rig = gen.rig();
    let mut faulty = Engine::new(rig, EngineOptions::default()).unwrap();
    let mut absent = Engine::new(rig, EngineOptions::default()).unwrap();
    let mut nans = Engine::new(rig, EngineOptions::default()).unwrap();
    let n = rig.cameras()[0].width() as usize * rig.cameras()[0].height() as usize;
    let lit = vec![1.0f32; n];
    let dark = vec![0.0f32; n];
    let nan = vec![f32::NAN; n];
    let (w, h) = (rig.cameras()[0].width(), rig.cameras()[0].height());
    for (i, s) in samples.iter().enumerate() {
        let k = i % rig.len();
        for (name, bad) in [("lit", &lit), ("dark", &dark)] {
            let mut v = views(&gen, s);
            let mut without = v.clone();
            v[k] = MatteView::f32(bad, w, h, w as usize).unwrap();
            without[k] = MatteView::absent();
            let a = faulty.process(&Frame::new(&v)).unwrap().to_vec();
            let dropped = faulty.failed_views().to_vec();
            let b = absent.process(&Frame::new(&without)).unwrap().to_vec();
            assert_eq!(
                dropped
                    .iter()
                    .enumerate()
                    .filter(|(_, d)| **d)
                    .map(|(j, _)| j)
                    .collect::<Vec<_>>(),
                vec![k],
                "frame {i}: camera {k} {name}"
            );
            assert_eq!(
                a.len(),
                1,
                "frame {i}: camera {k} {name}: {} people",
                a.len()
            );
            assert_eq!(a.len(), b.len());
            for (p, q) in a.iter().zip(&b) {
                assert_eq!(p.track_id, q.track_id);
                assert_eq!(p.joints_raw, q.joints_raw, "frame {i}: camera {k} {name}");
            }
        }
        let mut v = views(&gen, s);
        v[k] = MatteView::f32(&nan, w, h, w as usize).unwrap();
        let e = nans.process(&Frame::new(&v)).unwrap_err();
        let cam = rig.cameras()[k].name();
        assert!(
            matches!(&e, Error::InvalidMatte { camera, problem } if camera == cam && problem.contains("NaN")),
            "{e}"
        );
        assert_eq!(nans.process(&Frame::new(&views(&gen, s))).unwrap().len(), 1);
    }
}

#[test]
fn search_near_the_tracks_finds_what_the_full_search_finds() {
    const FRAMES: usize = 20;
    let (gen, samples) = clip_frames(FRAMES);
    let near = EngineOptions::default();
    assert_eq!(near.full_search_every, 10);
    let full = EngineOptions {
        full_search_every: 1,
        ..EngineOptions::default()
    };
    let mut a = Engine::new(gen.rig(), near).unwrap();
    let mut b = Engine::new(gen.rig(), full).unwrap();
    let (mut diff, mut err, mut locate) = (0.0, 0.0, [0.0f64; 2]);
    for s in &samples {
        let v = views(&gen, s);
        let pa = a.process(&Frame::new(&v)).unwrap().to_vec();
        locate[0] += a.timings().locate;
        let pb = b.process(&Frame::new(&v)).unwrap().to_vec();
        locate[1] += b.timings().locate;
        assert_eq!((pa.len(), pb.len()), (1, 1));
        assert_eq!(pa[0].track_id, pb[0].track_id);
        diff += mpjpe_mm(&pa[0].joints, &pb[0].joints) / FRAMES as f64;
        err += mpjpe_mm(&pa[0].joints, &s.joints_world) / FRAMES as f64;
    }
    println!(
        "near the tracks vs the whole volume: joints {diff:.1} mm apart on average, MPJPE \
         {err:.1} mm; locate {:.1} ms vs {:.1} ms a frame",
        locate[0] * 1e3 / FRAMES as f64,
        locate[1] * 1e3 / FRAMES as f64
    );
    assert!(diff < 10.0, "{diff} mm");
    assert!(err < MPJPE_BOUND_MM, "{err} mm");
    let e = Engine::new(
        gen.rig(),
        EngineOptions {
            full_search_every: 0,
            ..EngineOptions::default()
        },
    )
    .err()
    .unwrap();
    assert!(e.to_string().contains("full_search_every"), "{e}");
}

#[test]
fn two_people_each_found_tracked_and_posed() {
    const LEN: usize = 6;
    let gen = held_out_generator(12, Some(LEN), false);
    // The first pair of sequences whose people stand at least 1.4 m apart.
    let starts: Vec<Sample> = (0..12u64)
        .map(|s| {
            dataset::make_range(&gen, s * LEN as u64..s * LEN as u64 + 1, false)
                .unwrap()
                .remove(0)
        })
        .collect();
    let dist = |a: &Sample, b: &Sample| {
        ((a.center[0] - b.center[0]).powi(2) + (a.center[1] - b.center[1]).powi(2)).sqrt()
    };
    let (a, b) = (0..12)
        .flat_map(|i| (i + 1..12).map(move |j| (i, j)))
        .find(|&(i, j)| dist(&starts[i], &starts[j]) > 1.4)
        .expect("two sequences 1.4 m apart among the first 12");
    let run = |s: usize| {
        dataset::make_range(&gen, (s * LEN) as u64..((s + 1) * LEN) as u64, true).unwrap()
    };
    let (sa, sb) = (run(a), run(b));
    let mut engine = Engine::new(gen.rig(), EngineOptions::default()).unwrap();
    let mut ids: Vec<[u64; 2]> = Vec::new();
    let (mut err, mut extra) = ([0.0f64; 2], 0);
    for (x, y) in sa.iter().zip(&sb) {
        let joined: Vec<Vec<f32>> = x
            .mattes
            .as_ref()
            .unwrap()
            .iter()
            .zip(y.mattes.as_ref().unwrap())
            .map(|(m, n)| m.iter().zip(n).map(|(p, q)| p.max(*q)).collect())
            .collect();
        let v: Vec<MatteView<'_>> = gen
            .rig()
            .cameras()
            .iter()
            .zip(&joined)
            .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
            .collect();
        let people = engine.process(&Frame::new(&v)).unwrap();
        assert!(
            people.len() >= 2,
            "{} people found, expected both",
            people.len()
        );
        extra += people.len() - 2;
        let mut frame_ids = [0u64; 2];
        for (k, truth) in [x, y].into_iter().enumerate() {
            let p = people
                .iter()
                .min_by(|p, q| {
                    mpjpe_mm(&p.joints, &truth.joints_world)
                        .total_cmp(&mpjpe_mm(&q.joints, &truth.joints_world))
                })
                .unwrap();
            err[k] += mpjpe_mm(&p.joints, &truth.joints_world) / LEN as f64;
            frame_ids[k] = p.track_id;
        }
        assert_ne!(frame_ids[0], frame_ids[1], "both people got the same track");
        ids.push(frame_ids);
    }
    println!(
        "two people {:.2} m apart: MPJPE {:.1} mm and {:.1} mm over {LEN} frames; {extra} extra blobs",
        dist(&sa[0], &sb[0]),
        err[0],
        err[1]
    );
    assert!(
        ids.iter().all(|i| *i == ids[0]),
        "track ids changed: {ids:?}"
    );
    for e in err {
        assert!(e < MPJPE_BOUND_MM, "MPJPE {e:.1} mm");
    }
}

#[test]
fn native_and_tract_engines_agree_frame_by_frame() {
    // The same frames through the default (native) backend and through tract: the same
    // person, joints within 0.05 mm, volumes within 1e-4 (the parity tolerance).
    let (gen, samples) = clip_frames(4);
    let make = |kind| {
        let opts = EngineOptions {
            backend: BackendOptions {
                kind,
                ..Default::default()
            },
            ..Default::default()
        };
        Engine::new(gen.rig(), opts).unwrap()
    };
    let (mut native, mut tract) = (make(BackendKind::Native), make(BackendKind::Tract));
    for s in &samples {
        let v = views(&gen, s);
        let a: Vec<(Pose, Vec<f32>)> = native
            .process(&Frame::new(&v))
            .unwrap()
            .iter()
            .map(|p| (p.joints, p.volume().to_vec()))
            .collect();
        let b = tract.process(&Frame::new(&v)).unwrap();
        assert_eq!(a.len(), 1);
        assert_eq!(b.len(), 1);
        let d = mpjpe_mm(&a[0].0, &b[0].joints);
        let dv = a[0]
            .1
            .iter()
            .zip(b[0].volume())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f32, f32::max);
        println!("native vs tract: joints {d:.4} mm, volume {dv:.2e}");
        assert!(d < 0.05, "joints differ by {d} mm");
        assert!(dv <= 1e-4, "volumes differ by {dv}");
    }
}

#[test]
fn each_scale_is_smoothed_by_its_own_lstm_where_it_has_one() {
    // Each scale ships with an LSTM trained on its own poses (pvhpose-lstm-x{1,2,4}.onnx);
    // a folder without one falls back to the shared pvhpose-lstm.onnx. The bundled engine, a
    // models folder and explicit files must all smooth each scale with the same file, and the
    // two LSTMs must smooth differently (else this test could not tell which one ran).
    use pvhpose::engine::Models;
    let onnx = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../onnx");
    let (gen, samples) = clip_frames(7);
    let smoothed = |scale: usize, models: Models| -> Vec<Pose> {
        let opts = EngineOptions {
            scale,
            models,
            ..Default::default()
        };
        let mut engine = Engine::new(gen.rig(), opts).unwrap();
        samples
            .iter()
            .map(|s| {
                let v = views(&gen, s);
                let people = engine.process(&Frame::new(&v)).unwrap();
                assert_eq!(people.len(), 1);
                people[0].joints_smoothed.expect("smoothing is on")
            })
            .collect()
    };
    let files = |scale: usize, lstm: &str| Models::Files {
        autoencoder: onnx.join(format!("pvhpose-x{scale}.onnx")),
        lstm: Some(onnx.join(lstm)),
    };
    let worst = |a: &[Pose], b: &[Pose]| -> f64 {
        a.iter()
            .zip(b)
            .map(|(p, q)| mpjpe_mm(p, q))
            .fold(0.0, f64::max)
    };
    for scale in [1, 2, 4] {
        let file = format!("pvhpose-lstm-x{scale}.onnx");
        assert_eq!(Models::lstm_in(&onnx, scale as u32), onnx.join(&file));
        let own = smoothed(scale, files(scale, &file));
        let shared = smoothed(scale, files(scale, "pvhpose-lstm.onnx"));
        let bundled = smoothed(scale, Models::Bundled);
        let dir = smoothed(scale, Models::Dir(onnx.clone()));
        let apart = worst(&own, &shared);
        println!(
            "x{scale}: own vs shared LSTM up to {apart:.2} mm; bundled {:.2e}, folder {:.2e} mm from own",
            worst(&bundled, &own),
            worst(&dir, &own)
        );
        assert!(
            apart > 1.0,
            "x{scale}: the two LSTMs smooth alike ({apart} mm)"
        );
        assert!(
            worst(&bundled, &own) < 1e-6,
            "bundled x{scale} did not use its own LSTM"
        );
        assert!(
            worst(&dir, &own) < 1e-6,
            "the folder's x{scale} did not use its own LSTM"
        );
        if scale == 1 {
            // A folder with x1 and the shared LSTM only: x1 is smoothed by the shared one.
            let bare = tempfile::tempdir().unwrap();
            for f in ["pvhpose-x1.onnx", "pvhpose-lstm.onnx"] {
                std::fs::copy(onnx.join(f), bare.path().join(f)).unwrap();
            }
            assert_eq!(
                Models::lstm_in(bare.path(), 1),
                bare.path().join("pvhpose-lstm.onnx")
            );
            let fallback = smoothed(1, Models::Dir(bare.path().to_path_buf()));
            assert!(
                worst(&fallback, &shared) < 1e-6,
                "a folder without x1's own LSTM did not use the shared one"
            );
        }
    }
}

#[test]
fn the_size_cue_reaches_the_network_on_every_backend() {
    // tests/data/models/size-cue-toy.onnx (make_size_cue_toy.py) returns the cue channel's
    // value as every pose coordinate and the PVH channel as its volume. A ball a child's size
    // gets a box shrunk by the zoom, a large one the model's box: the network must read
    // ln(box edge / 2.2 m) for each, and the PVH beside it unchanged.
    use pvhpose::engine::Models;
    use pvhpose_tests::{ring, sphere_matte};
    let rig = ring(8, 4.0, 2.2, 480, 270, true);
    // far enough apart that neither ball reaches into the other's 2.2 m box
    let centers = [Point3::new(0.9, -0.8, 0.6), Point3::new(-0.9, 0.9, 1.0)];
    let radii = [0.16, 0.45];
    let mattes: Vec<pvhpose::Matte> = rig
        .cameras()
        .iter()
        .map(|c| {
            let mut m = sphere_matte(c, &centers[0], radii[0]);
            let other = sphere_matte(c, &centers[1], radii[1]);
            for (a, b) in m.data_mut().iter_mut().zip(other.data()) {
                *a = a.max(*b);
            }
            m
        })
        .collect();
    let views: Vec<MatteView<'_>> = mattes.iter().map(|m| m.view()).collect();
    let mut kinds = vec![BackendKind::Native, BackendKind::Tract];
    if cfg!(feature = "ort") && std::env::var_os("ORT_DYLIB_PATH").is_some() {
        kinds.push(BackendKind::Ort);
    }
    for kind in kinds {
        let opts = EngineOptions {
            scale: 1,
            smoothing: false,
            models: Models::Files {
                autoencoder: data("models/size-cue-toy.onnx"),
                lstm: None,
            },
            backend: BackendOptions {
                kind,
                threads: 1,
                ..Default::default()
            },
            ..Default::default()
        };
        let mut engine = Engine::new(&rig, opts).unwrap();
        assert!(engine.model_info().size_cue());
        let frame = Frame {
            mattes: &views,
            subjects: Some(&centers),
        };
        let people = engine.process(&frame).unwrap();
        assert_eq!(people.len(), 2, "{kind:?}");
        let mut cues = Vec::new();
        for p in people {
            let factor = p.grid.edge() / 2.2;
            // The engine turns the pose to world metres by pose_scale_m (1.1) times the factor.
            let local = p.grid.world_to_grid(&Point3::from(nalgebra::Vector3::from(
                p.joints_raw[0].map(f64::from),
            )));
            let cue = local / (1.1 * factor);
            for c in [cue.x, cue.y, cue.z] {
                assert!(
                    (c - factor.ln()).abs() < 1e-4,
                    "{kind:?}: cue {c}, factor {factor}"
                );
            }
            assert_eq!(p.input().len(), 32 * 32 * 32);
            assert_eq!(p.volume(), p.input(), "{kind:?}: the PVH channel");
            cues.push(factor.ln());
        }
        println!("{kind:?}: cues read {cues:?}");
        assert!(cues[0] < -0.2, "the small ball's box shrank: {cues:?}");
        assert!(
            cues[1].abs() < 1e-9,
            "the large ball keeps the model's box: {cues:?}"
        );
    }
}

/// Angle of `pose`'s trunk (pelvis to neck) from the world's z (ring8's up), degrees.
fn trunk_tilt_deg(pose: &Pose) -> f64 {
    let d: Vec<f64> = (0..3).map(|k| (pose[3][k] - pose[0][k]) as f64).collect();
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    (d[2] / n).clamp(-1.0, 1.0).acos().to_degrees()
}

/// A person bent over or lying (the data engine's augmented poses of the held-out clips)
/// is read a second time on a box turned upright, and that reading is closer to the
/// truth than the first; a person standing is read once, and exactly as with the turn off.
#[test]
fn a_tilted_person_is_read_again_upright_and_closer() {
    let gen = held_out_generator(21, None, true);
    let samples = dataset::make_range(&gen, 0..48, true).unwrap();
    let engine = |upright: bool, turns: usize| {
        let o = EngineOptions {
            scale: 1,
            smoothing: false,
            upright: pvhpose::upright::UprightOptions {
                enabled: upright,
                turns,
                ..Default::default()
            },
            ..EngineOptions::default()
        };
        Engine::new(gen.rig(), o).unwrap()
    };
    let (mut on, mut once, mut off) = (engine(true, 2), engine(true, 1), engine(false, 2));
    let min_tilt = pvhpose::upright::UprightOptions::default().min_tilt_deg;
    let (mut tilted, mut standing) = (Vec::new(), 0);
    for s in &samples {
        let tilt = trunk_tilt_deg(&s.joints_world);
        if (15.0..60.0).contains(&tilt) {
            continue;
        }
        let v = views(&gen, s);
        let pelvis = Point3::new(
            s.joints_world[0][0] as f64,
            s.joints_world[0][1] as f64,
            s.joints_world[0][2] as f64,
        );
        // Independent frames: no track carries over.
        for e in [&mut on, &mut once, &mut off] {
            e.reset();
            e.process(&Frame::new(&v)).unwrap();
        }
        let (Some(a), Some(b), Some(c)) = (
            on.person_at(&pelvis),
            off.person_at(&pelvis),
            once.person_at(&pelvis),
        ) else {
            continue;
        };
        assert!(!b.turned_upright);
        if tilt < 15.0 && trunk_tilt_deg(&b.joints_raw) < min_tilt {
            assert!(!a.turned_upright, "a standing person is read once");
            assert_eq!(a.joints_raw, b.joints_raw);
            assert_eq!(a.volume(), b.volume());
            standing += 1;
        } else if tilt >= 60.0 {
            tilted.push((
                a.turned_upright,
                mpjpe_mm(&a.joints_raw, &s.joints_world),
                mpjpe_mm(&b.joints_raw, &s.joints_world),
                mpjpe_mm(&c.joints_raw, &s.joints_world),
            ));
            // The volume is the first reading's either way.
            assert_eq!(a.volume(), b.volume());
        }
    }
    let n = tilted.len() as f64;
    let turned = tilted.iter().filter(|t| t.0).count();
    let (e_on, e_off, e_once) = (
        tilted.iter().map(|t| t.1).sum::<f64>() / n,
        tilted.iter().map(|t| t.2).sum::<f64>() / n,
        tilted.iter().map(|t| t.3).sum::<f64>() / n,
    );
    println!(
        "{} tilted frames ({turned} read again): {e_on:.1} mm with two turns, {e_once:.1} with \
         one, against {e_off:.1} read once; {standing} standing frames read once",
        tilted.len()
    );
    assert!(
        tilted.len() >= 5 && standing >= 5,
        "the run holds both kinds"
    );
    assert!(
        turned * 10 >= tilted.len() * 8,
        "most lying people are read again"
    );
    assert!(
        e_on < e_off - 20.0,
        "{e_on:.1} mm upright against {e_off:.1}"
    );
    assert!(
        e_on < e_once,
        "{e_on:.1} mm with two turns against {e_once:.1} with one"
    );
}

/// `v` as the rotation matrix taking z onto it (Rodrigues), row-major; a vector pointing
/// straight down gives the half turn about x. Written here apart from the engine's.
fn turn_onto(v: [f64; 3]) -> [[f64; 3]; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let u = [v[0] / n, v[1] / n, v[2] / n];
    let (c, s) = (u[2], (u[0] * u[0] + u[1] * u[1]).sqrt());
    if s < 1e-12 {
        return if c > 0.0 {
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        } else {
            [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
        };
    }
    // Axis k = z x u / |z x u| = (-u_y, u_x, 0) / s; R = I + s K + (1 - c) K^2.
    let k = [-u[1] / s, u[0] / s, 0.0];
    let kk = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let k2: f64 = (0..3).map(|m| kk[i][m] * kk[m][j]).sum();
            r[i][j] = f64::from(u8::from(i == j)) + s * kk[i][j] + (1.0 - c) * k2;
        }
    }
    r
}

/// A lying or bent-over person's track is smoothed by the LSTM on the box turned upright
/// along the newest pose's trunk, as the network read them, and a standing person's on the
/// box as it is: the engine's smoothed pose is what the LSTM file, run here on the track's
/// raw poses in that frame, gives. The LSTM learnt from people standing, so on the tilted
/// frames the turned frame is closer to the truth than the box's own.
#[test]
fn a_tilted_track_is_smoothed_on_the_box_turned_upright() {
    use pvhpose::skeleton::NUM_JOINTS;
    const LEN: usize = 8;
    const RUNS: u64 = 14;
    let gen = held_out_generator(23, Some(LEN), true);
    let onnx = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../onnx");
    let mut lstm = pvhpose::backend::load(
        onnx.join("pvhpose-lstm-x1.onnx").as_path(),
        &BackendOptions::default(),
    )
    .unwrap();
    let scale = lstm.info().pose_scale_m() as f64;
    let mut engine = Engine::new(
        gen.rig(),
        EngineOptions {
            scale: 1,
            ..EngineOptions::default()
        },
    )
    .unwrap();
    let box_edge = engine.options().locate.box_edge;
    // The LSTM on `history` (oldest first) in the frame whose axes are `r`'s columns.
    let mut smooth = |history: &[Pose], r: &[[f64; 3]; 3], unit: f64| -> Pose {
        let o = history[history.len() - 1][0];
        let mut input = Vec::with_capacity(history.len() * NUM_JOINTS * 3);
        for pose in history {
            for q in pose {
                let w: Vec<f64> = (0..3).map(|k| (q[k] - o[k]) as f64).collect();
                // The frame's coordinates: R^T w.
                let local = [0, 1, 2].map(|col| (0..3).map(|k| r[k][col] * w[k]).sum::<f64>());
                input.extend(local.map(|l| (l / unit) as f32));
            }
        }
        let mut out = vec![0.0f32; NUM_JOINTS * 3];
        lstm.run(&input, &mut [&mut out[..]]).unwrap();
        let mut pose = [[0.0f32; 3]; NUM_JOINTS];
        for (j, p) in pose.iter_mut().enumerate() {
            for k in 0..3 {
                let w: f64 = (0..3).map(|m| r[k][m] * out[3 * j + m] as f64).sum();
                p[k] = (w * unit) as f32 + o[k];
            }
        }
        pose
    };
    let identity = turn_onto([0.0, 0.0, 1.0]);
    let min_tilt = pvhpose::upright::UprightOptions::default().min_tilt_deg;
    let (mut tilted, mut standing, mut worst) = (Vec::new(), 0, 0.0f64);
    for run in 0..RUNS {
        let samples =
            dataset::make_range(&gen, run * LEN as u64..(run + 1) * LEN as u64, true).unwrap();
        engine.reset();
        let mut raw: Vec<Pose> = Vec::new();
        for s in &samples {
            let v = views(&gen, s);
            let people = engine.process(&Frame::new(&v)).unwrap();
            let Some(p) = people.first().filter(|_| people.len() == 1) else {
                // A frame without its one person ends the track: start the run afresh.
                engine.reset();
                raw.clear();
                continue;
            };
            if p.frames_tracked == 1 {
                raw.clear();
            }
            raw.push(p.joints_raw);
            // ring8's box is aligned with the world (z up), so grid and world agree.
            assert_eq!(*p.grid.rotation(), nalgebra::Rotation3::identity());
            let mut history: Vec<Pose> = raw.iter().rev().take(5).rev().copied().collect();
            while history.len() < 5 {
                history.insert(0, history[0]);
            }
            let newest = history[4];
            let trunk: Vec<f64> = (0..3)
                .map(|k| (newest[3][k] - newest[0][k]) as f64)
                .collect();
            let unit = scale * p.grid.edge() / box_edge;
            let as_is = smooth(&history, &identity, unit);
            let upright = smooth(&history, &turn_onto([trunk[0], trunk[1], trunk[2]]), unit);
            let is_tilted = trunk_tilt_deg(&newest) > min_tilt;
            let expected = if is_tilted { upright } else { as_is };
            let got = p.joints_smoothed.expect("smoothing is on");
            worst = worst.max(mpjpe_mm(&got, &expected));
            if is_tilted {
                tilted.push((
                    mpjpe_mm(&upright, &s.joints_world),
                    mpjpe_mm(&as_is, &s.joints_world),
                ));
            } else {
                standing += 1;
            }
        }
    }
    let n = tilted.len() as f64;
    let (e_up, e_as_is) = (
        tilted.iter().map(|t| t.0).sum::<f64>() / n,
        tilted.iter().map(|t| t.1).sum::<f64>() / n,
    );
    println!(
        "{} tilted frames smoothed upright: {e_up:.1} mm against {e_as_is:.1} on the box as it \
         is; {standing} standing frames; the engine within {worst:.2e} mm of the LSTM run here",
        tilted.len()
    );
    assert!(
        tilted.len() >= 10 && standing >= 10,
        "the runs hold both kinds"
    );
    assert!(
        worst < 0.05,
        "the engine's smoothing is {worst} mm from the LSTM's"
    );
    assert!(
        e_up < e_as_is - 10.0,
        "{e_up:.1} mm upright against {e_as_is:.1}"
    );
}
