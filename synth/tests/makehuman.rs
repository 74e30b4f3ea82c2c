//! The MakeHuman body: shape, placement, posing, silhouettes and occupancy, on the
//! embedded asset (nothing outside the repository is read).
//!
//! Timings: `cargo test --release -p pvhpose-synth --test makehuman -- --nocapture`.

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;
use std::time::Instant;

use nalgebra::{Point2, Point3, Rotation3, Vector3};
use pvhpose::skeleton::{Joint, Pose};
use pvhpose::{Camera, Distortion, Grid, Intrinsics};
use pvhpose_synth::body::{BodyModel, PosedBody};
use pvhpose_synth::makehuman::{MakeHumanBody, PosedMesh, Shape};
use pvhpose_synth::silhouette::RayTable;

fn body(shape: Shape) -> MakeHumanBody {
    MakeHumanBody::new(shape).expect("the embedded asset builds")
}

fn joint(p: &Pose, j: Joint) -> Vector3<f64> {
    let v = p[j as usize];
    Vector3::new(v[0] as f64, v[1] as f64, v[2] as f64)
}

fn set(p: &mut Pose, j: Joint, v: Vector3<f64>) {
    p[j as usize] = [v.x as f32, v.y as f32, v.z as f32];
}

/// The rest pose with the left arm (elbow and everything below) turned 90 degrees
/// about the shoulder, up and out to the side; and that rotation.
fn arm_raised(b: &MakeHumanBody) -> (Pose, Rotation3<f64>) {
    let mut p = b.rest_pose();
    let r = Rotation3::from_axis_angle(&Vector3::y_axis(), -FRAC_PI_2);
    let s = joint(&p, Joint::LShoulder);
    for j in [Joint::LElbow, Joint::LWrist, Joint::LHand, Joint::LHandTip] {
        let v = s + r * (joint(&p, j) - s);
        set(&mut p, j, v);
    }
    (p, r)
}

/// Every directed edge once and its reverse once: closed and consistently oriented.
fn is_closed(triangles: &[[u32; 3]]) -> bool {
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for t in triangles {
        for k in 0..3 {
            *edges.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    edges
        .iter()
        .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1))
}

fn max_distance(a: &PosedMesh, b: &PosedMesh) -> f64 {
    a.vertices()
        .iter()
        .zip(b.vertices())
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

#[test]
fn rest_mesh_stands_on_the_floor_facing_minus_y() {
    let b = body(Shape::default());
    let mesh = b.rest_mesh();
    assert!(is_closed(mesh.triangles()), "the body mesh is not closed");
    let bb = mesh.bounds();
    let height = bb.max[2] - bb.min[2];
    println!(
        "default body: {height:.3} m tall, {:.1} litres, bounds x {:.3}..{:.3} y {:.3}..{:.3}",
        mesh.volume() * 1000.0,
        bb.min[0],
        bb.max[0],
        bb.min[1],
        bb.max[1]
    );
    assert!(bb.min[2].abs() < 1e-9, "lowest vertex at z {}", bb.min[2]);
    assert!((1.6..1.8).contains(&height), "height {height}");
    assert!((b.height() - height).abs() < 1e-9);
    let vol = mesh.volume();
    assert!((0.045..0.09).contains(&vol), "volume {vol} m^3");
    let p = b.rest_pose();
    // Pelvis on the z axis, at hip height.
    let pel = joint(&p, Joint::Pelvis);
    assert!(pel.x.abs() < 1e-6 && pel.y.abs() < 1e-6 && (0.8..1.0).contains(&pel.z));
    // Faces -y: the toes are in front of the ankles, the nose in front of the head.
    for (ankle, toe) in [(Joint::LAnkle, Joint::LToe), (Joint::RAnkle, Joint::RToe)] {
        let d = joint(&p, toe) - joint(&p, ankle);
        assert!(d.y < -0.1 && d.z < 0.0, "{toe:?} - {ankle:?} = {d:?}");
    }
    let head = joint(&p, Joint::Head);
    let nose = mesh
        .vertices()
        .iter()
        .filter(|v| (v.z - head.z).abs() < 0.05)
        .map(|v| v.y)
        .fold(f64::INFINITY, f64::min);
    assert!(
        nose < head.y - 0.08,
        "nose at y {nose}, head joint at {}",
        head.y
    );
    // The subject's left is +x, feet on the floor.
    assert!(joint(&p, Joint::LShoulder).x > 0.1 && joint(&p, Joint::RShoulder).x < -0.1);
    assert!(joint(&p, Joint::LAnkle).z < 0.12 && joint(&p, Joint::HeadTop).z > 1.55);
    // Joint order along the body.
    let z = |j| joint(&p, j).z;
    use Joint::*;
    assert!(z(Pelvis) < z(Spine) && z(Spine) < z(Chest) && z(Chest) < z(Neck));
    assert!(z(Neck) < z(Head) && z(Head) < z(HeadTop));
    assert!(z(LAnkle) < z(LKnee) && z(LKnee) < z(LHip));
}

#[test]
fn shape_extremes_differ_sensibly() {
    let base = Shape::default();
    let thin = body(Shape {
        weight: 0.0,
        ..base
    });
    let heavy = body(Shape {
        weight: 1.0,
        ..base
    });
    let (vt, vh) = (thin.rest_mesh().volume(), heavy.rest_mesh().volume());
    println!("weight 0: {:.1} l, weight 1: {:.1} l", vt * 1e3, vh * 1e3);
    assert!(vh > 1.15 * vt, "heavy {vh} vs thin {vt}");
    let short = body(Shape {
        height: 0.0,
        ..base
    });
    let tall = body(Shape {
        height: 1.0,
        ..base
    });
    println!(
        "height 0: {:.3} m, height 1: {:.3} m",
        short.height(),
        tall.height()
    );
    assert!(tall.height() > short.height() + 0.2);
    let female = body(Shape {
        gender: 0.0,
        ..base
    });
    let male = body(Shape {
        gender: 1.0,
        ..base
    });
    println!(
        "female: {:.3} m, male: {:.3} m",
        female.height(),
        male.height()
    );
    assert!(male.height() > female.height());
    let muscular = body(Shape {
        muscle: 1.0,
        ..base
    });
    let old = body(Shape { age: 1.0, ..base });
    for (name, b) in [("muscle 1", &muscular), ("age 1", &old)] {
        let m = b.rest_mesh();
        assert!(is_closed(m.triangles()));
        assert!(
            m.volume() > 0.03 && (1.4..2.0).contains(&b.height()),
            "{name}"
        );
    }
    // Out of range.
    assert!(MakeHumanBody::new(Shape { age: 1.5, ..base }).is_err());
    assert!(MakeHumanBody::new(Shape {
        gender: f64::NAN,
        ..base
    })
    .is_err());
}

/// Rest height, the sums of z and of |v|^2 over the rest vertices, and a few rest
/// joints (HeadTop, Neck, Pelvis, LWrist, RKnee, LAnkle) of three adult shapes, as the
/// asset before the child and baby targets (young and old only) gave them.
#[allow(clippy::type_complexity)]
const ADULTS_BEFORE_CHILDREN: [(Shape, f64, f64, f64, [[f32; 3]; 6]); 3] = [
    (
        Shape {
            gender: 0.5,
            age: 0.0,
            weight: 0.5,
            muscle: 0.5,
            height: 0.5,
            proportions: 0.5,
            youth: 0.0,
        },
        1.6594100019865436,
        13189.66440509674,
        18059.005757590887,
        [
            [0.0, -0.032449998, 1.6626151],
            [0.0, -0.0001599995, 1.413755],
            [0.0, 0.0, 0.86564505],
            [0.45333502, -0.17836, 1.0150613],
            [-0.142465, -0.032429997, 0.47474754],
            [0.18057, -0.017745, 0.06914502],
        ],
    ),
    (
        Shape {
            gender: 1.0,
            age: 0.6,
            weight: 0.9,
            muscle: 0.2,
            height: 0.8,
            proportions: 0.1,
            youth: 0.0,
        },
        2.1454799761268077,
        17382.948543457365,
        30972.679016904836,
        [
            [0.0, -0.039245997, 2.1523051],
            [0.0, -0.008285999, 1.863715],
            [0.0, 0.0, 1.148633],
            [0.564065, -0.249876, 1.3547913],
            [-0.177415, -0.028145997, 0.6002675],
            [0.21572, 0.009509, 0.087685004],
        ],
    ),
    (
        Shape {
            gender: 0.0,
            age: 1.0,
            weight: 0.1,
            muscle: 0.9,
            height: 0.2,
            proportions: 0.9,
            youth: 0.0,
        },
        1.3636199785323697,
        10742.794767113845,
        12079.184655978883,
        [
            [0.0, -0.049129996, 1.3686451],
            [0.0, -0.027849998, 1.136255],
            [0.0, 0.0, 0.693705],
            [0.379965, -0.17892, 0.82699126],
            [-0.116155, -0.025549999, 0.4439075],
            [0.17414, 0.0022650005, 0.070504986],
        ],
    ),
];

#[test]
fn adult_shapes_are_unchanged_by_the_child_targets() {
    use Joint::*;
    for (shape, height, sum_z, sum_sq, joints) in ADULTS_BEFORE_CHILDREN {
        let b = body(shape);
        let m = b.rest_mesh();
        let sz: f64 = m.vertices().iter().map(|v| v.z).sum();
        let s2: f64 = m.vertices().iter().map(|v| v.coords.norm_squared()).sum();
        assert!(
            (b.height() - height).abs() < 1e-6,
            "{shape:?}: {}",
            b.height()
        );
        assert!((sz - sum_z).abs() < 1e-6, "{shape:?}: sum z {sz}");
        assert!((s2 - sum_sq).abs() < 1e-6, "{shape:?}: sum |v|^2 {s2}");
        let p = b.rest_pose();
        for (j, want) in [HeadTop, Neck, Pelvis, LWrist, RKnee, LAnkle]
            .iter()
            .zip(joints)
        {
            let got = p[*j as usize];
            let d = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f32::max);
            assert!(d < 1e-6, "{shape:?}: {j:?} {got:?}, was {want:?}");
        }
    }
    assert_eq!(ADULTS_BEFORE_CHILDREN[0].0, Shape::default());
}

/// Stature, head (HeadTop to Neck) over stature, and leg (hip to knee to ankle) over
/// stature.
fn proportions(b: &MakeHumanBody) -> (f64, f64, f64) {
    use Joint::*;
    let p = b.rest_pose();
    let d = |a: Joint, z: Joint| (joint(&p, a) - joint(&p, z)).norm();
    let h = b.height();
    (
        h,
        d(HeadTop, Neck) / h,
        (d(LHip, LKnee) + d(LKnee, LAnkle)) / h,
    )
}

#[test]
fn children_are_shorter_with_larger_heads_and_shorter_legs() {
    let youth = |y: f64| Shape {
        youth: y,
        ..Shape::default()
    };
    let adult = body(Shape::default());
    let child = body(youth(1.0));
    let small = body(youth(1.5));
    let baby = body(youth(2.0));
    let mut rows = Vec::new();
    for (name, b) in [
        ("adult", &adult),
        ("youth 0.5", &body(youth(0.5))),
        ("child (youth 1)", &child),
        ("youth 1.5", &small),
        ("baby (youth 2)", &baby),
    ] {
        let (h, head, leg) = proportions(b);
        println!(
            "{name} ({:.1} years): {h:.3} m, head/height {head:.3}, legs/height {leg:.3}, \
             {:.1} l",
            b.shape().years(),
            b.rest_mesh().volume() * 1e3
        );
        rows.push((h, head, leg));
        // A sound body: closed, standing on the floor, posable.
        let m = b.rest_mesh();
        assert!(is_closed(m.triangles()), "{name}");
        assert!(m.volume() > 0.003, "{name}: {} m^3", m.volume());
        assert!(m.bounds().min[2].abs() < 1e-9, "{name}");
        let p = b.rest_pose();
        let z = |j| joint(&p, j).z;
        use Joint::*;
        assert!(z(LAnkle) < z(LKnee) && z(LKnee) < z(LHip) && z(Pelvis) < z(Chest));
        assert!(z(Chest) < z(Neck) && z(Neck) < z(Head) && z(Head) < z(HeadTop));
        let d = max_distance(&b.pose(&p), &m);
        assert!(d < 1e-3, "{name}: rest pose {d} m off the rest mesh");
    }
    let [(ha, head_a, leg_a), _, (hc, head_c, leg_c), (hs, head_s, leg_s), (hb, head_b, leg_b)] =
        rows[..]
    else {
        unreachable!()
    };
    // MakeHuman's 10-year-old (gender 0.5) is about 1.31 m, its 1-year-old 0.60 m.
    assert!((1.2..1.45).contains(&hc), "child {hc} m");
    assert!(hc < ha - 0.25, "child {hc} m, adult {ha} m");
    assert!(
        (0.85..1.1).contains(&hs) && hs < hc - 0.2,
        "youth 1.5: {hs} m"
    );
    assert!((0.5..0.75).contains(&hb) && hb < hs - 0.2, "baby: {hb} m");
    // The head takes a larger share of the stature the younger the body ...
    assert!(head_c > head_a && head_s > head_c + 0.01 && head_b > head_s + 0.02);
    // ... and the legs a smaller one (barely so at 10 years, as in people).
    assert!(leg_c < leg_a && leg_s < leg_a - 0.02 && leg_b < leg_s - 0.03);
    // Youth replaces age; 0 is the adult itself, and youth blends continuously from it.
    let aged_child = body(Shape {
        age: 0.8,
        ..youth(1.0)
    });
    assert_eq!(
        max_distance(&aged_child.rest_mesh(), &child.rest_mesh()),
        0.0
    );
    let barely = body(youth(1e-9));
    assert!(max_distance(&barely.rest_mesh(), &adult.rest_mesh()) < 1e-6);
    // MakeHuman has no baby proportions targets: a baby's proportions change nothing.
    let ideal = body(Shape {
        proportions: 1.0,
        ..youth(2.0)
    });
    assert_eq!(max_distance(&ideal.rest_mesh(), &baby.rest_mesh()), 0.0);
    // Children still take the other parameters.
    let heavy = body(Shape {
        weight: 1.0,
        ..youth(1.0)
    });
    let (vh, vc) = (heavy.rest_mesh().volume(), child.rest_mesh().volume());
    println!("child weight 1: {:.1} l vs {:.1} l", vh * 1e3, vc * 1e3);
    assert!(vh > 1.05 * vc, "{vh} vs {vc}");
}

#[test]
fn years_follow_makehuman_age_anchors() {
    let at = |age: f64, youth: f64| {
        Shape {
            age,
            youth,
            ..Shape::default()
        }
        .years()
    };
    for (age, youth, want) in [
        (0.0, 0.0, 25.0),
        (1.0, 0.0, 90.0),
        (0.5, 0.0, 57.5),
        (0.0, 0.5, 17.5),
        (0.9, 0.5, 17.5),
        (0.0, 1.0, 10.0),
        (0.0, 1.5, 5.5),
        (0.0, 2.0, 1.0),
    ] {
        let got = at(age, youth);
        assert!((got - want).abs() < 1e-12, "age {age} youth {youth}: {got}");
    }
}

#[test]
fn youth_out_of_range_is_refused() {
    for y in [-0.1, 2.1, f64::NAN, f64::INFINITY] {
        let shape = Shape {
            youth: y,
            ..Shape::default()
        };
        let err = MakeHumanBody::new(shape).unwrap_err().to_string();
        assert!(
            err.contains("shape.youth") && err.contains("[0, 2]"),
            "youth {y}: {err}"
        );
        assert!(shape.validate().is_err());
    }
    for y in [0.0, 1.0, 2.0] {
        let shape = Shape {
            youth: y,
            ..Shape::default()
        };
        shape.validate().unwrap();
    }
    // Serialised shapes from before youth existed read as adults.
    let old: Shape = serde_json::from_str(
        r#"{"gender":0.5,"age":0.0,"weight":0.5,"muscle":0.5,"height":0.5,"proportions":0.5}"#,
    )
    .unwrap();
    assert_eq!(old, Shape::default());
}

#[test]
fn rest_pose_reproduces_the_rest_mesh() {
    for shape in [
        Shape::default(),
        Shape {
            gender: 1.0,
            weight: 0.9,
            muscle: 0.2,
            age: 0.6,
            height: 0.8,
            proportions: 0.1,
            youth: 0.0,
        },
    ] {
        let b = body(shape);
        let posed = b.pose(&b.rest_pose());
        let d = max_distance(&posed, &b.rest_mesh());
        assert!(d < 1e-3, "{shape:?}: {d} m");
        // Translated: the mesh follows rigidly.
        let mut p = b.rest_pose();
        for j in p.iter_mut() {
            j[0] += 0.5;
            j[1] -= 1.0;
        }
        let moved = b.pose(&p);
        let d = moved
            .vertices()
            .iter()
            .zip(b.rest_mesh().vertices())
            .map(|(p, q)| (p - q - Vector3::new(0.5, -1.0, 0.0)).norm())
            .fold(0.0, f64::max);
        assert!(d < 1e-3, "translated: {d}");
    }
}

#[test]
fn rotated_and_scaled_pose() {
    let b = body(Shape::default());
    // A whole-body rotation about z moves every vertex rigidly.
    let r = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.7);
    let mut p = b.rest_pose();
    for j in p.iter_mut() {
        let v = r * Vector3::new(j[0] as f64, j[1] as f64, j[2] as f64);
        *j = [v.x as f32, v.y as f32, v.z as f32];
    }
    let posed = b.pose(&p);
    let d = posed
        .vertices()
        .iter()
        .zip(b.rest_mesh().vertices())
        .map(|(p, q)| (p.coords - r * q.coords).norm())
        .fold(0.0, f64::max);
    assert!(d < 1e-3, "rotated: {d}");
    // A uniformly 10 % larger skeleton stretches the body along its bones: about 10 %
    // taller.
    let mut p = b.rest_pose();
    for j in p.iter_mut() {
        for c in j.iter_mut() {
            *c *= 1.1;
        }
    }
    let big = b.pose(&p).bounds();
    let h = big.max[2] - big.min[2];
    assert!((h / b.height() - 1.1).abs() < 0.02, "{h} vs {}", b.height());
}

#[test]
fn raised_arm_moves_the_hand_with_it() {
    let b = body(Shape::default());
    let (pose, r) = arm_raised(&b);
    let rest = b.rest_mesh();
    let posed = b.pose(&pose);
    assert!(posed
        .vertices()
        .iter()
        .all(|v| v.coords.iter().all(|c| c.is_finite())));
    let names = MakeHumanBody::bone_names().unwrap();
    let dom = b.dominant_bones();
    let is = |v: usize, set: &[&str]| set.contains(&names[dom[v].0]) && dom[v].1 > 0.9;
    let hand = ["LeftHand", "LeftFingerBase", "LeftHandFinger1", "LThumb"];
    let shoulder = joint(&b.rest_pose(), Joint::LShoulder);
    let (mut n, mut centroid, mut worst) = (0, Vector3::zeros(), 0.0f64);
    for v in 0..rest.vertices().len() {
        if !is(v, &hand) {
            continue;
        }
        let want = shoulder + r * (rest.vertices()[v].coords - shoulder);
        worst = worst.max((posed.vertices()[v].coords - want).norm());
        centroid += posed.vertices()[v].coords;
        n += 1;
    }
    assert!(n > 300, "{n} hand vertices");
    centroid /= n as f64;
    // The hand's centre lies on the new wrist -> fingertip segment.
    let (w, tip) = (joint(&pose, Joint::LWrist), joint(&pose, Joint::LHandTip));
    let along = ((centroid - w).dot(&(tip - w)) / (tip - w).norm_squared()).clamp(0.0, 1.0);
    let to_joint = (centroid - (w + (tip - w) * along)).norm();
    println!(
        "raised arm: {n} hand vertices, worst {:.1} mm from the rigidly turned rest hand, \
         centroid {:.1} mm from the new wrist-fingertip segment",
        worst * 1e3,
        to_joint * 1e3
    );
    assert!(worst < 0.01, "{worst}");
    assert!(to_joint < 0.03, "{to_joint}");
    // The hand is now above the shoulder, every hand vertex within a hand's breadth of
    // the new segment; the right side did not move.
    assert!(centroid.z > shoulder.z + 0.3);
    for v in 0..rest.vertices().len() {
        if is(v, &hand) {
            let p = posed.vertices()[v].coords;
            let t = ((p - w).dot(&(tip - w)) / (tip - w).norm_squared()).clamp(0.0, 1.0);
            let d = (p - (w + (tip - w) * t)).norm();
            assert!(d < 0.1, "hand vertex {v} is {d} m from the hand");
        }
    }
    let right = ["RightHand", "RightForeArm", "RightUpLeg", "RightFoot"];
    let moved = (0..rest.vertices().len())
        .filter(|&v| is(v, &right))
        .map(|v| (posed.vertices()[v] - rest.vertices()[v]).norm())
        .fold(0.0, f64::max);
    assert!(moved < 1e-3, "{moved}");
    // Still a closed body of about the same volume.
    assert!(is_closed(posed.triangles()));
    let (v0, v1) = (rest.volume(), posed.volume());
    assert!((v1 / v0 - 1.0).abs() < 0.03, "{v0} -> {v1}");
}

#[test]
fn non_finite_joints_keep_their_rest_place() {
    let b = body(Shape::default());
    let mut p = b.rest_pose();
    p[Joint::LToe as usize] = [f32::NAN; 3];
    let d = max_distance(&b.pose(&p), &b.rest_mesh());
    assert!(d < 1e-3, "{d}");
}

/// Moller-Trumbore: distance along the ray to the triangle, if hit.
fn ray_triangle(o: &Vector3<f64>, d: &Vector3<f64>, tri: [Vector3<f64>; 3]) -> Option<f64> {
    let e1 = tri[1] - tri[0];
    let e2 = tri[2] - tri[0];
    let p = d.cross(&e2);
    let det = e1.dot(&p);
    if det.abs() < 1e-18 {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - tri[0];
    let u = s.dot(&p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(&e1);
    let v = d.dot(&q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(&q) * inv;
    (t > 0.0).then_some(t)
}

/// Per-pixel reference: does the ray through the pixel centre hit any triangle? Chunks
/// of consecutive triangles are culled by their bounding spheres first.
fn brute_force_mask(cam: &Camera, mesh: &PosedMesh) -> Vec<bool> {
    let v: Vec<Vector3<f64>> = mesh.vertices().iter().map(|p| p.coords).collect();
    let tris = mesh.triangles();
    let chunks: Vec<(usize, Vector3<f64>, f64)> = (0..tris.len())
        .step_by(32)
        .map(|s| {
            let e = (s + 32).min(tris.len());
            let pts = tris[s..e].iter().flat_map(|t| t.map(|i| v[i as usize]));
            let (mut lo, mut hi) = (Vector3::repeat(f64::INFINITY), Vector3::repeat(f64::MIN));
            for p in pts {
                lo = lo.inf(&p);
                hi = hi.sup(&p);
            }
            (s, (lo + hi) * 0.5, (hi - lo).norm() * 0.5)
        })
        .collect();
    let (w, h) = (cam.width(), cam.height());
    let mut out = vec![false; (w * h) as usize];
    for y in 0..h {
        for x in 0..w {
            let Some(ray) = cam.pixel_to_ray(Point2::new(x as f64, y as f64)) else {
                continue;
            };
            let (o, d) = (ray.origin.coords, ray.direction.into_inner());
            'chunks: for &(s, c, rad) in &chunks {
                let oc = c - o;
                let along = oc.dot(&d);
                if (oc - d * along).norm_squared() > rad * rad {
                    continue;
                }
                for t in &tris[s..(s + 32).min(tris.len())] {
                    if ray_triangle(&o, &d, t.map(|i| v[i as usize])).is_some() {
                        out[(y * w + x) as usize] = true;
                        break 'chunks;
                    }
                }
            }
        }
    }
    out
}

fn camera(w: u32, h: u32, f: f64, eye: Point3<f64>, distortion: [f64; 5]) -> Camera {
    Camera::look_at(
        "c",
        w,
        h,
        Intrinsics::new(f, f, (w as f64 - 1.0) * 0.5, (h as f64 - 1.0) * 0.5),
        Distortion::from_opencv(distortion),
        eye,
        Point3::new(0.0, 0.0, 0.9),
        Vector3::z(),
    )
    .unwrap()
}

#[test]
fn silhouette_matches_ray_casting() {
    let b = body(Shape {
        weight: 0.7,
        ..Shape::default()
    });
    let (pose, _) = arm_raised(&b);
    let mesh = b.pose(&pose);
    for (eye, dist) in [
        (
            Point3::new(2.2, -3.0, 1.5),
            [-0.15, 0.04, 0.001, -0.001, 0.0],
        ),
        (Point3::new(-3.2, 1.0, 0.6), [0.0; 5]),
    ] {
        let cam = camera(160, 120, 230.0, eye, dist);
        let rays = RayTable::new(&cam);
        let mut cov = vec![0.0f32; 160 * 120];
        mesh.silhouette(&cam, &rays, &mut cov);
        assert!(cov.iter().all(|c| (0.0..=1.0).contains(c)));
        let want = brute_force_mask(&cam, &mesh);
        let (mut inter, mut uni) = (0usize, 0usize);
        for (c, w) in cov.iter().zip(&want) {
            let got = *c >= 0.5;
            inter += (got && *w) as usize;
            uni += (got || *w) as usize;
        }
        let iou = inter as f64 / uni as f64;
        let partial = cov.iter().filter(|c| **c > 0.0 && **c < 1.0).count();
        let area: f32 = cov.iter().sum();
        let hits = want.iter().filter(|w| **w).count();
        println!(
            "silhouette from {eye:?}: {uni} pixels, IoU {iou:.4}, {partial} partial, \
             coverage sum {area:.1} vs {hits} ray hits"
        );
        assert!(
            (area as f64 / hits as f64 - 1.0).abs() < 0.02,
            "{area} vs {hits}"
        );
        assert!(uni > 1500, "{uni} pixels is too small a silhouette to test");
        assert!(iou > 0.97, "IoU {iou}");
        assert!(partial > 100, "no anti-aliasing: {partial} partial pixels");
    }
}

#[test]
fn occupancy_matches_the_mesh_volume() {
    let b = body(Shape::default());
    let (pose, _) = arm_raised(&b);
    let mesh = b.pose(&pose);
    let vol = mesh.volume();
    let p = b.rest_pose();
    for rotation in [
        Rotation3::identity(),
        Rotation3::from_axis_angle(&Vector3::z_axis(), 0.5),
    ] {
        let grid = Grid::new(Point3::new(0.05, 0.0, 1.0), 2.2, 64, rotation).unwrap();
        let mut occ = vec![0.0f32; grid.len()];
        mesh.occupancy(&grid, &mut occ);
        assert!(occ.iter().all(|o| (0.0..=1.0).contains(o)));
        let v3 = grid.voxel_size().powi(3);
        let sum: f64 = occ.iter().map(|&o| o as f64).sum::<f64>() * v3;
        println!(
            "occupancy 64^3: {:.2} l vs mesh {:.2} l ({:+.2} %)",
            sum * 1e3,
            vol * 1e3,
            (sum / vol - 1.0) * 100.0
        );
        assert!((sum / vol - 1.0).abs() < 0.03, "{sum} vs {vol}");
        // Deep inside the torso, and far outside.
        let torso = (joint(&p, Joint::Spine) + joint(&p, Joint::Chest)) * 0.5;
        let q = grid.local_to_index(&grid.world_to_grid(&Point3::from(torso)));
        let n = grid.res();
        let (i, j, k) = (
            q.x.round() as usize,
            q.y.round() as usize,
            q.z.round() as usize,
        );
        assert_eq!(occ[(k * n + j) * n + i], 1.0, "torso voxel");
        assert_eq!(occ[0], 0.0);
        assert_eq!(occ[(n - 1) * n * n + n - 1], 0.0);
        let outside = grid.local_to_index(&grid.world_to_grid(&Point3::new(0.6, -0.6, 0.5)));
        let (i, j, k) = (
            outside.x.round() as usize,
            outside.y.round() as usize,
            outside.z.round() as usize,
        );
        assert_eq!(occ[(k * n + j) * n + i], 0.0, "outside voxel");
        // Anti-aliased: fractional voxels at the surface.
        assert!(occ.iter().filter(|o| **o > 0.0 && **o < 1.0).count() > 1000);
    }
    let bb = mesh.bounds();
    assert!(bb.max[0] > 0.6 && bb.min[2].abs() < 0.01, "{bb:?}");
}

#[test]
fn timings() {
    // Best of `reps` runs (the machine may be shared).
    let reps = if cfg!(debug_assertions) { 1 } else { 20 };
    let best = |f: &mut dyn FnMut()| {
        (0..reps)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64() * 1e3
            })
            .fold(f64::INFINITY, f64::min)
    };
    let shape = Shape {
        gender: 0.3,
        weight: 0.6,
        ..Shape::default()
    };
    let build = best(&mut || {
        body(shape);
    });
    let b = body(shape);
    let (pose, _) = arm_raised(&b);
    let pose_ms = best(&mut || {
        b.pose(&pose);
    });
    let mesh = b.pose(&pose);
    let cam = camera(
        480,
        270,
        420.0,
        Point3::new(3.0, -2.5, 1.4),
        [-0.1, 0.02, 0.0, 0.0, 0.0],
    );
    let rays = RayTable::new(&cam);
    let mut img = vec![0.0f32; 480 * 270];
    let sil = best(&mut || mesh.silhouette(&cam, &rays, &mut img));
    let covered: f32 = img.iter().sum();
    assert!(covered > 2000.0, "{covered}");
    let mut occ_ms = Vec::new();
    for res in [32, 64, 128] {
        let grid = Grid::new(Point3::new(0.0, 0.0, 1.0), 2.2, res, Rotation3::identity()).unwrap();
        let mut occ = vec![0.0f32; grid.len()];
        occ_ms.push((res, best(&mut || mesh.occupancy(&grid, &mut occ))));
    }
    println!(
        "timings ({}, best of {reps}): build {build:.2} ms, pose {pose_ms:.2} ms, silhouette \
         480x270 ({covered:.0} px covered) {sil:.2} ms, occupancy {}",
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
        occ_ms
            .iter()
            .map(|(r, ms)| format!("{r}^3 {ms:.2} ms"))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// Distance from `p` to the segment `a`-`b`.
fn to_segment(p: Vector3<f64>, a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared().max(1e-12)).clamp(0.0, 1.0);
    (p - (a + (b - a) * t)).norm()
}

#[test]
fn real_mocap_frames_pose_cleanly() {
    use pvhpose_synth::bvh::{Bvh, Units};
    use pvhpose_synth::retarget::retarget_bvh;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/mocap/");
    let b = body(Shape {
        gender: 0.8,
        weight: 0.7,
        ..Shape::default()
    });
    let names = MakeHumanBody::bone_names().unwrap();
    let dom = b.dominant_bones();
    let group = |set: &[&str]| -> Vec<usize> {
        (0..dom.len())
            .filter(|&v| set.contains(&names[dom[v].0]) && dom[v].1 > 0.9)
            .collect()
    };
    let parts = [
        (
            group(&["LeftHand", "LeftFingerBase", "LeftHandFinger1", "LThumb"]),
            Joint::LWrist,
            Joint::LHandTip,
        ),
        (
            group(&["RightHand", "RightFingerBase", "RightHandFinger1", "RThumb"]),
            Joint::RWrist,
            Joint::RHandTip,
        ),
        (group(&["LeftFoot"]), Joint::LAnkle, Joint::LToe),
        (group(&["RightFoot"]), Joint::RAnkle, Joint::RToe),
        (group(&["LeftLeg"]), Joint::LKnee, Joint::LAnkle),
        (group(&["RightForeArm"]), Joint::RElbow, Joint::RWrist),
        (group(&["Head"]), Joint::Head, Joint::HeadTop),
    ];
    let centre = |mesh: &PosedMesh, verts: &[usize]| {
        verts
            .iter()
            .map(|&i| mesh.vertices()[i].coords)
            .sum::<Vector3<f64>>()
            / verts.len() as f64
    };
    // How far each part's centre lies off its bone at rest (the head's is in front).
    let (rest, rest_pose) = (b.rest_mesh(), b.rest_pose());
    let rest_off: Vec<f64> = parts
        .iter()
        .map(|(verts, a, z)| {
            to_segment(
                centre(&rest, verts),
                joint(&rest_pose, *a),
                joint(&rest_pose, *z),
            )
        })
        .collect();
    for (file, units) in [
        ("bandai1_walk_normal_001_60f.bvh", Units::Centimetres),
        ("cmu_ci_94_01_60f.bvh", Units::Cmu),
        ("cmu_ci_05_20-mb_60f.bvh", Units::Cmu),
    ] {
        let bvh = Bvh::from_path(format!("{dir}{file}")).unwrap();
        let motion = retarget_bvh(&bvh, units).unwrap();
        let (mut vmin, mut vmax, mut worst) = (f64::INFINITY, 0.0f64, 0.0f64);
        for pose in motion.frames.iter().step_by(6) {
            let mesh = b.pose(pose);
            assert!(mesh
                .vertices()
                .iter()
                .all(|v| v.coords.iter().all(|c| c.is_finite())));
            let v = mesh.volume();
            vmin = vmin.min(v);
            vmax = vmax.max(v);
            // Each body part's centre stays on its bone.
            for ((verts, a, z), off) in parts.iter().zip(&rest_off) {
                let d = to_segment(centre(&mesh, verts), joint(pose, *a), joint(pose, *z));
                worst = worst.max(d - off);
                assert!(
                    d < off + 0.03,
                    "{file}: {a:?}-{z:?} part centre {d} m off its bone ({off} at rest)"
                );
            }
        }
        println!(
            "{file}: {} frames, volume {:.1}..{:.1} l, part centres at most {:.1} mm farther off \
             their bones than at rest",
            motion.frames.len().div_ceil(6),
            vmin * 1e3,
            vmax * 1e3,
            worst * 1e3
        );
        assert!(vmax < 1.1 * vmin, "{file}: volume {vmin}..{vmax}");
    }
}
