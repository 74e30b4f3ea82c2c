//! Mapping source skeletons onto pvhpose's canonical 26 joints
//! ([`pvhpose::skeleton`]): per frame a [`Pose`] (`[[f32; 3]; 26]`), metres, z up.
//!
//! # Families
//!
//! The family is detected from the joint names ([`Family::detect`]):
//!
//! | family | source | joints |
//! |---|---|---|
//! | [`Family::Bandai`] | Bandai-Namco Research Motion Datasets 1 and 2 | 22: `joint_Root`, `Hips`, `Spine`, `Chest`, `Neck`, `Head`, `Shoulder_L`, `UpperArm_L`, `LowerArm_L`, `Hand_L`, `UpperLeg_L`, `LowerLeg_L`, `Foot_L`, `Toes_L` (and `_R`); all end sites have zero offset |
//! | [`Family::CmuMotionBuilder`] | CMU, MotionBuilder-style names (fairmotion 01_01, CreativeInquiry 05_20) | 31: `Hips`, `LHipJoint`, `LeftUpLeg`, `LeftLeg`, `LeftFoot`, `LeftToeBase`, `LowerBack`, `Spine`, `Spine1`, `Neck`, `Neck1`, `Head`, `LeftShoulder`, `LeftArm`, `LeftForeArm`, `LeftHand`, `LeftFingerBase`, `LFingers` or `LeftHandIndex1`, `LThumb`, ... |
//! | [`Family::Cmu3dsMax`] | CMU, 3dsMax-style names (bvh11 131_0x, CreativeInquiry 94_01) | 31: `Hips`, `LHipJoint`, `LeftHip`, `LeftKnee`, `LeftAnkle`, `LeftToe`, `lowerback`, `Chest`, `Chest2`, `lowerneck`, `Neck`, `Head`, `LeftCollar`, `LeftShoulder`, `LeftElbow`, `LeftWrist`, `lhand`, `LFingers`, `LThumb`, ... |
//! | [`Family::Daz`] | CMU in the Daz-friendly release (CreativeInquiry pirouette, salsa_beemsoft) | 43: `hip`, `abdomen`, `chest`, `neck`, `head`, `leftEye`, `rightEye`, `lCollar`, `lShldr`, `lForeArm`, `lHand`, five two-joint fingers (`lMid1`, `lMid2`, ...), `lButtock`, `lThigh`, `lShin`, `lFoot` (foot end site at the ball) |
//! | [`Family::DeepMimic`] | DeepMimic `humanoid3d` (JSON keyframes) | 15: `root`, `chest`, `neck`, `right_hip`, `right_knee`, `right_ankle`, `right_shoulder`, `right_elbow`, `right_wrist`, and `left_` |
//!
//! # Rules
//!
//! `H` below is a per-skeleton reference stature estimated from the legs:
//! `H = (thigh + shin) / 0.491` (hip-joint centre to knee to ankle is 0.245 H + 0.246 H in
//! Drillis & Contini's segment proportions), averaged over both legs, measured on each
//! frame (bone lengths are constant, so it is constant). Proportions used:
//! [`LEG_FRACTION`], [`HAND_FRACTION`], [`NECK_TO_CROWN_FRACTION`],
//! [`EYE_TO_CROWN_FRACTION`], [`HAND_CENTRE`]. `lerp(a, b, t) = a + t (b - a)`.
//!
//! For every family:
//! - `pelvis` = midpoint of the two hip joints.
//! - `l_hand` = `wrist + 0.25 L d`, `l_hand_tip` = `wrist + L d`, with hand length
//!   `L = 0.108 H` and `d` the unit direction of the hand (per family below): a straight
//!   hand and fingers along the hand's own direction.
//!
//! Per family (left side shown; the right side is the same with `_R`, `Right`, `r`,
//! `right_`):
//!
//! | canonical | Bandai | CMU MotionBuilder | CMU 3dsMax | Daz | DeepMimic |
//! |---|---|---|---|---|---|
//! | `spine` | `Spine` | `lerp(Hips, Spine, 0.5)` | `lerp(Hips, Chest, 0.5)` | `abdomen` | `chest` (the humanoid's waist joint) |
//! | `chest` | `Chest` | `Spine` | `Chest` | `chest` | `lerp(chest, neck, 1/3)` |
//! | `neck` | `Neck` | `lerp(Neck, Neck1, 0.5)` | `lerp(lowerneck, Neck, 0.5)` | `neck` | `neck` |
//! | `head` | `Head` | `lerp(Neck1, Head, 0.5)` | `lerp(Neck, Head, 0.5)` | `head` | `neck + R_neck (0, 0.45 c, 0)` |
//! | `head_top` | A | `Head` end site | `Head` end site | B | `neck + R_neck (0, c, 0)` |
//! | `l_clavicle` | `Shoulder_L` | `lerp(LeftShoulder, LeftArm, 0.25)` | `lerp(LeftCollar, LeftShoulder, 0.25)` | `lCollar` | `lerp(neck, left_shoulder, 0.25)` |
//! | `l_shoulder` | `UpperArm_L` | `LeftArm` | `LeftShoulder` | `lShldr` | `left_shoulder` |
//! | `l_elbow` | `LowerArm_L` | `LeftForeArm` | `LeftElbow` | `lForeArm` | `left_elbow` |
//! | `l_wrist` | `Hand_L` | `LeftHand` | `LeftWrist` | `lHand` | `left_wrist` |
//! | hand direction `d` | `R_Hand_L ô` (C) | `LeftHand -> LFingers` (or `LeftHandIndex1`) | `LeftWrist -> LFingers` | `lHand -> lMid1` | `left_elbow -> left_wrist` (the wrist is a fixed joint) |
//! | `l_hip` | `UpperLeg_L` | `LeftUpLeg` | `LeftHip` | `lThigh` | `left_hip` |
//! | `l_knee` | `LowerLeg_L` | `LeftLeg` | `LeftKnee` | `lShin` | `left_knee` |
//! | `l_ankle` | `Foot_L` | `LeftFoot` | `LeftAnkle` | `lFoot` | `left_ankle` |
//! | `l_toe` (ball) | `Toes_L` | `LeftToeBase` | `LeftToe` | `lFoot` end site | D |
//!
//! - **A** (Bandai, end sites have zero offset): `head_top = head + u (0.182 H - |head -
//!   neck|)`, clamped to at least `0.06 H`, where `u = R_Head ô` with `ô` the unit `OFFSET` of
//!   `Head`: the direction of the incoming bone, expressed in the head's own frame, i.e.
//!   the neck continued and turned by the head's rotation (Bandai's joint frames have x
//!   along each bone, so `ô` is x̂). The crown sits `0.182 H` above the neck base (C7 /
//!   shoulder level is at 0.818 H).
//! - **B** (Daz, no crown site but eyes): `u = R_head ŷ` (the head's up axis; Daz's rest
//!   pose is upright with world-aligned frames), `e` = midpoint of `leftEye` and
//!   `rightEye`: `head_top = head + u ((e - head)·u + 0.064 H)` (eye level is 0.936 H).
//! - **C** (Bandai, zero-offset hand end sites): `R_Hand_L ô`, `ô` the unit `OFFSET` of
//!   `Hand_L` (+x̂ on the left, -x̂ on the right): the forearm continued and turned by the
//!   hand's rotation, so it follows wrist flexion.
//! - **D** (DeepMimic): the ball of the foot in the foot box of the character file
//!   (`BodyDefs`, body `left_ankle`, a box of length `l` along x centred at `a`):
//!   `ankle + R_ankle (a_x - l/2 + 0.73 l, a_y, a_z)`, 73 % of the foot length from the
//!   heel, at the box's mid-height. `c` (DeepMimic crown height above the neck joint) is
//!   the top of the `neck` body's sphere: `AttachY + Param0 / 2` (Param0 is the diameter),
//!   0.2775 m for `humanoid3d`.
//!
//! The CMU rules place `neck` halfway up the lower-neck bone because CMU's `Spine1` (=
//! `Neck`, `lowerneck`) sits several centimetres below the shoulder joints; `head` halfway
//! up the upper-neck bone because CMU's `Head` joint is only a head-height below the
//! crown end site. The CMU collars start on the midline, hence the clavicle at a quarter
//! of the collar bone.
//!
//! # Units
//!
//! The caller gives the units ([`Units`]); [`guess_units`] picks them from the leg length
//! when unknown: Bandai centimetres, CMU units (0.056444) for the CMU BVH clips, Daz
//! centimetres for the pirouette and `Units::Scale(1.28)` for the salsa_beemsoft files
//! (their offsets are exactly the Daz skeleton in centimetres divided by 128).

use std::path::Path;

use nalgebra::{Point3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use pvhpose::rig::grid_rotation_for;
use pvhpose::skeleton::{Joint as C, Pose, NUM_JOINTS};
use pvhpose::Axis;

use crate::bvh::{Bvh, FkOptions, JointPose, Units};
use crate::{Error, Result};

/// Thigh + shin (hip-joint centre to knee to ankle) as a fraction of stature.
pub const LEG_FRACTION: f64 = 0.491;
/// Hand length (wrist to middle fingertip) as a fraction of stature.
pub const HAND_FRACTION: f64 = 0.108;
/// Neck base (C7, shoulder level at 0.818 H) to crown as a fraction of stature.
pub const NECK_TO_CROWN_FRACTION: f64 = 0.182;
/// Eye level (0.936 H) to crown as a fraction of stature.
pub const EYE_TO_CROWN_FRACTION: f64 = 0.064;
/// Where `hand` sits along the hand, as a fraction of the hand length from the wrist
/// (halfway from the wrist to the knuckles, which are about half-way along the hand).
pub const HAND_CENTRE: f64 = 0.25;

/// A source skeleton family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Family {
    /// Bandai-Namco Research Motion Datasets (22 joints).
    Bandai,
    /// CMU database, MotionBuilder-style names (`LeftUpLeg`, `LeftArm`, ...).
    CmuMotionBuilder,
    /// CMU database, 3dsMax-style names (`LeftHip`, `LeftCollar`, ...).
    Cmu3dsMax,
    /// CMU database in the Daz-friendly release (`lThigh`, `lShldr`, ...).
    Daz,
    /// DeepMimic's `humanoid3d` character.
    DeepMimic,
    /// Reallusion Character Creator / iClone `CC_Base` rig (CMU re-exported from iClone:
    /// `CC_Base_L_Thigh`, `CC_Base_Spine02`, ..., with twist and share bones).
    CcBase,
}

const BANDAI_SIG: &[&str] = &[
    "Hips",
    "Spine",
    "Chest",
    "Neck",
    "Head",
    "Shoulder_L",
    "UpperArm_L",
    "LowerArm_L",
    "Hand_L",
    "UpperLeg_L",
    "LowerLeg_L",
    "Foot_L",
    "Toes_L",
    "Shoulder_R",
    "UpperArm_R",
    "LowerArm_R",
    "Hand_R",
    "UpperLeg_R",
    "LowerLeg_R",
    "Foot_R",
    "Toes_R",
];
const MB_SIG: &[&str] = &[
    "Hips",
    "LeftUpLeg",
    "LeftLeg",
    "LeftFoot",
    "LeftToeBase",
    "RightUpLeg",
    "RightLeg",
    "RightFoot",
    "RightToeBase",
    "Spine",
    "Spine1",
    "Neck",
    "Neck1",
    "Head",
    "LeftShoulder",
    "LeftArm",
    "LeftForeArm",
    "LeftHand",
    "RightShoulder",
    "RightArm",
    "RightForeArm",
    "RightHand",
];
const MAX_SIG: &[&str] = &[
    "Hips",
    "LeftHip",
    "LeftKnee",
    "LeftAnkle",
    "LeftToe",
    "RightHip",
    "RightKnee",
    "RightAnkle",
    "RightToe",
    "Chest",
    "Chest2",
    "lowerneck",
    "Neck",
    "Head",
    "LeftCollar",
    "LeftShoulder",
    "LeftElbow",
    "LeftWrist",
    "RightCollar",
    "RightShoulder",
    "RightElbow",
    "RightWrist",
];
const DAZ_SIG: &[&str] = &[
    "hip", "abdomen", "chest", "neck", "head", "leftEye", "rightEye", "lCollar", "lShldr",
    "lForeArm", "lHand", "lMid1", "lThigh", "lShin", "lFoot", "rCollar", "rShldr", "rForeArm",
    "rHand", "rMid1", "rThigh", "rShin", "rFoot",
];
const DEEPMIMIC_SIG: &[&str] = &[
    "root",
    "chest",
    "neck",
    "right_hip",
    "right_knee",
    "right_ankle",
    "right_shoulder",
    "right_elbow",
    "right_wrist",
    "left_hip",
    "left_knee",
    "left_ankle",
    "left_shoulder",
    "left_elbow",
    "left_wrist",
];

const CC_SIG: &[&str] = &[
    "CC_Base_Hip",
    "CC_Base_Pelvis",
    "CC_Base_L_Thigh",
    "CC_Base_L_Calf",
    "CC_Base_L_Foot",
    "CC_Base_L_ToeBase",
    "CC_Base_R_Thigh",
    "CC_Base_R_Calf",
    "CC_Base_R_Foot",
    "CC_Base_R_ToeBase",
    "CC_Base_Waist",
    "CC_Base_Spine01",
    "CC_Base_Spine02",
    "CC_Base_NeckTwist01",
    "CC_Base_Head",
    "CC_Base_L_Clavicle",
    "CC_Base_L_Upperarm",
    "CC_Base_L_Forearm",
    "CC_Base_L_Hand",
    "CC_Base_R_Clavicle",
    "CC_Base_R_Upperarm",
    "CC_Base_R_Forearm",
    "CC_Base_R_Hand",
];

impl Family {
    /// All families.
    pub const ALL: [Family; 6] = [
        Family::Bandai,
        Family::CmuMotionBuilder,
        Family::Cmu3dsMax,
        Family::Daz,
        Family::DeepMimic,
        Family::CcBase,
    ];

    /// A short human-readable name.
    pub fn name(self) -> &'static str {
        match self {
            Family::Bandai => "Bandai-Namco (22 joints)",
            Family::CmuMotionBuilder => "CMU MotionBuilder-style (31 joints)",
            Family::Cmu3dsMax => "CMU 3dsMax-style (31 joints)",
            Family::Daz => "CMU Daz-style (43 joints)",
            Family::DeepMimic => "DeepMimic humanoid3d (15 joints)",
            Family::CcBase => "iClone CC_Base (about 100 joints)",
        }
    }

    /// The joint names that identify the family.
    pub fn signature(self) -> &'static [&'static str] {
        match self {
            Family::Bandai => BANDAI_SIG,
            Family::CmuMotionBuilder => MB_SIG,
            Family::Cmu3dsMax => MAX_SIG,
            Family::Daz => DAZ_SIG,
            Family::DeepMimic => DEEPMIMIC_SIG,
            Family::CcBase => CC_SIG,
        }
    }

    /// The family whose signature names are best represented among `names` (at least
    /// 60 % of them present), or `None`. Tolerant of a few missing joints so that a
    /// damaged skeleton is reported as a [`Error::MissingJoint`] of its family rather
    /// than as unknown.
    pub fn detect<S: AsRef<str>>(names: &[S]) -> Option<Family> {
        let mut best: Option<(Family, f64)> = None;
        for f in Family::ALL {
            let sig = f.signature();
            let hits = sig
                .iter()
                .filter(|s| names.iter().any(|n| n.as_ref() == **s))
                .count();
            let score = hits as f64 / sig.len() as f64;
            if score >= 0.6 && best.is_none_or(|(_, b)| score > b) {
                best = Some((f, score));
            }
        }
        best.map(|(f, _)| f)
    }
}

impl std::fmt::Display for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A retargeted motion: canonical poses (metres, z up) with their times.
#[derive(Clone, Debug)]
pub struct Motion26 {
    /// The source family.
    pub family: Family,
    /// What the retargeting assumed for a degenerate skeleton ([`BvhRetarget::warnings`]).
    pub warnings: Vec<String>,
    /// The source file (or `<memory>`).
    pub source: String,
    /// Start time of each frame, seconds from the first.
    pub times: Vec<f64>,
    /// One canonical pose per frame.
    pub frames: Vec<Pose>,
}

impl Motion26 {
    /// Frames per second, from the first frame interval (0 for fewer than 2 frames).
    pub fn fps(&self) -> f64 {
        match self.times.get(1) {
            Some(t) if *t > 0.0 => 1.0 / t,
            _ => 0.0,
        }
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }
}

// ---------------------------------------------------------------------------------------
// The two operations the rules are written in.

/// `lerp(a, b, t) = a + t (b - a)`, as the module docs write it.
fn lerp(a: Point3<f64>, b: Point3<f64>, t: f64) -> Point3<f64> {
    a + (b - a) * t
}

/// The unit vector along `v`, or `None` for a (near-)zero or overflowing one.
fn unit(v: Vector3<f64>) -> Option<Vector3<f64>> {
    let n = v.norm();
    (n > 1e-12 && n.is_finite()).then(|| v * n.recip())
}

// ---------------------------------------------------------------------------------------
// The rules, resolved to source joint indices.

/// A point from source joints.
#[derive(Clone, Copy, Debug)]
enum Pt {
    J(usize),
    Lerp(usize, usize, f64),
    /// A point fixed in a joint's frame: `position + R * offset`.
    Local(usize, Vector3<f64>),
}

impl Pt {
    fn eval(self, p: &[JointPose]) -> Point3<f64> {
        match self {
            Pt::J(i) => p[i].position,
            Pt::Lerp(a, b, t) => lerp(p[a].position, p[b].position, t),
            Pt::Local(j, o) => p[j].position + p[j].rotation * o,
        }
    }
}

#[derive(Clone, Copy, Debug)]
enum Crown {
    /// A crown end site or other point.
    Point(Pt),
    /// Rule A: along the head joint's local axis to 0.182 H above the neck.
    Extend { joint: usize, axis: Vector3<f64> },
    /// The head bone continued: from `joint` along its local `axis` (the incoming bone's
    /// direction in its own frame, so turned by the head's rotation), as far again as
    /// the bone from `from` to `joint` (the crown of a CMU skeleton whose `Head` end site
    /// is missing: CMU's end site is as long as the upper-neck bone, 1.77 against 1.76).
    Continue {
        joint: usize,
        from: usize,
        axis: Vector3<f64>,
    },
    /// Rule B: above the eyes along the head's local up axis.
    Eyes {
        joint: usize,
        axis: Vector3<f64>,
        l_eye: usize,
        r_eye: usize,
    },
}

#[derive(Clone, Copy, Debug)]
enum HandDir {
    /// Wrist towards this joint.
    Toward(usize),
    /// This local axis of the wrist joint.
    Axis(Vector3<f64>),
    /// Along the forearm (elbow to wrist).
    Forearm,
}

#[derive(Clone, Copy, Debug)]
struct Side {
    clavicle: Pt,
    shoulder: usize,
    elbow: usize,
    wrist: usize,
    hand: HandDir,
    hip: usize,
    knee: usize,
    ankle: usize,
    toe: Pt,
}

#[derive(Clone, Copy, Debug)]
struct Rules {
    spine: Pt,
    chest: Pt,
    neck: Pt,
    head: Pt,
    crown: Crown,
    left: Side,
    right: Side,
}

/// Resolves names to indices, with errors that name the canonical joint.
struct Lookup<'a> {
    names: Vec<&'a str>,
    file: &'a str,
    family: Family,
    /// What was assumed for a degenerate skeleton, one line each.
    warnings: std::cell::RefCell<Vec<String>>,
}

impl Lookup<'_> {
    fn get(&self, name: &str, needed_for: C) -> Result<usize> {
        self.any(&[name], needed_for)
    }

    fn find(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|m| *m == name)
    }

    fn warn(&self, message: String) {
        self.warnings
            .borrow_mut()
            .push(format!("{}: {message}", self.file));
    }

    /// The hand's direction towards `fingers`, or, when the skeleton has no such joint
    /// (a hand without fingers), along the forearm, with a warning.
    fn hand_toward(&self, fingers: &[&str], needed_for: C) -> HandDir {
        match fingers.iter().find_map(|n| self.find(n)) {
            Some(i) => HandDir::Toward(i),
            None => {
                self.warn(format!(
                    "no `{}`: `{}` assumed straight along the forearm",
                    fingers.join("` or `"),
                    needed_for.name()
                ));
                HandDir::Forearm
            }
        }
    }

    fn any(&self, names: &[&str], needed_for: C) -> Result<usize> {
        for n in names {
            if let Some(i) = self.names.iter().position(|m| m == n) {
                return Ok(i);
            }
        }
        Err(Error::MissingJoint {
            file: self.file.to_owned(),
            family: self.family.name().to_owned(),
            joint: names.join("` or `"),
            needed_for: needed_for.name().to_owned(),
        })
    }
}

fn side_names(family: Family, left: bool) -> impl Fn(&str) -> String {
    move |base: &str| match family {
        Family::Bandai => format!("{base}_{}", if left { "L" } else { "R" }),
        Family::CmuMotionBuilder | Family::Cmu3dsMax => {
            format!("{}{base}", if left { "Left" } else { "Right" })
        }
        Family::Daz => format!("{}{base}", if left { "l" } else { "r" }),
        Family::DeepMimic => format!("{}_{base}", if left { "left" } else { "right" }),
        Family::CcBase => format!("CC_Base_{}_{base}", if left { "L" } else { "R" }),
    }
}

fn bvh_rules(bvh: &Bvh, family: Family) -> Result<(Rules, Vec<String>)> {
    let lk = Lookup {
        names: bvh.joint_names(),
        file: bvh.source(),
        family,
        warnings: Default::default(),
    };
    let unit_offset = |j: usize, needed_for: C| -> Result<Vector3<f64>> {
        let o = bvh.joints()[j].offset;
        unit(o).ok_or_else(|| Error::MissingJoint {
            file: bvh.source().to_owned(),
            family: family.name().to_owned(),
            joint: format!("{} (with a non-zero OFFSET)", bvh.joints()[j].name),
            needed_for: needed_for.name().to_owned(),
        })
    };
    let side = |left: bool| -> Result<Side> {
        let s = side_names(family, left);
        let c = |l: C, r: C| if left { l } else { r };
        Ok(match family {
            Family::Bandai => {
                let wrist = lk.get(&s("Hand"), c(C::LWrist, C::RWrist))?;
                Side {
                    clavicle: Pt::J(lk.get(&s("Shoulder"), c(C::LClavicle, C::RClavicle))?),
                    shoulder: lk.get(&s("UpperArm"), c(C::LShoulder, C::RShoulder))?,
                    elbow: lk.get(&s("LowerArm"), c(C::LElbow, C::RElbow))?,
                    wrist,
                    hand: HandDir::Axis(unit_offset(wrist, c(C::LHandTip, C::RHandTip))?),
                    hip: lk.get(&s("UpperLeg"), c(C::LHip, C::RHip))?,
                    knee: lk.get(&s("LowerLeg"), c(C::LKnee, C::RKnee))?,
                    ankle: lk.get(&s("Foot"), c(C::LAnkle, C::RAnkle))?,
                    toe: Pt::J(lk.get(&s("Toes"), c(C::LToe, C::RToe))?),
                }
            }
            Family::CmuMotionBuilder => {
                let collar = lk.get(&s("Shoulder"), c(C::LClavicle, C::RClavicle))?;
                let shoulder = lk.get(&s("Arm"), c(C::LShoulder, C::RShoulder))?;
                let fingers = if left {
                    lk.hand_toward(&["LFingers", "LeftHandIndex1"], C::LHandTip)
                } else {
                    lk.hand_toward(&["RFingers", "RightHandIndex1"], C::RHandTip)
                };
                Side {
                    clavicle: Pt::Lerp(collar, shoulder, 0.25),
                    shoulder,
                    elbow: lk.get(&s("ForeArm"), c(C::LElbow, C::RElbow))?,
                    wrist: lk.get(&s("Hand"), c(C::LWrist, C::RWrist))?,
                    hand: fingers,
                    hip: lk.get(&s("UpLeg"), c(C::LHip, C::RHip))?,
                    knee: lk.get(&s("Leg"), c(C::LKnee, C::RKnee))?,
                    ankle: lk.get(&s("Foot"), c(C::LAnkle, C::RAnkle))?,
                    toe: Pt::J(lk.get(&s("ToeBase"), c(C::LToe, C::RToe))?),
                }
            }
            Family::Cmu3dsMax => {
                let collar = lk.get(&s("Collar"), c(C::LClavicle, C::RClavicle))?;
                let shoulder = lk.get(&s("Shoulder"), c(C::LShoulder, C::RShoulder))?;
                let fingers = lk.hand_toward(
                    &[if left { "LFingers" } else { "RFingers" }],
                    c(C::LHandTip, C::RHandTip),
                );
                Side {
                    clavicle: Pt::Lerp(collar, shoulder, 0.25),
                    shoulder,
                    elbow: lk.get(&s("Elbow"), c(C::LElbow, C::RElbow))?,
                    wrist: lk.get(&s("Wrist"), c(C::LWrist, C::RWrist))?,
                    hand: fingers,
                    hip: lk.get(&s("Hip"), c(C::LHip, C::RHip))?,
                    knee: lk.get(&s("Knee"), c(C::LKnee, C::RKnee))?,
                    ankle: lk.get(&s("Ankle"), c(C::LAnkle, C::RAnkle))?,
                    toe: Pt::J(lk.get(&s("Toe"), c(C::LToe, C::RToe))?),
                }
            }
            Family::Daz => Side {
                clavicle: Pt::J(lk.get(&s("Collar"), c(C::LClavicle, C::RClavicle))?),
                shoulder: lk.get(&s("Shldr"), c(C::LShoulder, C::RShoulder))?,
                elbow: lk.get(&s("ForeArm"), c(C::LElbow, C::RElbow))?,
                wrist: lk.get(&s("Hand"), c(C::LWrist, C::RWrist))?,
                hand: lk.hand_toward(&[&s("Mid1")], c(C::LHandTip, C::RHandTip)),
                hip: lk.get(&s("Thigh"), c(C::LHip, C::RHip))?,
                knee: lk.get(&s("Shin"), c(C::LKnee, C::RKnee))?,
                ankle: lk.get(&s("Foot"), c(C::LAnkle, C::RAnkle))?,
                toe: Pt::J(lk.get(&format!("{}/end", s("Foot")), c(C::LToe, C::RToe))?),
            },
            Family::CcBase => Side {
                clavicle: Pt::J(lk.get(&s("Clavicle"), c(C::LClavicle, C::RClavicle))?),
                shoulder: lk.get(&s("Upperarm"), c(C::LShoulder, C::RShoulder))?,
                elbow: lk.get(&s("Forearm"), c(C::LElbow, C::RElbow))?,
                wrist: lk.get(&s("Hand"), c(C::LWrist, C::RWrist))?,
                hand: lk.hand_toward(&[&s("Mid1")], c(C::LHandTip, C::RHandTip)),
                hip: lk.get(&s("Thigh"), c(C::LHip, C::RHip))?,
                knee: lk.get(&s("Calf"), c(C::LKnee, C::RKnee))?,
                ankle: lk.get(&s("Foot"), c(C::LAnkle, C::RAnkle))?,
                toe: Pt::J(lk.get(&s("ToeBase"), c(C::LToe, C::RToe))?),
            },
            Family::DeepMimic => return Err(deepmimic_not_bvh()),
        })
    };
    // The crown from a `Head` end site, or, when it is missing or has zero length (as in
    // some retargeted libraries), the head bone continued, with a warning.
    let crown_site = |head: usize| -> Result<Crown> {
        let site = lk
            .find("Head/end")
            .filter(|&i| unit(bvh.joints()[i].offset).is_some());
        if let Some(i) = site {
            return Ok(Crown::Point(Pt::J(i)));
        }
        lk.warn(format!(
            "the `Head` end site is {}: `head_top` assumed as far beyond `Head` as `Head` is \
             from its parent, along that bone turned by the head",
            if lk.find("Head/end").is_some() {
                "zero-length"
            } else {
                "missing"
            }
        ));
        let from = bvh.joints()[head]
            .parent
            .ok_or_else(|| Error::MissingJoint {
                file: bvh.source().to_owned(),
                family: family.name().to_owned(),
                joint: "a parent of `Head`".into(),
                needed_for: C::HeadTop.name().to_owned(),
            })?;
        Ok(Crown::Continue {
            joint: head,
            from,
            axis: unit_offset(head, C::HeadTop)?,
        })
    };
    let left = side(true)?;
    let right = side(false)?;
    // Spine, chest, neck and head on joints of those names, the crown by rule A.
    let trunk = |[spine, chest, neck, head]: [&str; 4]| -> Result<Rules> {
        let head = lk.get(head, C::Head)?;
        Ok(Rules {
            spine: Pt::J(lk.get(spine, C::Spine)?),
            chest: Pt::J(lk.get(chest, C::Chest)?),
            neck: Pt::J(lk.get(neck, C::Neck)?),
            head: Pt::J(head),
            crown: Crown::Extend {
                joint: head,
                axis: unit_offset(head, C::HeadTop)?,
            },
            left,
            right,
        })
    };
    let rules = match family {
        Family::Bandai => trunk(["Spine", "Chest", "Neck", "Head"])?,
        Family::CmuMotionBuilder => {
            let hips = lk.get("Hips", C::Spine)?;
            let spine = lk.get("Spine", C::Spine)?;
            let neck = lk.get("Neck", C::Neck)?;
            let neck1 = lk.get("Neck1", C::Neck)?;
            let head = lk.get("Head", C::Head)?;
            Rules {
                spine: Pt::Lerp(hips, spine, 0.5),
                chest: Pt::J(spine),
                neck: Pt::Lerp(neck, neck1, 0.5),
                head: Pt::Lerp(neck1, head, 0.5),
                crown: crown_site(head)?,
                left,
                right,
            }
        }
        Family::Cmu3dsMax => {
            let hips = lk.get("Hips", C::Spine)?;
            let chest = lk.get("Chest", C::Chest)?;
            let lowerneck = lk.get("lowerneck", C::Neck)?;
            let neck = lk.get("Neck", C::Neck)?;
            let head = lk.get("Head", C::Head)?;
            Rules {
                spine: Pt::Lerp(hips, chest, 0.5),
                chest: Pt::J(chest),
                neck: Pt::Lerp(lowerneck, neck, 0.5),
                head: Pt::Lerp(neck, head, 0.5),
                crown: crown_site(head)?,
                left,
                right,
            }
        }
        Family::Daz => {
            let head = lk.get("head", C::Head)?;
            Rules {
                spine: Pt::J(lk.get("abdomen", C::Spine)?),
                chest: Pt::J(lk.get("chest", C::Chest)?),
                neck: Pt::J(lk.get("neck", C::Neck)?),
                head: Pt::J(head),
                crown: Crown::Eyes {
                    joint: head,
                    axis: Vector3::y(),
                    l_eye: lk.get("leftEye", C::HeadTop)?,
                    r_eye: lk.get("rightEye", C::HeadTop)?,
                },
                left,
                right,
            }
        }
        Family::CcBase => trunk([
            "CC_Base_Spine01",
            "CC_Base_Spine02",
            "CC_Base_NeckTwist01",
            "CC_Base_Head",
        ])?,
        Family::DeepMimic => return Err(deepmimic_not_bvh()),
    };
    Ok((rules, lk.warnings.into_inner()))
}

fn deepmimic_not_bvh() -> Error {
    Error::arg(
        "family",
        "DeepMimic motions are JSON keyframes, not BVH; use retarget_deepmimic",
    )
}

/// The reference stature `H` from the legs of a frame (see the module docs).
fn stature(p: &[JointPose], l: &Side, r: &Side) -> f64 {
    let leg = |s: &Side| {
        (p[s.hip].position - p[s.knee].position).norm()
            + (p[s.knee].position - p[s.ankle].position).norm()
    };
    0.5 * (leg(l) + leg(r)) / LEG_FRACTION
}

/// Fills the arm and leg of one side.
fn apply_side(p: &[JointPose], s: &Side, h: f64, out: &mut [Point3<f64>; NUM_JOINTS], left: bool) {
    let pick = |l: C, r: C| if left { l.index() } else { r.index() };
    let wrist = p[s.wrist].position;
    let elbow = p[s.elbow].position;
    let forearm = unit(wrist - elbow).unwrap_or(Vector3::new(0.0, 0.0, -1.0));
    let d = match s.hand {
        HandDir::Toward(j) => unit(p[j].position - wrist),
        HandDir::Axis(a) => unit(p[s.wrist].rotation * a),
        HandDir::Forearm => None,
    }
    .unwrap_or(forearm);
    let lh = HAND_FRACTION * h;
    out[pick(C::LClavicle, C::RClavicle)] = s.clavicle.eval(p);
    out[pick(C::LShoulder, C::RShoulder)] = p[s.shoulder].position;
    out[pick(C::LElbow, C::RElbow)] = elbow;
    out[pick(C::LWrist, C::RWrist)] = wrist;
    out[pick(C::LHand, C::RHand)] = wrist + d * (HAND_CENTRE * lh);
    out[pick(C::LHandTip, C::RHandTip)] = wrist + d * lh;
    out[pick(C::LHip, C::RHip)] = p[s.hip].position;
    out[pick(C::LKnee, C::RKnee)] = p[s.knee].position;
    out[pick(C::LAnkle, C::RAnkle)] = p[s.ankle].position;
    out[pick(C::LToe, C::RToe)] = s.toe.eval(p);
}

fn apply_rules(p: &[JointPose], r: &Rules) -> Pose {
    let h = stature(p, &r.left, &r.right);
    let mut out = [Point3::origin(); NUM_JOINTS];
    apply_side(p, &r.left, h, &mut out, true);
    apply_side(p, &r.right, h, &mut out, false);
    out[C::Pelvis.index()] = lerp(out[C::LHip.index()], out[C::RHip.index()], 0.5);
    out[C::Spine.index()] = r.spine.eval(p);
    out[C::Chest.index()] = r.chest.eval(p);
    let neck = r.neck.eval(p);
    let head = r.head.eval(p);
    out[C::Neck.index()] = neck;
    out[C::Head.index()] = head;
    out[C::HeadTop.index()] = match r.crown {
        Crown::Point(pt) => pt.eval(p),
        Crown::Continue { joint, from, axis } => {
            let u = unit(p[joint].rotation * axis).unwrap_or(Vector3::z());
            p[joint].position + u * (p[joint].position - p[from].position).norm()
        }
        Crown::Extend { joint, axis } => {
            let u = unit(p[joint].rotation * axis).unwrap_or(Vector3::z());
            let l = (NECK_TO_CROWN_FRACTION * h - (head - neck).norm()).max(0.06 * h);
            head + u * l
        }
        Crown::Eyes {
            joint,
            axis,
            l_eye,
            r_eye,
        } => {
            let u = unit(p[joint].rotation * axis).unwrap_or(Vector3::z());
            let e = lerp(p[l_eye].position, p[r_eye].position, 0.5);
            let l = (e - head).dot(&u) + EYE_TO_CROWN_FRACTION * h;
            head + u * l
        }
    };
    let mut pose = [[0.0f32; 3]; NUM_JOINTS];
    for (o, v) in pose.iter_mut().zip(out.iter()) {
        *o = v.coords.map(|x| x as f32).into();
    }
    pose
}

/// Retargets BVH frames onto the canonical skeleton, with the joint lookups done once.
#[derive(Clone, Debug)]
pub struct BvhRetarget {
    family: Family,
    rules: Rules,
    warnings: Vec<String>,
}

impl BvhRetarget {
    /// Detects the family from the joint names and resolves its rules. Errors:
    /// [`Error::UnknownSkeleton`] if no family matches, [`Error::MissingJoint`] if the
    /// family matches but lacks a joint that a rule needs.
    pub fn new(bvh: &Bvh) -> Result<BvhRetarget> {
        let names = bvh.joint_names();
        let family = Family::detect(&names)
            .filter(|f| *f != Family::DeepMimic)
            .ok_or_else(|| unknown_skeleton(bvh.source(), &names))?;
        BvhRetarget::with_family(bvh, family)
    }

    /// Resolves the rules of a given family (errors as [`BvhRetarget::new`]).
    pub fn with_family(bvh: &Bvh, family: Family) -> Result<BvhRetarget> {
        let (rules, warnings) = bvh_rules(bvh, family)?;
        Ok(BvhRetarget {
            family,
            rules,
            warnings,
        })
    }

    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// What was assumed because the skeleton lacks something a rule reads (a zero-length
    /// `Head` end site, a hand without fingers), one line each; empty for a whole one.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The canonical pose of one frame. `scratch` holds the FK result (reused between
    /// calls to avoid allocation).
    pub fn pose(
        &self,
        bvh: &Bvh,
        frame: usize,
        opts: &FkOptions,
        scratch: &mut Vec<JointPose>,
    ) -> Result<Pose> {
        bvh.fk_into(frame, opts, scratch)?;
        Ok(apply_rules(scratch, &self.rules))
    }

    /// Every frame.
    pub fn motion(&self, bvh: &Bvh, opts: &FkOptions) -> Result<Motion26> {
        let mut scratch = Vec::with_capacity(bvh.joints().len());
        let mut frames = Vec::with_capacity(bvh.num_frames());
        for f in 0..bvh.num_frames() {
            frames.push(self.pose(bvh, f, opts, &mut scratch)?);
        }
        Ok(Motion26 {
            family: self.family,
            warnings: self.warnings.clone(),
            source: bvh.source().to_owned(),
            times: (0..bvh.num_frames())
                .map(|i| i as f64 * bvh.frame_time())
                .collect(),
            frames,
        })
    }
}

fn unknown_skeleton(file: &str, names: &[&str]) -> Error {
    let shown: Vec<&str> = names
        .iter()
        .filter(|n| !n.contains('/'))
        .take(12)
        .copied()
        .collect();
    Error::UnknownSkeleton {
        file: file.to_owned(),
        message: format!(
            "the joint names ({}{}) match none of the supported skeletons (Bandai-Namco \
             `Hips`/`UpperArm_L`/`Toes_L`, CMU MotionBuilder `LeftUpLeg`/`LeftArm`, CMU 3dsMax \
             `LeftHip`/`LeftCollar`, Daz `lThigh`/`lShldr`); expected at least 60 % of one \
             family's joint names",
            shown.join(", "),
            if names.len() > shown.len() {
                ", ..."
            } else {
                ""
            }
        ),
    }
}

/// Detects the family and retargets every frame of a BVH file in the given units (file
/// up axis `+y`).
pub fn retarget_bvh(bvh: &Bvh, units: Units) -> Result<Motion26> {
    BvhRetarget::new(bvh)?.motion(bvh, &FkOptions::new(units))
}

/// Reads a BVH file and retargets it; `units: None` uses [`guess_units`].
pub fn load_bvh(path: impl AsRef<Path>, units: Option<Units>) -> Result<Motion26> {
    let bvh = Bvh::from_path(path)?;
    let units = match units {
        Some(u) => u,
        None => guess_units(&bvh)?,
    };
    retarget_bvh(&bvh, units)
}

/// Guesses a BVH file's units from its family and its leg length in file units (in frame
/// 0: hip to knee to ankle, averaged over both legs): among the family's plausible
/// presets, the one that brings the leg closest (in ratio) to an adult's 0.82 m. Presets:
/// Bandai centimetres or metres; CMU [`Units::Cmu`], metres, centimetres or inches; Daz
/// centimetres, metres or `Scale(1.28)` (the salsa_beemsoft files are the Daz skeleton in
/// centimetres divided by 128). A heuristic: pass the units explicitly when known.
pub fn guess_units(bvh: &Bvh) -> Result<Units> {
    let rt = BvhRetarget::new(bvh)?;
    let cands: &[Units] = match rt.family {
        Family::Bandai => &[Units::Centimetres, Units::Metres],
        Family::CmuMotionBuilder | Family::Cmu3dsMax => {
            &[Units::Cmu, Units::Metres, Units::Centimetres, Units::Inches]
        }
        Family::Daz => &[Units::Centimetres, Units::Metres, Units::Scale(1.28)],
        Family::CcBase => &[Units::Centimetres, Units::Metres],
        Family::DeepMimic => &[Units::Metres],
    };
    if bvh.num_frames() == 0 {
        return Err(Error::arg(
            "bvh",
            format!("`{}` has no frames to measure the legs on", bvh.source()),
        ));
    }
    let mut scratch = Vec::new();
    bvh.fk_into(0, &FkOptions::raw(), &mut scratch)?;
    let leg = LEG_FRACTION * stature(&scratch, &rt.rules.left, &rt.rules.right);
    let mut best = (cands[0], f64::INFINITY);
    for &u in cands {
        let err = (leg * u.scale() / 0.82).ln().abs();
        if err < best.1 {
            best = (u, err);
        }
    }
    Ok(best.0)
}

// ---------------------------------------------------------------------------------------
// DeepMimic.

/// A DeepMimic joint type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DmJointKind {
    /// The root (`"none"`): 3 position + 4 quaternion values.
    Root,
    /// Spherical: a quaternion `(w, x, y, z)`, 4 values.
    Spherical,
    /// Revolute: one angle in radians about the joint's local z axis.
    Revolute,
    /// Fixed: no values.
    Fixed,
}

impl DmJointKind {
    /// Values per keyframe.
    pub fn dofs(self) -> usize {
        match self {
            DmJointKind::Root => 7,
            DmJointKind::Spherical => 4,
            DmJointKind::Revolute => 1,
            DmJointKind::Fixed => 0,
        }
    }
}

/// A joint of a DeepMimic character.
#[derive(Clone, Debug, PartialEq)]
pub struct DmJoint {
    /// The name, e.g. `right_knee`.
    pub name: String,
    /// The parent's index, `None` for the root.
    pub parent: Option<usize>,
    /// The joint type.
    pub kind: DmJointKind,
    /// Position in the parent's frame, metres (`AttachX/Y/Z`).
    pub attach: Vector3<f64>,
}

/// A DeepMimic character (`humanoid3d_character.txt`): the skeleton, plus the two body
/// shapes the retargeting reads (head sphere, foot box).
#[derive(Clone, Debug)]
pub struct DeepMimicCharacter {
    source: String,
    joints: Vec<DmJoint>,
    /// Crown height above the neck joint (top of the `neck` body sphere).
    crown: f64,
    /// Ball of the foot in the ankle frames (left, right).
    balls: [Vector3<f64>; 2],
}

/// A DeepMimic motion: keyframes `[dt, root pos (3), root quat (4), joint values...]`.
#[derive(Clone, Debug)]
pub struct DeepMimicMotion {
    source: String,
    /// `"wrap"` (cyclic) or `"none"`.
    pub loop_mode: String,
    /// The keyframes as read.
    pub frames: Vec<Vec<f64>>,
    frame_lines: Vec<usize>,
}

fn json_err(file: &str, e: &serde_json::Error) -> Error {
    if e.is_eof() {
        Error::truncated(file, e.line(), format!("JSON ends early: {e}"))
    } else {
        Error::syntax(file, e.line(), format!("not valid JSON: {e}"))
    }
}

fn read_text(path: &Path) -> Result<String> {
    Ok(pvhpose::files::read_to_string(
        path,
        pvhpose::files::Limit::Motion,
    )?)
}

impl DeepMimicCharacter {
    /// Reads a character file.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        Self::parse_named(&read_text(path)?, &path.display().to_string())
    }

    /// Parses a character file's JSON; errors name the file as `name`.
    pub fn parse_named(text: &str, name: &str) -> Result<Self> {
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| json_err(name, &e))?;
        let bad = |m: String| Error::syntax(name, 1, m);
        let js = v
            .get("Skeleton")
            .and_then(|s| s.get("Joints"))
            .and_then(|j| j.as_array())
            .ok_or_else(|| bad("expected `Skeleton.Joints`, an array of joints".into()))?;
        let mut joints = Vec::with_capacity(js.len());
        for (k, j) in js.iter().enumerate() {
            let num = |key: &str| -> Result<f64> {
                j.get(key)
                    .and_then(|x| x.as_f64())
                    .ok_or_else(|| bad(format!("joint {k}: expected a number `{key}`")))
            };
            let jname = j
                .get("Name")
                .and_then(|x| x.as_str())
                .ok_or_else(|| bad(format!("joint {k}: expected a string `Name`")))?
                .to_owned();
            let id = num("ID")?;
            if id != k as f64 {
                return Err(bad(format!(
                    "joint `{jname}`: ID {id} out of order; expected joints listed by ID, 0 first"
                )));
            }
            let parent = num("Parent")?;
            let parent = if parent < 0.0 {
                None
            } else if parent < k as f64 && parent.fract() == 0.0 {
                Some(parent as usize)
            } else {
                return Err(bad(format!(
                    "joint `{jname}`: Parent {parent} must be -1 or the ID of an earlier joint"
                )));
            };
            let kind = match j.get("Type").and_then(|x| x.as_str()) {
                Some("none") => DmJointKind::Root,
                Some("spherical") => DmJointKind::Spherical,
                Some("revolute") => DmJointKind::Revolute,
                Some("fixed") => DmJointKind::Fixed,
                other => {
                    return Err(bad(format!(
                    "joint `{jname}`: Type {other:?}; expected none, spherical, revolute or fixed"
                )))
                }
            };
            if (kind == DmJointKind::Root) != parent.is_none() {
                return Err(bad(format!(
                    "joint `{jname}`: only the root (Parent -1) may have Type none"
                )));
            }
            for t in ["AttachThetaX", "AttachThetaY", "AttachThetaZ"] {
                if j.get(t).and_then(|x| x.as_f64()).unwrap_or(0.0) != 0.0 {
                    return Err(bad(format!(
                        "joint `{jname}`: non-zero {t} is not supported (every humanoid3d joint has 0)"
                    )));
                }
            }
            joints.push(DmJoint {
                name: jname,
                parent,
                kind,
                attach: Vector3::new(num("AttachX")?, num("AttachY")?, num("AttachZ")?),
            });
        }
        let missing = |what: &str, for_: C| Error::MissingJoint {
            file: name.to_owned(),
            family: Family::DeepMimic.name().to_owned(),
            joint: what.to_owned(),
            needed_for: for_.name().to_owned(),
        };
        let bodies = v.get("BodyDefs").and_then(|b| b.as_array());
        // (position in the joint's frame, the shape's three parameters)
        let body = |bname: &str, shape: &str| -> Option<(Vector3<f64>, [f64; 3])> {
            let b = bodies?.iter().find(|b| {
                b.get("Name").and_then(|x| x.as_str()) == Some(bname)
                    && b.get("Shape").and_then(|x| x.as_str()) == Some(shape)
            })?;
            let g = |k: &str| b.get(k).and_then(|x| x.as_f64());
            Some((
                Vector3::new(g("AttachX")?, g("AttachY")?, g("AttachZ")?),
                [g("Param0")?, g("Param1")?, g("Param2")?],
            ))
        };
        let (head_at, head_p) = body("neck", "sphere")
            .ok_or_else(|| missing("BodyDefs `neck` (sphere)", C::HeadTop))?;
        let crown = head_at[1] + 0.5 * head_p[0];
        let ball = |side: &str, for_: C| -> Result<Vector3<f64>> {
            let (a, p) = body(&format!("{side}_ankle"), "box")
                .ok_or_else(|| missing(&format!("BodyDefs `{side}_ankle` (box)"), for_))?;
            Ok(Vector3::new(a[0] - 0.5 * p[0] + 0.73 * p[0], a[1], a[2]))
        };
        let balls = [ball("left", C::LToe)?, ball("right", C::RToe)?];
        let ch = DeepMimicCharacter {
            source: name.to_owned(),
            joints,
            crown,
            balls,
        };
        Ok(ch)
    }

    /// The joints, parents first.
    pub fn joints(&self) -> &[DmJoint] {
        &self.joints
    }

    /// Values per keyframe, including the leading duration.
    pub fn frame_len(&self) -> usize {
        1 + self.joints.iter().map(|j| j.kind.dofs()).sum::<usize>()
    }

    /// Forward kinematics of one keyframe (`[dt, root pos, root quat, ...]`) into `out`:
    /// world positions (metres) and orientations, with DeepMimic's y up rotated onto z as
    /// for BVH (the SDK's rotation, [`pvhpose::rig::grid_rotation_for`] inverted:
    /// `(x, y, z) -> (z, x, y)`).
    pub fn fk_into(&self, frame: &[f64], out: &mut Vec<JointPose>) -> Result<()> {
        if frame.len() != self.frame_len() {
            return Err(Error::arg(
                "frame",
                format!(
                    "{} values; `{}` expects {} (duration, root position and quaternion, then each joint)",
                    frame.len(),
                    self.source,
                    self.frame_len()
                ),
            ));
        }
        let world = grid_rotation_for(Axis::PosY).inverse();
        out.resize(self.joints.len(), JointPose::default());
        let mut k = 1;
        for (i, j) in self.joints.iter().enumerate() {
            let (t, r) = match j.kind {
                DmJointKind::Root => {
                    let t = Vector3::new(frame[k], frame[k + 1], frame[k + 2]);
                    let q = quat(&frame[k + 3..k + 7], &self.source, &j.name)?;
                    (t, q)
                }
                DmJointKind::Spherical => {
                    (j.attach, quat(&frame[k..k + 4], &self.source, &j.name)?)
                }
                DmJointKind::Revolute => (
                    j.attach,
                    Rotation3::from_axis_angle(&Vector3::z_axis(), frame[k]),
                ),
                DmJointKind::Fixed => (j.attach, Rotation3::identity()),
            };
            k += j.kind.dofs();
            let (pp, pr) = match j.parent {
                Some(p) => (out[p].position, out[p].rotation),
                None => (Point3::origin(), world),
            };
            out[i] = JointPose {
                position: pp + pr * t,
                rotation: pr * r,
            };
        }
        Ok(())
    }
}

/// The rotation of a quaternion given as `(w, x, y, z)` (normalised here).
fn quat(q: &[f64], file: &str, joint: &str) -> Result<Rotation3<f64>> {
    let quaternion = Quaternion::new(q[0], q[1], q[2], q[3]);
    let n = quaternion.norm();
    if !(n > 1e-6 && n.is_finite()) {
        return Err(Error::arg(
            "frame",
            format!("{file}: joint `{joint}`: quaternion {q:?} has no direction; expected (w, x, y, z) of unit length"),
        ));
    }
    Ok(UnitQuaternion::from_quaternion(quaternion).to_rotation_matrix())
}

/// 1-based line where each element of the top-level `"Frames"` array starts.
fn frame_lines(text: &str) -> Vec<usize> {
    let mut out = Vec::new();
    let Some(start) = text.find("\"Frames\"") else {
        return out;
    };
    let mut line = 1 + text[..start].matches('\n').count();
    let mut depth = 0usize;
    let mut in_str = false;
    for c in text[start + 8..].chars() {
        match c {
            '\n' => line += 1,
            '"' => in_str = !in_str,
            '[' if !in_str => {
                depth += 1;
                if depth == 2 {
                    out.push(line);
                }
            }
            ']' if !in_str => {
                if depth <= 1 {
                    break;
                }
                depth -= 1;
            }
            _ => {}
        }
    }
    out
}

impl DeepMimicMotion {
    /// Reads a motion file.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        Self::parse_named(&read_text(path)?, &path.display().to_string())
    }

    /// Parses a motion file's JSON; errors name the file as `name`.
    pub fn parse_named(text: &str, name: &str) -> Result<Self> {
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| json_err(name, &e))?;
        let lines = frame_lines(text);
        let line_of = |k: usize| lines.get(k).copied().unwrap_or(1);
        let loop_mode = v
            .get("Loop")
            .and_then(|x| x.as_str())
            .unwrap_or("none")
            .to_owned();
        let fs = v
            .get("Frames")
            .and_then(|f| f.as_array())
            .ok_or_else(|| Error::syntax(name, 1, "expected `Frames`, an array of keyframes"))?;
        let mut frames = Vec::with_capacity(fs.len());
        for (k, f) in fs.iter().enumerate() {
            let arr = f.as_array().ok_or_else(|| {
                Error::syntax(
                    name,
                    line_of(k),
                    format!("keyframe {k} is not an array of numbers"),
                )
            })?;
            let mut vals = Vec::with_capacity(arr.len());
            for (i, x) in arr.iter().enumerate() {
                match x.as_f64().filter(|x| x.abs() <= crate::bvh::MAX_VALUE) {
                    Some(x) => vals.push(x),
                    None => {
                        return Err(Error::syntax(
                            name,
                            line_of(k),
                            format!(
                                "keyframe {k}, value {i}: `{x}`; expected a finite number \
                                 within +-{}",
                                crate::bvh::MAX_VALUE
                            ),
                        ))
                    }
                }
            }
            if vals.first().is_some_and(|dt| *dt < 0.0) {
                return Err(Error::syntax(
                    name,
                    line_of(k),
                    format!("keyframe {k}: negative duration {}", vals[0]),
                ));
            }
            frames.push(vals);
        }
        Ok(DeepMimicMotion {
            source: name.to_owned(),
            loop_mode,
            frames,
            frame_lines: lines,
        })
    }

    /// The file name used in messages.
    pub fn source(&self) -> &str {
        &self.source
    }
}

/// Retargets a DeepMimic motion onto the canonical skeleton (rules in the module docs).
/// Errors: [`Error::FrameLength`] if a keyframe does not fit the character,
/// [`Error::MissingJoint`] if the character lacks a joint the rules need.
pub fn retarget_deepmimic(ch: &DeepMimicCharacter, motion: &DeepMimicMotion) -> Result<Motion26> {
    let lk = Lookup {
        names: ch.joints.iter().map(|j| j.name.as_str()).collect(),
        file: &ch.source,
        family: Family::DeepMimic,
        warnings: Default::default(),
    };
    let chest = lk.get("chest", C::Spine)?;
    let neck = lk.get("neck", C::Neck)?;
    let side = |left: bool| -> Result<Side> {
        let s = side_names(Family::DeepMimic, left);
        let c = |l: C, r: C| if left { l } else { r };
        let shoulder = lk.get(&s("shoulder"), c(C::LShoulder, C::RShoulder))?;
        let ankle = lk.get(&s("ankle"), c(C::LAnkle, C::RAnkle))?;
        Ok(Side {
            clavicle: Pt::Lerp(neck, shoulder, 0.25),
            shoulder,
            elbow: lk.get(&s("elbow"), c(C::LElbow, C::RElbow))?,
            wrist: lk.get(&s("wrist"), c(C::LWrist, C::RWrist))?,
            hand: HandDir::Forearm,
            hip: lk.get(&s("hip"), c(C::LHip, C::RHip))?,
            knee: lk.get(&s("knee"), c(C::LKnee, C::RKnee))?,
            ankle,
            toe: Pt::Local(ankle, ch.balls[usize::from(!left)]),
        })
    };
    let rules = Rules {
        spine: Pt::J(chest),
        chest: Pt::Lerp(chest, neck, 1.0 / 3.0),
        neck: Pt::J(neck),
        head: Pt::Local(neck, Vector3::new(0.0, 0.45 * ch.crown, 0.0)),
        crown: Crown::Point(Pt::Local(neck, Vector3::new(0.0, ch.crown, 0.0))),
        left: side(true)?,
        right: side(false)?,
    };
    let mut scratch = Vec::with_capacity(ch.joints.len());
    let mut frames = Vec::with_capacity(motion.frames.len());
    let mut times = Vec::with_capacity(motion.frames.len());
    let mut t = 0.0;
    let expected = ch.frame_len();
    for (k, f) in motion.frames.iter().enumerate() {
        if f.len() != expected {
            return Err(Error::FrameLength {
                file: motion.source.clone(),
                line: motion.frame_lines.get(k).copied().unwrap_or(0),
                frame: k,
                got: f.len(),
                expected,
            });
        }
        ch.fk_into(f, &mut scratch)?;
        frames.push(apply_rules(&scratch, &rules));
        times.push(t);
        t += f[0];
    }
    Ok(Motion26 {
        family: Family::DeepMimic,
        warnings: Vec::new(),
        source: motion.source.clone(),
        times,
        frames,
    })
}
