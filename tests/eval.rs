//! `pvhpose eval`: its measures on analytic cases, and its agreement with the training
//! side's `onnx/train/evaluate.py` on the same held-out frames (the committed JSON in
//! tests/data/eval, made as its README says), running the SDK engine in-process.

use std::path::PathBuf;

use nalgebra::{Rotation3, Unit, Vector3};
use pvhpose::skeleton::{Joint, Pose, NUM_JOINTS};
use pvhpose_cli::eval::{self, Boxes, EvalConfig, Row, SplitRun};
use pvhpose_cli::metrics;
use pvhpose_synth::library::{Sources, Split};
use pvhpose_tests::data;
use serde_json::Value;

/// A pose with some spread in every direction (not planar, not symmetric).
fn test_pose() -> Pose {
    let mut p = [[0.0f32; 3]; NUM_JOINTS];
    for (j, q) in p.iter_mut().enumerate() {
        let t = j as f32;
        *q = [
            0.3 * (0.7 * t).sin() + 0.01 * t,
            0.2 * (1.3 * t).cos(),
            0.07 * t + 0.05 * (t * 0.4).sin(),
        ];
    }
    p
}

fn transform(p: &Pose, rot: &Rotation3<f64>, scale: f64, shift: Vector3<f64>) -> Pose {
    let mut out = *p;
    for q in out.iter_mut() {
        let v = rot * Vector3::new(q[0] as f64, q[1] as f64, q[2] as f64) * scale + shift;
        *q = [v.x as f32, v.y as f32, v.z as f32];
    }
    out
}

#[test]
fn pa_mpjpe_of_a_rotated_scaled_shifted_copy_is_zero_and_a_mirror_is_not() {
    let truth = test_pose();
    let rot = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -1.0, 0.5)), 2.1);
    let pred = transform(&truth, &rot, 1.37, Vector3::new(0.4, -2.0, 1.1));
    assert!(metrics::mpjpe(&pred, &truth) > 0.5, "the copy is far away");
    let pa = metrics::pa_mpjpe(&pred, &truth);
    assert!(pa < 1e-6, "PA-MPJPE {pa} m");
    // The other way round too (scale < 1).
    assert!(metrics::pa_mpjpe(&truth, &pred) < 1e-6);
    // A mirror image is not a rotation: alignment may not reflect.
    let mut mirror = truth;
    for q in mirror.iter_mut() {
        q[0] = -q[0];
    }
    assert!(metrics::pa_mpjpe(&mirror, &truth) > 0.01);
    // Pure noise on top of a similarity: the aligned error is no larger than the noise.
    let mut noisy = truth;
    for (j, q) in noisy.iter_mut().enumerate() {
        q[j % 3] += if j % 2 == 0 { 0.01 } else { -0.01 };
    }
    let moved = transform(&noisy, &rot, 0.8, Vector3::new(1.0, 1.0, 1.0));
    let pa = metrics::pa_mpjpe(&moved, &truth);
    assert!(pa > 0.001 && pa <= 0.0101, "PA-MPJPE {pa} m");
    // Degenerate prediction (all joints at one point): only translated, no NaN.
    let dot = [[1.0f32, 2.0, 3.0]; NUM_JOINTS];
    assert!(metrics::pa_mpjpe(&dot, &truth).is_finite());
}

#[test]
fn pck_counts_the_joints_within_each_distance() {
    let truth = [[0.0f32; 3]; NUM_JOINTS];
    let mut pred = truth;
    // Joint j is (j * 10 + 5) mm off: 5, 15, ..., 255 mm.
    for (j, q) in pred.iter_mut().enumerate() {
        q[1] = (j as f32 * 10.0 + 5.0) / 1000.0;
    }
    let e = metrics::joint_errors(&pred, &truth);
    let counts: Vec<usize> = metrics::PCK_THRESHOLDS_MM
        .iter()
        .map(|&t| metrics::count_within(&e, t))
        .collect();
    assert_eq!(counts, [5, 10, 15]);
    assert!((metrics::mpjpe(&pred, &truth) - 0.130).abs() < 1e-6);
}

#[test]
fn iou_and_mse_of_two_cubes() {
    let n = 10;
    let cube = |lo: usize, hi: usize| -> Vec<f32> {
        let mut v = vec![0.0f32; n * n * n];
        for k in lo..hi {
            for j in lo..hi {
                for i in lo..hi {
                    v[(k * n + j) * n + i] = 1.0;
                }
            }
        }
        v
    };
    let (a, b) = (cube(0, 6), cube(2, 8));
    // 4^3 shared of 6^3 + 6^3 - 4^3.
    let want = 64.0 / (216.0 + 216.0 - 64.0);
    assert!((metrics::iou(&a, &b, 0.5) - want).abs() < 1e-12);
    assert_eq!(metrics::iou(&a, &a, 0.5), 1.0);
    // 0.5 is inside, just under is not.
    let half: Vec<f32> = a.iter().map(|v| v * 0.5).collect();
    assert_eq!(metrics::iou(&half, &a, 0.5), 1.0);
    let under: Vec<f32> = a.iter().map(|v| v * 0.499).collect();
    assert_eq!(metrics::iou(&under, &a, 0.5), 0.0);
    let empty = vec![0.0f32; n * n * n];
    assert_eq!(metrics::iou(&empty, &empty, 0.5), 1.0, "both empty agree");
    // Voxels in one cube only: 216 - 64 each.
    let mse = metrics::mse(&a, &b);
    assert!((mse - 2.0 * 152.0 / 1000.0).abs() < 1e-12, "{mse}");
}

#[test]
fn h36m17_spine_is_the_midpoint_and_head_the_crown() {
    let p = test_pose();
    let h = metrics::h36m17(&p);
    let (s, c) = (p[Joint::Spine as usize], p[Joint::Chest as usize]);
    for ax in 0..3 {
        assert!((h[7][ax] - 0.5 * (s[ax] + c[ax])).abs() < 1e-7);
    }
    assert_eq!(h[10], p[Joint::HeadTop as usize]);
    assert_eq!(h[0], p[Joint::Pelvis as usize]);
}

/// The repository's models folder.
fn models() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../onnx")
}

fn num(v: &Value, key: &str) -> f64 {
    v.get(key)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("evaluate.py row has no number `{key}`"))
}

/// Tolerances of the agreement (tests/data/eval/README.md). The one difference between
/// the two sides is the shard's 8-bit storage of the input PVH: evaluate.py reads the
/// PVH rounded to 1/255, the engine uses it in f32 (it rounds to exactly the stored
/// bytes). On these 40 frames that moves the mean MPJPE by 0.06 (x1) and 0.07 mm (x2) and
/// single frames by up to 1.7 mm with the round-1 models, 2.1 mm with round 2's (the
/// networks' sensitivity to a 1/255 input step changes with training); onnxruntime on the
/// engine's f32 PVH agreed with the engine within 0.005 mm a frame. Over 2000 frames the
/// means agree far closer. A wrong box, joint order or backend moves frames by tens of mm.
const TOL_MM: f64 = 0.15;
const TOL_FRAME_MM: f64 = 3.0;
const TOL_PCK: f64 = 0.005;
const TOL_MSE_REL: f64 = 1e-3;
const TOL_IOU: f64 = 1e-3;

fn compare(ours: &Row, py: &Value) {
    let name = format!("{} {}", ours.model, ours.data);
    let close = |what: &str, a: f64, b: f64, tol: f64| {
        assert!(
            (a - b).abs() <= tol,
            "{name}: {what}: pvhpose eval {a}, evaluate.py {b} (tolerance {tol})"
        );
    };
    close("mpjpe_mm", ours.mpjpe_mm, num(py, "mpjpe_mm"), TOL_MM);
    for (key, v) in [
        ("mpjpe_lstm_mm", ours.mpjpe_lstm_mm),
        ("mpjpe17_lstm_mm", ours.mpjpe17_lstm_mm),
        ("pa_mpjpe_lstm_mm", ours.pa_mpjpe_lstm_mm),
        ("pa_mpjpe17_lstm_mm", ours.pa_mpjpe17_lstm_mm),
    ] {
        close(
            key,
            v.expect("sequence data: LSTM measured"),
            num(py, key),
            TOL_MM,
        );
    }
    close("mpjpe17_mm", ours.mpjpe17_mm, num(py, "mpjpe17_mm"), TOL_MM);
    close(
        "pa_mpjpe_mm",
        ours.pa_mpjpe_mm,
        num(py, "pa_mpjpe_mm"),
        TOL_MM,
    );
    close(
        "pa_mpjpe17_mm",
        ours.pa_mpjpe17_mm,
        num(py, "pa_mpjpe17_mm"),
        TOL_MM,
    );
    for (key, v) in [
        ("pck50", ours.pck50),
        ("pck100", ours.pck100),
        ("pck150", ours.pck150),
    ] {
        close(key, v, num(py, key), TOL_PCK);
    }
    for (key, v) in [
        ("volume_mse_net_e3", ours.volume_mse_net_e3),
        ("volume_mse_tricubic_e3", ours.volume_mse_tricubic_e3),
        ("volume_mse_ratio", ours.volume_mse_ratio),
    ] {
        let p = num(py, key);
        close(key, v, p, TOL_MSE_REL * p.abs());
    }
    close(
        "volume_iou_net",
        ours.volume_iou_net,
        num(py, "volume_iou_net"),
        TOL_IOU,
    );
    close(
        "volume_iou_tricubic",
        ours.volume_iou_tricubic,
        num(py, "volume_iou_tricubic"),
        TOL_IOU,
    );
    let actions = py["per_action"].as_object().expect("per_action");
    assert_eq!(
        ours.per_action.keys().collect::<Vec<_>>(),
        actions.keys().collect::<Vec<_>>(),
        "{name}: actions"
    );
    for (k, a) in &ours.per_action {
        let p = &actions[k];
        assert_eq!(a.frames as f64, num(p, "frames"), "{name} {k}: frames");
        close(k, a.mpjpe_mm, num(p, "mpjpe_mm"), TOL_MM);
        close(k, a.mpjpe17_mm, num(p, "mpjpe17_mm"), TOL_MM);
        close(
            k,
            a.mpjpe_lstm_mm.expect("LSTM"),
            num(p, "mpjpe_lstm_mm"),
            TOL_MM,
        );
    }
    // Frame by frame the pose agrees too (a frame may move by more than the mean's
    // tolerance, never by much).
    let frames = py["per_frame_mm"].as_array().expect("per_frame_mm");
    assert_eq!(frames.len(), ours.per_frame_mm.len());
    for (i, (a, b)) in ours.per_frame_mm.iter().zip(frames).enumerate() {
        let a = a.expect("truth boxes: every frame scored");
        let b = b.as_f64().expect("a number");
        assert!(
            (a - b).abs() < TOL_FRAME_MM,
            "{name}: frame {i}: {a} vs {b} mm"
        );
    }
}

#[test]
fn agrees_with_evaluate_py_on_the_same_held_out_frames() {
    let fixture = data("eval/evaluate-py-test-unseen-40f-seed4-x1x2.json");
    let text = std::fs::read_to_string(&fixture).expect("fixture");
    let py: Value = serde_json::from_str(&text).expect("JSON");
    let py_rows = py["rows"].as_array().expect("rows");
    let cfg = EvalConfig {
        sources: Sources::one(&data("mocap")),
        splits: vec![SplitRun {
            split: Split::TestUnseen,
            seed: 4,
            sequence: Some(20),
        }],
        frames: 40,
        scales: vec![1, 2],
        boxes: vec![Boxes::Truth, Boxes::Locate],
        models: models(),
        // The native PVH from the engine's own mattes: at x1 it is the engine's input.
        native_scale: None,
        // evaluate.py reads each frame alone, once: the network's own labelling, on the
        // box as located.
        keep_facing: false,
        upright: false,
        ..EvalConfig::model_card(Split::TestUnseen, 1)
    };
    let report = eval::run(&cfg, &mut |_, _| {}).expect("eval runs");
    assert_eq!(report.native_matte_scale, 0.25);
    assert_eq!(report.rows.len(), 4, "2 scales x 2 box sources");
    for row in &report.rows {
        println!(
            "{} {:?}: MPJPE {:.3} mm, LSTM {:.3}, H36M-17 {:.3}, PA {:.3}, PCK50 {:.4}, \
             vol MSE net {:.4}e-3 tricubic {:.4}e-3, IoU {:.4} / {:.4}; {} found, {} breaks",
            row.model,
            row.boxes,
            row.mpjpe_mm,
            row.mpjpe_lstm_mm.unwrap_or(f64::NAN),
            row.mpjpe17_mm,
            row.pa_mpjpe_mm,
            row.pck50,
            row.volume_mse_net_e3,
            row.volume_mse_tricubic_e3,
            row.volume_iou_net,
            row.volume_iou_tricubic,
            row.frames_found,
            row.track_breaks
        );
        assert_eq!(row.frames, 40);
        assert_eq!(row.track_breaks, 0, "one track per sequence");
        match row.boxes {
            Boxes::Truth => {
                let p = py_rows
                    .iter()
                    .find(|r| r["model"].as_str() == Some(row.model.as_str()))
                    .unwrap_or_else(|| panic!("no evaluate.py row for {}", row.model));
                assert_eq!(row.frames_found, 40);
                compare(row, p);
            }
            Boxes::Locate => {
                // The real pipeline finds the person in every frame of this clip, and
                // its boxes differ from the written ones only by the data engine's
                // jitter: the pose error may move, but not by much.
                assert_eq!(row.frames_found, 40, "person found in every frame");
                let truth = report
                    .rows
                    .iter()
                    .find(|r| r.scale == row.scale && r.boxes == Boxes::Truth)
                    .expect("truth row");
                assert!(
                    (row.mpjpe_mm - truth.mpjpe_mm).abs() < 15.0,
                    "locate {:.1} mm vs truth boxes {:.1} mm",
                    row.mpjpe_mm,
                    truth.mpjpe_mm
                );
                assert!(row.volume_iou_net > 0.5 && row.volume_iou_net <= 1.0);
            }
        }
        // At x1 the native PVH is the engine's own input PVH, which is what "tricubic"
        // means at x1: built twice, by the engine and by the evaluation, they agree.
        if row.scale == 1 {
            assert!(
                row.native_mse_tricubic_e3 < 1e-9,
                "{}",
                row.native_mse_tricubic_e3
            );
            assert!((row.volume_mse_native_e3 - row.volume_mse_tricubic_e3).abs() < 1e-9);
            assert!((row.native_iou_tricubic - 1.0).abs() < 1e-12);
        } else {
            // At x2 the hull built at 64^3 is closer to the body than the up-sampled 32^3.
            assert!(
                row.volume_iou_native > row.volume_iou_tricubic,
                "native {} tricubic {}",
                row.volume_iou_native,
                row.volume_iou_tricubic
            );
        }
        assert!((0.0..=1.0).contains(&row.lr_swapped_share));
        assert!(row.mpjpe_best_labelling_mm <= row.mpjpe_mm + 1e-9);
        assert!((0.0..=1.0).contains(&row.share_over_200mm));
    }
    let md = eval::markdown(&report);
    assert!(
        md.contains("| x2 | test-unseen | locate | 40 | 40 |"),
        "{md}"
    );
}

#[test]
fn bad_configuration_is_an_error_naming_what_was_expected() {
    let base = EvalConfig {
        sources: Sources::one(&data("mocap")),
        models: models(),
        frames: 2,
        ..EvalConfig::model_card(Split::TestUnseen, 1)
    };
    let err = |cfg: EvalConfig| eval::run(&cfg, &mut |_, _| {}).unwrap_err();
    let e = err(EvalConfig {
        scales: vec![3],
        ..base.clone()
    });
    assert!(e.contains("expected one or more of 1, 2, 4"), "{e}");
    let e = err(EvalConfig {
        frames: 0,
        ..base.clone()
    });
    assert!(e.contains("expected at least 1"), "{e}");
    let e = err(EvalConfig {
        sources: Sources::one(&data("no-such-folder")),
        ..base.clone()
    });
    assert!(e.contains("--mocap"), "{e}");
    let e = err(EvalConfig {
        models: data("mocap"),
        ..base.clone()
    });
    assert!(e.contains("pvhpose-x1.onnx"), "{e}");
    // The bundled clips hold no test-seen motion.
    let e = err(EvalConfig {
        splits: vec![SplitRun::model_card(Split::TestSeen)],
        ..base.clone()
    });
    assert!(e.contains("test-seen"), "{e}");
    assert_eq!("truth".parse::<Boxes>(), Ok(Boxes::Truth));
    assert!("boxes"
        .parse::<Boxes>()
        .unwrap_err()
        .contains("locate or truth"));
}

/// test-hard end to end on the bundled clips (the karate take held out there): children
/// and large adults, props, absent cameras and augmented poses go through the engine, and
/// the report's new measures are what they say (shares in [0, 1], the better labelling
/// never worse, the native PVH at x1 filmed at full resolution: the engine's hull, more
/// sharply).
#[test]
fn test_hard_runs_through_the_engine_with_every_new_measure() {
    let cfg = EvalConfig {
        sources: Sources {
            roots: vec![data("mocap"), data("mocap-extra")],
            rules: Default::default(),
        },
        splits: vec![SplitRun::model_card(Split::TestHard)],
        frames: 20,
        scales: vec![1],
        models: models(),
        ..EvalConfig::model_card(Split::TestHard, 1)
    };
    let report = eval::run(&cfg, &mut |_, _| {}).expect("eval runs");
    let row = &report.rows[0];
    println!(
        "test-hard: {} of {} found, MPJPE {:.1} mm, L/R swapped {:.2}, best labelling {:.1}, \
         > 200 mm {:.2}, native IoU {:.3}",
        row.frames_found,
        row.frames,
        row.mpjpe_mm,
        row.lr_swapped_share,
        row.mpjpe_best_labelling_mm,
        row.share_over_200mm,
        row.volume_iou_native
    );
    assert_eq!(row.data, "test-hard");
    assert_eq!(row.frames, 20);
    assert!(row.frames_found > 0);
    assert!((0.0..=1.0).contains(&row.lr_swapped_share));
    assert!(row.mpjpe_best_labelling_mm <= row.mpjpe_mm + 1e-9);
    // The native PVH from the cameras' full resolution (the model card's): another film
    // of the same views than the engine's input, so at 32^3 the same hull, not the same
    // values.
    assert_eq!(report.native_matte_scale, 1.0);
    assert!(
        !report.keep_facing,
        "left and right as the network reads them, by default"
    );
    assert!(row.native_mse_tricubic_e3 > 0.0);
    assert!(
        (0.8..1.0).contains(&row.native_iou_tricubic),
        "{}",
        row.native_iou_tricubic
    );
    assert!(row.per_action.keys().all(|a| a.starts_with("cmu-martial:")));
    assert!(eval::markdown(&report).contains("| x1 | test-hard | locate |"));
}
