//! Synthetic subjects: each is one fixed body (type and shape) and one set of bone
//! proportions, so that "seen" and "unseen" subjects mean something in evaluation even
//! though many motion sources share one skeleton.
//!
//! Subjects are made from their id alone (not from the run's seed): subject 3 is the
//! same person in every split and every run. Ids 0..[`SEEN_SUBJECTS`] appear in train,
//! validation and test-seen; ids from [`UNSEEN_BASE`] only in test-unseen; ids from
//! [`HARD_BASE`] (children from 5 to 10 years and large adults, every one a MakeHuman
//! body whose own skeleton the motion is retargeted to) only in test-hard, unless the
//! user names the bodies of a split ([`Bodies`]). Ids from [`SEEN_HARD_BASE`] are
//! training's own children and large adults, made the same way but other bodies (and
//! children down to 0.87 m), so that a model can learn small people while test-hard's
//! bodies stay held out.

use pvhpose::skeleton::{Joint, Pose, NUM_JOINTS, PARENTS};
use rand::RngExt;

use crate::body::{BodyModel, CapsuleBody, PosedBody, PosedCapsules};
use crate::library::Split;
use crate::makehuman::{MakeHumanBody, PosedMesh, Shape};
use crate::rng::rng_for;

/// Number of subjects seen in training.
pub const SEEN_SUBJECTS: u32 = 12;
/// Number of held-out subjects.
pub const UNSEEN_SUBJECTS: u32 = 4;
/// First held-out subject id.
pub const UNSEEN_BASE: u32 = 1000;
/// Number of test-hard subjects: [`HARD_CHILDREN`] children, then large adults.
pub const HARD_SUBJECTS: u32 = 8;
/// How many of the test-hard subjects are children.
pub const HARD_CHILDREN: u32 = 5;
/// First test-hard subject id.
pub const HARD_BASE: u32 = 2000;
/// Number of training children and large adults ([`Bodies::SeenHard`]):
/// [`SEEN_HARD_CHILDREN`] children, then large adults.
pub const SEEN_HARD_SUBJECTS: u32 = 10;
/// How many of the training children and large adults are children.
pub const SEEN_HARD_CHILDREN: u32 = 6;
/// First id of the training children and large adults.
pub const SEEN_HARD_BASE: u32 = 3000;
/// A set of bodies with their own skeletons: ids `base..base + subjects`, the first
/// `children` of them children (MakeHuman `youth` drawn from `youth`), the rest large
/// adults. One description serves test-hard's set and training's, so that the two differ
/// only in their numbers.
struct OwnSkeletons {
    base: u32,
    subjects: u32,
    children: u32,
    youth: (f64, f64),
}

impl OwnSkeletons {
    fn ids(&self) -> std::ops::Range<u32> {
        self.base..self.base + self.subjects
    }
}

/// test-hard's children (5.5 to 10 years) and large adults.
const HARD_SET: OwnSkeletons = OwnSkeletons {
    base: HARD_BASE,
    subjects: HARD_SUBJECTS,
    children: HARD_CHILDREN,
    youth: (1.0, 1.5),
};
/// Training's own children (3.7 to 9 years) and large adults.
const SEEN_HARD_SET: OwnSkeletons = OwnSkeletons {
    base: SEEN_HARD_BASE,
    subjects: SEEN_HARD_SUBJECTS,
    children: SEEN_HARD_CHILDREN,
    youth: (1.1, 1.7),
};
/// Seed of the subject generator (fixed: subjects do not depend on a run's seed).
const SUBJECT_SEED: u64 = 0x5EED_B0D1;

/// One synthetic person.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Subject {
    /// Stable id.
    pub id: u32,
    /// Overall scale of bone lengths (0.88 to 1.12: about 1.45 to 1.95 m tall for a
    /// 1.7 m source skeleton).
    pub stature: f64,
    /// Extra scale of the limbs relative to the trunk (0.94 to 1.06).
    pub limb_ratio: f64,
    /// Shoulder width factor (0.9 to 1.15).
    pub shoulders: f64,
    /// The body: the MakeHuman mesh for even ids, the parametric body for odd ones.
    #[serde(skip)]
    pub body: SubjectBody,
    /// The body's description, for the manifest.
    pub body_kind: String,
    /// The body's own bone lengths (metres, per canonical joint from its parent), when the
    /// motion is retargeted to its skeleton rather than scaled ([`Subject::apply`]).
    pub bones: Option<[f32; NUM_JOINTS]>,
}

/// A subject's body, of either model.
#[derive(Clone, Debug)]
pub enum SubjectBody {
    /// The parametric capsule-and-ellipsoid body.
    Capsules(CapsuleBody),
    /// The MakeHuman mesh with a shape.
    Mesh(Box<MakeHumanBody>),
}

impl PartialEq for SubjectBody {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (SubjectBody::Capsules(a), SubjectBody::Capsules(b)) => a == b,
            (SubjectBody::Mesh(a), SubjectBody::Mesh(b)) => a.shape() == b.shape(),
            _ => false,
        }
    }
}

/// A posed subject body.
pub enum PosedSubject {
    /// Parametric.
    Capsules(PosedCapsules),
    /// Mesh.
    Mesh(PosedMesh),
}

impl BodyModel for SubjectBody {
    type Posed = PosedSubject;
    fn pose(&self, pose: &Pose) -> PosedSubject {
        match self {
            SubjectBody::Capsules(b) => PosedSubject::Capsules(b.pose(pose)),
            SubjectBody::Mesh(b) => PosedSubject::Mesh(b.pose(pose)),
        }
    }
}

impl PosedBody for PosedSubject {
    fn silhouette(
        &self,
        cam: &pvhpose::Camera,
        rays: &crate::silhouette::RayTable,
        out: &mut [f32],
    ) {
        match self {
            PosedSubject::Capsules(b) => b.silhouette(cam, rays, out),
            PosedSubject::Mesh(b) => b.silhouette(cam, rays, out),
        }
    }
    fn occupancy(&self, grid: &pvhpose::Grid, out: &mut [f32]) {
        match self {
            PosedSubject::Capsules(b) => b.occupancy(grid, out),
            PosedSubject::Mesh(b) => b.occupancy(grid, out),
        }
    }
    fn bounds(&self) -> pvhpose::Aabb {
        match self {
            PosedSubject::Capsules(b) => b.bounds(),
            PosedSubject::Mesh(b) => b.bounds(),
        }
    }
}

impl Subject {
    /// Subject `id`, deterministic. Fails only if the embedded MakeHuman asset is
    /// unreadable.
    pub fn new(id: u32) -> crate::Result<Subject> {
        for set in [&HARD_SET, &SEEN_HARD_SET] {
            if set.ids().contains(&id) {
                return Subject::own_skeleton(id, id - set.base < set.children, set.youth);
            }
        }
        let mut r = rng_for(SUBJECT_SEED, &[id as u64]);
        let mut u = |lo: f64, hi: f64| lo + (hi - lo) * r.random::<f64>();
        let stature = u(0.88, 1.12);
        let limb_ratio = u(0.94, 1.06);
        let shoulders = u(0.9, 1.15);
        let (body, body_kind) = if id.is_multiple_of(2) {
            let shape = Shape {
                gender: u(0.0, 1.0),
                age: u(0.0, 0.5),
                weight: u(0.15, 0.9),
                muscle: u(0.2, 0.85),
                height: u(0.3, 0.7),
                proportions: u(0.3, 0.8),
                youth: 0.0,
            };
            let kind = format!(
                "makehuman gender {:.2} age {:.2} weight {:.2} muscle {:.2} height {:.2} proportions {:.2}",
                shape.gender, shape.age, shape.weight, shape.muscle, shape.height, shape.proportions
            );
            (
                SubjectBody::Mesh(Box::new(MakeHumanBody::new(shape)?)),
                kind,
            )
        } else {
            let b = CapsuleBody {
                girth: u(0.85, 1.2),
                trunk: u(0.9, 1.25),
                limbs: u(0.85, 1.2),
            };
            let kind = format!(
                "capsules girth {:.2} trunk {:.2} limbs {:.2}",
                b.girth, b.trunk, b.limbs
            );
            (SubjectBody::Capsules(b), kind)
        };
        Ok(Subject {
            id,
            stature,
            limb_ratio,
            shoulders,
            body,
            body_kind,
            bones: None,
        })
    }

    /// A child (MakeHuman `youth` drawn from `youth`) or a large adult (weight 0.85 to 1,
    /// height 0.55 to 0.75: about 1.75 to 2 m), with the body's own bone lengths
    /// ([`OwnSkeletons`]).
    fn own_skeleton(id: u32, child: bool, youth: (f64, f64)) -> crate::Result<Subject> {
        let mut r = rng_for(SUBJECT_SEED, &[id as u64]);
        let mut u = |lo: f64, hi: f64| lo + (hi - lo) * r.random::<f64>();
        let shape = if child {
            Shape {
                gender: u(0.0, 1.0),
                age: 0.0,
                weight: u(0.3, 0.8),
                muscle: u(0.3, 0.7),
                height: u(0.3, 0.7),
                proportions: u(0.3, 0.8),
                youth: u(youth.0, youth.1),
            }
        } else {
            Shape {
                gender: u(0.0, 1.0),
                age: u(0.0, 0.6),
                weight: u(0.85, 1.0),
                muscle: u(0.3, 0.9),
                height: u(0.55, 0.75),
                proportions: u(0.3, 0.8),
                youth: 0.0,
            }
        };
        let body = MakeHumanBody::new(shape)?;
        let rest = body.rest_pose();
        let mut bones = [0f32; NUM_JOINTS];
        for (j, b) in bones.iter_mut().enumerate() {
            if let Some(p) = PARENTS[j] {
                *b = (0..3)
                    .map(|a| (rest[j][a] - rest[p][a]).powi(2))
                    .sum::<f32>()
                    .sqrt();
            }
        }
        let body_kind = format!(
            "makehuman {} ({:.1} years, {:.2} m) gender {:.2} weight {:.2} muscle {:.2} height {:.2} proportions {:.2}, own skeleton",
            if child { "child" } else { "large adult" },
            shape.years(),
            body.height(),
            shape.gender,
            shape.weight,
            shape.muscle,
            shape.height,
            shape.proportions
        );
        Ok(Subject {
            id,
            stature: 1.0,
            limb_ratio: 1.0,
            shoulders: 1.0,
            body: SubjectBody::Mesh(Box::new(body)),
            body_kind,
            bones: Some(bones),
        })
    }

    /// Apply the subject's proportions to a pose: every bone vector is scaled (limbs by
    /// `stature * limb_ratio`, clavicles by `stature * shoulders`, the rest by
    /// `stature`) outwards from the pelvis, or, for a subject with its own skeleton
    /// ([`Subject::bones`]), given that bone's length along the source bone's direction
    /// (a child's larger head and shorter legs, not a scaled adult); then the body is
    /// moved vertically so that its lowest foot joint stays where the source's was (feet
    /// stay on the floor).
    pub fn apply(&self, pose: &Pose) -> Pose {
        let mut out = *pose;
        let lowest = |p: &Pose| {
            [Joint::LAnkle, Joint::RAnkle, Joint::LToe, Joint::RToe]
                .iter()
                .map(|j| p[*j as usize][2])
                .fold(f32::INFINITY, f32::min)
        };
        for j in 1..pose.len() {
            let Some(parent) = PARENTS[j] else { continue };
            let s = match &self.bones {
                Some(b) => {
                    let len = (0..3)
                        .map(|a| (pose[j][a] - pose[parent][a]).powi(2))
                        .sum::<f32>()
                        .sqrt();
                    if len > 1e-6 {
                        b[j] / len
                    } else {
                        0.0
                    }
                }
                None => self.bone_scale(j) as f32,
            };
            for a in 0..3 {
                out[j][a] = out[parent][a] + (pose[j][a] - pose[parent][a]) * s;
            }
        }
        let dz = lowest(pose) - lowest(&out);
        for p in out.iter_mut() {
            p[2] += dz;
        }
        out
    }

    fn bone_scale(&self, child: usize) -> f64 {
        use Joint::*;
        let limb = [
            LShoulder, LElbow, LWrist, LHand, LHandTip, RShoulder, RElbow, RWrist, RHand, RHandTip,
            LKnee, LAnkle, LToe, RKnee, RAnkle, RToe,
        ];
        if child == LShoulder as usize || child == RShoulder as usize {
            self.stature * self.shoulders
        } else if limb.iter().any(|j| *j as usize == child) {
            self.stature * self.limb_ratio
        } else {
            self.stature
        }
    }
}

/// Which bodies a split's samples are made with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Bodies {
    /// The training subjects (train, validation, test-seen).
    Seen,
    /// The held-out adults (test-unseen).
    Unseen,
    /// Children and large adults with their own skeletons (test-hard).
    Hard,
    /// Training's own children and large adults: other bodies than test-hard's.
    SeenHard,
}

impl Bodies {
    /// The bodies `split` uses unless told otherwise.
    pub fn of(split: Split) -> Bodies {
        match split {
            Split::TestUnseen => Bodies::Unseen,
            Split::TestHard => Bodies::Hard,
            Split::Train | Split::Validation | Split::TestSeen => Bodies::Seen,
        }
    }

    /// The subject ids.
    pub fn ids(self) -> Vec<u32> {
        match self {
            Bodies::Seen => (0..SEEN_SUBJECTS).collect(),
            Bodies::Unseen => (UNSEEN_BASE..UNSEEN_BASE + UNSEEN_SUBJECTS).collect(),
            Bodies::Hard => HARD_SET.ids().collect(),
            Bodies::SeenHard => SEEN_HARD_SET.ids().collect(),
        }
    }
}

impl std::str::FromStr for Bodies {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<Bodies> {
        match s {
            "seen" => Ok(Bodies::Seen),
            "unseen" => Ok(Bodies::Unseen),
            "hard" => Ok(Bodies::Hard),
            "seen-hard" => Ok(Bodies::SeenHard),
            _ => Err(crate::Error::arg(
                "bodies",
                format!("`{s}`; expected seen, unseen, hard or seen-hard"),
            )),
        }
    }
}

/// The subject ids a split draws from ([`Bodies::of`]).
pub fn ids_for(split: Split) -> Vec<u32> {
    Bodies::of(split).ids()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subjects_are_fixed_and_distinct() {
        assert_eq!(Subject::new(3).unwrap(), Subject::new(3).unwrap());
        assert_ne!(Subject::new(3).unwrap(), Subject::new(5).unwrap());
        assert!(matches!(
            Subject::new(4).unwrap().body,
            SubjectBody::Mesh(_)
        ));
        assert!(matches!(
            Subject::new(5).unwrap().body,
            SubjectBody::Capsules(_)
        ));
        assert!(ids_for(Split::Train)
            .iter()
            .all(|i| !ids_for(Split::TestUnseen).contains(i)));
    }

    #[test]
    fn proportions_scale_bones_and_keep_feet_down() {
        let mut pose: Pose = [[0.0; 3]; 26];
        // A stick figure: everything stacked up the z axis from the pelvis at 1 m,
        // feet at the floor.
        for (j, p) in pose.iter_mut().enumerate() {
            p[2] = 1.0 + 0.02 * j as f32;
        }
        for j in [Joint::LKnee, Joint::RKnee] {
            pose[j as usize] = [0.0, 0.0, 0.5];
        }
        for j in [Joint::LAnkle, Joint::RAnkle] {
            pose[j as usize] = [0.0, 0.0, 0.08];
        }
        for j in [Joint::LToe, Joint::RToe] {
            pose[j as usize] = [0.1, 0.0, 0.03];
        }
        for j in [Joint::LHip, Joint::RHip] {
            pose[j as usize] = [0.0, 0.0, 0.95];
        }
        let s = Subject {
            stature: 1.1,
            limb_ratio: 1.0,
            ..Subject::new(1).unwrap()
        };
        let out = s.apply(&pose);
        let lowest = out.iter().map(|p| p[2]).fold(f32::INFINITY, f32::min);
        assert!((lowest - 0.03).abs() < 1e-6);
        let shin = |p: &Pose| p[Joint::LKnee as usize][2] - p[Joint::LAnkle as usize][2];
        assert!((shin(&out) / shin(&pose) - 1.1).abs() < 1e-5);
    }
}
