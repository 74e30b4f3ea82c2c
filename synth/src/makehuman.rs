//! The MakeHuman body: a real human mesh (CC0, MakeHuman's `hm08` base mesh) shaped by
//! MakeHuman's macro targets, skinned to a 31-bone rig named like the CMU
//! MotionBuilder skeleton, and posed from the 26 canonical joint positions.
//!
//! # The asset
//!
//! `synth/assets/makehuman/body.bin` (about 5.4 MB, embedded in the library with
//! `include_bytes!`, so nothing is read at run time) is made by
//! `synth/tools/make_body_asset.py` from the MakeHuman files; its docstring documents
//! the binary layout and `synth/assets/makehuman/CREDITS.md` the licence. It holds the
//! `body` group of the base mesh (13,380 vertices, 26,756 triangles, closed and
//! outward-oriented), in metres, z up, the subject's left towards +x and **the body
//! facing -y**; the 4 largest skinning weights per vertex; the rig's joint points (the
//! means of MakeHuman's joint-cube helpers); and 108 macro targets (adults, children
//! and babies) as per-vertex deltas quantised to 0.1 mm, with the matching delta of
//! every joint point.
//!
//! # Shape
//!
//! [`Shape`] holds MakeHuman's macro parameters, each in [0, 1] (`youth` in [0, 2]),
//! combined as MakeHuman does: every target is weighted by the product of its
//! parameters' weights, where a parameter interpolates linearly between the provided
//! extremes (and, for the three-level ones, through the average):
//!
//! - gender `g`: female `1 - g`, male `g`;
//! - the age anchor, from `youth` `y` and `age` `a`:
//!   - `y = 0` (an adult): young `1 - a`, old `a` (MakeHuman's age 0.5 to 1.0: 25 to
//!     90 years);
//!   - `0 < y <= 1`: young `1 - y`, child `y` (MakeHuman's age 0.5 down to 0.1875: 25
//!     to 10 years);
//!   - `1 < y <= 2`: child `2 - y`, baby `y - 1` (MakeHuman's age 0.1875 down to 0: 10
//!     years to 1 year);
//!
//!   so `age` only counts for adults (`y = 0`; a child or baby is never also old), and
//!   `y = 0` gives exactly the adult shape of the first line ([`Shape::years`] gives
//!   the approximate age the blend stands for);
//! - muscle and weight `m`: min `max(0, 1 - 2m)`, max `max(0, 2m - 1)`, average the rest;
//! - height `h`: min `max(0, 1 - 2h)`, max `max(0, 2h - 1)` (0.5: no height target);
//! - proportions `p`: uncommon `max(0, 1 - 2p)`, ideal `max(0, 2p - 1)`.
//!
//! The targets applied are `race-{gender}-{age}` (MakeHuman's default race mix, 1/3 of
//! each of its three races, the part of the shape that carries gender and age),
//! `universal-{gender}-{age}-{muscle}-{weight}`, `height-{gender}-{age}-{height}` and
//! `proportions-{gender}-{age}-{proportions}`, `{age}` being each of the age anchors
//! young, old, child and baby (MakeHuman ships no baby proportions targets, so the baby
//! part of a shape ignores proportions, as in MakeHuman; MakeHuman also varies the
//! height and proportions targets with muscle and weight; the asset keeps the
//! average-muscle, average-weight ones: the others differ from them by under 0.4 mm
//! per vertex on average, a few centimetres at most, but for one odd MakeHuman file).
//! The joints move with the targets exactly as in MakeHuman: each rig joint is the
//! mean of its joint-cube vertices, and the targets move those too. The shaped body is then placed with its lowest vertex
//! at z = 0 and its pelvis (the midpoint of the hip joints) at x = y = 0.
//!
//! # Posing
//!
//! [`MakeHumanBody`] implements [`BodyModel`]: every rig bone follows a segment of
//! the canonical skeleton (position-based retargeting, so every motion source is
//! handled the same way):
//!
//! | rig bones | canonical segment | twist about the segment |
//! |---|---|---|
//! | `Hips`, `LowerBack` | pelvis -> spine | `Hips`: the hip line `l_hip - r_hip`; `LowerBack` inherits |
//! | `Spine` | spine -> chest | the mean of the hip and shoulder lines |
//! | `Spine1` | chest -> neck | the shoulder line `l_shoulder - r_shoulder` |
//! | `Neck`, `Neck1` | neck -> head | inherited |
//! | `Head` | head -> head_top | inherited (the canonical skeleton has no face direction) |
//! | `LeftShoulder` | l_clavicle -> l_shoulder | inherited |
//! | `LeftArm` | l_shoulder -> l_elbow | the elbow's bend plane (`l_wrist - l_elbow`), faded out as the arm straightens |
//! | `LeftForeArm` | l_elbow -> l_wrist | inherited (a hinge once the upper arm is twisted) |
//! | `LeftHand`, `LeftFingerBase`, `LThumb` | l_wrist -> l_hand | inherited |
//! | `LeftHandFinger1` | l_hand -> l_hand_tip | inherited |
//! | `LHipJoint` | pelvis -> l_hip | inherited |
//! | `LeftUpLeg` | l_hip -> l_knee | the knee's forward direction: `l_toe - l_ankle` plus `l_knee - l_ankle` (unit vectors) |
//! | `LeftLeg` | l_knee -> l_ankle | inherited |
//! | `LeftFoot`, `LeftToeBase` | l_ankle -> l_toe | inherited (the toes stay rigid with the foot) |
//!
//! and the same on the right. Down the hierarchy, a bone's world rotation is the
//! minimal rotation taking its parent-rotated rest direction onto the target direction,
//! times its parent's rotation ("inherited" twist), then, where the table names a
//! reference, a rotation about the target direction that turns the rotated rest
//! reference onto the target's (both taken perpendicular to the segment), applied in
//! full when both references are more than about 15 degrees off the segment, not at
//! all within 3 degrees, linearly in between (the sine of the angle). Each bone also
//! scales the mesh along its rest segment by the ratio of target to rest segment length
//! (clamped to [0.2, 5]; the girth is left alone), so the body takes the motion's
//! proportions; a segment of zero length keeps its parent's rotation and its rest
//! length. The bone's transform pins the segment's start on the target joint:
//! `x' = target[from] + R (I + (s - 1) u u^T) (x - rest[from])`. Vertices are then
//! skinned linearly (linear blend skinning with the 4 weights). Posing with
//! [`MakeHumanBody::rest_pose`] gives the rest mesh back exactly.
//!
//! The rest canonical joints are: `pelvis` the midpoint of the hip joints; `spine`,
//! `chest`, `neck`, `head` the rig's spine-2, spine-1, neck and head joints; `head_top`
//! the top of the head bone (the crown); clavicle, shoulder, elbow, wrist (`hand`
//! joint), hip (`upper-leg`), knee, ankle from the rig; `*_hand` halfway between the
//! wrist and the middle finger's knuckle; `*_hand_tip` the middle fingertip; `*_toe`
//! the third toe's metatarso-phalangeal joint (the ball of the foot).
//!
//! The posed [`PosedMesh`] renders anti-aliased silhouettes and its true occupancy
//! with [`crate::mesh_raster`].

use std::sync::{Arc, OnceLock};

use nalgebra::{Matrix3, Point3, Rotation3, Unit, Vector3};
use pvhpose::skeleton::{Joint, Pose, NUM_JOINTS};
use pvhpose::{Aabb, Camera, Grid};

use crate::body::{BodyModel, PosedBody};
use crate::mesh_raster;
use crate::silhouette::RayTable;
use crate::{Error, Result};

/// The embedded asset (see the module documentation).
static ASSET_BYTES: &[u8] = include_bytes!("../assets/makehuman/body.bin");

const MAGIC: &[u8; 8] = b"PVHMHB\x00\x01";

/// Bounds on a bone's stretch along its segment (target length / rest length), so that
/// a degenerate joint (a segment of almost zero length) cannot flatten the mesh.
const MIN_SCALE: f64 = 0.2;
/// See [`MIN_SCALE`].
const MAX_SCALE: f64 = 5.0;

/// A subject's body shape: MakeHuman's macro parameters, each in [0, 1] but `youth` in
/// [0, 2] (see the module documentation for how they combine).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Shape {
    /// 0 female, 1 male.
    pub gender: f64,
    /// 0 young adult (25 years), 1 old (90 years). Only for adults: ignored when
    /// `youth > 0`.
    pub age: f64,
    /// 0 thinnest, 0.5 average, 1 heaviest (48, 55 and 61 litres for the default other
    /// parameters).
    pub weight: f64,
    /// 0 least muscular, 0.5 average, 1 most muscular.
    pub muscle: f64,
    /// 0 shortest, 0.5 average, 1 tallest: MakeHuman's own range, 1.29 to 2.38 m for
    /// the default other parameters (1.66 m at 0.5). Posing rescales the bones to the
    /// motion's, so what remains is the build that goes with the height.
    pub height: f64,
    /// 0 uncommon, 0.5 regular, 1 ideal proportions.
    pub proportions: f64,
    /// Youth, in [0, 2]: 0 the adult that `age` describes; from 0 to 1 MakeHuman's
    /// young adult (25 years) blends linearly into its child (10 years), from 1 to 2
    /// the child into its baby (1 year). When `youth > 0`, `age` is ignored. Defaults
    /// to 0 when missing from serialised shapes. For the default other parameters the
    /// body is 1.66 m tall at 0, 1.31 m at 1, 0.96 m at 1.5 and 0.60 m at 2.
    #[serde(default)]
    pub youth: f64,
}

impl Default for Shape {
    /// MakeHuman's default human: gender 0.5, a young adult, everything else average.
    fn default() -> Self {
        Shape {
            gender: 0.5,
            age: 0.0,
            weight: 0.5,
            muscle: 0.5,
            height: 0.5,
            proportions: 0.5,
            youth: 0.0,
        }
    }
}

impl Shape {
    /// Check every parameter is finite and in [0, 1], `youth` in [0, 2].
    pub fn validate(&self) -> Result<()> {
        let fields = [
            ("shape.gender", self.gender),
            ("shape.age", self.age),
            ("shape.weight", self.weight),
            ("shape.muscle", self.muscle),
            ("shape.height", self.height),
            ("shape.proportions", self.proportions),
        ];
        for (name, v) in fields {
            if !(0.0..=1.0).contains(&v) {
                return Err(Error::arg(name, format!("{v}; expected a value in [0, 1]")));
            }
        }
        if !(0.0..=2.0).contains(&self.youth) {
            return Err(Error::arg(
                "shape.youth",
                format!(
                    "{}; expected a value in [0, 2] (0 adult, 1 child, 2 baby)",
                    self.youth
                ),
            ));
        }
        Ok(())
    }

    /// The age in years that the shape stands for, approximately (MakeHuman's own
    /// mapping of its age anchors): `25 + 65 age` for an adult (`youth` 0), else 25
    /// years at `youth` 0 down to 10 at `youth` 1 and 1 year at `youth` 2, linearly in
    /// between.
    pub fn years(&self) -> f64 {
        if self.youth <= 0.0 {
            25.0 + 65.0 * self.age
        } else if self.youth <= 1.0 {
            25.0 - 15.0 * self.youth
        } else {
            10.0 - 9.0 * (self.youth - 1.0)
        }
    }

    /// The weight of each target of the asset that this shape uses.
    fn target_weights(&self) -> Vec<(String, f64)> {
        let three = |v: f64, lo: &'static str, mid: &'static str, hi: &'static str| {
            let l = (1.0 - 2.0 * v).max(0.0);
            let h = (2.0 * v - 1.0).max(0.0);
            [(lo, l), (mid, 1.0 - l - h), (hi, h)]
        };
        let genders = [("female", 1.0 - self.gender), ("male", self.gender)];
        let ages = if self.youth <= 0.0 {
            [("young", 1.0 - self.age), ("old", self.age)]
        } else if self.youth <= 1.0 {
            [("young", 1.0 - self.youth), ("child", self.youth)]
        } else {
            [("child", 2.0 - self.youth), ("baby", self.youth - 1.0)]
        };
        let muscles = three(self.muscle, "minmuscle", "averagemuscle", "maxmuscle");
        let weights = three(self.weight, "minweight", "averageweight", "maxweight");
        let heights = three(self.height, "minheight", "", "maxheight");
        let props = three(
            self.proportions,
            "uncommonproportions",
            "",
            "idealproportions",
        );
        let mut out = Vec::new();
        for (g, wg) in genders {
            for (a, wa) in ages {
                let ga = wg * wa;
                if ga <= 0.0 {
                    continue;
                }
                out.push((format!("race-{g}-{a}"), ga));
                for (m, wm) in muscles {
                    for (w, ww) in weights {
                        out.push((format!("universal-{g}-{a}-{m}-{w}"), ga * wm * ww));
                    }
                }
                for (h, wh) in heights {
                    if !h.is_empty() {
                        out.push((format!("height-{g}-{a}-{h}"), ga * wh));
                    }
                }
                for (p, wp) in props {
                    // MakeHuman ships no baby proportions targets.
                    if !p.is_empty() && a != "baby" {
                        out.push((format!("proportions-{g}-{a}-{p}"), ga * wp));
                    }
                }
            }
        }
        out.retain(|(_, w)| *w > 0.0);
        out
    }
}

// ---------------------------------------------------------------------------------
// Asset parsing.

/// Per-vertex deltas of one target.
enum Deltas {
    /// `(vertex, delta)` pairs.
    Sparse(Vec<u16>, Vec<[i16; 3]>),
    /// One delta per vertex.
    Dense(Vec<[i16; 3]>),
}

struct Target {
    name: String,
    deltas: Deltas,
    /// One delta per joint point.
    points: Vec<[i16; 3]>,
}

/// The parsed asset.
struct Asset {
    vertices: Vec<[f64; 3]>,
    triangles: Arc<[[u32; 3]]>,
    /// Per vertex: 4 (bone, weight), weights summing to 1.
    skin: Vec<[(u8, f32); 4]>,
    /// Bone names and parents, parents first.
    bones: Vec<(String, Option<usize>)>,
    /// Joint point names and rest positions.
    points: Vec<(String, [f64; 3])>,
    targets: Vec<Target>,
    /// Metres per delta step.
    unit: f64,
}

/// A little-endian reader over the asset bytes.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> std::result::Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        match end {
            Some(end) => {
                let s = &self.bytes[self.pos..end];
                self.pos = end;
                Ok(s)
            }
            None => Err(format!(
                "truncated at byte {} reading {what} ({n} bytes wanted, {} left)",
                self.pos,
                self.bytes.len() - self.pos
            )),
        }
    }
    fn array<const N: usize>(&mut self, what: &str) -> std::result::Result<[u8; N], String> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }
    fn u8(&mut self, what: &str) -> std::result::Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    fn u16(&mut self, what: &str) -> std::result::Result<u16, String> {
        Ok(u16::from_le_bytes(self.array(what)?))
    }
    fn i16(&mut self, what: &str) -> std::result::Result<i16, String> {
        Ok(i16::from_le_bytes(self.array(what)?))
    }
    fn u32(&mut self, what: &str) -> std::result::Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    fn f32(&mut self, what: &str) -> std::result::Result<f32, String> {
        Ok(f32::from_le_bytes(self.array(what)?))
    }
    fn str(&mut self, what: &str) -> std::result::Result<String, String> {
        let n = self.u8(what)? as usize;
        let s = self.take(n, what)?;
        String::from_utf8(s.to_vec()).map_err(|_| format!("{what}: not UTF-8"))
    }
    fn vec3(&mut self, what: &str) -> std::result::Result<[f64; 3], String> {
        let x = self.f32(what)?;
        let y = self.f32(what)?;
        let z = self.f32(what)?;
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            return Err(format!("{what}: not finite"));
        }
        Ok([x as f64, y as f64, z as f64])
    }
    fn delta(&mut self, what: &str) -> std::result::Result<[i16; 3], String> {
        Ok([self.i16(what)?, self.i16(what)?, self.i16(what)?])
    }
}

fn parse_asset(bytes: &[u8]) -> std::result::Result<Asset, String> {
    let mut r = Reader { bytes, pos: 0 };
    if r.take(8, "magic")? != MAGIC {
        return Err("bad magic: not a pvhpose MakeHuman body asset (version 1)".into());
    }
    let nv = r.u32("vertex count")? as usize;
    let nt = r.u32("triangle count")? as usize;
    let nb = r.u32("bone count")? as usize;
    let np = r.u32("point count")? as usize;
    let ntg = r.u32("target count")? as usize;
    let unit = r.f32("delta unit")? as f64;
    if nv == 0 || nv > u16::MAX as usize + 1 || nt == 0 || nb == 0 || nb > 255 {
        return Err(format!(
            "counts out of range: {nv} vertices, {nt} triangles, {nb} bones"
        ));
    }
    if !(unit.is_finite() && unit > 0.0) {
        return Err(format!("delta unit {unit}; expected a positive length"));
    }
    let mut vertices = Vec::with_capacity(nv);
    for _ in 0..nv {
        vertices.push(r.vec3("vertex")?);
    }
    let mut triangles = Vec::with_capacity(nt);
    for t in 0..nt {
        let mut tri = [0u32; 3];
        for v in tri.iter_mut() {
            *v = r.u16("triangle")? as u32;
            if *v as usize >= nv {
                return Err(format!("triangle {t} uses vertex {v} of {nv}"));
            }
        }
        triangles.push(tri);
    }
    let mut skin_bones = Vec::with_capacity(nv);
    for _ in 0..nv {
        skin_bones.push(r.array::<4>("skin bones")?);
    }
    let mut skin = Vec::with_capacity(nv);
    for (v, bones) in skin_bones.iter().enumerate() {
        let mut w = [0f32; 4];
        for x in w.iter_mut() {
            *x = r.u16("skin weights")? as f32;
        }
        let sum: f32 = w.iter().sum();
        if sum <= 0.0 {
            return Err(format!("vertex {v} has no skinning weight"));
        }
        let mut s = [(0u8, 0f32); 4];
        for k in 0..4 {
            if bones[k] as usize >= nb {
                return Err(format!("vertex {v} weighted to bone {} of {nb}", bones[k]));
            }
            s[k] = (bones[k], w[k] / sum);
        }
        skin.push(s);
    }
    let mut bones = Vec::with_capacity(nb);
    for b in 0..nb {
        let name = r.str("bone name")?;
        let p = r.u8("bone parent")?;
        let parent = if p == 255 {
            None
        } else if (p as usize) < b {
            Some(p as usize)
        } else {
            return Err(format!("bone `{name}` has parent {p}, not before it"));
        };
        bones.push((name, parent));
    }
    let mut points = Vec::with_capacity(np);
    for _ in 0..np {
        let name = r.str("point name")?;
        points.push((name, r.vec3("point position")?));
    }
    let mut targets = Vec::with_capacity(ntg);
    for _ in 0..ntg {
        let name = r.str("target name")?;
        let deltas = match r.u8("target kind")? {
            0 => {
                let n = r.u32("target count")? as usize;
                if n > nv {
                    return Err(format!("target `{name}`: {n} entries for {nv} vertices"));
                }
                let mut idx = Vec::with_capacity(n);
                for _ in 0..n {
                    let i = r.u16("target vertex")?;
                    if i as usize >= nv {
                        return Err(format!("target `{name}`: vertex {i} of {nv}"));
                    }
                    idx.push(i);
                }
                let mut d = Vec::with_capacity(n);
                for _ in 0..n {
                    d.push(r.delta("target delta")?);
                }
                Deltas::Sparse(idx, d)
            }
            1 => {
                let mut d = Vec::with_capacity(nv);
                for _ in 0..nv {
                    d.push(r.delta("target delta")?);
                }
                Deltas::Dense(d)
            }
            k => return Err(format!("target `{name}`: unknown kind {k}")),
        };
        let mut pts = Vec::with_capacity(np);
        for _ in 0..np {
            pts.push(r.delta("point delta")?);
        }
        targets.push(Target {
            name,
            deltas,
            points: pts,
        });
    }
    if r.take(4, "end marker")? != b"END\n" || r.pos != bytes.len() {
        return Err(format!(
            "bad end marker or trailing bytes at {} of {}",
            r.pos,
            bytes.len()
        ));
    }
    Ok(Asset {
        vertices,
        triangles: triangles.into(),
        skin,
        bones,
        points,
        targets,
        unit,
    })
}

fn asset() -> Result<&'static Asset> {
    static ASSET: OnceLock<std::result::Result<Asset, String>> = OnceLock::new();
    ASSET
        .get_or_init(|| parse_asset(ASSET_BYTES))
        .as_ref()
        .map_err(|e| Error::arg("makehuman asset", e.clone()))
}

// ---------------------------------------------------------------------------------
// Bone mapping.

/// How a bone's twist about its segment is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Twist {
    /// The parent's rotation, minimally swung.
    Inherit,
    /// The hip line.
    HipLine,
    /// The mean of the hip and shoulder lines.
    HipAndShoulderLines,
    /// The shoulder line.
    ShoulderLine,
    /// The elbow's bend plane (left or right).
    Arm(bool),
    /// The knee's forward direction (left or right).
    Leg(bool),
}

/// (bone, segment start, segment end, twist) for each rig bone.
const BONE_MAP: [(&str, Joint, Joint, Twist); 31] = {
    use Joint::*;
    use Twist::{Arm, HipAndShoulderLines, HipLine, Inherit, Leg, ShoulderLine};
    [
        ("Hips", Pelvis, Spine, HipLine),
        ("LowerBack", Pelvis, Spine, Inherit),
        ("Spine", Spine, Chest, HipAndShoulderLines),
        ("Spine1", Chest, Neck, ShoulderLine),
        ("Neck", Neck, Head, Inherit),
        ("Neck1", Neck, Head, Inherit),
        ("Head", Head, HeadTop, Inherit),
        ("LeftShoulder", LClavicle, LShoulder, Inherit),
        ("LeftArm", LShoulder, LElbow, Arm(true)),
        ("LeftForeArm", LElbow, LWrist, Inherit),
        ("LeftHand", LWrist, LHand, Inherit),
        ("LeftFingerBase", LWrist, LHand, Inherit),
        ("LThumb", LWrist, LHand, Inherit),
        ("LeftHandFinger1", LHand, LHandTip, Inherit),
        ("RightShoulder", RClavicle, RShoulder, Inherit),
        ("RightArm", RShoulder, RElbow, Arm(false)),
        ("RightForeArm", RElbow, RWrist, Inherit),
        ("RightHand", RWrist, RHand, Inherit),
        ("RightFingerBase", RWrist, RHand, Inherit),
        ("RThumb", RWrist, RHand, Inherit),
        ("RightHandFinger1", RHand, RHandTip, Inherit),
        ("LHipJoint", Pelvis, LHip, Inherit),
        ("LeftUpLeg", LHip, LKnee, Leg(true)),
        ("LeftLeg", LKnee, LAnkle, Inherit),
        ("LeftFoot", LAnkle, LToe, Inherit),
        ("LeftToeBase", LAnkle, LToe, Inherit),
        ("RHipJoint", Pelvis, RHip, Inherit),
        ("RightUpLeg", RHip, RKnee, Leg(false)),
        ("RightLeg", RKnee, RAnkle, Inherit),
        ("RightFoot", RAnkle, RToe, Inherit),
        ("RightToeBase", RAnkle, RToe, Inherit),
    ]
};

/// Joint positions as f64 vectors.
type Joints = [Vector3<f64>; NUM_JOINTS];

fn unit_or_zero(v: Vector3<f64>) -> Vector3<f64> {
    let n = v.norm();
    if n > 1e-12 {
        v / n
    } else {
        Vector3::zeros()
    }
}

/// The twist reference of a bone in a pose (not yet made perpendicular to the segment).
fn reference(twist: Twist, p: &Joints) -> Option<Vector3<f64>> {
    use Joint::*;
    let at = |j: Joint| p[j as usize];
    let line = |a: Joint, b: Joint| unit_or_zero(at(a) - at(b));
    Some(match twist {
        Twist::Inherit => return None,
        Twist::HipLine => line(LHip, RHip),
        Twist::HipAndShoulderLines => line(LHip, RHip) + line(LShoulder, RShoulder),
        Twist::ShoulderLine => line(LShoulder, RShoulder),
        Twist::Arm(left) => {
            let (e, w) = if left {
                (LElbow, LWrist)
            } else {
                (RElbow, RWrist)
            };
            line(w, e)
        }
        Twist::Leg(left) => {
            let (k, a, t) = if left {
                (LKnee, LAnkle, LToe)
            } else {
                (RKnee, RAnkle, RToe)
            };
            line(t, a) + line(k, a)
        }
    })
}

/// The minimal rotation taking unit `a` onto unit `b` (a half turn about an axis
/// perpendicular to `a` when they are opposite).
fn swing(a: &Vector3<f64>, b: &Vector3<f64>) -> Rotation3<f64> {
    // (nalgebra's `rotation_between` takes `acos` of a dot product that can round past
    // 1 for nearly parallel vectors.)
    let c = a.cross(b);
    let (sin, cos) = (c.norm(), a.dot(b));
    if sin > 1e-12 {
        return Rotation3::from_axis_angle(&Unit::new_unchecked(c / sin), sin.atan2(cos));
    }
    if cos >= 0.0 {
        return Rotation3::identity();
    }
    let helper = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    Rotation3::from_axis_angle(&Unit::new_normalize(a.cross(&helper)), std::f64::consts::PI)
}

/// One rig bone's rest data.
#[derive(Clone, Debug)]
struct Bone {
    parent: Option<usize>,
    from: usize,
    to: usize,
    twist: Twist,
    /// Unit rest segment direction and length.
    dir: Vector3<f64>,
    len: f64,
    /// Rest twist reference (full vector; projected when used).
    reference: Option<Vector3<f64>>,
}

// ---------------------------------------------------------------------------------
// The body.

/// One subject: the MakeHuman mesh in a [`Shape`], ready to pose. Cheap to pose many
/// times; build one per subject.
#[derive(Clone, Debug)]
pub struct MakeHumanBody {
    shape: Shape,
    rest: Vec<Vector3<f64>>,
    rest_joints: Joints,
    bones: Vec<Bone>,
    skin: &'static [[(u8, f32); 4]],
    triangles: Arc<[[u32; 3]]>,
}

impl MakeHumanBody {
    /// Build the subject with shape `shape` (every parameter in [0, 1], `youth` in
    /// [0, 2]).
    pub fn new(shape: Shape) -> Result<MakeHumanBody> {
        shape.validate()?;
        let a = asset()?;
        let mut verts: Vec<Vector3<f64>> = a.vertices.iter().map(|v| Vector3::from(*v)).collect();
        let mut points: Vec<Vector3<f64>> =
            a.points.iter().map(|(_, p)| Vector3::from(*p)).collect();
        for (name, w) in shape.target_weights() {
            let Some(t) = a.targets.iter().find(|t| t.name == name) else {
                return Err(Error::arg(
                    "makehuman asset",
                    format!("has no target `{name}`"),
                ));
            };
            let s = w * a.unit;
            let d = |q: &[i16; 3]| Vector3::new(q[0] as f64, q[1] as f64, q[2] as f64) * s;
            match &t.deltas {
                Deltas::Sparse(idx, ds) => {
                    for (i, q) in idx.iter().zip(ds) {
                        verts[*i as usize] += d(q);
                    }
                }
                Deltas::Dense(ds) => {
                    for (v, q) in verts.iter_mut().zip(ds) {
                        *v += d(q);
                    }
                }
            }
            for (p, q) in points.iter_mut().zip(&t.points) {
                *p += d(q);
            }
        }
        let point = |name: &str| -> Result<Vector3<f64>> {
            a.points
                .iter()
                .position(|(n, _)| n == name)
                .map(|i| points[i])
                .ok_or_else(|| Error::arg("makehuman asset", format!("has no point `{name}`")))
        };
        // The canonical rest joints (see the module documentation).
        let mut j = [Vector3::zeros(); NUM_JOINTS];
        {
            use Joint::*;
            j[Spine as usize] = point("spine-2")?;
            j[Chest as usize] = point("spine-1")?;
            j[Neck as usize] = point("neck")?;
            j[Head as usize] = point("head")?;
            j[HeadTop as usize] = point("head-2")?;
            for (s, side) in [("l", true), ("r", false)] {
                let pick = |l: Joint, r: Joint| (if side { l } else { r }) as usize;
                let p = |n: &str| point(&format!("{s}-{n}"));
                j[pick(LClavicle, RClavicle)] = p("clavicle")?;
                j[pick(LShoulder, RShoulder)] = p("shoulder")?;
                j[pick(LElbow, RElbow)] = p("elbow")?;
                j[pick(LWrist, RWrist)] = p("hand")?;
                j[pick(LHand, RHand)] = (p("hand")? + p("finger-3-1")?) * 0.5;
                j[pick(LHandTip, RHandTip)] = p("finger-3-4")?;
                j[pick(LHip, RHip)] = p("upper-leg")?;
                j[pick(LKnee, RKnee)] = p("knee")?;
                j[pick(LAnkle, RAnkle)] = p("ankle")?;
                j[pick(LToe, RToe)] = p("toe-3-1")?;
            }
            j[Pelvis as usize] = (j[LHip as usize] + j[RHip as usize]) * 0.5;
        }
        // Place: lowest vertex at z = 0, pelvis at x = y = 0.
        let floor = verts.iter().map(|v| v.z).fold(f64::INFINITY, f64::min);
        let pel = j[Joint::Pelvis as usize];
        let shift = Vector3::new(-pel.x, -pel.y, -floor);
        for v in verts.iter_mut() {
            *v += shift;
        }
        for p in j.iter_mut() {
            *p += shift;
        }
        // Bones, in the asset's (parents first) order.
        let mut bones = Vec::with_capacity(a.bones.len());
        for (name, parent) in &a.bones {
            let Some(&(_, from, to, twist)) = BONE_MAP.iter().find(|(n, ..)| n == name) else {
                return Err(Error::arg(
                    "makehuman asset",
                    format!("bone `{name}` has no canonical segment"),
                ));
            };
            let seg = j[to as usize] - j[from as usize];
            let len = seg.norm();
            if len < 1e-6 {
                return Err(Error::arg(
                    "makehuman asset",
                    format!("bone `{name}`: rest segment of zero length"),
                ));
            }
            bones.push(Bone {
                parent: *parent,
                from: from as usize,
                to: to as usize,
                twist,
                dir: seg / len,
                len,
                reference: reference(twist, &j),
            });
        }
        Ok(MakeHumanBody {
            shape,
            rest: verts,
            rest_joints: j,
            bones,
            skin: &a.skin,
            triangles: a.triangles.clone(),
        })
    }

    /// The shape it was built with.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The canonical joints of the rest mesh (metres, z up, feet on z = 0, facing -y):
    /// posing with it gives [`MakeHumanBody::rest_mesh`] back.
    pub fn rest_pose(&self) -> Pose {
        let mut p = [[0f32; 3]; NUM_JOINTS];
        for (o, j) in p.iter_mut().zip(&self.rest_joints) {
            *o = [j.x as f32, j.y as f32, j.z as f32];
        }
        p
    }

    /// The rest mesh (the shaped body in MakeHuman's rest pose, placed as documented).
    pub fn rest_mesh(&self) -> PosedMesh {
        PosedMesh {
            vertices: self.rest.iter().map(|v| Point3::from(*v)).collect(),
            triangles: self.triangles.clone(),
        }
    }

    /// Rest height: the top of the mesh above its lowest point, metres.
    pub fn height(&self) -> f64 {
        self.rest
            .iter()
            .map(|v| v.z)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Names of the rig's bones, in skinning index order (parents first).
    pub fn bone_names() -> Result<Vec<&'static str>> {
        Ok(asset()?.bones.iter().map(|(n, _)| n.as_str()).collect())
    }

    /// Per vertex, the index (into [`MakeHumanBody::bone_names`]) of the bone with the
    /// largest skinning weight, and that weight.
    pub fn dominant_bones(&self) -> Vec<(usize, f32)> {
        self.skin
            .iter()
            .map(|s| {
                s.iter().fold((0usize, 0f32), |best, &(b, w)| {
                    if w > best.1 {
                        (b as usize, w)
                    } else {
                        best
                    }
                })
            })
            .collect()
    }

    /// The per-bone affine transforms `(linear, translation)` for `pose`.
    fn bone_transforms(&self, pose: &Pose) -> Vec<(Matrix3<f64>, Vector3<f64>)> {
        let mut t = self.rest_joints;
        for (o, p) in t.iter_mut().zip(pose) {
            // A joint that is not finite keeps its rest position.
            if p.iter().all(|c| c.is_finite()) {
                *o = Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            }
        }
        let mut rots: Vec<Rotation3<f64>> = Vec::with_capacity(self.bones.len());
        let mut out = Vec::with_capacity(self.bones.len());
        for b in &self.bones {
            let parent = b
                .parent
                .map(|p| rots[p])
                .unwrap_or_else(Rotation3::identity);
            let from_parent = parent * b.dir;
            let seg = t[b.to] - t[b.from];
            let len = seg.norm();
            let (target, scale) = if len > 1e-9 {
                (seg / len, (len / b.len).clamp(MIN_SCALE, MAX_SCALE))
            } else {
                (from_parent, 1.0)
            };
            let mut r = swing(&from_parent, &target) * parent;
            if let (Some(rest_ref), Some(tref)) = (b.reference, reference(b.twist, &t)) {
                let r1 = r * rest_ref;
                let r1 = r1 - target * target.dot(&r1);
                let r2 = tref - target * target.dot(&tref);
                let m = r1.norm().min(r2.norm());
                // Fade in between about 3 and 15 degrees off the segment.
                let fade = ((m - 0.05) / 0.2).clamp(0.0, 1.0);
                if fade > 0.0 {
                    let angle = target.dot(&r1.cross(&r2)).atan2(r1.dot(&r2));
                    r = Rotation3::from_axis_angle(&Unit::new_unchecked(target), angle * fade) * r;
                }
            }
            rots.push(r);
            let stretch = Matrix3::identity() + b.dir * b.dir.transpose() * (scale - 1.0);
            let lin = r.matrix() * stretch;
            let tr = t[b.from] - lin * self.rest_joints[b.from];
            out.push((lin, tr));
        }
        out
    }
}

impl BodyModel for MakeHumanBody {
    type Posed = PosedMesh;

    /// Pose by the canonical joint positions (see the module documentation). A joint
    /// that is not finite is taken at its rest position.
    fn pose(&self, pose: &Pose) -> PosedMesh {
        let xf = self.bone_transforms(pose);
        let vertices = self
            .rest
            .iter()
            .zip(self.skin)
            .map(|(v, s)| {
                let mut p = Vector3::zeros();
                for &(b, w) in s {
                    if w > 0.0 {
                        let (l, t) = &xf[b as usize];
                        p += (l * v + t) * w as f64;
                    }
                }
                Point3::from(p)
            })
            .collect();
        PosedMesh {
            vertices,
            triangles: self.triangles.clone(),
        }
    }
}

/// A closed triangle mesh in the world (metres): a posed [`MakeHumanBody`], or any
/// closed, outward-oriented mesh.
#[derive(Clone, Debug)]
pub struct PosedMesh {
    vertices: Vec<Point3<f64>>,
    triangles: Arc<[[u32; 3]]>,
}

impl PosedMesh {
    /// A mesh from vertices and triangles (counter-clockwise seen from outside). Every
    /// index must be a vertex and every vertex finite.
    pub fn new(vertices: Vec<Point3<f64>>, triangles: Arc<[[u32; 3]]>) -> Result<PosedMesh> {
        if let Some(v) = vertices
            .iter()
            .position(|p| !p.coords.iter().all(|c| c.is_finite()))
        {
            return Err(Error::arg("vertices", format!("vertex {v} is not finite")));
        }
        if let Some((t, tri)) = triangles
            .iter()
            .enumerate()
            .find(|(_, t)| t.iter().any(|&i| i as usize >= vertices.len()))
        {
            return Err(Error::arg(
                "triangles",
                format!(
                    "triangle {t} {tri:?} indexes past the {} vertices",
                    vertices.len()
                ),
            ));
        }
        Ok(PosedMesh {
            vertices,
            triangles,
        })
    }

    /// The vertices, world metres.
    pub fn vertices(&self) -> &[Point3<f64>] {
        &self.vertices
    }

    /// The triangles (vertex indices, counter-clockwise seen from outside).
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Enclosed volume, cubic metres (divergence theorem over the triangles; negative
    /// for an inside-out mesh).
    pub fn volume(&self) -> f64 {
        let v = &self.vertices;
        self.triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (
                    v[t[0] as usize].coords,
                    v[t[1] as usize].coords,
                    v[t[2] as usize].coords,
                );
                a.dot(&b.cross(&c))
            })
            .sum::<f64>()
            / 6.0
    }
}

impl PosedBody for PosedMesh {
    fn silhouette(&self, cam: &Camera, _rays: &RayTable, out: &mut [f32]) {
        let pixels: Vec<Option<[f64; 2]>> = self
            .vertices
            .iter()
            .map(|p| cam.project(p).map(|q| [q.x, q.y]))
            .collect();
        out.fill(0.0);
        mesh_raster::coverage(
            cam.width() as usize,
            cam.height() as usize,
            &pixels,
            &self.triangles,
            out,
        );
    }

    fn occupancy(&self, grid: &Grid, out: &mut [f32]) {
        let points: Vec<[f64; 3]> = self
            .vertices
            .iter()
            .map(|p| {
                let q = grid.local_to_index(&grid.world_to_grid(p));
                [q.x, q.y, q.z]
            })
            .collect();
        out.fill(0.0);
        mesh_raster::occupancy(grid.res(), &points, &self.triangles, out);
    }

    fn bounds(&self) -> Aabb {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for p in &self.vertices {
            for ax in 0..3 {
                min[ax] = min[ax].min(p[ax]);
                max[ax] = max[ax].max(p[ax]);
            }
        }
        Aabb { min, max }
    }
}
