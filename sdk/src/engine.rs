//! The streaming pipeline an integrator calls every frame: mattes (or images and clean
//! plates) in; for each person a stable track id, the 26 joints in world metres (raw and
//! LSTM-smoothed) and the up-scaled volume with its grid-to-world transform out.
//!
//! ```text
//! mattes ─> locate (or the caller's boxes) ─> per person: PVH 32^3 ─> autoencoder
//!        ─> pose (box frame -> world) + volume (32n)^3 ─> track ─> LSTM over 5 poses
//! ```
//!
//! The first two steps are the [`FrontEnd`]'s (as the data engine made the training
//! inputs); each person's input PVH stays readable through [`Person::input`].
//!
//! Everything a frame needs is allocated in [`Engine::new`]; in the steady state a frame
//! allocates nothing on the heap on the matte path with the default native backend
//! (`tests/engine_alloc.rs` counts every thread's allocations over 130 frames at each
//! scale: none). tract allocates its intermediate tensors per run, and onnxruntime a few
//! small Rust-side buffers (see [`crate::backend`]). People are processed one after the
//! other at batch 1.
//!
//! # Threads
//!
//! `Engine` is [`Send`]: move it to the thread that runs the camera loop. It is not
//! `Sync` and [`Engine::process`] takes `&mut self`: one frame at a time per engine. For
//! several rigs or streams, make one engine each (they share nothing but, for tract, the
//! process-wide matrix-multiply thread pool). The PVH and the subject search run on the
//! engine's own team of [`EngineOptions::threads`] threads (started in `new`, asleep
//! between frames); the network's threads are the backend's (the native backend's team
//! is its own too).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use crate::backend::{self, BackendOptions, Network};
use crate::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
use crate::error::{Error, Result};
use crate::front::{FrontEnd, FrontOptions};
use crate::grid::Grid;
use crate::locate::LocateOptions;
use crate::matte::MatteView;
use crate::model::ModelInfo;
use crate::pvh::Combine;
use crate::rig::Rig;
use crate::skeleton::{Pose, NUM_JOINTS};
use crate::track::{Tracker, HISTORY};
use crate::upright::UprightOptions;
use crate::workers::Workers;
use crate::zoom::{HullSize, ZoomOptions};

/// Voxels a side of the networks' input.
pub const INPUT_RES: usize = 32;

/// Where the engine's networks come from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Models {
    /// The models compiled into the library (Cargo feature `bundled-models`, on by
    /// default): no files to manage.
    #[default]
    Bundled,
    /// A folder holding `pvhpose-x{1,2,4}.onnx` and `pvhpose-lstm.onnx`, as `onnx/`; a
    /// scale's own LSTM, `pvhpose-lstm-x{scale}.onnx`, is used instead when present
    /// ([`Models::lstm_in`]).
    Dir(PathBuf),
    /// Explicit files (the LSTM may be absent when smoothing is off).
    Files {
        /// The autoencoder for the configured scale.
        autoencoder: PathBuf,
        /// The temporal LSTM.
        lstm: Option<PathBuf>,
    },
}

impl Models {
    /// The LSTM file of a models folder for `scale`: the scale's own
    /// (`pvhpose-lstm-x{scale}.onnx`, trained on that network's poses) when the folder has
    /// it, else the shared `pvhpose-lstm.onnx`. An LSTM learns the errors of the network it
    /// was trained behind, and smooths another network's poses worse (`onnx/README.md`).
    pub fn lstm_in(dir: &Path, scale: u32) -> PathBuf {
        let own = dir.join(format!("pvhpose-lstm-x{scale}.onnx"));
        if own.is_file() {
            own
        } else {
            dir.join("pvhpose-lstm.onnx")
        }
    }
}

/// How the engine is set up. `Default` gives x2, the native backend, the bundled models,
/// smoothing on, two threads.
#[derive(Clone, Debug, PartialEq)]
pub struct EngineOptions {
    /// Up-scaling of the output volume: 1, 2 or 4 (32^3, 64^3 or 128^3).
    pub scale: usize,
    /// Where the networks come from.
    pub models: Models,
    /// Which backend runs them, with how many threads.
    pub backend: BackendOptions,
    /// Temporal smoothing by the LSTM (per track).
    pub smoothing: bool,
    /// Keep each track's left and right ([`crate::facing`]): a pose the network reads as
    /// the person's mirror image is given the track's labelling back, before the LSTM.
    /// Off by default: with the round-4 models it mends nothing on the held-out splits
    /// (their swapped frames come in whole runs) and costs 0.3-0.8 mm (`onnx/README.md`).
    pub keep_facing: bool,
    /// Threads for the PVH and the subject search (the engine's own team, the calling
    /// thread included).
    pub threads: usize,
    /// How views are combined in the PVH. Robust with one tolerated view by default, as
    /// the models were trained: one camera with a hole cannot cut a limb off.
    pub combine: Combine,
    /// Subject search (used when the frame brings no boxes). Its box edge must be the
    /// models' (`pvhpose.edge_m`), which the engine checks.
    pub locate: LocateOptions,
    /// Most people processed per frame (largest first); each costs one network run.
    pub max_people: usize,
    /// Search the whole capture volume every this many frames (1: every frame); in
    /// between, the last frame's people are found again near where they were
    /// ([`crate::locate::Locator::find_near`]), and a frame where one of them is not
    /// searches the whole volume at once. Someone who walks in is found within this many
    /// frames. Used when the frame brings no boxes.
    pub full_search_every: usize,
    /// A person is the same track when their box centre moved less than this, metres,
    /// since the last frame.
    pub track_radius: f64,
    /// Background subtraction for [`Engine::process_images`].
    pub background: BackgroundOptions,
    /// A small person's box shrinks to their size ([`crate::zoom`]); on by default.
    pub zoom: ZoomOptions,
    /// A person whose trunk tilts far from upright is read a second time on a box
    /// turned upright along it, and the LSTM reads their track on that turn too
    /// ([`crate::upright`]); on by default.
    pub upright: UprightOptions,
}

impl Default for EngineOptions {
    fn default() -> Self {
        let front = FrontOptions::default();
        EngineOptions {
            scale: 2,
            models: Models::Bundled,
            backend: BackendOptions::default(),
            smoothing: true,
            keep_facing: false,
            threads: front.threads,
            combine: front.combine,
            locate: front.locate,
            max_people: 4,
            full_search_every: 10,
            track_radius: 0.5,
            background: BackgroundOptions::default(),
            zoom: ZoomOptions::default(),
            upright: UprightOptions::default(),
        }
    }
}

impl EngineOptions {
    /// The front half's settings: the PVH, the subject search and the networks' 32^3 box.
    pub fn front(&self) -> FrontOptions {
        let mut locate = self.locate;
        // Refine enough pieces for every person the engine may return, two each.
        locate.max_refined = locate.max_refined.max(2 * self.max_people);
        FrontOptions {
            combine: self.combine,
            locate,
            input_res: INPUT_RES,
            threads: self.threads,
        }
    }
}

/// One frame: a matte per rig camera, in rig order, and optionally the people's box
/// centres from the integrator's own tracker (world metres); without them the engine
/// finds the people itself.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// Foreground probability per camera.
    pub mattes: &'a [MatteView<'a>],
    /// Box centres, world metres (each inside the rig's capture volume).
    pub subjects: Option<&'a [Point3<f64>]>,
}

impl<'a> Frame<'a> {
    /// A frame of mattes; the engine finds the people.
    pub fn new(mattes: &'a [MatteView<'a>]) -> Frame<'a> {
        Frame {
            mattes,
            subjects: None,
        }
    }

    /// The same frame with the people's box centres given.
    pub fn with_subjects(self, subjects: &'a [Point3<f64>]) -> Frame<'a> {
        Frame {
            subjects: Some(subjects),
            ..self
        }
    }
}

/// One person's result. Owned by the engine and overwritten by the next frame.
#[derive(Clone, Debug)]
pub struct Person {
    /// Stable across frames while the person stays in view (see [`crate::track`]).
    pub track_id: u64,
    /// Frames this track has been seen in, this one included.
    pub frames_tracked: u64,
    /// The engine's estimate: the smoothed pose when smoothing is on, else
    /// [`Person::joints_tracked`].
    pub joints: Pose,
    /// The autoencoder's pose, world metres.
    pub joints_raw: Pose,
    /// The autoencoder's pose in its track's left/right labelling (with
    /// [`EngineOptions::keep_facing`]; else [`Person::joints_raw`]).
    pub joints_tracked: Pose,
    /// Whether [`Person::joints_tracked`] is [`Person::joints_raw`] with left and right
    /// exchanged.
    pub sides_swapped: bool,
    /// The LSTM's pose, world metres (None with smoothing off).
    pub joints_smoothed: Option<Pose>,
    /// How far the views back [`Person::joints`], in [0, 1]: the silhouette support of
    /// the limbs ([`crate::quality`]), from the data alone.
    pub quality: f32,
    /// The same per joint (of the bones meeting there).
    pub joint_quality: [f32; NUM_JOINTS],
    /// The network's input box: 32^3 over [`EngineOptions::locate`]'s box edge, or a
    /// smaller one for a small person ([`EngineOptions::zoom`]).
    pub grid: Grid,
    /// The volume's grid: the same box at (32 x scale)^3.
    pub volume_grid: Grid,
    /// Whether [`Person::joints_raw`] is the second reading, on [`Person::grid`] turned
    /// upright along the first reading's trunk ([`EngineOptions::upright`]).
    pub turned_upright: bool,
    input: Vec<f32>,
    volume: Vec<f32>,
}

impl Person {
    /// The input PVH the network read, occupancy in `[0, 1]` on [`Person::grid`],
    /// `[k][j][i]` (z slowest): built by the engine's [`FrontEnd`], so nobody need build
    /// it again (for a picture, a baseline or a check).
    pub fn input(&self) -> &[f32] {
        &self.input[..self.input.len().min(INPUT_RES.pow(3))]
    }

    /// The input PVH as a 3-D view `[k][j][i]`.
    pub fn input_view(&self) -> Result<ndarray::ArrayView3<'_, f32>> {
        let n = self.grid.res();
        ndarray::ArrayView3::from_shape((n, n, n), self.input()).map_err(|e| {
            Error::InvalidGrid(format!(
                "input of {} values for {n}^3: {e}",
                self.input().len()
            ))
        })
    }

    /// Occupancy in `[0, 1]` on [`Person::volume_grid`], `[k][j][i]` (z slowest).
    pub fn volume(&self) -> &[f32] {
        &self.volume
    }

    /// The volume as a closed triangle mesh in world metres: marching cubes at occupancy
    /// `iso` (0.5 separates inside from outside for the network's sigmoid output).
    pub fn mesh(&self, iso: f32) -> Result<crate::mesh::Mesh> {
        crate::mesh::marching_cubes(
            &self.volume,
            self.volume_grid.res(),
            &self.volume_grid.index_to_world_matrix(),
            iso,
        )
    }

    /// The input PVH as a mesh, as [`Person::mesh`]: what the hull alone gives, beside
    /// the network's volume (the viewer shows both).
    pub fn input_mesh(&self, iso: f32) -> Result<crate::mesh::Mesh> {
        crate::mesh::marching_cubes(
            self.input(),
            self.grid.res(),
            &self.grid.index_to_world_matrix(),
            iso,
        )
    }

    /// The volume as a 3-D view `[k][j][i]`.
    pub fn volume_view(&self) -> Result<ndarray::ArrayView3<'_, f32>> {
        let n = self.volume_grid.res();
        ndarray::ArrayView3::from_shape((n, n, n), &self.volume).map_err(|e| {
            Error::InvalidGrid(format!(
                "volume of {} values for {n}^3: {e}",
                self.volume.len()
            ))
        })
    }
}

/// The per-frame pipeline. See the module docs.
pub struct Engine {
    rig: Rig,
    opts: EngineOptions,
    /// Keeps the PVH's thread team alive (the builders hold it too).
    _team: Arc<Workers>,
    front: FrontEnd,
    net: Box<dyn Network>,
    lstm: Option<Box<dyn Network>>,
    info: ModelInfo,
    pose_scale: f64,
    centers: Vec<Point3<f64>>,
    pose_out: Vec<f32>,
    lstm_in: Vec<f32>,
    lstm_out: Vec<f32>,
    people: Vec<Person>,
    count: usize,
    /// The people the last frame's search found (for the next one's search near them).
    previous: Vec<crate::locate::Subject>,
    /// Frames since the last search of the whole volume.
    since_full: usize,
    tracker: Tracker,
    clock: StageClock,
    subtractor: BackgroundSubtractor,
    bg_mattes: Vec<Vec<f32>>,
    /// The second reading's input and volume ([`crate::upright`]); its volume is dropped.
    turned_input: Vec<f32>,
    turned_volume: Vec<f32>,
}

impl Engine {
    /// Load and check the models for `rig` and prepare every buffer a frame needs.
    pub fn new(rig: &Rig, options: EngineOptions) -> Result<Engine> {
        let o = &options;
        if ![1, 2, 4].contains(&o.scale) {
            return Err(Error::arg(
                "scale",
                format!("{}; expected 1, 2 or 4", o.scale),
            ));
        }
        if o.full_search_every == 0 {
            return Err(Error::arg(
                "full_search_every",
                "0; expected 1 (search the whole volume every frame) or more",
            ));
        }
        if o.max_people == 0 || o.max_people > 64 {
            return Err(Error::arg(
                "max_people",
                format!("{}; expected 1..=64", o.max_people),
            ));
        }
        if !(o.track_radius.is_finite() && o.track_radius > 0.0) {
            return Err(Error::arg(
                "track_radius",
                format!("{}; expected metres > 0", o.track_radius),
            ));
        }
        if o.threads == 0 || o.threads > 256 {
            return Err(Error::arg(
                "threads",
                format!("{}; expected 1..=256", o.threads),
            ));
        }
        o.zoom.check()?;
        o.upright.check()?;
        let (net, lstm) = load_models(o)?;
        let info = net.info().clone();
        info.expect_autoencoder(o.scale as u32, INPUT_RES, o.locate.box_edge as f32)?;
        if let Some(l) = &lstm {
            l.info().expect_lstm(HISTORY)?;
            let (a, b) = (l.info().pose_scale_m(), info.pose_scale_m());
            if (a - b).abs() > 1e-6 {
                return Err(Error::ModelMismatch {
                    origin: l.info().origin().to_string(),
                    problem: format!(
                        "pose scale {a} m; expected the autoencoder's {b} m (a pair trained together)"
                    ),
                });
            }
        }
        let team = Arc::new(
            Workers::new(o.threads)
                .map_err(|e| Error::arg("threads", format!("cannot start the threads: {e}")))?,
        );
        let front = FrontEnd::on_team(rig, o.front(), Arc::clone(&team))?;
        let out_res = INPUT_RES * o.scale;
        // Person slots are allocated here, once, so that a frame allocates nothing. A slot
        // is only visible through `people()[..count]` after `run_person` has written its
        // grid, input, pose and volume; until then it holds the rig's centre box and zeros.
        let unused = front.grid(rig.look_at_point())?;
        let people = (0..o.max_people)
            .map(|_| {
                Ok(Person {
                    track_id: 0,
                    frames_tracked: 0,
                    joints: [[0.0; 3]; NUM_JOINTS],
                    joints_raw: [[0.0; 3]; NUM_JOINTS],
                    joints_tracked: [[0.0; 3]; NUM_JOINTS],
                    sides_swapped: false,
                    joints_smoothed: None,
                    quality: 0.0,
                    joint_quality: [0.0; NUM_JOINTS],
                    grid: unused,
                    volume_grid: unused.with_res(out_res)?,
                    turned_upright: false,
                    // the PVH, then the size cue's channel when the model reads one
                    input: vec![0.0; info.input().len()],
                    volume: vec![0.0; out_res.pow(3)],
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let info_input_len = info.input().len();
        let bg_mattes = rig
            .cameras()
            .iter()
            .map(|c| vec![0.0; c.width() as usize * c.height() as usize])
            .collect();
        Ok(Engine {
            rig: rig.clone(),
            pose_scale: info.pose_scale_m() as f64,
            info,
            _team: team,
            front,
            net,
            lstm,
            centers: Vec::with_capacity(o.max_people),
            pose_out: vec![0.0; NUM_JOINTS * 3],
            lstm_in: vec![0.0; HISTORY * NUM_JOINTS * 3],
            lstm_out: vec![0.0; NUM_JOINTS * 3],
            people,
            count: 0,
            previous: Vec::with_capacity(64),
            since_full: 0,
            tracker: Tracker::new(o.max_people, o.track_radius),
            clock: StageClock::new(),
            subtractor: BackgroundSubtractor::new(o.background.clone())?,
            bg_mattes,
            turned_input: vec![0.0; info_input_len],
            turned_volume: vec![0.0; out_res.pow(3)],
            opts: options,
        })
    }

    /// The rig.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// The options in use.
    pub fn options(&self) -> &EngineOptions {
        &self.opts
    }

    /// Which cameras the last frame dropped as failed (lit all over, or dark while the
    /// others see someone; [`crate::front::ViewScreen::screen`]), in rig order.
    pub fn failed_views(&self) -> &[bool] {
        self.front.failed_views()
    }

    /// What the autoencoder says about itself.
    pub fn model_info(&self) -> &ModelInfo {
        &self.info
    }

    /// The results of the last successful frame.
    pub fn people(&self) -> &[Person] {
        &self.people[..self.count]
    }

    /// The person of the last successful frame at `point` (world metres; a track's or a
    /// box's centre, say): the one whose box centre is nearest, if within
    /// [`crate::front::MATCH_RADIUS_EDGES`] box edges ([`FrontEnd::matching`]).
    pub fn person_at(&self, point: &Point3<f64>) -> Option<&Person> {
        let people = self.people();
        self.front
            .matching(people.iter().map(|p| p.grid.center()), point)
            .map(|i| &people[i])
    }

    /// Where the time of the last successful [`Engine::process`] went (see [`Timings`]).
    pub fn timings(&self) -> Timings {
        self.clock.last
    }

    /// End every track (e.g. after a cut in the video): the next frame starts afresh.
    pub fn reset(&mut self) {
        self.tracker.clear();
        self.count = 0;
        self.previous.clear();
    }

    /// Process one frame. Returns the people found (largest first, at most
    /// [`EngineOptions::max_people`]); an empty slice when nobody is there.
    ///
    /// Bad input (wrong number of mattes, a matte that does not fit its camera, NaN, a
    /// box centre outside the capture volume, more box centres than
    /// [`EngineOptions::max_people`]) is an error; the engine's tracks are then
    /// left as they were and the next frame may proceed.
    ///
    /// Cameras may be absent ([`MatteView::absent`]): the frame is then processed as the
    /// rig without them would process it (same capture volume). With every camera absent
    /// the frame has nobody in it and the tracks are left as they were.
    pub fn process(&mut self, frame: &Frame<'_>) -> Result<&[Person]> {
        self.clock.begin();
        self.count = 0;
        self.front.check_mattes(frame.mattes)?;
        // A view that failed this frame (lit all over, or dark while the others see
        // someone) abstains, as an absent one does.
        let screened = self.front.screen(frame.mattes);
        let mattes: &[MatteView<'_>] = &screened;
        self.clock.lap(Stage::Pvh);
        if mattes.iter().all(|m| m.is_absent()) {
            // No evidence at all: nobody, and the tracks wait for the next frame.
            self.clock.finish(Stage::Lstm);
            return Ok(&self.people[..0]);
        }
        self.centers.clear();
        let max = self.opts.max_people;
        match frame.subjects {
            Some(list) => {
                if list.len() > max {
                    return Err(Error::arg(
                        "subjects",
                        format!(
                            "{} box centres; expected at most max_people ({max}), one per \
                             person to process",
                            list.len()
                        ),
                    ));
                }
                self.front.check_centers("subjects", list)?;
                self.centers.extend(list.iter());
                self.previous.clear();
            }
            None => {
                let every = self.opts.full_search_every;
                let near = every > 1
                    && !self.previous.is_empty()
                    && self.since_full + 1 < every
                    && self.opts.locate.refine_res > 0;
                let mut found_all = false;
                if near {
                    let (all, found) = self.front.find_near(mattes, &self.previous)?;
                    found_all = all;
                    if all {
                        self.previous.clear();
                        self.previous.extend_from_slice(found);
                    }
                }
                if found_all {
                    self.since_full += 1;
                } else {
                    let found = self.front.find(mattes)?;
                    self.previous.clear();
                    self.previous.extend_from_slice(found);
                    self.since_full = 0;
                }
                self.centers
                    .extend(self.previous.iter().take(max).map(|s| s.center));
            }
        }
        self.clock.lap(Stage::Locate);
        for p in 0..self.centers.len() {
            self.run_person(p, mattes)?;
        }
        // Only now, with every person computed, do the tracks move on.
        let n = self.centers.len();
        self.tracker.update(
            self.centers
                .iter()
                .zip(&self.people[..n])
                .map(|(c, p)| (*c, &p.joints_raw)),
        );
        for p in 0..n {
            self.smooth(p)?;
            let person = &mut self.people[p];
            (person.quality, person.joint_quality) = crate::quality::silhouette_support(
                self.front.pvh().cameras(),
                mattes,
                &person.joints,
            );
        }
        self.clock.finish(Stage::Lstm);
        self.count = n;
        Ok(&self.people[..n])
    }

    /// [`Engine::process`] on colour images: each is background-subtracted against its
    /// camera's clean plate (both in rig order) into the engine's own matte buffers. A
    /// camera whose image is `None` is absent this frame.
    pub fn process_images(
        &mut self,
        images: &[Option<RgbImage<'_>>],
        plates: &[CleanPlate],
        subjects: Option<&[Point3<f64>]>,
    ) -> Result<&[Person]> {
        let n = self.rig.len();
        if images.len() != n || plates.len() != n {
            return Err(Error::MatteCount {
                expected: n,
                got: if images.len() != n {
                    images.len()
                } else {
                    plates.len()
                },
            });
        }
        for (k, cam) in self.rig.cameras().iter().enumerate() {
            if plates[k].width() != cam.width() || plates[k].height() != cam.height() {
                return Err(Error::InvalidImage {
                    camera: cam.name().to_string(),
                    problem: format!(
                        "clean plate is {}x{}; expected the camera's {}x{}",
                        plates[k].width(),
                        plates[k].height(),
                        cam.width(),
                        cam.height()
                    ),
                });
            }
            if let Some(image) = images[k] {
                self.subtractor
                    .subtract(&plates[k], image, &mut self.bg_mattes[k])?;
            }
        }
        let mattes = std::mem::take(&mut self.bg_mattes);
        let result = (|| {
            let views = self
                .rig
                .cameras()
                .iter()
                .zip(&mattes)
                .zip(images)
                .map(|((c, m), image)| match image {
                    Some(_) => MatteView::f32(m, c.width(), c.height(), c.width() as usize),
                    None => Ok(MatteView::absent()),
                })
                .collect::<Result<smallvec::SmallVec<[MatteView<'_>; 32]>>>()?;
            let frame = Frame {
                mattes: &views,
                subjects,
            };
            self.process(&frame).map(|p| p.len())
        })();
        self.bg_mattes = mattes;
        result.map(|n| &self.people[..n])
    }

    /// PVH and network for person slot `p` (box centre `self.centers[p]`).
    fn run_person(&mut self, p: usize, mattes: &[MatteView<'_>]) -> Result<()> {
        // The search's people are `previous` in `centers`' order; with the caller's boxes
        // `previous` is empty, and the box is sized by the hull in it.
        let size = self.previous.get(p).map(HullSize::of_subject);
        let person = &mut self.people[p];
        // With a size cue the PVH is followed by its channel (ModelInfo::size_cue).
        let (pvh, cue) = person
            .input
            .split_at_mut_checked(INPUT_RES.pow(3))
            .ok_or_else(|| Error::InvalidGrid("the network reads less than a PVH".into()))?;
        let grid = self
            .front
            .person_input(self.centers[p], size, mattes, &self.opts.zoom, pvh)?;
        let zoom = grid.edge() / self.front.box_edge();
        let cue_value = crate::model::size_cue(grid.edge(), self.front.box_edge());
        cue.fill(cue_value);
        self.clock.lap(Stage::Pvh);
        self.net.run(
            &person.input,
            &mut [&mut self.pose_out[..], &mut person.volume[..]],
        )?;
        let unit = self.pose_scale * zoom;
        pose_to_world(&self.pose_out, &grid, unit, &mut person.joints_raw);
        person.turned_upright = false;
        // Each turn lays the rig-aligned box's z along the last reading's trunk.
        let mut next = self.opts.upright.turned(&grid, &person.joints_raw);
        let mut turns = 0;
        while let Some(turned) = next {
            let (pvh, turned_cue) = self
                .turned_input
                .split_at_mut_checked(INPUT_RES.pow(3))
                .ok_or_else(|| Error::InvalidGrid("the network reads less than a PVH".into()))?;
            self.clock.lap(Stage::Network);
            self.front.build_input(&turned, mattes, pvh)?;
            turned_cue.fill(cue_value);
            self.clock.lap(Stage::Pvh);
            self.net.run(
                &self.turned_input,
                &mut [&mut self.pose_out[..], &mut self.turned_volume[..]],
            )?;
            pose_to_world(&self.pose_out, &turned, unit, &mut person.joints_raw);
            person.turned_upright = true;
            turns += 1;
            next = (turns < self.opts.upright.turns)
                .then(|| crate::upright::along_trunk(&grid, &person.joints_raw, 0.0))
                .flatten();
        }
        person.joints = person.joints_raw;
        person.joints_tracked = person.joints_raw;
        person.sides_swapped = false;
        person.joints_smoothed = None;
        person.grid = grid;
        person.volume_grid = grid.with_res(INPUT_RES * self.opts.scale)?;
        self.clock.lap(Stage::Network);
        Ok(())
    }

    /// Track bookkeeping, the track's facing and the LSTM for person slot `p` (after the
    /// tracker's update).
    fn smooth(&mut self, p: usize) -> Result<()> {
        if self.opts.keep_facing {
            if let Some(kept) = self.tracker.keep_facing(p) {
                self.people[p].sides_swapped = kept.swapped;
            }
        }
        let track = self.tracker.tracks()[p];
        let person = &mut self.people[p];
        person.track_id = track.id;
        person.frames_tracked = track.frames;
        person.joints_tracked = track.history[HISTORY - 1];
        person.joints = person.joints_tracked;
        let Some(lstm) = self.lstm.as_mut() else {
            return Ok(());
        };
        // The LSTM's frame: grid axes, origin at the newest raw pelvis, / pose_scale, and
        // for a small person's box / its factor too, so that the LSTM sees their motion
        // at an adult's size, as the autoencoder saw their hull. A tilted person's track
        // is read on the grid turned upright along the newest pose's trunk, as the
        // network read them ([`crate::upright`]): the LSTM too learnt from people standing.
        let turned = self
            .opts
            .upright
            .turned(&person.grid, &track.history[HISTORY - 1]);
        let rot = turned.as_ref().unwrap_or(&person.grid).rotation();
        let newest = track.history[HISTORY - 1][0];
        let origin = Vector3::new(newest[0] as f64, newest[1] as f64, newest[2] as f64);
        let unit = self.pose_scale * person.grid.edge() / self.front.box_edge();
        let inv = 1.0 / unit;
        for (t, pose) in track.history.iter().enumerate() {
            for (j, q) in pose.iter().enumerate() {
                let w = Vector3::new(q[0] as f64, q[1] as f64, q[2] as f64) - origin;
                let l = rot.inverse_transform_vector(&w) * inv;
                let o = (t * NUM_JOINTS + j) * 3;
                self.lstm_in[o] = l.x as f32;
                self.lstm_in[o + 1] = l.y as f32;
                self.lstm_in[o + 2] = l.z as f32;
            }
        }
        lstm.run(&self.lstm_in, &mut [&mut self.lstm_out[..]])?;
        let mut smoothed = [[0.0f32; 3]; NUM_JOINTS];
        for (j, s) in smoothed.iter_mut().enumerate() {
            let q = &self.lstm_out[3 * j..3 * j + 3];
            let l = Vector3::new(q[0] as f64, q[1] as f64, q[2] as f64) * unit;
            let w = rot * l + origin;
            *s = [w.x as f32, w.y as f32, w.z as f32];
        }
        person.joints_smoothed = Some(smoothed);
        person.joints = smoothed;
        Ok(())
    }
}

/// Seconds per stage of the last successful [`Engine::process`] call, from
/// [`Engine::timings`]: wall-clock time ([`std::time::Instant`], no allocation), summed
/// over the frame's people. The stages add up to `total` but for a few microseconds of
/// bookkeeping. [`Engine::process_images`] adds background subtraction before `process`;
/// that time is in none of these.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Checking the mattes, then sampling them into each person's 32^3 PVH.
    pub pvh: f64,
    /// Finding the people (the coarse search over the capture volume), or checking the
    /// caller's box centres.
    pub locate: f64,
    /// The autoencoder, with copying its outputs and placing the pose in the world.
    pub network: f64,
    /// Tracking and the LSTM, with its frame changes (0 but for tracking with smoothing off).
    pub lstm: f64,
    /// The whole call.
    pub total: f64,
}

/// The stages of [`Timings`] a lap is charged to.
#[derive(Clone, Copy)]
enum Stage {
    Pvh,
    Locate,
    Network,
    Lstm,
}

/// Accumulates one frame's [`Timings`]; `last` is published only when a frame succeeds.
struct StageClock {
    start: std::time::Instant,
    mark: std::time::Instant,
    current: Timings,
    last: Timings,
}

impl StageClock {
    fn new() -> StageClock {
        let now = std::time::Instant::now();
        StageClock {
            start: now,
            mark: now,
            current: Timings::default(),
            last: Timings::default(),
        }
    }

    fn begin(&mut self) {
        self.start = std::time::Instant::now();
        self.mark = self.start;
        self.current = Timings::default();
    }

    /// Charges the time since the previous lap (or `begin`) to `stage`.
    fn lap(&mut self, stage: Stage) {
        let now = std::time::Instant::now();
        let dt = now.duration_since(self.mark).as_secs_f64();
        self.mark = now;
        let t = &mut self.current;
        *match stage {
            Stage::Pvh => &mut t.pvh,
            Stage::Locate => &mut t.locate,
            Stage::Network => &mut t.network,
            Stage::Lstm => &mut t.lstm,
        } += dt;
    }

    /// The last lap, then the frame's total; publishes the frame's timings.
    fn finish(&mut self, stage: Stage) {
        self.lap(stage);
        self.current.total = self.mark.duration_since(self.start).as_secs_f64();
        self.last = self.current;
    }
}

/// An autoencoder and, with smoothing on, the LSTM.
type Loaded = (Box<dyn Network>, Option<Box<dyn Network>>);

/// The networks for `o`: (autoencoder, LSTM when smoothing is on).
fn load_models(o: &EngineOptions) -> Result<Loaded> {
    let scale = o.scale as u32;
    match &o.models {
        Models::Bundled => bundled_models(o, scale),
        Models::Dir(d) => {
            let ae = backend::load(&d.join(format!("pvhpose-x{scale}.onnx")), &o.backend)?;
            let lstm = if o.smoothing {
                Some(backend::load(&Models::lstm_in(d, scale), &o.backend)?)
            } else {
                None
            };
            Ok((ae, lstm))
        }
        Models::Files { autoencoder, lstm } => {
            let ae = backend::load(autoencoder, &o.backend)?;
            let lstm = match (o.smoothing, lstm) {
                (false, _) => None,
                (true, Some(p)) => Some(backend::load(p, &o.backend)?),
                (true, None) => {
                    return Err(Error::arg(
                        "models",
                        "smoothing is on but no LSTM file was given; expected \
                         Models::Files { lstm: Some(..) } or smoothing off",
                    ))
                }
            };
            Ok((ae, lstm))
        }
    }
}

#[cfg(feature = "bundled-models")]
fn bundled_models(o: &EngineOptions, scale: u32) -> Result<Loaded> {
    let ae = backend::load(
        crate::bundled::expect_autoencoder(scale)?.source(),
        &o.backend,
    )?;
    let lstm = if o.smoothing {
        Some(backend::load(
            crate::bundled::expect_lstm_for(scale)?.source(),
            &o.backend,
        )?)
    } else {
        None
    };
    Ok((ae, lstm))
}

#[cfg(not(feature = "bundled-models"))]
fn bundled_models(_: &EngineOptions, _: u32) -> Result<Loaded> {
    Err(Error::arg(
        "models",
        "this build has no bundled models (Cargo feature `bundled-models` off); expected a \
         folder of models (Rust: Models::Dir or Models::Files; C: \
         pvh_engine_options_set_model_dir)",
    ))
}

/// The network's pose output (`pose_out`, 78 values in units of `unit` metres on `grid`'s
/// axes about its centre) in world metres.
fn pose_to_world(pose_out: &[f32], grid: &Grid, unit: f64, out: &mut Pose) {
    for (q, o) in pose_out.chunks_exact(3).zip(out.iter_mut()) {
        let local = Point3::new(q[0] as f64, q[1] as f64, q[2] as f64) * unit;
        let w = grid.grid_to_world(&local);
        *o = [w.x as f32, w.y as f32, w.z as f32];
    }
}
