//! Making one training sample: a frame of real motion on a synthetic subject, placed
//! and turned at random in the capture volume, filmed by every camera of the rig
//! (anti-aliased silhouettes with segmentation faults), then processed exactly as the
//! SDK will at inference: the person is found in a coarse PVH of the whole volume, a
//! subject-centred box is taken around it (with jitter; a small person's shrunk to
//! their size, [`pvhpose::zoom`]), and the 32^3 input PVH is built from the faulty
//! mattes. The truth is the body's own occupancy on the same box
//! at 64^3 (and 128^3), and the joints in the box's frame. The native PVH, when asked
//! for, is the hull of the same scene filmed again at the cameras' full resolution with
//! the same faults ([`crate::faults::FaultLog`]), as the paper's reference volume is.

use nalgebra::{Point3, Rotation3, Vector3};
use pvhpose::front::{FrontEnd, FrontOptions};
use pvhpose::locate::LocateOptions;
use pvhpose::pvh::Combine;
use pvhpose::skeleton::{Joint, Pose, NUM_JOINTS};
use pvhpose::zoom::{HullSize, ZoomOptions};
use pvhpose::{MatteView, Rig};
use rand::RngExt;

use crate::body::{BodyModel, PosedBody};
use crate::faults::{self, AppliedFaults, FaultContext, FaultLog, FaultProfile};
use crate::library::{Clip, Split};
use crate::retarget::Motion26;
use crate::rng::rng_for;
use crate::silhouette::RayTable;
use crate::subject::{Bodies, Subject};
use crate::{Error, Result};

/// Stream id of the per-sequence draws (far from the per-camera fault streams).
const SEQUENCE_STREAM: u64 = 1 << 40;
/// Stream ids of the scene's draws (props, pose augmentation, absent cameras), apart
/// from every other stream so that a scene left at its default changes no sample.
const PROPS_STREAM: u64 = (1 << 40) + 1;
const AUGMENT_STREAM: u64 = (1 << 40) + 2;
const ABSENT_STREAM: u64 = (1 << 40) + 3;

/// What is in the scene besides the subject, and what the clips do not hold: the hard
/// cases. All off by default; [`Scene::hard`] is test-hard's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
pub struct Scene {
    /// Up to this many static props (boxes, balls, chairs) beside the subject, fixed for
    /// a sequence ([`crate::props`]).
    pub props: u32,
    /// Up to this many cameras absent in a frame (half the frames have some), never
    /// leaving fewer than 3.
    pub absent_cameras: u32,
    /// Poses augmented ([`crate::augment`]): upper and lower body from different clips,
    /// joint-angle changes, the body pitched or rolled; the same draw for every frame of
    /// a sequence.
    pub augment: bool,
}

/// A scene as chosen by the user: each field given or left to the split's own
/// ([`Scene::of`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SceneChoice {
    /// [`Scene::props`], if given.
    pub props: Option<u32>,
    /// [`Scene::absent_cameras`], if given.
    pub absent_cameras: Option<u32>,
    /// [`Scene::augment`], if given.
    pub augment: Option<bool>,
}

impl SceneChoice {
    /// The scene for `split`.
    pub fn for_split(self, split: Split) -> Scene {
        let d = Scene::of(split);
        Scene {
            props: self.props.unwrap_or(d.props),
            absent_cameras: self.absent_cameras.unwrap_or(d.absent_cameras),
            augment: self.augment.unwrap_or(d.augment),
        }
    }
}

impl Scene {
    /// test-hard's scene: up to 2 props, up to 2 absent cameras, augmented poses.
    pub fn hard() -> Scene {
        Scene {
            props: 2,
            absent_cameras: 2,
            augment: true,
        }
    }

    /// The scene `split` uses unless told otherwise ([`Scene::hard`] for test-hard, none
    /// for the others).
    pub fn of(split: Split) -> Scene {
        match split {
            Split::TestHard => Scene::hard(),
            _ => Scene::default(),
        }
    }
}

/// How samples are made.
#[derive(Clone, Debug)]
pub struct SampleConfig {
    /// Images are rendered at this fraction of the rig's resolution (the 32^3 input
    /// needs a few pixels per voxel, not HD).
    pub matte_scale: f64,
    /// Box edge, metres.
    pub edge: f64,
    /// Input PVH resolution.
    pub input_res: usize,
    /// Truth resolutions, among 32, 64 and 128.
    pub truth_res: Vec<usize>,
    /// Resolutions of the native PVH (among 64 and 128): the hull of the sample's views
    /// (faulty, without the ones the engine leaves out) built on the same box; none by
    /// default.
    pub native_res: Vec<usize>,
    /// The native PVH's mattes: `Some(s)` films the same scene again at `s` of the rig's
    /// resolution (1: the cameras' full resolution, the paper's reference) with the same
    /// faults ([`FaultLog::replay`]); `None` builds it from the sample's own mattes (at
    /// `matte_scale`). The second film is made only when a native PVH is asked for or
    /// mattes are kept ([`Sample::native_mattes`]).
    pub native_matte_scale: Option<f64>,
    /// Segmentation faults.
    pub faults: FaultProfile,
    /// Uniform jitter of the box centre on each axis, metres (the located centre moves
    /// with the pose; training sees a little more).
    pub jitter: f64,
    /// Subjects are placed uniformly on a disc of this radius around the rig's centre.
    pub placement_radius: f64,
    /// How the PVH combines views (as the engine will). Robust with one tolerated view
    /// by default: a single camera with a hole or a missing limb then cannot cut the
    /// person apart (with the plain product, 3 % of realistic samples were not found).
    pub combine: Combine,
    /// Consecutive frames instead of independent ones (for temporal models and
    /// evaluation with smoothing); `None`: every sample draws its own frame.
    pub sequence: Option<SequenceConfig>,
    /// Which bodies; `None`: the split's own ([`Bodies::of`]).
    pub bodies: Option<Bodies>,
    /// Props, absent cameras, augmented poses; none by default.
    pub scene: Scene,
    /// A small person's box shrinks to their size, as the engine's does
    /// ([`pvhpose::EngineOptions::zoom`]; on by default), so that the networks learn
    /// children at the scale the engine shows them.
    pub zoom: ZoomOptions,
}

/// Samples in runs of `len` consecutive frames at `fps`: sample `i` is frame `i % len`
/// of sequence `i / len`, which fixes clip, start, subject, yaw and placement; faults and
/// box jitter stay per frame, as they are in a live feed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SequenceConfig {
    /// Frames per sequence.
    pub len: usize,
    /// Frame rate of the sequence (the clip is resampled to it, nearest frame).
    pub fps: f64,
}

impl SampleConfig {
    /// Check every field: a bad value fails here, once, not on every sample.
    pub fn validate(&self) -> Result<()> {
        let finite_pos = |name: &'static str, v: f64, lo: f64, hi: f64| {
            if v.is_finite() && v > lo && v <= hi {
                Ok(())
            } else {
                Err(Error::arg(
                    name,
                    format!("{v}; expected a number in ({lo}, {hi}]"),
                ))
            }
        };
        finite_pos("matte_scale", self.matte_scale, 0.0, 4.0)?;
        finite_pos("edge", self.edge, 0.0, 100.0)?;
        if let Some(v) = self.native_matte_scale {
            finite_pos("native_matte_scale", v, 0.0, 4.0)?;
        }
        if !(self.placement_radius.is_finite() && (0.0..=100.0).contains(&self.placement_radius)) {
            return Err(Error::arg(
                "placement_radius",
                format!("{}; expected metres in [0, 100]", self.placement_radius),
            ));
        }
        if !(self.jitter.is_finite() && self.jitter >= 0.0 && self.jitter < self.edge / 2.0) {
            return Err(Error::arg(
                "jitter",
                format!("{}; expected metres in [0, edge / 2)", self.jitter),
            ));
        }
        if !(4..=256).contains(&self.input_res) {
            return Err(Error::arg(
                "input_res",
                format!("{}; expected 4..=256 voxels a side", self.input_res),
            ));
        }
        if let Some(q) = self.sequence {
            if q.len == 0 || q.len > 100_000 {
                return Err(Error::arg(
                    "sequence.len",
                    format!("{}; expected 1..=100000 frames", q.len),
                ));
            }
            finite_pos("sequence.fps", q.fps, 0.0, 1000.0)?;
        }
        self.zoom.check()?;
        if self.native_res.iter().any(|r| ![64, 128].contains(r)) {
            return Err(Error::arg(
                "native_res",
                format!(
                    "{:?}; expected resolutions among 64 and 128",
                    self.native_res
                ),
            ));
        }
        if self.truth_res.is_empty() || self.truth_res.iter().any(|r| ![32, 64, 128].contains(r)) {
            return Err(Error::arg(
                "truth_res",
                format!(
                    "{:?}; expected resolutions among 32, 64, 128",
                    self.truth_res
                ),
            ));
        }
        Ok(())
    }
}

impl Default for SampleConfig {
    fn default() -> Self {
        SampleConfig {
            matte_scale: 0.25,
            edge: 2.2,
            input_res: 32,
            truth_res: vec![64],
            native_res: Vec::new(),
            native_matte_scale: None,
            faults: FaultProfile::realistic(),
            jitter: 0.05,
            placement_radius: 1.0,
            combine: FrontOptions::default().combine,
            sequence: None,
            bodies: None,
            scene: Scene::default(),
            zoom: ZoomOptions::default(),
        }
    }
}

/// One sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Input PVH, `input_res^3`, `[k][j][i]`.
    pub input: Vec<f32>,
    /// Truth occupancies, one per configured resolution.
    pub truth: Vec<Vec<f32>>,
    /// The native PVH, one per [`SampleConfig::native_res`].
    pub native: Vec<Vec<f32>>,
    /// Joints in the box's frame (metres, origin at the box centre, z up).
    pub joints: Pose,
    /// Joints in the world (metres).
    pub joints_world: Pose,
    /// Box centre in the world.
    pub center: [f64; 3],
    /// Box edge, metres: [`SampleConfig::edge`], or less for a small person
    /// ([`SampleConfig::zoom`]). The engine's pose is the network's times
    /// `pose_scale * box_edge / edge`.
    pub box_edge: f64,
    /// Index of the clip in the library.
    pub clip: u32,
    /// Frame of the clip.
    pub frame: u32,
    /// Subject id.
    pub subject: u32,
    /// Rotation about the vertical axis applied to the motion, radians.
    pub yaw: f32,
    /// Whether the SDK's subject finder found the person (if not, the box was centred
    /// on the body's bounds; such samples are rare and flagged).
    pub located: bool,
    /// Faults applied, per camera.
    pub faults: Vec<u16>,
    /// The rendered (faulty) mattes, kept only when asked (previews).
    pub mattes: Option<Vec<Vec<f32>>>,
    /// The native PVH's own mattes ([`SampleConfig::native_matte_scale`], cameras of
    /// [`Generator::native_rig`]), kept only when asked; the views in
    /// [`Sample::left_out`] are not filmed (all 0).
    pub native_mattes: Option<Vec<Vec<f32>>>,
    /// Per camera, whether it was absent this frame (its matte rendered but not used).
    pub absent: Vec<bool>,
    /// Per camera, whether the engine leaves its view out this frame: absent, or failed
    /// the front end's screen (lit all over, dark while others see someone).
    pub left_out: Vec<bool>,
    /// The props in the scene.
    pub props: Vec<crate::props::PropKind>,
    /// Whether the pose is an augmented one.
    pub augmented: bool,
}

/// A clip's motion, prepared: every frame centred horizontally on its pelvis and
/// lifted so the clip's lowest toe sits 3 cm above the floor (the ball of the foot).
#[derive(Clone, Debug)]
pub struct PreparedClip {
    /// Library entry.
    pub clip: Clip,
    /// Frames.
    pub frames: Vec<Pose>,
    /// Frames per second of the source (0 when unknown: one frame).
    pub fps: f64,
    /// What the retargeting assumed for a degenerate skeleton ([`Motion26::warnings`]).
    pub warnings: Vec<String>,
}

impl PreparedClip {
    /// Prepare a loaded motion. Fails on an empty one.
    pub fn new(clip: Clip, motion: &Motion26) -> Result<PreparedClip> {
        if motion.frames.is_empty() {
            return Err(Error::arg(
                "motion",
                format!("{} has no frames", clip.path.display()),
            ));
        }
        let toe = |p: &Pose| p[Joint::LToe as usize][2].min(p[Joint::RToe as usize][2]);
        let floor = motion.frames.iter().map(toe).fold(f32::INFINITY, f32::min);
        let frames = motion
            .frames
            .iter()
            .map(|p| {
                let c = p[Joint::Pelvis as usize];
                let mut q = *p;
                for j in q.iter_mut() {
                    j[0] -= c[0];
                    j[1] -= c[1];
                    j[2] += 0.03 - floor;
                }
                q
            })
            .collect();
        Ok(PreparedClip {
            clip,
            frames,
            fps: motion.fps(),
            warnings: motion.warnings.clone(),
        })
    }
}

/// Makes samples for one split on one rig. Shared by the worker threads; each worker
/// brings its own [`Scratch`].
pub struct Generator {
    rig: Rig,
    rays: Vec<RayTable>,
    clips: Vec<PreparedClip>,
    /// Clip index for each of a split's frames (uniform over frames, so long clips
    /// count in proportion).
    weights: Vec<(u32, u32)>,
    subjects: Vec<Subject>,
    config: SampleConfig,
    split: Split,
    seed: u64,
    front: FrontEnd,
    native: Option<NativeFilm>,
}

/// The cameras the native PVH's mattes are filmed with, and its hull builder.
struct NativeFilm {
    rig: Rig,
    rays: Vec<RayTable>,
    front: FrontEnd,
}

/// Per-worker buffers.
pub struct Scratch {
    front: FrontEnd,
    mattes: Vec<Vec<f32>>,
    native_mattes: Vec<Vec<f32>>,
    logs: Vec<FaultLog>,
    fault_scratch: Vec<f32>,
    prop_scratch: Vec<f32>,
}

/// One matte buffer per camera of `rig`.
fn matte_buffers(rig: &Rig) -> Vec<Vec<f32>> {
    rig.cameras()
        .iter()
        .map(|c| vec![0.0; c.width() as usize * c.height() as usize])
        .collect()
}

/// The views of `mattes` (one per camera of `rig`, each its camera's size), those in
/// `left_out` absent: how a sample's mattes ([`Sample::mattes`], with
/// [`Sample::absent`]; [`Sample::native_mattes`], with [`Sample::left_out`]) are read.
pub fn views_of<'m>(
    rig: &Rig,
    mattes: &'m [Vec<f32>],
    left_out: &[bool],
) -> Result<Vec<MatteView<'m>>> {
    Ok(rig
        .cameras()
        .iter()
        .zip(mattes)
        .zip(left_out)
        .map(|((c, m), gone)| {
            if *gone {
                Ok(MatteView::absent())
            } else {
                MatteView::f32(m, c.width(), c.height(), c.width() as usize)
            }
        })
        .collect::<pvhpose::Result<_>>()?)
}

impl Generator {
    /// A generator for `split` of the prepared clips (only those of the split are used),
    /// filming with `rig` (at full resolution; rendering uses `config.matte_scale`).
    pub fn new(
        rig: &Rig,
        clips: Vec<PreparedClip>,
        split: Split,
        seed: u64,
        config: SampleConfig,
    ) -> Result<Generator> {
        if rig.up() != pvhpose::Axis::PosZ {
            return Err(Error::arg(
                "rig",
                format!(
                    "up is {}; the data engine places subjects on a z-up floor at z = 0 \
                     (expected a rig whose up is +z, like the presets)",
                    rig.up()
                ),
            ));
        }
        config.validate()?;
        let clips: Vec<PreparedClip> = clips
            .into_iter()
            .filter(|c| c.clip.split == split && !c.frames.is_empty())
            .collect();
        if clips.is_empty() {
            return Err(Error::arg(
                "split",
                format!("no clip of the library belongs to `{}`", split.name()),
            ));
        }
        let full = rig;
        let rig = rig.resized(config.matte_scale)?;
        let rays = rig.cameras().iter().map(RayTable::new).collect();
        let mut weights = Vec::new();
        for (ci, c) in clips.iter().enumerate() {
            for f in 0..c.frames.len() {
                weights.push((ci as u32, f as u32));
            }
        }
        let subjects = config
            .bodies
            .unwrap_or(Bodies::of(split))
            .ids()
            .into_iter()
            .map(Subject::new)
            .collect::<Result<Vec<_>>>()?;
        // The SDK's front half as the engine runs it, on this worker's thread.
        let front_options = FrontOptions {
            combine: config.combine,
            locate: LocateOptions {
                box_edge: config.edge,
                ..Default::default()
            },
            input_res: config.input_res,
            threads: 1,
        };
        let front = FrontEnd::new(&rig, front_options)?;
        let native = match config.native_matte_scale {
            Some(s) => {
                let rig = full.resized(s)?;
                let rays = rig.cameras().iter().map(RayTable::new).collect();
                let front = FrontEnd::new(&rig, front_options)?;
                Some(NativeFilm { rig, rays, front })
            }
            None => None,
        };
        Ok(Generator {
            rig,
            rays,
            clips,
            weights,
            subjects,
            config,
            split,
            seed,
            front,
            native,
        })
    }

    /// The rig the native PVH's mattes are filmed with, when it has its own
    /// ([`SampleConfig::native_matte_scale`]).
    pub fn native_rig(&self) -> Option<&Rig> {
        self.native.as_ref().map(|n| &n.rig)
    }

    /// The rig as rendered (resized).
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// The clips in use.
    pub fn clips(&self) -> &[PreparedClip] {
        &self.clips
    }

    /// The subjects in use.
    pub fn subjects(&self) -> &[Subject] {
        &self.subjects
    }

    /// The configuration.
    pub fn config(&self) -> &SampleConfig {
        &self.config
    }

    /// Fresh per-worker buffers.
    pub fn scratch(&self) -> Scratch {
        Scratch {
            front: self.front.clone(),
            mattes: matte_buffers(&self.rig),
            native_mattes: self
                .native
                .as_ref()
                .map(|n| matte_buffers(&n.rig))
                .unwrap_or_default(),
            logs: vec![FaultLog::default(); self.rig.len()],
            fault_scratch: Vec::new(),
            prop_scratch: Vec::new(),
        }
    }

    /// Make sample `index`. Depends only on (seed, split, index).
    pub fn make(&self, index: u64, scratch: &mut Scratch, keep_mattes: bool) -> Result<Sample> {
        let sizes_fit = scratch.mattes.len() == self.rig.len()
            && scratch
                .mattes
                .iter()
                .zip(self.rig.cameras())
                .all(|(m, c)| m.len() == c.width() as usize * c.height() as usize)
            && scratch.logs.len() == self.rig.len()
            && self.native.as_ref().is_none_or(|n| {
                scratch.native_mattes.len() == n.rig.len()
                    && scratch
                        .native_mattes
                        .iter()
                        .zip(n.rig.cameras())
                        .all(|(m, c)| m.len() == c.width() as usize * c.height() as usize)
            });
        if !sizes_fit {
            return Err(Error::arg(
                "scratch",
                "made by another generator; expected one from this generator's scratch()",
            ));
        }
        let mut rng = rng_for(self.seed, &[self.split.id(), index]);
        let draw = |rng: &mut rand_pcg::Pcg64Mcg| {
            let (ci, fi) = self.weights[rng.random_range(0..self.weights.len())];
            let subject = &self.subjects[rng.random_range(0..self.subjects.len())];
            let yaw = rng.random_range(0.0..std::f32::consts::TAU);
            let r = self.config.placement_radius * rng.random::<f64>().sqrt();
            let a = rng.random_range(0.0..std::f64::consts::TAU);
            (ci, fi, subject, yaw, r, a)
        };
        let (mut ci, mut fi, mut subject, mut yaw, mut r, mut a) = draw(&mut rng);
        // The run this sample belongs to and its frame in it (itself alone without
        // sequences): the scene's fixed draws come from the run's stream.
        let (run, run_frame) = match self.config.sequence {
            Some(q) => (index / q.len as u64, index % q.len as u64),
            None => (index, 0),
        };
        let mut step = 0.0;
        if let Some(q) = self.config.sequence {
            // The sequence's own draw; the per-sample stream above still drives faults
            // and jitter. The start is moved back so the whole run fits in the clip.
            let (seq, k) = (index / q.len as u64, index % q.len as u64);
            let mut srng = rng_for(self.seed, &[self.split.id(), SEQUENCE_STREAM, seq]);
            (ci, fi, subject, yaw, r, a) = draw(&mut srng);
            let clip = &self.clips[ci as usize];
            step = if clip.fps > 0.0 {
                clip.fps / q.fps
            } else {
                0.0
            };
            let last = clip.frames.len() as u32 - 1;
            let span = ((q.len - 1) as f64 * step).round() as u32;
            let start = fi.min(last.saturating_sub(span));
            fi = (start + (k as f64 * step).round() as u32).min(last);
        }
        let centre = self.rig.look_at_point();
        let offset = Vector3::new(centre.x + r * a.cos(), centre.y + r * a.sin(), 0.0);

        // Pose in the world: the subject's proportions, turned by yaw, placed.
        let mut src = self.clips[ci as usize].frames[fi as usize];
        let mut augmented = false;
        if self.config.scene.augment {
            // The partner clip for the mix and every draw of the augmentation come from
            // the run's stream: a run keeps one augmentation while its frames advance.
            let mut arng = rng_for(self.seed, &[self.split.id(), AUGMENT_STREAM, run]);
            let (c2, f2) = self.weights[arng.random_range(0..self.weights.len())];
            let other = &self.clips[c2 as usize];
            let f2 = (f2 as f64 + run_frame as f64 * step).round() as usize;
            let partner = other.frames[f2.min(other.frames.len() - 1)];
            if let Some(p) = crate::augment::augment(&mut arng, &src, &partner) {
                src = p;
                augmented = true;
            }
        }
        let mut pose = subject.apply(&src);
        if augmented {
            crate::augment::floor(&mut pose);
        }
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw as f64);
        let mut world: Pose = [[0.0; 3]; NUM_JOINTS];
        for (w, p) in world.iter_mut().zip(pose.iter()) {
            let q = rot * Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64) + offset;
            *w = [q.x as f32, q.y as f32, q.z as f32];
        }
        let body = subject.body.pose(&world);
        let props = if self.config.scene.props > 0 {
            let mut prng = rng_for(self.seed, &[self.split.id(), PROPS_STREAM, run]);
            crate::props::scatter(&mut prng, self.config.scene.props, [offset.x, offset.y])?
        } else {
            Vec::new()
        };
        let mut absent = vec![false; self.rig.len()];
        if self.config.scene.absent_cameras > 0 {
            let mut arng = rng_for(self.seed, &[self.split.id(), ABSENT_STREAM, index]);
            let most =
                (self.config.scene.absent_cameras as usize).min(self.rig.len().saturating_sub(3));
            if most > 0 && arng.random::<f32>() < 0.5 {
                let k = arng.random_range(1..=most);
                while absent.iter().filter(|a| **a).count() < k {
                    let n = absent.len();
                    absent[arng.random_range(0..n)] = true;
                }
            }
        }

        // Film it.
        let extremity_joints = [
            Joint::LHandTip,
            Joint::RHandTip,
            Joint::LToe,
            Joint::RToe,
            Joint::HeadTop,
        ];
        let mut applied = Vec::with_capacity(self.rig.len());
        for (k, cam) in self.rig.cameras().iter().enumerate() {
            let m = &mut scratch.mattes[k];
            body.silhouette(cam, &self.rays[k], m);
            crate::props::film(&props, cam, &self.rays[k], m, &mut scratch.prop_scratch);
            let px = |j: Joint| {
                let p = world[j as usize];
                cam.project(&Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
                    .map(|q| [q.x as f32, q.y as f32])
                    .unwrap_or([f32::NAN, f32::NAN])
            };
            let ext: Vec<[f32; 2]> = extremity_joints.iter().map(|j| px(*j)).collect();
            let feet = [
                px(Joint::LToe),
                px(Joint::RToe),
                px(Joint::LAnkle),
                px(Joint::RAnkle),
            ];
            let top = px(Joint::HeadTop);
            let bottom = px(Joint::LAnkle);
            let height = ((top[0] - bottom[0]).powi(2) + (top[1] - bottom[1]).powi(2)).sqrt();
            let ctx = FaultContext {
                width: cam.width(),
                height: cam.height(),
                extremities: &ext,
                feet: &feet,
                body_height_px: if height.is_finite() { height } else { 0.0 },
            };
            let mut frng = rng_for(self.seed, &[self.split.id(), index, 1000 + k as u64]);
            let f: AppliedFaults = faults::apply_logged(
                &self.config.faults,
                &mut frng,
                &ctx,
                m,
                &mut scratch.fault_scratch,
                &mut scratch.logs[k],
            );
            applied.push(f.bits);
        }

        // Find the person as the engine will.
        let views = views_of(&self.rig, &scratch.mattes, &absent)?;
        // Without the views that failed (a camera lit all over...), as the engine does.
        let views = scratch.front.screen(&views).into_owned();
        let left_out: Vec<bool> = views.iter().map(MatteView::is_absent).collect();
        let found = scratch.front.find(&views)?;
        let pelvis = Point3::new(world[0][0] as f64, world[0][1] as f64, world[0][2] as f64);
        let nearest = self
            .front
            .matching(found.iter().map(|s| s.center), &pelvis)
            .map(|i| &found[i]);
        // Sized as the engine sizes a found person: by their own part of the hull; one not
        // found, by all the hull in the box.
        let (mut c, size, located) = match nearest {
            Some(s) => (s.center, Some(HullSize::of_subject(s)), true),
            None => (body.bounds().center(), None, false),
        };
        for ax in 0..3 {
            c[ax] += rng.random_range(-1.0..=1.0) * self.config.jitter;
        }
        let mut input = vec![0.0; self.front.grid(c)?.len()];
        let grid = self
            .front
            .person_input(c, size, &views, &self.config.zoom, &mut input)?;
        // A volume per resolution on the sample's box.
        let volumes = |res: &[usize], fill: &dyn Fn(&pvhpose::Grid, &mut [f32]) -> Result<()>| {
            res.iter()
                .map(|&n| {
                    let g = grid.with_res(n)?;
                    let mut v = vec![0.0; g.len()];
                    fill(&g, &mut v)?;
                    Ok(v)
                })
                .collect::<Result<Vec<_>>>()
        };
        let truth = volumes(&self.config.truth_res, &|g, v| {
            body.occupancy(g, v);
            Ok(())
        })?;
        // The native PVH's own film: the same scene, cameras and faults at its scale.
        let film_native = !self.config.native_res.is_empty() || keep_mattes;
        let native_views = match &self.native {
            Some(n) if film_native => {
                for (k, cam) in n.rig.cameras().iter().enumerate() {
                    let m = &mut scratch.native_mattes[k];
                    if left_out[k] {
                        m.fill(0.0);
                        continue;
                    }
                    body.silhouette(cam, &n.rays[k], m);
                    crate::props::film(&props, cam, &n.rays[k], m, &mut scratch.prop_scratch);
                    scratch.logs[k].replay(
                        cam.width(),
                        cam.height(),
                        m,
                        &mut scratch.fault_scratch,
                    );
                }
                Some(views_of(&n.rig, &scratch.native_mattes, &left_out)?)
            }
            _ => None,
        };
        let native = match (&self.native, &native_views) {
            (Some(n), Some(nv)) => volumes(&self.config.native_res, &|g, v| {
                Ok(n.front.build_input(g, nv, v)?)
            })?,
            _ => volumes(&self.config.native_res, &|g, v| {
                Ok(self.front.build_input(g, &views, v)?)
            })?,
        };
        let mut joints: Pose = [[0.0; 3]; NUM_JOINTS];
        for (o, w) in joints.iter_mut().zip(world.iter()) {
            let l = grid.world_to_grid(&Point3::new(w[0] as f64, w[1] as f64, w[2] as f64));
            *o = [l.x as f32, l.y as f32, l.z as f32];
        }
        Ok(Sample {
            input,
            truth,
            native,
            joints,
            joints_world: world,
            center: [c.x, c.y, c.z],
            box_edge: grid.edge(),
            clip: ci,
            frame: fi,
            subject: subject.id,
            yaw,
            located,
            faults: applied,
            mattes: keep_mattes.then(|| scratch.mattes.clone()),
            native_mattes: (keep_mattes && native_views.is_some())
                .then(|| scratch.native_mattes.clone()),
            absent,
            left_out,
            props: props.iter().map(|p| p.kind).collect(),
            augmented,
        })
    }
}
