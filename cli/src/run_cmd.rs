//! `pvhpose run`: a whole recording, frame by frame, through the engine. Reads one file
//! per camera and frame (mattes, or images with clean plates or a background estimated
//! from the recording), treats a camera whose file is missing or unusable as absent for
//! that frame, and writes `people.jsonl`, one BVH per track, and optional meshes and
//! overlays into `--out`.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use pvhpose::background::{self, CleanPlate, RgbImage};
use pvhpose::engine::{Engine, EngineOptions, Timings};
use pvhpose::locate::LocateOptions;
use pvhpose::pvh::Combine;
use pvhpose::skeleton::Pose;
use pvhpose::{Frame, MatteView, Rig};

use crate::calib_cmd::LoadArgs;
use crate::pvh_cmd::{fit_rig, parse_combine, ImageFile};
use crate::recording::{parse_frames, FrameRange, Pattern};
use crate::video::{self, VideoReader};
use crate::{images, render, CliResult};
use pvhpose_cli::scene;

/// Frames taken for a background estimated from the recording.
const MEDIAN_FRAMES: usize = 15;

#[derive(Args)]
pub struct RunArgs {
    /// Calibration file (any format `pvhpose calib check` reads).
    #[arg(long)]
    calib: PathBuf,
    /// The world's up axis, if the calibration does not fix it.
    #[arg(long)]
    up: Option<pvhpose::Axis>,
    /// Length unit of a calibration that does not say (m, cm, mm).
    #[arg(long)]
    unit: Option<pvhpose::calib::Unit>,
    /// Folder of mattes (grey images, white = foreground), one file per camera and frame.
    #[arg(long, conflicts_with_all = ["images", "background"], required_unless_present = "images")]
    mattes: Option<PathBuf>,
    /// Folder of colour images, one file per camera and frame.
    #[arg(long)]
    images: Option<PathBuf>,
    /// Folder of clean plates (the empty scene), one per camera; without it the
    /// background is the per-pixel median of 15 frames spread across the recording.
    #[arg(long, requires = "images")]
    background: Option<PathBuf>,
    /// File name of a clean plate (`{camera}` is the camera's name).
    #[arg(long, default_value = "{camera}")]
    background_pattern: String,
    /// File name of a camera's frame: `{camera}` is its name, `{frame}` (or
    /// `{frame:06}`, zero-padded) the frame number; the extension may be left out. A
    /// video per camera (`{camera}.mp4`; also mov, avi, mkv, webm, m4v) is read through
    /// the `ffmpeg` program.
    #[arg(long, default_value = "{camera}/{frame:06}")]
    pattern: String,
    /// Frames to run: `A..B` (both included), `A..`, `..B` or one frame.
    #[arg(long, value_parser = parse_frames)]
    frames: Option<FrameRange>,
    /// Up-scaling of the output volume: 1, 2 or 4.
    #[arg(long, default_value_t = 2)]
    scale: usize,
    /// How views combine in the PVH: `product`, or `robust:K` (K disagreeing cameras
    /// tolerated; the models were trained with robust:1).
    #[arg(long, default_value = "robust:1", value_parser = parse_combine)]
    combine: Combine,
    /// Smallest hull component that is a person, cubic metres.
    #[arg(long, default_value_t = LocateOptions::default().min_volume)]
    min_volume: f64,
    /// Largest hull component that is a person, cubic metres.
    #[arg(long, default_value_t = LocateOptions::default().max_volume)]
    max_volume: f64,
    /// Least share of the cameras seeing a component that must support it (0: off).
    #[arg(long, default_value_t = LocateOptions::default().min_support)]
    min_support: f64,
    /// Most people per frame.
    #[arg(long, default_value_t = 4)]
    max_people: usize,
    /// Search the whole capture volume every N frames (1: every frame); in between,
    /// near the people of the last frame.
    #[arg(long, default_value_t = EngineOptions::default().full_search_every)]
    full_search_every: usize,
    /// No LSTM smoothing (the joints are the autoencoder's).
    #[arg(long)]
    no_smoothing: bool,
    /// Each track keeps its left and right (by default they are as the network reads
    /// each frame).
    #[arg(long)]
    keep_facing: bool,
    /// Keep every person's box at the model's edge (by default a small person's shrinks
    /// to their size, so that the network sees them at an adult's).
    #[arg(long)]
    no_zoom: bool,
    /// Read every person once on the rig-aligned box (by default a person whose trunk tilts
    /// far from upright is read again, and smoothed, on a box turned upright along it).
    #[arg(long)]
    no_upright: bool,
    /// Also write each person's volume as a PLY mesh every N frames (`every:N`).
    #[arg(long, value_parser = parse_every)]
    mesh: Option<u64>,
    /// Cameras to draw the skeletons on (comma-separated names), as PNGs.
    #[arg(long, value_delimiter = ',')]
    overlay: Vec<String>,
    /// Draw the overlays every N frames.
    #[arg(long, default_value_t = 1)]
    overlay_every: u64,
    /// Frame rate of the recording (for the BVH files' frame time).
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// Output folder (created): people.jsonl, track_<id>.bvh, summary.json, meshes/,
    /// overlays/, contact.png.
    #[arg(long, default_value = "pvhpose-run")]
    out: PathBuf,
}

fn parse_every(s: &str) -> Result<u64, String> {
    s.strip_prefix("every:")
        .and_then(|n| n.parse::<u64>().ok())
        .filter(|n| *n > 0)
        .ok_or_else(|| format!("`{s}`; expected `every:N` with N >= 1"))
}

/// Where the frames come from.
enum Source {
    Mattes(PathBuf),
    Images {
        dir: PathBuf,
        plates: Vec<CleanPlate>,
    },
}

impl Source {
    /// The recording's folder.
    fn dir(&self) -> &Path {
        match self {
            Source::Mattes(d) | Source::Images { dir: d, .. } => d,
        }
    }
}

/// One camera's input this frame.
enum Input {
    Grey(image::GrayImage),
    Rgb(image::RgbImage),
}

/// Per-stage seconds summed over the run.
#[derive(Default)]
struct Totals {
    read: f64,
    background: f64,
    engine: Timings,
}

pub fn run(a: RunArgs) -> CliResult {
    let pattern = Pattern::new(&a.pattern)?;
    let dir = a.mattes.clone().or(a.images.clone()).ok_or_else(|| {
        "give --mattes DIR, or --images DIR (with --background DIR if you have clean plates)"
            .to_string()
    })?;
    if !dir.is_dir() {
        return Err(format!("{}: no such folder", dir.display()).into());
    }
    let full = LoadArgs {
        file: a.calib.clone(),
        up: a.up,
        unit: a.unit,
        panoptic_type: None,
    }
    .load()?;

    // The frames there are, per camera, within --frames.
    let range = a.frames.unwrap_or(FrameRange {
        first: 0,
        last: u64::MAX,
    });
    let video = video::is_video(&a.pattern);
    if video && pattern.numbers_frames() {
        return Err(format!(
            "--pattern `{}` names video files, one per camera: leave `{{frame}}` out (for \
             example `{{camera}}.mp4`)",
            a.pattern
        )
        .into());
    }
    // Per camera with a video: its size and frame count.
    let mut probed: Vec<Option<(u32, u32, Option<u64>)>> = vec![None; full.len()];
    if video {
        for (k, c) in full.cameras().iter().enumerate() {
            let path = dir.join(pattern.name(c.name(), 0));
            if path.is_file() {
                probed[k] = Some(video::probe(&path)?);
            }
        }
    }
    let per_camera: Vec<BTreeSet<u64>> = full
        .cameras()
        .iter()
        .enumerate()
        .map(|(k, c)| {
            if video {
                return match probed[k] {
                    Some((_, _, Some(n))) => (0..n).filter(|f| range.contains(*f)).collect(),
                    // A container that does not say: up to --frames' last, at most a day
                    // at 60 fps; frames past the end are absent.
                    Some((_, _, None)) => (range.first..=range.last.min(5_184_000)).collect(),
                    None => BTreeSet::new(),
                };
            }
            pattern
                .frames(&dir, c.name())
                .into_iter()
                .filter(|f| range.contains(*f))
                .collect()
        })
        .collect();
    let frames: BTreeSet<u64> = per_camera.iter().flatten().copied().collect();
    if frames.is_empty() {
        let first = full.cameras()[0].name();
        let why = pattern.nothing_matches(&dir, first, range.first);
        let within = match a.frames {
            Some(r) => format!(" within --frames {}..{}", r.first, r.last),
            None => String::new(),
        };
        return Err(format!("{why}{within}").into());
    }
    let have: Vec<&str> = full
        .cameras()
        .iter()
        .zip(&per_camera)
        .filter(|(_, f)| !f.is_empty())
        .map(|(c, _)| c.name())
        .collect();
    let none: Vec<&str> = full
        .cameras()
        .iter()
        .zip(&per_camera)
        .filter(|(_, f)| f.is_empty())
        .map(|(c, _)| c.name())
        .collect();
    if !none.is_empty() {
        eprintln!(
            "note: {} of {} cameras have no file in the recording and are left out: {}",
            none.len(),
            full.len(),
            none.join(", ")
        );
    }
    // The rig of the cameras with files, fitted to their files' sizes.
    let mut sized = Vec::new();
    for name in &have {
        let k = full.index_of(name).unwrap_or(0);
        let cam = full.camera(name).ok_or("camera vanished")?;
        if let Some((w, h, _)) = probed[k] {
            sized.push(ImageFile::new(cam, w, h, dir.join(pattern.name(name, 0))));
            continue;
        }
        let f = *per_camera[k].iter().next().unwrap_or(&0);
        let Some(path) = pattern.find(&dir, name, f) else {
            continue;
        };
        let (w, h) =
            image::image_dimensions(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        sized.push(ImageFile::new(cam, w, h, path));
    }
    let rig = fit_rig(&full, &sized)?;
    // Where the viewer finds a frame's inputs: the pattern with the first file's extension.
    let image_files = (!video)
        .then(|| sized.first().map(|f| f.path().to_path_buf()))
        .flatten()
        .map(|p| {
            let ext = p.extension().map(|e| e.to_string_lossy().into_owned());
            let text = pattern.text().to_string();
            match ext {
                Some(e) if !text.ends_with(&format!(".{e}")) => format!("{text}.{e}"),
                _ => text,
            }
        });
    let mut videos: Option<Vec<VideoReader>> = if video {
        Some(
            rig.cameras()
                .iter()
                .map(|c| {
                    VideoReader::open(
                        &dir.join(pattern.name(c.name(), 0)),
                        c.width(),
                        c.height(),
                        a.mattes.is_some(),
                    )
                })
                .collect::<CliResult<Vec<_>>>()?,
        )
    } else {
        None
    };
    let source = match (&a.mattes, &a.images) {
        (Some(d), _) => Source::Mattes(d.clone()),
        (None, Some(d)) => Source::Images {
            dir: d.clone(),
            plates: plates(&a, &rig, &pattern, d, &frames)?,
        },
        (None, None) => unreachable!("checked above"),
    };

    let options = EngineOptions {
        scale: a.scale,
        smoothing: !a.no_smoothing,
        keep_facing: a.keep_facing,
        zoom: pvhpose::zoom::ZoomOptions {
            enabled: !a.no_zoom,
            ..Default::default()
        },
        upright: pvhpose::upright::UprightOptions {
            enabled: !a.no_upright,
            ..Default::default()
        },
        combine: a.combine,
        max_people: a.max_people,
        full_search_every: a.full_search_every,
        locate: LocateOptions {
            min_volume: a.min_volume,
            max_volume: a.max_volume,
            min_support: a.min_support,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut engine = Engine::new(&rig, options)?;
    for name in &a.overlay {
        if rig.camera(name).is_none() {
            return Err(format!(
                "--overlay {name}: no such camera with files; the rig has {}",
                rig.names().join(", ")
            )
            .into());
        }
    }

    // Everything checked: now the outputs.
    pvhpose::files::create_dir(&a.out)?;
    let jsonl_path = a.out.join("people.jsonl");
    // In place once the run is done; a failed run leaves no partial file.
    let mut jsonl = pvhpose::files::Output::create(&jsonl_path)?;
    let bar = ProgressBar::new(frames.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames {per_sec} eta {eta} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut warned: BTreeMap<String, String> = BTreeMap::new();
    let mut tracks: BTreeMap<u64, Vec<(u64, Pose)>> = BTreeMap::new();
    let mut totals = Totals::default();
    let (mut with_people, mut most, mut no_views) = (0usize, 0usize, 0usize);
    let mut processed = 0usize;
    let mut contact: Vec<image::RgbImage> = Vec::new();
    let mut meshes: Vec<scene::MeshFile> = Vec::new();
    let t_run = Instant::now();
    let result = (|| -> CliResult {
        for &f in &frames {
            if videos
                .as_ref()
                .is_some_and(|v| v.iter().all(VideoReader::ended))
            {
                break;
            }
            processed += 1;
            let t0 = Instant::now();
            let inputs = read_frame(
                &rig,
                &source,
                &pattern,
                videos.as_deref_mut(),
                f,
                &mut warned,
                &bar,
            );
            totals.read += t0.elapsed().as_secs_f64();
            let absent: Vec<&str> = rig
                .cameras()
                .iter()
                .zip(&inputs)
                .filter(|(_, i)| i.is_none())
                .map(|(c, _)| c.name())
                .collect();
            no_views += (absent.len() == rig.len()) as usize;
            let t1 = Instant::now();
            let people = match &source {
                Source::Mattes(_) => {
                    let views = inputs
                        .iter()
                        .map(|i| match i {
                            Some(Input::Grey(g)) => {
                                MatteView::u8(g.as_raw(), g.width(), g.height(), g.width() as usize)
                            }
                            _ => Ok(MatteView::absent()),
                        })
                        .collect::<pvhpose::Result<Vec<_>>>()?;
                    engine.process(&Frame::new(&views))?.len()
                }
                Source::Images { plates, .. } => {
                    let imgs: Vec<Option<RgbImage>> = inputs
                        .iter()
                        .map(|i| match i {
                            Some(Input::Rgb(m)) => {
                                Some(RgbImage::packed(m.as_raw(), m.width(), m.height()))
                            }
                            _ => None,
                        })
                        .collect();
                    engine.process_images(&imgs, plates, None)?.len()
                }
            };
            let people = &engine.people()[..people];
            let t = engine.timings();
            totals.background += (t1.elapsed().as_secs_f64() - t.total).max(0.0);
            add(&mut totals.engine, &t);
            with_people += (!people.is_empty()) as usize;
            most = most.max(people.len());
            let line = scene::frame_json(f, &absent, people, Some(t.total), None);
            writeln!(jsonl, "{line}").map_err(|e| format!("{}: {e}", jsonl_path.display()))?;
            for p in people {
                tracks.entry(p.track_id).or_default().push((f, p.joints));
            }
            if a.mesh.is_some_and(|n| f % n == 0) {
                let dir = a.out.join("meshes");
                pvhpose::files::create_dir(&dir)?;
                for p in people {
                    let name = format!("frame{f:06}_track{}.ply", p.track_id);
                    p.mesh(0.5)?.save_ply(&dir.join(&name))?;
                    meshes.push(scene::MeshFile {
                        frame: f,
                        track: p.track_id,
                        label: format!("x{}", a.scale),
                        path: PathBuf::from("meshes").join(name),
                    });
                }
            }
            if !a.overlay.is_empty() && f % a.overlay_every.max(1) == 0 {
                overlays(&a, &rig, &inputs, people, f, &mut contact)?;
            }
            bar.inc(1);
        }
        Ok(())
    })();
    bar.finish_and_clear();
    result?;
    jsonl.commit()?;
    let wall = t_run.elapsed().as_secs_f64();

    let mut written = vec![jsonl_path.display().to_string()];
    for (id, seq) in &tracks {
        let path = a.out.join(format!("track_{id}.bvh"));
        pvhpose::bvh::write(&path, &gapless(seq), a.fps, rig.up())?;
        written.push(path.display().to_string());
    }
    if !contact.is_empty() {
        let path = a.out.join("contact.png");
        images::save_png(&contact_sheet(&contact), &path)?;
        written.push(path.display().to_string());
    }
    let n = processed as f64;
    let per = |s: f64| if s > 0.0 { n / s } else { f64::INFINITY };
    let e = &totals.engine;
    let summary = serde_json::json!({
        "frames": processed,
        "frames_with_people": with_people,
        "frames_without_any_camera": no_views,
        "most_people_in_a_frame": most,
        "tracks": tracks.iter().map(|(id, s)| serde_json::json!({
            "id": id, "frames": s.len(), "first": s[0].0, "last": s[s.len() - 1].0,
        })).collect::<Vec<_>>(),
        "cameras": rig.names(),
        "absent_warnings": warned,
        "seconds": {
            "wall": wall, "read": totals.read, "background": totals.background,
            "pvh": e.pvh, "locate": e.locate, "network": e.network, "lstm": e.lstm,
        },
    });
    let mut view = scene::Scene::new(
        format!("pvhpose run: {}", source.dir().display()),
        "run",
        a.fps,
        &rig,
    );
    view.meshes = meshes;
    view.images = image_files.map(|pattern| scene::Images {
        root: std::path::absolute(source.dir()).unwrap_or_else(|_| source.dir().to_path_buf()),
        pattern,
        kind: match source {
            Source::Mattes(_) => "matte".into(),
            Source::Images { .. } => "image".into(),
        },
        frames: None,
    });
    view.save(&a.out)?;
    written.push(a.out.join(scene::SCENE_FILE).display().to_string());
    let spath = a.out.join("summary.json");
    pvhpose::files::write(
        &spath,
        (serde_json::to_string_pretty(&summary).unwrap_or_default() + "\n").as_bytes(),
    )?;
    written.push(spath.display().to_string());
    println!(
        "{processed} frames from {} cameras: people in {with_people} (at most {most} at once), {} tracks{}",
        rig.len(),
        tracks.len(),
        if no_views > 0 {
            format!(", {no_views} frames with no usable camera")
        } else {
            String::new()
        }
    );
    for (id, s) in &tracks {
        println!(
            "  track {id}: {} frames, {}..{}",
            s.len(),
            s[0].0,
            s[s.len() - 1].0
        );
    }
    let bg = match source {
        Source::Images { .. } => format!(", background {:.1}", per(totals.background)),
        Source::Mattes(_) => String::new(),
    };
    println!(
        "fps per stage: read {:.1}{bg}, pvh {:.1}, locate {:.1}, network {:.1}, lstm {:.1}; engine {:.1}, overall {:.1}",
        per(totals.read),
        per(e.pvh),
        per(e.locate),
        per(e.network),
        per(e.lstm),
        per(e.total),
        per(wall)
    );
    println!("wrote {}", written.join(", "));
    Ok(())
}

fn add(t: &mut Timings, f: &Timings) {
    t.pvh += f.pvh;
    t.locate += f.locate;
    t.network += f.network;
    t.lstm += f.lstm;
    t.total += f.total;
}

/// A track's poses, one per frame from its first to its last: a frame the track missed
/// holds its last pose, so that the BVH's time is the recording's.
fn gapless(seq: &[(u64, Pose)]) -> Vec<Pose> {
    let mut out: Vec<Pose> = Vec::with_capacity(seq.len());
    for (i, (f, p)) in seq.iter().enumerate() {
        if i > 0 {
            let gap = f.saturating_sub(seq[i - 1].0).saturating_sub(1);
            let last = seq[i - 1].1;
            out.extend(std::iter::repeat_n(last, gap.min(100_000) as usize));
        }
        out.push(*p);
    }
    out
}

/// Read every rig camera's file for frame `f`; a missing or unusable file is an absent
/// camera, with one warning per camera for the whole run.
fn read_frame(
    rig: &Rig,
    source: &Source,
    pattern: &Pattern,
    mut videos: Option<&mut [VideoReader]>,
    f: u64,
    warned: &mut BTreeMap<String, String>,
    bar: &ProgressBar,
) -> Vec<Option<Input>> {
    rig.cameras()
        .iter()
        .enumerate()
        .map(|(k, cam)| {
            let (dir, grey) = match source {
                Source::Mattes(d) => (d, true),
                Source::Images { dir, .. } => (dir, false),
            };
            let mut decoded = videos.as_deref_mut().map(|v| {
                v[k].frame(f).ok_or_else(|| {
                    format!(
                        "{}: the video has no frame {f}",
                        pattern.name(cam.name(), 0)
                    )
                })
            });
            let mut read = || -> Result<Input, String> {
                let (path, img) = match decoded.take() {
                    Some(raw) => {
                        let raw = raw?;
                        let (w, h) = (cam.width(), cam.height());
                        let img = if grey {
                            image::GrayImage::from_raw(w, h, raw)
                                .map(image::DynamicImage::ImageLuma8)
                        } else {
                            image::RgbImage::from_raw(w, h, raw).map(image::DynamicImage::ImageRgb8)
                        };
                        let name = dir.join(pattern.name(cam.name(), 0));
                        (name, img.ok_or("a short frame from ffmpeg")?)
                    }
                    None => {
                        let path = pattern
                            .find(dir, cam.name(), f)
                            .ok_or_else(|| format!("no file for frame {f}"))?;
                        let img = images::open(&path).map_err(|e| e.to_string())?;
                        (path, img)
                    }
                };
                if (img.width(), img.height()) != (cam.width(), cam.height()) {
                    return Err(format!(
                        "{} is {}x{}; expected {}x{} as the camera's other frames",
                        path.display(),
                        img.width(),
                        img.height(),
                        cam.width(),
                        cam.height()
                    ));
                }
                if grey {
                    let g = img.to_luma8();
                    if g.as_raw().iter().all(|&v| v >= 250) {
                        return Err(format!(
                            "{}: every pixel is foreground (a placeholder, not a matte)",
                            path.display()
                        ));
                    }
                    Ok(Input::Grey(g))
                } else {
                    let m = img.to_rgb8();
                    if let Some(why) =
                        background::unusable(&RgbImage::packed(m.as_raw(), m.width(), m.height()))
                    {
                        return Err(format!("{}: {why}", path.display()));
                    }
                    Ok(Input::Rgb(m))
                }
            };
            match read() {
                Ok(i) => Some(i),
                Err(why) => {
                    if !warned.contains_key(cam.name()) {
                        bar.suspend(|| {
                            eprintln!(
                                "warning: camera {} is absent from frame {f} ({why}); later \
                                 frames it misses are not reported",
                                cam.name()
                            )
                        });
                        warned.insert(cam.name().to_string(), format!("frame {f}: {why}"));
                    }
                    None
                }
            }
        })
        .collect()
}

/// A clean plate per rig camera: from `--background`, or the median of frames spread
/// across the recording.
fn plates(
    a: &RunArgs,
    rig: &Rig,
    pattern: &Pattern,
    dir: &Path,
    frames: &BTreeSet<u64>,
) -> CliResult<Vec<CleanPlate>> {
    let mut out = Vec::with_capacity(rig.len());
    for cam in rig.cameras() {
        let rgb = match &a.background {
            Some(bdir) => {
                let path =
                    images::find(bdir, &a.background_pattern, cam.name())?.ok_or_else(|| {
                        format!(
                            "no clean plate for camera {} in {} (--background-pattern `{}`); \
                             give one per camera, or leave out --background to estimate it \
                             from the recording",
                            cam.name(),
                            bdir.display(),
                            a.background_pattern
                        )
                    })?;
                images::rgb(&path)?
            }
            None if video::is_video(&a.pattern) => {
                let path = dir.join(pattern.name(cam.name(), 0));
                let total = frames.iter().next_back().map_or(0, |l| l + 1);
                let imgs = video::spread(&path, cam.width(), cam.height(), total, MEDIAN_FRAMES)?;
                median_of(cam, &imgs, "frames of its video")?
            }
            None => {
                let own: Vec<u64> = frames
                    .iter()
                    .copied()
                    .filter(|f| pattern.find(dir, cam.name(), *f).is_some())
                    .collect();
                let pick: Vec<u64> = if own.len() <= MEDIAN_FRAMES {
                    own.clone()
                } else {
                    (0..MEDIAN_FRAMES)
                        .map(|i| own[i * (own.len() - 1) / (MEDIAN_FRAMES - 1)])
                        .collect()
                };
                let mut imgs = Vec::new();
                for f in &pick {
                    if let Some(p) = pattern.find(dir, cam.name(), *f) {
                        let m = images::rgb(&p)?;
                        let usable = background::unusable(&RgbImage::packed(
                            m.as_raw(),
                            m.width(),
                            m.height(),
                        ))
                        .is_none();
                        if usable && (m.width(), m.height()) == (cam.width(), cam.height()) {
                            imgs.push(m);
                        }
                    }
                }
                median_of(cam, &imgs, "usable frames")?
            }
        };
        if (rgb.width(), rgb.height()) != (cam.width(), cam.height()) {
            return Err(format!(
                "the clean plate of camera {} is {}x{}; expected {}x{} as its frames",
                cam.name(),
                rgb.width(),
                rgb.height(),
                cam.width(),
                cam.height()
            )
            .into());
        }
        out.push(CleanPlate::new(
            cam.name(),
            RgbImage::packed(rgb.as_raw(), rgb.width(), rgb.height()),
        )?);
    }
    Ok(out)
}

/// The median background of `imgs` (`what` they are, for the message), at least 3.
fn median_of(
    cam: &pvhpose::Camera,
    imgs: &[image::RgbImage],
    what: &str,
) -> CliResult<image::RgbImage> {
    if imgs.len() < 3 {
        return Err(format!(
            "camera {}: {} {what} to estimate the background from; expected at least 3 \
             (give --background DIR with a clean plate per camera)",
            cam.name(),
            imgs.len()
        )
        .into());
    }
    let views: Vec<RgbImage> = imgs
        .iter()
        .map(|m| RgbImage::packed(m.as_raw(), m.width(), m.height()))
        .collect();
    let data = background::median_plate(cam.name(), &views)?;
    Ok(image::RgbImage::from_raw(cam.width(), cam.height(), data)
        .ok_or("median plate of the wrong size")?)
}

/// The skeletons drawn on the chosen cameras' frames.
fn overlays(
    a: &RunArgs,
    rig: &Rig,
    inputs: &[Option<Input>],
    people: &[pvhpose::Person],
    f: u64,
    contact: &mut Vec<image::RgbImage>,
) -> CliResult {
    let dir = a.out.join("overlays");
    pvhpose::files::create_dir(&dir)?;
    for name in &a.overlay {
        let Some(k) = rig.index_of(name) else {
            continue;
        };
        let cam = &rig.cameras()[k];
        let mut img = match &inputs[k] {
            Some(Input::Rgb(m)) => m.clone(),
            Some(Input::Grey(g)) => image::DynamicImage::ImageLuma8(g.clone()).to_rgb8(),
            None => continue,
        };
        for p in people {
            let px: Vec<[f32; 2]> = p
                .joints
                .iter()
                .map(|q| {
                    cam.project(&nalgebra::Point3::new(
                        q[0] as f64,
                        q[1] as f64,
                        q[2] as f64,
                    ))
                    .map(|v| [v.x as f32, v.y as f32])
                    .unwrap_or([f32::NAN; 2])
                })
                .collect();
            render::skeleton(&mut img, &px, 1.0);
        }
        let path = dir.join(format!("frame{f:06}_{name}.png"));
        images::save_png(&img, &path)?;
        if contact.len() < 48 {
            contact.push(image::imageops::thumbnail(
                &img,
                320,
                320 * img.height() / img.width().max(1),
            ));
        }
    }
    Ok(())
}

/// Up to 48 overlays in rows of 6.
fn contact_sheet(tiles: &[image::RgbImage]) -> image::RgbImage {
    let rows: Vec<image::RgbImage> = tiles.chunks(6).map(render::row).collect();
    render::column(&rows)
}
