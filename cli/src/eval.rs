//! Held-out evaluation of the SDK pipeline, the engine behind `pvhpose eval`.
//!
//! The data engine (`pvhpose-synth`) renders a split exactly as `pvhpose synth` writes it
//! (same generator, seed, sequence layout and faults: sample `i` is identical), keeping
//! the mattes; each frame's mattes go through [`pvhpose::Engine`] frame by frame, one
//! engine per (scale, box source), with [`Engine::reset`] at every sequence start so that
//! each sequence is a new track (the LSTM's window is then padded with the first pose,
//! as `onnx/train/evaluate.py`'s `lstm_smooth` does).
//!
//! Box sources ([`Boxes`]):
//! - `locate`: the real pipeline; the engine finds the people in the mattes. The person
//!   whose box centre is nearest the true pelvis (within 0.6 box edges, the data
//!   engine's own rule: [`Engine::person_at`], [`pvhpose::front::FrontEnd::matching`]) is
//!   scored; a frame without one is a miss, counted and left out of the means.
//! - `truth`: the data engine's box centre (`Sample::center`, the one the written split's
//!   input was built on) is given as the frame's subject, so the engine's PVH is the
//!   written input (before its 8-bit storage) and the numbers are comparable with
//!   `evaluate.py` on the same split.
//!
//! Measures (see [`crate::metrics`]): MPJPE over the 26 joints and the Human3.6M 17
//! ([`pvhpose::skeleton::H36M17`]), raw and LSTM-smoothed, overall and per action
//! (`dataset:action` of the clip); PA-MPJPE; PCK at 50 / 100 / 150 mm over the 26 joints;
//! volume MSE of the network's output and of the tricubic up-sampled input PVH (the
//! engine's own, [`pvhpose::Person::input`]; Keys
//! a = -0.5, unclamped: [`pvhpose::resample`], the paper's baseline; for x1 the PVH
//! itself) against the truth occupancy of the body on the engine's own output grid
//! (rendered by the data engine), their ratio, and IoU at 0.5.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use ndarray::ArrayViewMut3;
use pvhpose::engine::{Engine, EngineOptions, Frame, Models};
use pvhpose::resample::{self, OutputRange};
use pvhpose::skeleton::Pose;
use pvhpose::{BackendKind, BackendOptions, MatteView};
use pvhpose_synth::body::{BodyModel, PosedBody};
use pvhpose_synth::dataset;
use pvhpose_synth::faults::FaultProfile;
use pvhpose_synth::library::{Sources, Split};
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{
    views_of, Generator, Sample, SampleConfig, SceneChoice, SequenceConfig,
};
use pvhpose_synth::subject::Bodies;
use serde::Serialize;

use crate::metrics::{self, IOU_THRESHOLD, PCK_THRESHOLDS_MM};
use crate::scene;

/// Errors are messages for the user.
pub type Result<T> = std::result::Result<T, String>;

/// Where the engine's boxes come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Boxes {
    /// The engine finds the person in the mattes (the real pipeline).
    Locate,
    /// The data engine's box centre is given to the engine (the written split's input).
    Truth,
}

impl Boxes {
    /// `locate` or `truth`.
    pub fn name(self) -> &'static str {
        match self {
            Boxes::Locate => "locate",
            Boxes::Truth => "truth",
        }
    }
}

impl std::str::FromStr for Boxes {
    type Err = String;
    fn from_str(s: &str) -> Result<Boxes> {
        match s {
            "locate" => Ok(Boxes::Locate),
            "truth" => Ok(Boxes::Truth),
            _ => Err(format!("`{s}`; expected locate or truth")),
        }
    }
}

/// The seed of the model card's held-out set of `split` (onnx/README.md,
/// `out/gen.sh`): test-unseen 4, test-seen 3, validation 2, test-hard 5; train 21 (the
/// first training set).
pub fn default_seed(split: Split) -> u64 {
    match split {
        Split::TestHard => 5,
        Split::TestUnseen => 4,
        Split::TestSeen => 3,
        Split::Validation => 2,
        Split::Train => 21,
    }
}

/// The model card's sequence length for `split`: runs of 20 frames for the test sets
/// (so that the LSTM is measured), independent frames otherwise.
pub fn default_sequence(split: Split) -> Option<usize> {
    match split {
        Split::TestUnseen | Split::TestSeen | Split::TestHard => Some(20),
        Split::Validation | Split::Train => None,
    }
}

/// One split to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub struct SplitRun {
    /// The split.
    pub split: Split,
    /// The data engine's seed ([`default_seed`]).
    pub seed: u64,
    /// Runs of this many consecutive frames; None: independent frames, no LSTM.
    pub sequence: Option<usize>,
}

impl SplitRun {
    /// The model card's settings for `split`.
    pub fn model_card(split: Split) -> SplitRun {
        SplitRun {
            split,
            seed: default_seed(split),
            sequence: default_sequence(split),
        }
    }
}

/// What to evaluate.
#[derive(Clone, Debug)]
pub struct EvalConfig {
    /// Where the motion comes from: folders and the user's split rules.
    pub sources: Sources,
    /// Which bodies (None: each split's own).
    pub bodies: Option<Bodies>,
    /// Props, absent cameras, augmented poses, as given (the rest: each split's own).
    pub staging: SceneChoice,
    /// Rig preset.
    pub rig: String,
    /// Splits, each with its seed and sequence length.
    pub splits: Vec<SplitRun>,
    /// Frames per split.
    pub frames: usize,
    /// Up-scaling factors (1, 2, 4): one engine each.
    pub scales: Vec<usize>,
    /// Box sources: one engine each (per scale).
    pub boxes: Vec<Boxes>,
    /// Folder of `pvhpose-x{1,2,4}.onnx` and `pvhpose-lstm.onnx` (a scale's own
    /// `pvhpose-lstm-x{scale}.onnx` first, as the engine loads it).
    pub models: PathBuf,
    /// Matte fault profile: none, realistic or harsh (the written sets: realistic).
    pub faults: String,
    /// Fraction of the rig's resolution the mattes are rendered at (None: the preset's).
    pub matte_scale: Option<f64>,
    /// Fraction of the rig's resolution the native PVH's mattes are filmed at, with the
    /// same faults (1: the cameras' full resolution, the paper's reference); None: the
    /// engine's own mattes.
    pub native_scale: Option<f64>,
    /// Frame rate of the sequences.
    pub fps: f64,
    /// Each track keeps its left and right ([`EngineOptions::keep_facing`]); the raw
    /// measures are of the network's pose in the track's labelling.
    pub keep_facing: bool,
    /// A small person's box shrinks to their size ([`EngineOptions::zoom`]).
    pub zoom: bool,
    /// A tilted person is read again turned upright ([`EngineOptions::upright`]).
    pub upright: bool,
    /// How many times their box is turned ([`pvhpose::upright::UprightOptions::turns`]).
    pub upright_turns: usize,
    /// The trunk's tilt that turns it, degrees
    /// ([`pvhpose::upright::UprightOptions::min_tilt_deg`]).
    pub upright_min_tilt_deg: f64,
    /// Which backend runs the networks.
    pub backend: BackendKind,
    /// Threads for the data engine, the PVH and the networks.
    pub threads: usize,
    /// Where to leave a scene per split for `pvhpose view` (`DIR/<split>/`: the first
    /// engine's people, the truth, the per-joint error, and the mattes of the first
    /// frame of each run); None: no scene.
    pub scene: Option<PathBuf>,
}

impl EvalConfig {
    /// The model card's settings for one split at one scale (2000 frames, realistic
    /// faults, models in `onnx/`, the real pipeline).
    pub fn model_card(split: Split, scale: usize) -> EvalConfig {
        EvalConfig {
            sources: Sources {
                roots: vec![
                    PathBuf::from("../shared/data/mocap"),
                    PathBuf::from("../shared/data/mocap-extra"),
                ],
                rules: Default::default(),
            },
            bodies: None,
            staging: SceneChoice::default(),
            rig: "ring8".into(),
            splits: vec![SplitRun::model_card(split)],
            frames: 2000,
            scales: vec![scale],
            boxes: vec![Boxes::Locate],
            models: PathBuf::from("onnx"),
            faults: "realistic".into(),
            matte_scale: None,
            native_scale: Some(1.0),
            fps: 30.0,
            keep_facing: false,
            zoom: true,
            upright: true,
            upright_turns: pvhpose::upright::UprightOptions::default().turns,
            upright_min_tilt_deg: pvhpose::upright::UprightOptions::default().min_tilt_deg,
            backend: BackendKind::default(),
            threads: 2,
            scene: None,
        }
    }

    fn validate(&self) -> Result<()> {
        if self.frames == 0 {
            return Err("--frames 0; expected at least 1 frame".into());
        }
        if self.splits.is_empty() {
            return Err(
                "no split; expected at least one of train, validation, test-seen, test-unseen, \
                 test-hard"
                    .into(),
            );
        }
        if self.scales.is_empty() || self.scales.iter().any(|s| ![1, 2, 4].contains(s)) {
            return Err(format!(
                "scales {:?}; expected one or more of 1, 2, 4",
                self.scales
            ));
        }
        if self.boxes.is_empty() {
            return Err("no box source; expected locate, truth or both".into());
        }
        if self.threads == 0 || self.threads > 256 {
            return Err(format!("--threads {}; expected 1..=256", self.threads));
        }
        for s in &self.splits {
            if s.sequence == Some(0) {
                return Err(format!(
                    "sequence length 0 for {}; expected at least 1 frame, or none",
                    s.split.name()
                ));
            }
        }
        if let Some(r) = self.sources.roots.iter().find(|r| !r.is_dir()) {
            return Err(format!(
                "no motion-capture folder at {}; give --mocap DIR (the full library is \
                 shared/data/mocap and mocap-extra; the repository bundles a few clips in \
                 tests/data/mocap and tests/data/mocap-extra)",
                r.display()
            ));
        }
        for scale in &self.scales {
            let p = self.models.join(format!("pvhpose-x{scale}.onnx"));
            if !p.is_file() {
                return Err(format!(
                    "no model {}; expected --models to name a folder of pvhpose-x{{1,2,4}}.onnx \
                     and pvhpose-lstm.onnx (the repository's onnx/)",
                    p.display()
                ));
            }
        }
        Ok(())
    }
}

/// Per-action means.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ActionRow {
    /// Frames of the action scored (the person was found).
    pub frames: usize,
    /// MPJPE over the 26 joints, mm.
    pub mpjpe_mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mpjpe_lstm_mm: Option<f64>,
    /// MPJPE over the Human3.6M 17, mm.
    pub mpjpe17_mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mpjpe17_lstm_mm: Option<f64>,
}

/// Results of one engine (one model and box source) on one split. Key names are
/// `evaluate.py`'s where it has the same measure.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The autoencoder's file name.
    pub model: String,
    /// Up-scaling factor.
    pub scale: usize,
    /// The split's name.
    pub data: String,
    /// Its seed.
    pub seed: u64,
    /// Box source.
    pub boxes: Boxes,
    /// Frames run.
    pub frames: usize,
    /// Frames where the person was found (all of them with `truth` boxes).
    pub frames_found: usize,
    /// Frames where the engine found nobody near the person.
    pub missed: usize,
    /// Other people the engine reported (false detections), summed over frames.
    pub extra_people: usize,
    /// Frames where a sequence's track restarted after its first frame.
    pub track_breaks: usize,
    /// MPJPE over the 26 joints, mm.
    pub mpjpe_mm: f64,
    /// With the LSTM (sequence data only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mpjpe_lstm_mm: Option<f64>,
    /// MPJPE over the Human3.6M 17, mm.
    pub mpjpe17_mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mpjpe17_lstm_mm: Option<f64>,
    /// Procrustes-aligned MPJPE over the 26 joints, mm.
    pub pa_mpjpe_mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pa_mpjpe_lstm_mm: Option<f64>,
    /// Procrustes-aligned MPJPE over the Human3.6M 17, mm.
    pub pa_mpjpe17_mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pa_mpjpe17_lstm_mm: Option<f64>,
    /// Share of the 26 joints within 50 mm.
    pub pck50: f64,
    /// Within 100 mm.
    pub pck100: f64,
    /// Within 150 mm.
    pub pck150: f64,
    /// Within 50 mm, with the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pck50_lstm: Option<f64>,
    /// Within 100 mm, with the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pck100_lstm: Option<f64>,
    /// Within 150 mm, with the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pck150_lstm: Option<f64>,
    /// Volume MSE x 1e3 of the network's output.
    pub volume_mse_net_e3: f64,
    /// Of the tricubic up-sampled input PVH.
    pub volume_mse_tricubic_e3: f64,
    /// Tricubic over network.
    pub volume_mse_ratio: f64,
    /// Mean per-frame IoU at 0.5 of the network's output.
    pub volume_iou_net: f64,
    /// Of the tricubic up-sampled input.
    pub volume_iou_tricubic: f64,
    /// Volume MSE x 1e3 against the body of the native PVH: the hull built from the
    /// same mattes at the output resolution on the same box.
    pub volume_mse_native_e3: f64,
    /// Its IoU at 0.5 against the body.
    pub volume_iou_native: f64,
    /// Against the native PVH (the paper's Table 4 metric): MSE x 1e3 of the network.
    pub native_mse_net_e3: f64,
    /// Of the tricubic up-sampled input, against the native PVH.
    pub native_mse_tricubic_e3: f64,
    /// Tricubic over network, against the native PVH (the paper: 26.7 at x2).
    pub native_mse_ratio: f64,
    /// IoU at 0.5 of the network against the native PVH.
    pub native_iou_net: f64,
    /// Of the tricubic up-sampled input, against the native PVH.
    pub native_iou_tricubic: f64,
    /// Share of found frames whose raw pose is closer to the truth with left and right
    /// swapped (the person read facing the other way, or the limbs' labels crossed).
    pub lr_swapped_share: f64,
    /// MPJPE (26 joints, raw) if every frame took the better of its labelling and the
    /// swapped one, mm.
    pub mpjpe_best_labelling_mm: f64,
    /// Share of found frames whose raw pose is the second reading, turned upright
    /// ([`pvhpose::Person::turned_upright`]).
    pub upright_share: f64,
    /// Share of found frames whose raw error exceeds 200 mm.
    pub share_over_200mm: f64,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub share_over_200mm_lstm: Option<f64>,
    /// Per action.
    pub per_action: BTreeMap<String, ActionRow>,
    /// MPJPE (26 joints) per frame, mm, 2 decimals; null where missed.
    pub per_frame_mm: Vec<Option<f64>>,
    /// With the LSTM.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub per_frame_lstm_mm: Option<Vec<Option<f64>>>,
    /// The engine's quality figure of the estimate (`Person::quality`) per frame; null
    /// where missed.
    pub per_frame_quality: Vec<Option<f64>>,
    /// Spearman's rank correlation of the per-frame quality with the per-frame error of
    /// the same estimate (with the LSTM when it runs); negative: lower quality, larger
    /// error.
    pub quality_rank_correlation: f64,
    /// Frames whose error exceeds 100 mm.
    pub frames_over_100mm: usize,
    /// Of those, the share among the lowest-scored 10 % of frames (None: no such frame).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quality_low10_share_over_100mm: Option<f64>,
    /// Seconds in the engine (`Engine::process`), all frames.
    pub engine_seconds: f64,
    /// Milliseconds per frame in the engine.
    pub engine_ms_per_frame: f64,
}

/// How one split was made.
#[derive(Clone, Debug, Serialize)]
pub struct SplitInfo {
    /// Name.
    pub split: String,
    /// Seed.
    pub seed: u64,
    /// Sequence length (None: independent frames).
    pub sequence: Option<usize>,
    /// Frames.
    pub frames: usize,
    /// Frames the data engine's own finder missed (boxes on the body's bounds).
    pub not_located_by_generator: usize,
    /// Seconds spent rendering.
    pub render_seconds: f64,
}

/// Everything one run measured.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// `pvhpose eval` and the version.
    pub tool: String,
    /// Rig preset.
    pub rig: String,
    /// Motion-capture folder.
    pub mocap: String,
    /// Models folder.
    pub models: String,
    /// The backend that ran them.
    pub backend: String,
    /// Fault profile.
    pub faults: String,
    /// Fraction of the rig's resolution the native PVH's mattes were filmed at.
    pub native_matte_scale: f64,
    /// Whether tracks kept their left and right ([`EvalConfig::keep_facing`]).
    pub keep_facing: bool,
    /// Whether small people's boxes shrank to their size ([`EvalConfig::zoom`]).
    pub zoom: bool,
    /// Whether tilted people were read again upright ([`EvalConfig::upright`]).
    pub upright: bool,
    /// How many times their box was turned ([`EvalConfig::upright_turns`]).
    pub upright_turns: usize,
    /// The tilt that turned it, degrees ([`EvalConfig::upright_min_tilt_deg`]).
    pub upright_min_tilt_deg: f64,
    /// Frames per split.
    pub frames: usize,
    /// The splits.
    pub splits: Vec<SplitInfo>,
    /// One per (split, scale, box source).
    pub rows: Vec<Row>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
}

/// Sums of the pose measures of one joint set.
#[derive(Clone, Debug, Default)]
struct PoseSums {
    n: usize,
    mpjpe: f64,
    mpjpe17: f64,
    pa: f64,
    pa17: f64,
    joints: usize,
    within: [usize; 3],
}

/// Pose measures of one frame.
#[derive(Clone, Copy, Debug)]
struct PoseFrame {
    mpjpe: f64,
    mpjpe17: f64,
    pa: f64,
    pa17: f64,
    within: [usize; 3],
    joints: usize,
}

impl PoseFrame {
    fn of(pred: &Pose, truth: &Pose) -> PoseFrame {
        let e = metrics::joint_errors(pred, truth);
        let (p17, t17) = (metrics::h36m17(pred), metrics::h36m17(truth));
        PoseFrame {
            mpjpe: e.iter().sum::<f64>() / e.len() as f64,
            mpjpe17: metrics::mpjpe(&p17, &t17),
            pa: metrics::pa_mpjpe(pred, truth),
            pa17: metrics::pa_mpjpe(&p17, &t17),
            within: PCK_THRESHOLDS_MM.map(|t| metrics::count_within(&e, t)),
            joints: e.len(),
        }
    }
}

impl PoseSums {
    fn add(&mut self, f: &PoseFrame) {
        self.n += 1;
        self.mpjpe += f.mpjpe;
        self.mpjpe17 += f.mpjpe17;
        self.pa += f.pa;
        self.pa17 += f.pa17;
        self.joints += f.joints;
        for (w, x) in self.within.iter_mut().zip(f.within) {
            *w += x;
        }
    }

    fn mm(&self, v: f64) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            v / self.n as f64 * 1000.0
        }
    }

    fn pck(&self, k: usize) -> f64 {
        if self.joints == 0 {
            f64::NAN
        } else {
            self.within[k] as f64 / self.joints as f64
        }
    }
}

#[derive(Clone, Debug, Default)]
struct ActionSums {
    raw: PoseSums,
    lstm: PoseSums,
}

/// One engine and what it has measured so far.
struct RowState {
    scale: usize,
    boxes: Boxes,
    engine: Engine,
    raw: PoseSums,
    lstm: PoseSums,
    actions: BTreeMap<String, ActionSums>,
    per_frame: Vec<Option<f64>>,
    per_frame_lstm: Vec<Option<f64>>,
    per_frame_quality: Vec<Option<f64>>,
    frames: usize,
    missed: usize,
    extra: usize,
    breaks: usize,
    vol_n: usize,
    mse_net: f64,
    mse_tri: f64,
    iou_net: f64,
    iou_tri: f64,
    mse_native: f64,
    iou_native: f64,
    native_mse_net: f64,
    native_mse_tri: f64,
    native_iou_net: f64,
    native_iou_tri: f64,
    lr_swapped: usize,
    best_labelling: f64,
    upright: usize,
    secs: f64,
    truth: Vec<f32>,
    tri: Vec<f32>,
    native: Vec<f32>,
    scratch: resample::Scratch,
}

/// The person of `engine`'s last frame scored against `s`'s truth: the one at the truth's
/// box (the first) or, with the engine's own search, the one nearest its pelvis.
fn truth_person<'a>(engine: &'a Engine, boxes: Boxes, s: &Sample) -> Option<&'a pvhpose::Person> {
    let pelvis = nalgebra::Point3::new(
        s.joints_world[0][0] as f64,
        s.joints_world[0][1] as f64,
        s.joints_world[0][2] as f64,
    );
    match boxes {
        Boxes::Truth => engine.people().first(),
        Boxes::Locate => engine.person_at(&pelvis),
    }
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// Share of the found frames (not None) whose error exceeds `mm`.
fn over(per_frame: &[Option<f64>], mm: f64) -> f64 {
    let found: Vec<f64> = per_frame.iter().flatten().copied().collect();
    found.iter().filter(|e| **e > mm).count() as f64 / found.len().max(1) as f64
}

impl RowState {
    fn finish(self, split: &SplitRun, with_lstm: bool) -> Row {
        let lstm = |v: f64| with_lstm.then_some(v);
        // The quality scores `joints`: the LSTM's when it runs.
        let errors = if with_lstm {
            &self.per_frame_lstm
        } else {
            &self.per_frame
        };
        let (q, e): (Vec<f64>, Vec<f64>) = self
            .per_frame_quality
            .iter()
            .zip(errors)
            .filter_map(|(q, e)| Some(((*q)?, (*e)?)))
            .unzip();
        let vn = self.vol_n.max(1) as f64;
        let (mse_net, mse_tri) = (self.mse_net / vn, self.mse_tri / vn);
        let nan_if_empty = |v: f64| if self.vol_n == 0 { f64::NAN } else { v };
        Row {
            model: format!("pvhpose-x{}.onnx", self.scale),
            scale: self.scale,
            data: split.split.name().to_string(),
            seed: split.seed,
            boxes: self.boxes,
            frames: self.frames,
            frames_found: self.raw.n,
            missed: self.missed,
            extra_people: self.extra,
            track_breaks: self.breaks,
            mpjpe_mm: self.raw.mm(self.raw.mpjpe),
            mpjpe_lstm_mm: lstm(self.lstm.mm(self.lstm.mpjpe)),
            mpjpe17_mm: self.raw.mm(self.raw.mpjpe17),
            mpjpe17_lstm_mm: lstm(self.lstm.mm(self.lstm.mpjpe17)),
            pa_mpjpe_mm: self.raw.mm(self.raw.pa),
            pa_mpjpe_lstm_mm: lstm(self.lstm.mm(self.lstm.pa)),
            pa_mpjpe17_mm: self.raw.mm(self.raw.pa17),
            pa_mpjpe17_lstm_mm: lstm(self.lstm.mm(self.lstm.pa17)),
            pck50: self.raw.pck(0),
            pck100: self.raw.pck(1),
            pck150: self.raw.pck(2),
            pck50_lstm: lstm(self.lstm.pck(0)),
            pck100_lstm: lstm(self.lstm.pck(1)),
            pck150_lstm: lstm(self.lstm.pck(2)),
            volume_mse_net_e3: nan_if_empty(mse_net * 1e3),
            volume_mse_tricubic_e3: nan_if_empty(mse_tri * 1e3),
            volume_mse_ratio: nan_if_empty(mse_tri / mse_net),
            volume_iou_net: nan_if_empty(self.iou_net / vn),
            volume_iou_tricubic: nan_if_empty(self.iou_tri / vn),
            volume_mse_native_e3: nan_if_empty(self.mse_native / vn * 1e3),
            volume_iou_native: nan_if_empty(self.iou_native / vn),
            native_mse_net_e3: nan_if_empty(self.native_mse_net / vn * 1e3),
            native_mse_tricubic_e3: nan_if_empty(self.native_mse_tri / vn * 1e3),
            native_mse_ratio: nan_if_empty(self.native_mse_tri / self.native_mse_net),
            native_iou_net: nan_if_empty(self.native_iou_net / vn),
            native_iou_tricubic: nan_if_empty(self.native_iou_tri / vn),
            lr_swapped_share: self.lr_swapped as f64 / self.raw.n.max(1) as f64,
            upright_share: self.upright as f64 / self.raw.n.max(1) as f64,
            mpjpe_best_labelling_mm: self.best_labelling / self.raw.n.max(1) as f64 * 1000.0,
            share_over_200mm: over(&self.per_frame, 200.0),
            share_over_200mm_lstm: lstm(over(&self.per_frame_lstm, 200.0)),
            per_action: self
                .actions
                .iter()
                .filter(|(_, a)| a.raw.n > 0)
                .map(|(k, a)| {
                    (
                        k.clone(),
                        ActionRow {
                            frames: a.raw.n,
                            mpjpe_mm: a.raw.mm(a.raw.mpjpe),
                            mpjpe_lstm_mm: lstm(a.lstm.mm(a.lstm.mpjpe)),
                            mpjpe17_mm: a.raw.mm(a.raw.mpjpe17),
                            mpjpe17_lstm_mm: lstm(a.lstm.mm(a.lstm.mpjpe17)),
                        },
                    )
                })
                .collect(),
            quality_rank_correlation: round2(metrics::spearman(&q, &e) * 100.0) / 100.0,
            frames_over_100mm: e.iter().filter(|v| **v > 100.0).count(),
            quality_low10_share_over_100mm: metrics::share_flagged(&q, &e, 100.0, 0.1),
            per_frame_quality: self.per_frame_quality,
            per_frame_mm: self.per_frame,
            per_frame_lstm_mm: with_lstm.then_some(self.per_frame_lstm),
            engine_seconds: self.secs,
            engine_ms_per_frame: self.secs * 1000.0 / self.frames.max(1) as f64,
        }
    }
}

/// What one frame gives the rows: the sample, its mattes, its action, where it is in
/// its sequence.
struct FrameCtx<'a> {
    sample: &'a Sample,
    views: &'a [MatteView<'a>],
    /// The SDK's front half on the native PVH's cameras.
    front: &'a pvhpose::front::FrontEnd,
    /// The native PVH's views: the native film's (or `views`), without the ones the
    /// engine leaves out this frame.
    screened: &'a [MatteView<'a>],
    action: &'a str,
    seq_pos: Option<usize>,
}

/// The posed body of a sample, made when first needed (for the truth volume).
struct Body<'a> {
    gen: &'a Generator,
    sample: &'a Sample,
    posed: Option<pvhpose_synth::subject::PosedSubject>,
}

impl Body<'_> {
    fn occupancy(&mut self, grid: &pvhpose::Grid, out: &mut [f32]) -> Result<()> {
        if self.posed.is_none() {
            let s = self
                .gen
                .subjects()
                .iter()
                .find(|s| s.id == self.sample.subject)
                .ok_or_else(|| {
                    format!(
                        "sample of subject {} not among the generator's subjects",
                        self.sample.subject
                    )
                })?;
            self.posed = Some(s.body.pose(&self.sample.joints_world));
        }
        if let Some(p) = &self.posed {
            p.occupancy(grid, out);
        }
        Ok(())
    }
}

fn process_frame(
    row: &mut RowState,
    ctx: &FrameCtx<'_>,
    body: &mut Body<'_>,
    with_lstm: bool,
) -> Result<()> {
    let s = ctx.sample;
    if ctx.seq_pos.is_none_or(|k| k == 0) {
        row.engine.reset();
    }
    row.frames += 1;
    let center = [nalgebra::Point3::new(s.center[0], s.center[1], s.center[2])];
    let frame = match row.boxes {
        Boxes::Truth => Frame::new(ctx.views).with_subjects(&center),
        Boxes::Locate => Frame::new(ctx.views),
    };
    let t0 = Instant::now();
    row.engine.process(&frame).map_err(|e| e.to_string())?;
    row.secs += t0.elapsed().as_secs_f64();
    let people = row.engine.people();
    let person = truth_person(&row.engine, row.boxes, s);
    let Some(person) = person else {
        row.missed += 1;
        row.extra += people.len();
        row.per_frame.push(None);
        row.per_frame_lstm.push(None);
        row.per_frame_quality.push(None);
        return Ok(());
    };
    row.extra += people.len().saturating_sub(1);
    if let Some(k) = ctx.seq_pos {
        if k > 0 && person.frames_tracked == 1 {
            row.breaks += 1;
        }
    }
    row.per_frame_quality
        .push(Some((person.quality as f64 * 1e4).round() / 1e4));
    // The raw pose is the network's in its track's labelling (as given to users with
    // smoothing off); with keep_facing off, the network's own.
    let raw = PoseFrame::of(&person.joints_tracked, &s.joints_world);
    row.raw.add(&raw);
    let swapped = metrics::mpjpe(
        &pvhpose::facing::swap_sides(&person.joints_tracked),
        &s.joints_world,
    );
    row.lr_swapped += usize::from(swapped < raw.mpjpe);
    row.best_labelling += swapped.min(raw.mpjpe);
    row.upright += usize::from(person.turned_upright);
    row.per_frame.push(Some(round2(raw.mpjpe * 1000.0)));
    let act = row.actions.entry(ctx.action.to_string()).or_default();
    act.raw.add(&raw);
    match (with_lstm, &person.joints_smoothed) {
        (true, Some(sm)) => {
            let f = PoseFrame::of(sm, &s.joints_world);
            row.lstm.add(&f);
            act.lstm.add(&f);
            row.per_frame_lstm.push(Some(round2(f.mpjpe * 1000.0)));
        }
        _ => row.per_frame_lstm.push(None),
    }

    // Volumes, on the engine's own box: the truth occupancy, the network's output and
    // the tricubic up-sampled input PVH the network read.
    let vg = person.volume_grid;
    let net = person.volume();
    row.truth.resize(vg.len(), 0.0);
    body.occupancy(&vg, &mut row.truth)?;
    let m = vg.res();
    row.tri.resize(vg.len(), 0.0);
    let input = person.input_view().map_err(|e| e.to_string())?;
    let mut out =
        ArrayViewMut3::from_shape((m, m, m), &mut row.tri[..]).map_err(|e| e.to_string())?;
    resample::upsample_into(
        &input,
        row.scale,
        OutputRange::Unclamped,
        &mut out,
        &mut row.scratch,
    )
    .map_err(|e| e.to_string())?;
    row.vol_n += 1;
    row.mse_net += metrics::mse(net, &row.truth);
    row.mse_tri += metrics::mse(&row.tri, &row.truth);
    row.iou_net += metrics::iou(net, &row.truth, IOU_THRESHOLD);
    row.iou_tri += metrics::iou(&row.tri, &row.truth, IOU_THRESHOLD);
    // The native PVH: the hull of the same mattes at the output resolution.
    row.native.resize(vg.len(), 0.0);
    ctx.front
        .build_input(&vg, ctx.screened, &mut row.native)
        .map_err(|e| e.to_string())?;
    row.mse_native += metrics::mse(&row.native, &row.truth);
    row.iou_native += metrics::iou(&row.native, &row.truth, IOU_THRESHOLD);
    row.native_mse_net += metrics::mse(net, &row.native);
    row.native_mse_tri += metrics::mse(&row.tri, &row.native);
    row.native_iou_net += metrics::iou(net, &row.native, IOU_THRESHOLD);
    row.native_iou_tri += metrics::iou(&row.tri, &row.native, IOU_THRESHOLD);
    Ok(())
}

/// Run the evaluation. `progress(done, total)` is called after every frame (frames over
/// all splits).
pub fn run(cfg: &EvalConfig, progress: &mut dyn FnMut(usize, usize)) -> Result<Report> {
    cfg.validate()?;
    let t_all = Instant::now();
    let faults = FaultProfile::by_name(&cfg.faults).ok_or_else(|| {
        format!(
            "unknown fault profile `{}`; expected none, realistic or harsh",
            cfg.faults
        )
    })?;
    let rig = rigs::preset(&cfg.rig).map_err(|e| e.to_string())?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cfg.threads)
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", cfg.threads))?;
    let total = cfg.frames * cfg.splits.len();
    let mut done = 0;
    let mut rows = Vec::new();
    let mut infos = Vec::new();
    let matte_scale = cfg
        .matte_scale
        .unwrap_or_else(|| rigs::default_matte_scale(&cfg.rig));
    let native_scale = cfg.native_scale.filter(|s| *s != matte_scale);
    for sr in &cfg.splits {
        let loaded = dataset::load_sources(&cfg.sources, sr.split).map_err(|e| e.to_string())?;
        let clips = loaded.clips;
        let config = SampleConfig {
            matte_scale,
            native_matte_scale: native_scale,
            // The truth volume is made here on each engine's own box; the generator's
            // (unused) is the cheapest. Truth resolutions do not change the samples.
            truth_res: vec![32],
            faults,
            sequence: sr.sequence.map(|len| SequenceConfig { len, fps: cfg.fps }),
            bodies: cfg.bodies,
            scene: cfg.staging.for_split(sr.split),
            ..Default::default()
        };
        let edge = config.edge;
        let combine = config.combine;
        let gen = Generator::new(&rig, clips, sr.split, sr.seed, config).map_err(|e| {
            format!(
                "{e} (mocap {}: does it hold {} clips?)",
                roots(&cfg.sources),
                sr.split.name()
            )
        })?;
        let with_lstm = sr.sequence.is_some();
        let actions: Vec<String> = gen
            .clips()
            .iter()
            .map(|c| format!("{}:{}", c.clip.dataset, c.clip.action))
            .collect();
        let mut states = Vec::new();
        for &scale in &cfg.scales {
            for &boxes in &cfg.boxes {
                let engine = Engine::new(
                    gen.rig(),
                    EngineOptions {
                        scale,
                        models: Models::Dir(cfg.models.clone()),
                        backend: BackendOptions {
                            kind: cfg.backend,
                            threads: cfg.threads,
                            ..Default::default()
                        },
                        smoothing: with_lstm,
                        keep_facing: cfg.keep_facing,
                        zoom: pvhpose::zoom::ZoomOptions {
                            enabled: cfg.zoom,
                            ..Default::default()
                        },
                        upright: pvhpose::upright::UprightOptions {
                            enabled: cfg.upright,
                            turns: cfg.upright_turns,
                            min_tilt_deg: cfg.upright_min_tilt_deg,
                        },
                        threads: cfg.threads,
                        locate: pvhpose::locate::LocateOptions {
                            box_edge: edge,
                            ..Default::default()
                        },
                        ..Default::default()
                    },
                )
                .map_err(|e| e.to_string())?;
                states.push(RowState {
                    scale,
                    boxes,
                    engine,
                    raw: Default::default(),
                    lstm: Default::default(),
                    actions: BTreeMap::new(),
                    per_frame: Vec::with_capacity(cfg.frames),
                    per_frame_lstm: Vec::with_capacity(cfg.frames),
                    per_frame_quality: Vec::with_capacity(cfg.frames),
                    frames: 0,
                    missed: 0,
                    extra: 0,
                    breaks: 0,
                    vol_n: 0,
                    mse_net: 0.0,
                    mse_tri: 0.0,
                    iou_net: 0.0,
                    iou_tri: 0.0,
                    mse_native: 0.0,
                    iou_native: 0.0,
                    native_mse_net: 0.0,
                    native_mse_tri: 0.0,
                    native_iou_net: 0.0,
                    native_iou_tri: 0.0,
                    lr_swapped: 0,
                    best_labelling: 0.0,
                    upright: 0,
                    secs: 0.0,
                    truth: Vec::new(),
                    tri: Vec::new(),
                    native: Vec::new(),
                    scratch: resample::Scratch::new(),
                });
            }
        }
        let mut front = pvhpose::front::FrontEnd::new(
            gen.rig(),
            pvhpose::front::FrontOptions {
                combine,
                threads: cfg.threads,
                ..Default::default()
            },
        )
        .map_err(|e| e.to_string())?;
        // The native PVH's builder, on its own film's cameras when it has one.
        let native_front = match gen.native_rig() {
            Some(r) => Some(
                pvhpose::front::FrontEnd::new(
                    r,
                    pvhpose::front::FrontOptions {
                        combine,
                        threads: cfg.threads,
                        ..Default::default()
                    },
                )
                .map_err(|e| e.to_string())?,
            ),
            None => None,
        };
        for w in &loaded.warnings {
            eprintln!("warning: {w}");
        }
        let mut not_located = 0;
        let mut render_secs = 0.0;
        let mut recorder = match &cfg.scene {
            Some(dir) => Some(SceneRecorder::new(dir, sr.split.name(), gen.rig())?),
            None => None,
        };
        const CHUNK: usize = 20;
        for start in (0..cfg.frames).step_by(CHUNK) {
            let end = (start + CHUNK).min(cfg.frames);
            let t0 = Instant::now();
            let samples = pool
                .install(|| dataset::make_range(&gen, start as u64..end as u64, true))
                .map_err(|e| e.to_string())?;
            render_secs += t0.elapsed().as_secs_f64();
            for (i, s) in (start..end).zip(&samples) {
                not_located += usize::from(!s.located);
                let mattes = s.mattes.as_deref().unwrap_or(&[]);
                let views = views_of(gen.rig(), mattes, &s.absent).map_err(|e| e.to_string())?;
                let action = actions
                    .get(s.clip as usize)
                    .map(String::as_str)
                    .unwrap_or("?");
                let screened = front.screen(&views).into_owned();
                let native_views = match (gen.native_rig(), &s.native_mattes) {
                    (Some(r), Some(m)) => {
                        Some(views_of(r, m, &s.left_out).map_err(|e| e.to_string())?)
                    }
                    _ => None,
                };
                let (native_front, native_views) = match (&native_front, &native_views) {
                    (Some(f), Some(v)) => (f, &v[..]),
                    _ => (&front, &screened[..]),
                };
                let ctx = FrameCtx {
                    sample: s,
                    views: &views,
                    front: native_front,
                    screened: native_views,
                    action,
                    seq_pos: sr.sequence.map(|l| i % l),
                };
                let mut body = Body {
                    gen: &gen,
                    sample: s,
                    posed: None,
                };
                for st in states.iter_mut() {
                    process_frame(st, &ctx, &mut body, with_lstm)?;
                }
                if let (Some(rec), Some(st)) = (recorder.as_mut(), states.first()) {
                    let run_start = ctx.seq_pos.is_none_or(|k| k == 0) && i % CHUNK == 0;
                    rec.frame(i as u64, s, st, gen.rig(), run_start)?;
                }
                done += 1;
                progress(done, total);
            }
        }
        if let Some(rec) = recorder {
            rec.finish(
                format!(
                    "pvhpose eval: {} ({} rig, x{}, {} boxes)",
                    sr.split.name(),
                    cfg.rig,
                    states_scale(&cfg.scales),
                    cfg.boxes.first().map(|b| b.name()).unwrap_or("locate")
                ),
                cfg.fps,
                gen.rig(),
            )?;
        }
        infos.push(SplitInfo {
            split: sr.split.name().to_string(),
            seed: sr.seed,
            sequence: sr.sequence,
            frames: cfg.frames,
            not_located_by_generator: not_located,
            render_seconds: render_secs,
        });
        rows.extend(states.into_iter().map(|st| st.finish(sr, with_lstm)));
    }
    Ok(Report {
        tool: format!("pvhpose eval {}", env!("CARGO_PKG_VERSION")),
        rig: cfg.rig.clone(),
        mocap: roots(&cfg.sources),
        models: cfg.models.display().to_string(),
        backend: cfg.backend.to_string(),
        faults: cfg.faults.clone(),
        native_matte_scale: native_scale.unwrap_or(matte_scale),
        keep_facing: cfg.keep_facing,
        zoom: cfg.zoom,
        upright: cfg.upright,
        upright_turns: cfg.upright_turns,
        upright_min_tilt_deg: cfg.upright_min_tilt_deg,
        frames: cfg.frames,
        splits: infos,
        rows,
        seconds: t_all.elapsed().as_secs_f64(),
    })
}

/// The motion folders, for messages and the report.
fn roots(s: &Sources) -> String {
    s.roots
        .iter()
        .map(|r| r.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn states_scale(scales: &[usize]) -> usize {
    scales.first().copied().unwrap_or(1)
}

/// The scene of one split for `pvhpose view`: the first engine's people each frame.
struct SceneRecorder {
    dir: PathBuf,
    lines: String,
    matte_frames: Vec<u64>,
}

const EVAL_MATTES: &str = "mattes/{camera}/{frame:06}.png";

impl SceneRecorder {
    fn new(dir: &std::path::Path, split: &str, rig: &pvhpose::Rig) -> Result<SceneRecorder> {
        let dir = dir.join(split);
        let mk = |d: &std::path::Path| pvhpose::files::create_dir(d).map_err(|e| e.to_string());
        mk(&dir)?;
        mk(&dir.join("mattes"))?;
        for c in rig.cameras() {
            mk(&dir.join("mattes").join(c.name()))?;
        }
        Ok(SceneRecorder {
            dir,
            lines: String::new(),
            matte_frames: Vec::new(),
        })
    }

    fn frame(
        &mut self,
        f: u64,
        s: &Sample,
        st: &RowState,
        rig: &pvhpose::Rig,
        with_mattes: bool,
    ) -> Result<()> {
        let people = st.engine.people();
        let matched = truth_person(&st.engine, st.boxes, s);
        let line = scene::frame_json(
            f,
            &[],
            people,
            Some(st.engine.timings().total),
            Some(scene::Truth {
                joints: &s.joints_world,
                error_mm: matched.map(|p| scene::joint_errors_mm(&p.joints, &s.joints_world)),
            }),
        );
        self.lines += &(line.to_string() + "\n");
        if with_mattes {
            self.matte_frames.push(f);
            for (c, m) in rig.cameras().iter().zip(s.mattes.as_deref().unwrap_or(&[])) {
                let name = scene::pattern_name(EVAL_MATTES, c.name(), f);
                scene::save_matte_png(&self.dir.join(name), m, c.width(), c.height())?;
            }
        }
        Ok(())
    }

    fn finish(self, title: String, fps: f64, rig: &pvhpose::Rig) -> Result<()> {
        pvhpose::files::write(self.dir.join(scene::FRAMES_FILE), self.lines.as_bytes())
            .map_err(|e| e.to_string())?;
        let mut view = scene::Scene::new(title, "eval", fps, rig);
        view.images = Some(scene::Images {
            root: PathBuf::new(),
            pattern: EVAL_MATTES.into(),
            kind: "matte".into(),
            frames: Some(self.matte_frames),
        });
        view.save(&self.dir)
    }
}

fn fmt1(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.1}"),
        _ => "-".into(),
    }
}

fn fmt3(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.3}")
    } else {
        "-".into()
    }
}

/// A ratio as `1.23x`, `-` when there is none.
fn ratio(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2}x")
    } else {
        "-".into()
    }
}

fn pct(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{:.1}", x * 100.0),
        _ => "-".into(),
    }
}

/// The report as Markdown: a summary table (one row per model, split and box source),
/// then per split the paper's layout (rows = model, with and without the LSTM; columns =
/// actions and the mean), over the 26 joints and over the Human3.6M 17.
pub fn markdown(r: &Report) -> String {
    let mut o = String::new();
    let splits: Vec<String> = r
        .splits
        .iter()
        .map(|s| {
            format!(
                "{} (seed {}, {})",
                s.split,
                s.seed,
                match s.sequence {
                    Some(l) => format!("runs of {l} frames"),
                    None => "independent frames".into(),
                }
            )
        })
        .collect();
    o += &format!(
        "{} on {}: {} frames of {}; faults {}; models {} ({} backend); motion {}; {}; {}; {}.\n\n",
        r.tool,
        r.rig,
        r.frames,
        splits.join(", "),
        r.faults,
        r.models,
        r.backend,
        r.mocap,
        if r.keep_facing {
            "tracks keep their left and right (raw = the network's pose in the track's labelling)"
        } else {
            "left and right as the network reads each frame"
        },
        if r.zoom {
            "small people's boxes shrink to their size"
        } else {
            "every box at the model's edge"
        },
        if r.upright {
            format!(
                "people tilted over {} degrees read again upright ({} turn{})",
                r.upright_min_tilt_deg,
                r.upright_turns,
                if r.upright_turns == 1 { "" } else { "s" }
            )
        } else {
            "every person read once".into()
        }
    );
    o += "MPJPE: mean per-joint position error, mm (26 joints; H36M-17: the Human3.6M 17-joint \
          subset). PA: after per-frame similarity (Umeyama) alignment. PCK: % of the 26 joints \
          within 50 / 100 / 150 mm. Volume MSE x 1e-3 against the truth on the engine's box at \
          the output resolution; tricubic: the input PVH up-sampled (x1: the PVH itself); \
          ratio = tricubic / network; IoU at occupancy 0.5. `found`: frames where the person \
          was found (the rest are left out of the means).\n\n";
    o += "| model | split | boxes | frames | found | MPJPE | + LSTM | H36M-17 | + LSTM | PA | + LSTM | PA H36M-17 | + LSTM | PCK 50/100/150 % | + LSTM | vol MSE net | tricubic | ratio | IoU net | tricubic |\n";
    o += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for x in &r.rows {
        let pck = format!(
            "{} / {} / {}",
            pct(Some(x.pck50)),
            pct(Some(x.pck100)),
            pct(Some(x.pck150))
        );
        let pck_l = if x.pck50_lstm.is_some() {
            format!(
                "{} / {} / {}",
                pct(x.pck50_lstm),
                pct(x.pck100_lstm),
                pct(x.pck150_lstm)
            )
        } else {
            "-".into()
        };
        o += &format!(
            "| x{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            x.scale,
            x.data,
            x.boxes.name(),
            x.frames,
            x.frames_found,
            fmt1(Some(x.mpjpe_mm)),
            fmt1(x.mpjpe_lstm_mm),
            fmt1(Some(x.mpjpe17_mm)),
            fmt1(x.mpjpe17_lstm_mm),
            fmt1(Some(x.pa_mpjpe_mm)),
            fmt1(x.pa_mpjpe_lstm_mm),
            fmt1(Some(x.pa_mpjpe17_mm)),
            fmt1(x.pa_mpjpe17_lstm_mm),
            pck,
            pck_l,
            fmt3(x.volume_mse_net_e3),
            fmt3(x.volume_mse_tricubic_e3),
            ratio(x.volume_mse_ratio),
            fmt3(x.volume_iou_net),
            fmt3(x.volume_iou_tricubic),
        );
    }
    let film = if r.native_matte_scale == 1.0 {
        "filmed at the cameras' full resolution".to_string()
    } else {
        format!(
            "filmed at {} of the cameras' resolution",
            r.native_matte_scale
        )
    };
    o += &format!(
        "\nVolumes against the body and against the native PVH (the hull of the same views, \
         {film} with the same faults, built at the output resolution on the same box: the \
         paper's Table 4 reference), MSE x 1e-3 and IoU; and left/right: the share of found \
         frames closer to the truth with the left and right labels swapped, the MPJPE if every \
         frame took the better labelling, the share of frames above 200 mm (raw, + \
         LSTM), and the share read a second time turned upright:\n\n"
    );
    o += "| model | split | boxes | \
          native vs body MSE | IoU | net vs native MSE | tricubic vs native | ratio | IoU net | \
          tricubic | L/R swapped | best-labelling MPJPE | > 200 mm | + LSTM | upright |\n\
          |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for x in &r.rows {
        o += &format!(
            "| x{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            x.scale,
            x.data,
            x.boxes.name(),
            fmt3(x.volume_mse_native_e3),
            fmt3(x.volume_iou_native),
            fmt3(x.native_mse_net_e3),
            fmt3(x.native_mse_tricubic_e3),
            ratio(x.native_mse_ratio),
            fmt3(x.native_iou_net),
            fmt3(x.native_iou_tricubic),
            pct(Some(x.lr_swapped_share)),
            fmt1(Some(x.mpjpe_best_labelling_mm)),
            pct(Some(x.share_over_200mm)),
            pct(x.share_over_200mm_lstm),
            pct(Some(x.upright_share)),
        );
    }
    for s in &r.splits {
        let rows: Vec<&Row> = r.rows.iter().filter(|x| x.data == s.split).collect();
        let mut actions: Vec<&String> = rows.iter().flat_map(|x| x.per_action.keys()).collect();
        actions.sort();
        actions.dedup();
        for (title, h17) in [("26 joints", false), ("Human3.6M 17 joints", true)] {
            o += &format!("\nMPJPE mm per action, {}, {title}:\n\n", s.split);
            o += "| model | ";
            for a in &actions {
                let frames = rows
                    .first()
                    .and_then(|x| x.per_action.get(*a))
                    .map(|v| v.frames)
                    .unwrap_or(0);
                o += &format!("{a} ({frames}) | ");
            }
            o += "mean |\n|---|";
            o += &"---|".repeat(actions.len() + 1);
            o += "\n";
            for x in &rows {
                let label = format!("x{} ({})", x.scale, x.boxes.name());
                let line = |name: String, lstm: bool| {
                    let mut l = format!("| {name} | ");
                    for a in &actions {
                        let v = x.per_action.get(*a).and_then(|v| match (h17, lstm) {
                            (false, false) => Some(v.mpjpe_mm),
                            (false, true) => v.mpjpe_lstm_mm,
                            (true, false) => Some(v.mpjpe17_mm),
                            (true, true) => v.mpjpe17_lstm_mm,
                        });
                        l += &format!("{} | ", fmt1(v));
                    }
                    let mean = match (h17, lstm) {
                        (false, false) => Some(x.mpjpe_mm),
                        (false, true) => x.mpjpe_lstm_mm,
                        (true, false) => Some(x.mpjpe17_mm),
                        (true, true) => x.mpjpe17_lstm_mm,
                    };
                    l += &format!("{} |\n", fmt1(mean));
                    l
                };
                o += &line(label.clone(), false);
                if x.mpjpe_lstm_mm.is_some() {
                    o += &line(format!("{label} + LSTM"), true);
                }
            }
        }
    }
    o += "\nQuality figure (`Person::quality`, the limbs' silhouette support, from the data \
          alone) against the error of the same estimate: rank correlation (negative: lower \
          figure, larger error), and the share of the frames above 100 mm that fall among the \
          lowest-scored 10 %:\n\n| model | split | boxes | rank correlation | frames > 100 mm | \
          of those in the lowest 10 % |\n|---|---|---|---|---|---|\n";
    for x in &r.rows {
        o += &format!(
            "| x{} | {} | {} | {:.2} | {} | {} |\n",
            x.scale,
            x.data,
            x.boxes.name(),
            x.quality_rank_correlation,
            x.frames_over_100mm,
            pct(x.quality_low10_share_over_100mm)
        );
    }
    o += "\nTimes: ";
    let t: Vec<String> = r
        .rows
        .iter()
        .map(|x| {
            format!(
                "x{} {} {}: {:.1} ms/frame in the engine",
                x.scale,
                x.boxes.name(),
                x.data,
                x.engine_ms_per_frame
            )
        })
        .chain(
            r.splits
                .iter()
                .map(|s| format!("{} rendering {:.0} s", s.split, s.render_seconds)),
        )
        .collect();
    o += &t.join("; ");
    o += &format!("; total {:.0} s.\n", r.seconds);
    o
}
