//! The one canonical skeleton of pvhpose: 26 joints, 3 coordinates each (the paper's
//! 78-D pose vector), in metres in a z-up world.
//!
//! Every data source (motion capture, the network's output, evaluation) is expressed in
//! this skeleton; the data engine (`pvhpose-synth`) maps each capture format onto it, and
//! reports are made on the Human3.6M 17-joint subset through [`to_h36m17`].
//!
//! # Layout
//!
//! | index | name | where it is |
//! |---|---|---|
//! | 0 | `pelvis` | the root: the midpoint of the two hip-joint centres (`l_hip`, `r_hip`) |
//! | 1 | `spine` | the lumbar spine, 35-50 % of the way up from `pelvis` to `neck`: the source's lower-back / abdomen joint |
//! | 2 | `chest` | the thoracic spine, 55-70 % of the way up from `pelvis` to `neck`: the source's chest / upper-spine joint |
//! | 3 | `neck` | the base of the neck (about C7), level with the clavicles' medial ends |
//! | 4 | `head` | the head joint: where the head pivots on the neck (skull base to mid-neck, depending on the source) |
//! | 5 | `head_top` | the crown, the highest point of the skull when upright |
//! | 6 / 12 | `l_clavicle` / `r_clavicle` | the medial (sternal) end of the clavicle |
//! | 7 / 13 | `l_shoulder` / `r_shoulder` | the gleno-humeral joint centre |
//! | 8 / 14 | `l_elbow` / `r_elbow` | the elbow joint centre |
//! | 9 / 15 | `l_wrist` / `r_wrist` | the wrist joint centre |
//! | 10 / 16 | `l_hand` / `r_hand` | the middle of the hand, halfway between the wrist and the knuckles (a quarter of the hand length from the wrist) |
//! | 11 / 17 | `l_hand_tip` / `r_hand_tip` | the tip of the straightened middle finger |
//! | 18 / 22 | `l_hip` / `r_hip` | the hip-joint centre (femoral head) |
//! | 19 / 23 | `l_knee` / `r_knee` | the knee joint centre |
//! | 20 / 24 | `l_ankle` / `r_ankle` | the ankle joint centre |
//! | 21 / 25 | `l_toe` / `r_toe` | the ball of the foot (the metatarso-phalangeal joints), **not** the toe tip |
//!
//! `l_` and `r_` are the subject's own left and right. The torso has 6 joints, each arm 6
//! and each leg 4: 6 + 12 + 8 = 26. Parents always precede their children ([`PARENTS`]),
//! so a forward pass over the joints in index order visits every parent first.
//!
//! How each motion-capture family's joints land on these points (and which points are
//! synthesised, e.g. `head_top`, `hand_tip`) is documented in `pvhpose-synth`'s
//! `retarget` module.

/// Number of joints in the canonical skeleton.
pub const NUM_JOINTS: usize = 26;

/// Length of the flat pose vector (26 joints x 3 coordinates): the paper's 78-D pose.
pub const POSE_DIM: usize = NUM_JOINTS * 3;

/// A pose: the 26 joints' positions in metres, z up, in [`JOINTS`] order.
pub type Pose = [[f32; 3]; NUM_JOINTS];

/// A canonical joint. `Joint::X as usize` is its index in [`JOINTS`] and in a [`Pose`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Joint {
    /// The root: midpoint of the two hip-joint centres.
    Pelvis = 0,
    /// Lumbar spine (35-50 % of the way from pelvis to neck).
    Spine = 1,
    /// Thoracic spine (55-70 % of the way from pelvis to neck).
    Chest = 2,
    /// Base of the neck (about C7).
    Neck = 3,
    /// The head joint, where the head pivots on the neck.
    Head = 4,
    /// The crown of the head.
    HeadTop = 5,
    /// Left clavicle, medial (sternal) end.
    LClavicle = 6,
    /// Left gleno-humeral joint.
    LShoulder = 7,
    /// Left elbow.
    LElbow = 8,
    /// Left wrist.
    LWrist = 9,
    /// Left hand, halfway between wrist and knuckles.
    LHand = 10,
    /// Left middle fingertip (finger straight).
    LHandTip = 11,
    /// Right clavicle, medial (sternal) end.
    RClavicle = 12,
    /// Right gleno-humeral joint.
    RShoulder = 13,
    /// Right elbow.
    RElbow = 14,
    /// Right wrist.
    RWrist = 15,
    /// Right hand, halfway between wrist and knuckles.
    RHand = 16,
    /// Right middle fingertip (finger straight).
    RHandTip = 17,
    /// Left hip-joint centre.
    LHip = 18,
    /// Left knee.
    LKnee = 19,
    /// Left ankle.
    LAnkle = 20,
    /// Left ball of the foot.
    LToe = 21,
    /// Right hip-joint centre.
    RHip = 22,
    /// Right knee.
    RKnee = 23,
    /// Right ankle.
    RAnkle = 24,
    /// Right ball of the foot.
    RToe = 25,
}

impl Joint {
    /// All joints in index order.
    pub const ALL: [Joint; NUM_JOINTS] = [
        Joint::Pelvis,
        Joint::Spine,
        Joint::Chest,
        Joint::Neck,
        Joint::Head,
        Joint::HeadTop,
        Joint::LClavicle,
        Joint::LShoulder,
        Joint::LElbow,
        Joint::LWrist,
        Joint::LHand,
        Joint::LHandTip,
        Joint::RClavicle,
        Joint::RShoulder,
        Joint::RElbow,
        Joint::RWrist,
        Joint::RHand,
        Joint::RHandTip,
        Joint::LHip,
        Joint::LKnee,
        Joint::LAnkle,
        Joint::LToe,
        Joint::RHip,
        Joint::RKnee,
        Joint::RAnkle,
        Joint::RToe,
    ];

    /// Index in [`JOINTS`], [`PARENTS`] and a [`Pose`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The snake_case name, as in [`JOINTS`].
    pub const fn name(self) -> &'static str {
        JOINTS[self as usize]
    }

    /// The parent joint; `None` for the root ([`Joint::Pelvis`]).
    pub fn parent(self) -> Option<Joint> {
        PARENTS[self as usize].map(|p| Joint::ALL[p])
    }

    /// The same joint on the other side of the body (itself for midline joints).
    pub fn mirror(self) -> Joint {
        Joint::ALL[MIRROR[self as usize]]
    }

    /// The joint with this index, if `index < 26`.
    pub fn from_index(index: usize) -> Option<Joint> {
        Joint::ALL.get(index).copied()
    }

    /// The joint with this snake_case name (exactly as in [`JOINTS`]).
    pub fn from_name(name: &str) -> Option<Joint> {
        JOINTS
            .iter()
            .position(|n| *n == name)
            .map(|i| Joint::ALL[i])
    }
}

/// The 26 joint names, snake_case, in index order.
pub const JOINTS: [&str; NUM_JOINTS] = [
    "pelvis",
    "spine",
    "chest",
    "neck",
    "head",
    "head_top",
    "l_clavicle",
    "l_shoulder",
    "l_elbow",
    "l_wrist",
    "l_hand",
    "l_hand_tip",
    "r_clavicle",
    "r_shoulder",
    "r_elbow",
    "r_wrist",
    "r_hand",
    "r_hand_tip",
    "l_hip",
    "l_knee",
    "l_ankle",
    "l_toe",
    "r_hip",
    "r_knee",
    "r_ankle",
    "r_toe",
];

/// Each joint's parent index (`None` for the root, `pelvis`). Every parent index is
/// smaller than its child's. The clavicles hang from `chest`, the hips from `pelvis`.
pub const PARENTS: [Option<usize>; NUM_JOINTS] = [
    None,     // pelvis
    Some(0),  // spine <- pelvis
    Some(1),  // chest <- spine
    Some(2),  // neck <- chest
    Some(3),  // head <- neck
    Some(4),  // head_top <- head
    Some(2),  // l_clavicle <- chest
    Some(6),  // l_shoulder <- l_clavicle
    Some(7),  // l_elbow <- l_shoulder
    Some(8),  // l_wrist <- l_elbow
    Some(9),  // l_hand <- l_wrist
    Some(10), // l_hand_tip <- l_hand
    Some(2),  // r_clavicle <- chest
    Some(12), // r_shoulder <- r_clavicle
    Some(13), // r_elbow <- r_shoulder
    Some(14), // r_wrist <- r_elbow
    Some(15), // r_hand <- r_wrist
    Some(16), // r_hand_tip <- r_hand
    Some(0),  // l_hip <- pelvis
    Some(18), // l_knee <- l_hip
    Some(19), // l_ankle <- l_knee
    Some(20), // l_toe <- l_ankle
    Some(0),  // r_hip <- pelvis
    Some(22), // r_knee <- r_hip
    Some(23), // r_ankle <- r_knee
    Some(24), // r_toe <- r_ankle
];

/// The 25 bones as `(parent, child)` index pairs, one per non-root joint, in child order.
pub const BONES: [(usize, usize); NUM_JOINTS - 1] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 4),
    (4, 5),
    (2, 6),
    (6, 7),
    (7, 8),
    (8, 9),
    (9, 10),
    (10, 11),
    (2, 12),
    (12, 13),
    (13, 14),
    (14, 15),
    (15, 16),
    (16, 17),
    (0, 18),
    (18, 19),
    (19, 20),
    (20, 21),
    (0, 22),
    (22, 23),
    (23, 24),
    (24, 25),
];

/// Left/right permutation: `MIRROR[j]` is the joint on the other side of the body
/// (`j` itself for the six midline joints). It is an involution (`MIRROR[MIRROR[j]] ==
/// j`). To mirror a pose, reflect one horizontal coordinate *and* permute the joints:
/// see [`mirror_pose`].
pub const MIRROR: [usize; NUM_JOINTS] = [
    0, 1, 2, 3, 4, 5, // torso
    12, 13, 14, 15, 16, 17, // left arm -> right arm
    6, 7, 8, 9, 10, 11, // right arm -> left arm
    22, 23, 24, 25, // left leg -> right leg
    18, 19, 20, 21, // right leg -> left leg
];

/// How a Human3.6M joint is obtained from the canonical skeleton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum H36mSource {
    /// Exactly this canonical joint.
    Joint(Joint),
    /// The midpoint of two canonical joints.
    Mid(Joint, Joint),
}

impl H36mSource {
    /// Evaluates the point on a pose.
    pub fn eval(self, pose: &Pose) -> [f32; 3] {
        match self {
            H36mSource::Joint(j) => pose[j.index()],
            H36mSource::Mid(a, b) => {
                let (a, b) = (pose[a.index()], pose[b.index()]);
                [
                    0.5 * (a[0] + b[0]),
                    0.5 * (a[1] + b[1]),
                    0.5 * (a[2] + b[2]),
                ]
            }
        }
    }
}

/// The Human3.6M 17-joint set used for reporting (MPJPE), in the usual H36M order, with
/// its definition on the canonical skeleton:
///
/// | # | H36M | from |
/// |---|---|---|
/// | 0 | `pelvis` (hip) | `pelvis` (both are the hip-joint midpoint) |
/// | 1-3 | `r_hip`, `r_knee`, `r_ankle` | the same canonical joints |
/// | 4-6 | `l_hip`, `l_knee`, `l_ankle` | the same canonical joints |
/// | 7 | `spine` | midpoint of `spine` and `chest` (H36M's spine point is about halfway up the trunk) |
/// | 8 | `thorax` | `neck` (base of the neck, between the clavicles) |
/// | 9 | `neck_nose` | `head` (the head joint at the top of the neck; H36M puts this point near the chin/nose) |
/// | 10 | `head` | `head_top` (H36M's head point is near the top of the head) |
/// | 11-13 | `l_shoulder`, `l_elbow`, `l_wrist` | the same canonical joints |
/// | 14-16 | `r_shoulder`, `r_elbow`, `r_wrist` | the same canonical joints |
///
/// Points 7, 9 and 10 are approximations of Human3.6M's marker-based definitions: compare
/// errors on them with other H36M-trained methods with that in mind.
pub const H36M17: [(&str, H36mSource); 17] = [
    ("pelvis", H36mSource::Joint(Joint::Pelvis)),
    ("r_hip", H36mSource::Joint(Joint::RHip)),
    ("r_knee", H36mSource::Joint(Joint::RKnee)),
    ("r_ankle", H36mSource::Joint(Joint::RAnkle)),
    ("l_hip", H36mSource::Joint(Joint::LHip)),
    ("l_knee", H36mSource::Joint(Joint::LKnee)),
    ("l_ankle", H36mSource::Joint(Joint::LAnkle)),
    ("spine", H36mSource::Mid(Joint::Spine, Joint::Chest)),
    ("thorax", H36mSource::Joint(Joint::Neck)),
    ("neck_nose", H36mSource::Joint(Joint::Head)),
    ("head", H36mSource::Joint(Joint::HeadTop)),
    ("l_shoulder", H36mSource::Joint(Joint::LShoulder)),
    ("l_elbow", H36mSource::Joint(Joint::LElbow)),
    ("l_wrist", H36mSource::Joint(Joint::LWrist)),
    ("r_shoulder", H36mSource::Joint(Joint::RShoulder)),
    ("r_elbow", H36mSource::Joint(Joint::RElbow)),
    ("r_wrist", H36mSource::Joint(Joint::RWrist)),
];

/// Parent of each [`H36M17`] point in the usual H36M kinematic tree (`None` for the
/// pelvis), for drawing and bone-length metrics.
pub const H36M17_PARENTS: [Option<usize>; 17] = [
    None,
    Some(0),
    Some(1),
    Some(2),
    Some(0),
    Some(4),
    Some(5),
    Some(0),
    Some(7),
    Some(8),
    Some(9),
    Some(8),
    Some(11),
    Some(12),
    Some(8),
    Some(14),
    Some(15),
];

/// The Human3.6M 17-joint points of a canonical pose (definitions in [`H36M17`]).
pub fn to_h36m17(pose: &Pose) -> [[f32; 3]; 17] {
    let mut out = [[0.0f32; 3]; 17];
    for (o, (_, src)) in out.iter_mut().zip(H36M17.iter()) {
        *o = src.eval(pose);
    }
    out
}

/// A pose mirrored left-right: coordinate `axis` (0 = x, 1 = y; a horizontal axis of the
/// z-up world) is negated and the joints are permuted with [`MIRROR`], so that the
/// result is again an anatomically valid pose (its `l_` joints are on its left).
/// Returns `None` if `axis > 1` (mirroring the up axis would turn the body upside down).
pub fn mirror_pose(pose: &Pose, axis: usize) -> Option<Pose> {
    if axis > 1 {
        return None;
    }
    let mut out = [[0.0f32; 3]; NUM_JOINTS];
    for (j, o) in out.iter_mut().enumerate() {
        let mut p = pose[MIRROR[j]];
        p[axis] = -p[axis];
        *o = p;
    }
    Some(out)
}

/// The pose as the flat 78-D vector `[x0, y0, z0, x1, ...]` (joint-major).
pub fn flatten(pose: &Pose) -> [f32; POSE_DIM] {
    let mut out = [0.0f32; POSE_DIM];
    for (j, p) in pose.iter().enumerate() {
        out[3 * j..3 * j + 3].copy_from_slice(p);
    }
    out
}

/// The pose from a flat 78-D vector (inverse of [`flatten`]).
pub fn unflatten(v: &[f32; POSE_DIM]) -> Pose {
    let mut out = [[0.0f32; 3]; NUM_JOINTS];
    for (j, p) in out.iter_mut().enumerate() {
        p.copy_from_slice(&v[3 * j..3 * j + 3]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_unique_snake_case_and_match_enum() {
        let set: HashSet<_> = JOINTS.iter().collect();
        assert_eq!(set.len(), NUM_JOINTS);
        for (i, n) in JOINTS.iter().enumerate() {
            assert!(
                n.chars().all(|c| c.is_ascii_lowercase() || c == '_'),
                "{n} is not snake_case"
            );
            assert_eq!(Joint::ALL[i].index(), i);
            assert_eq!(Joint::ALL[i].name(), *n);
            assert_eq!(Joint::from_name(n), Some(Joint::ALL[i]));
            assert_eq!(Joint::from_index(i), Some(Joint::ALL[i]));
        }
        assert_eq!(Joint::from_name("nose"), None);
        assert_eq!(Joint::from_index(26), None);
    }

    #[test]
    fn layout_is_6_torso_12_arms_8_legs() {
        let arms = JOINTS.iter().filter(|n| {
            ["clavicle", "shoulder", "elbow", "wrist", "hand"]
                .iter()
                .any(|k| n.contains(k))
        });
        let legs = JOINTS.iter().filter(|n| {
            ["hip", "knee", "ankle", "toe"]
                .iter()
                .any(|k| n.contains(k))
        });
        assert_eq!(arms.count(), 12);
        assert_eq!(legs.count(), 8);
    }

    #[test]
    fn parents_precede_children_single_root() {
        assert_eq!(PARENTS[0], None);
        for (j, p) in PARENTS.iter().enumerate().skip(1) {
            let p = p.expect("only the pelvis is a root");
            assert!(p < j, "parent {p} of {j} does not precede it");
        }
        assert_eq!(Joint::Pelvis.parent(), None);
        assert_eq!(Joint::LShoulder.parent(), Some(Joint::LClavicle));
    }

    #[test]
    fn bones_are_the_parent_links() {
        assert_eq!(BONES.len(), NUM_JOINTS - 1);
        for (k, &(p, c)) in BONES.iter().enumerate() {
            assert_eq!(c, k + 1);
            assert_eq!(PARENTS[c], Some(p));
        }
    }

    #[test]
    fn mirror_is_an_involution_swapping_sides() {
        for j in 0..NUM_JOINTS {
            assert_eq!(MIRROR[MIRROR[j]], j);
            let (n, m) = (JOINTS[j], JOINTS[MIRROR[j]]);
            if let Some(rest) = n.strip_prefix("l_") {
                assert_eq!(m, format!("r_{rest}"));
            } else if let Some(rest) = n.strip_prefix("r_") {
                assert_eq!(m, format!("l_{rest}"));
            } else {
                assert_eq!(m, n);
            }
            // The mirror respects the tree: parent of mirror = mirror of parent.
            assert_eq!(PARENTS[MIRROR[j]], PARENTS[j].map(|p| MIRROR[p]));
        }
        let perm: HashSet<_> = MIRROR.iter().collect();
        assert_eq!(perm.len(), NUM_JOINTS);
    }

    fn test_pose() -> Pose {
        let mut p = [[0.0f32; 3]; NUM_JOINTS];
        for (j, q) in p.iter_mut().enumerate() {
            *q = [
                j as f32 * 0.1,
                (j as f32 * 0.37).sin(),
                j as f32 * 0.05 + 1.0,
            ];
        }
        p
    }

    #[test]
    fn mirror_pose_twice_is_identity() {
        let p = test_pose();
        for axis in 0..2 {
            let m = mirror_pose(&p, axis).unwrap();
            assert_eq!(
                m[Joint::LWrist.index()][axis],
                -p[Joint::RWrist.index()][axis]
            );
            assert_eq!(mirror_pose(&m, axis).unwrap(), p);
        }
        assert!(mirror_pose(&p, 2).is_none());
    }

    #[test]
    fn h36m17_mapping() {
        let p = test_pose();
        let h = to_h36m17(&p);
        let names: Vec<_> = H36M17.iter().map(|(n, _)| *n).collect();
        assert_eq!(
            names,
            [
                "pelvis",
                "r_hip",
                "r_knee",
                "r_ankle",
                "l_hip",
                "l_knee",
                "l_ankle",
                "spine",
                "thorax",
                "neck_nose",
                "head",
                "l_shoulder",
                "l_elbow",
                "l_wrist",
                "r_shoulder",
                "r_elbow",
                "r_wrist"
            ]
        );
        assert_eq!(h[0], p[Joint::Pelvis.index()]);
        assert_eq!(h[3], p[Joint::RAnkle.index()]);
        assert_eq!(h[13], p[Joint::LWrist.index()]);
        let (s, c) = (p[Joint::Spine.index()], p[Joint::Chest.index()]);
        for k in 0..3 {
            assert!((h[7][k] - 0.5 * (s[k] + c[k])).abs() < 1e-6);
        }
        for (i, par) in H36M17_PARENTS.iter().enumerate() {
            if let Some(q) = par {
                assert!(*q < i);
            }
        }
    }

    #[test]
    fn flatten_roundtrip() {
        let p = test_pose();
        let v = flatten(&p);
        assert_eq!(v[3 * 7 + 2], p[7][2]);
        assert_eq!(unflatten(&v), p);
    }
}
