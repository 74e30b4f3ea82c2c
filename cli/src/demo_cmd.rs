//! `pvhpose demo`: the first run. With no arguments and no downloads it films a real
//! motion-capture clip bundled in the repository with the `ring8` rig, runs the whole SDK
//! pipeline (mattes, PVH, subject finding, network, LSTM) with the bundled models, prints
//! per-frame speed and joint error, and writes pictures, a mesh and the skeletons; then
//! does the same for the real CMU Panoptic frame in `tests/data/panoptic` (background
//! subtraction on real images, no ground truth).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use image::RgbImage;
use indicatif::{ProgressBar, ProgressStyle};
use nalgebra::Point3;
use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::engine::INPUT_RES;
use pvhpose::skeleton::{Pose, JOINTS};
use pvhpose::{
    BackendOptions, Camera, Combine, Engine, EngineOptions, Frame, MatteView, Person, Rig,
};
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};
use serde_json::json;

use crate::backend_arg::BackendArg;
use crate::pvh_cmd::{fit_rig, ImageFile};
use crate::render::{self, View};
use crate::CliResult;
use pvhpose_cli::scene;

/// Where outputs go when `--out` is not given (made whole, with its parents).
const DEFAULT_OUT: &str = "out/demo";

/// The novel viewpoint of the volume pictures: between two `ring8` cameras and above
/// them, as in the paper's Fig. 10.
const NOVEL_VIEW: View = View {
    azimuth: 67.5,
    elevation: 30.0,
};
const TILE: u32 = 240;

#[derive(Args)]
pub struct DemoArgs {
    /// Output folder.
    #[arg(long, default_value = DEFAULT_OUT)]
    out: PathBuf,
    /// Frames of the clip to film (30 per second).
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// Up-scaling of the volume: 1, 2 or 4.
    #[arg(long, default_value_t = 4)]
    scale: usize,
    /// Network backend: native (pvhpose's own, pure Rust), tract (pure Rust) or ort
    /// (onnxruntime, needs `--features ort` and ORT_DYLIB_PATH).
    #[arg(long, value_enum, default_value_t = BackendArg::Native)]
    backend: BackendArg,
    /// Rig preset that films the clip.
    #[arg(long, default_value = "ring8")]
    rig: String,
    /// Motion-capture folder; held-out (test-unseen) clips are used. Default: the
    /// clips bundled in tests/data/mocap.
    #[arg(long)]
    mocap: Option<PathBuf>,
    /// Which held-out sequence to film (the seed of the data engine).
    #[arg(long, default_value_t = 4)]
    seed: u64,
    /// The CMU Panoptic folder. Default: tests/data/panoptic.
    #[arg(long)]
    panoptic: Option<PathBuf>,
    /// Skip the Panoptic part.
    #[arg(long)]
    no_panoptic: bool,
}

/// `tests/data/<rel>` from the working directory if it is there (a checkout), else from
/// the source tree this tool was built from.
fn bundled(rel: &str) -> PathBuf {
    let here = Path::new("tests/data").join(rel);
    if here.exists() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(rel)
}

pub fn run(a: DemoArgs) -> CliResult {
    if ![1, 2, 4].contains(&a.scale) {
        return Err(format!("--scale {}: expected 1, 2 or 4", a.scale).into());
    }
    if a.frames == 0 || a.frames > 100_000 {
        return Err(format!("--frames {}: expected 1 to 100000", a.frames).into());
    }
    crate::out_folder(&a.out, DEFAULT_OUT)?;
    let options = EngineOptions {
        scale: a.scale,
        backend: BackendOptions {
            kind: a.backend.runnable()?,
            ..Default::default()
        },
        ..Default::default()
    };
    synthetic(&a, options.clone())?;
    if !a.no_panoptic {
        panoptic(&a, options)?;
    }
    println!("\nall outputs are in {}", a.out.display());
    Ok(())
}

fn mpjpe_mm(a: &Pose, b: &Pose) -> f64 {
    pvhpose_cli::metrics::mpjpe(a, b) * 1000.0
}

fn project(cam: &Camera, pose: &Pose) -> Vec<[f32; 2]> {
    pose.iter()
        .map(|p| {
            cam.project(&Point3::new(
                f64::from(p[0]),
                f64::from(p[1]),
                f64::from(p[2]),
            ))
            .map(|q| [q.x as f32, q.y as f32])
            .unwrap_or([f32::NAN; 2])
        })
        .collect()
}

/// The input PVH the network read (the engine's own, on the person's box) and the
/// up-scaled volume, both seen from [`NOVEL_VIEW`].
fn volume_tiles(person: &Person) -> CliResult<Vec<RgbImage>> {
    let pvh = person.input_view()?;
    let vol = person.volume_view()?;
    // Rendered large, then zoomed onto the body, the same way for both.
    let big = 3 * TILE;
    Ok(vec![
        render::zoom_to_content(
            &render::surface(&pvh, 0.5, NOVEL_VIEW, big, [0.6, 0.75, 0.9]),
            TILE,
        ),
        render::zoom_to_content(
            &render::surface(&vol, 0.5, NOVEL_VIEW, big, [0.85, 0.75, 0.6]),
            TILE,
        ),
    ])
}

fn save_png(img: &RgbImage, path: &Path) -> CliResult {
    crate::images::save_png(img, path)
}

fn save_json(v: &serde_json::Value, path: &Path) -> CliResult {
    let text = serde_json::to_string_pretty(v).map_err(|e| e.to_string())?;
    Ok(pvhpose::files::write(path, text.as_bytes())?)
}

fn pose_json(p: &Pose) -> serde_json::Value {
    json!(p
        .iter()
        .map(|q| q.map(|v| (f64::from(v) * 1e4).round() / 1e4))
        .collect::<Vec<_>>())
}

/// Matte views of a rendered sample, in rig order.
fn views_of<'a>(
    rig: &Rig,
    s: &'a pvhpose_synth::sample::Sample,
) -> pvhpose::Result<Vec<MatteView<'a>>> {
    let mattes = s.mattes.as_deref().unwrap_or(&[]);
    rig.cameras()
        .iter()
        .zip(mattes)
        .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize))
        .collect()
}

/// Part 1: a held-out motion-capture clip filmed by a synthetic rig; the truth is known.
fn synthetic(a: &DemoArgs, options: EngineOptions) -> CliResult {
    let mocap = a.mocap.clone().unwrap_or_else(|| bundled("mocap"));
    println!(
        "== 1. A held-out motion-capture clip ({}) filmed by the {} rig ==",
        mocap.display(),
        a.rig
    );
    let rig = rigs::preset(&a.rig)?;
    let clips = dataset::load_clips(&mocap, Split::TestUnseen)?;
    let config = SampleConfig {
        truth_res: vec![32],
        sequence: Some(SequenceConfig {
            len: a.frames,
            fps: 30.0,
        }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, a.seed, config)?;
    let t0 = Instant::now();
    let bar = ProgressBar::new(a.frames as u64).with_style(
        ProgressStyle::with_template("rendering mattes {bar:40} {pos}/{len} {elapsed}")
            .map_err(|e| e.to_string())?,
    );
    let mut samples = Vec::with_capacity(a.frames);
    for start in (0..a.frames as u64).step_by(8) {
        let end = (start + 8).min(a.frames as u64);
        samples.extend(dataset::make_range(&gen, start..end, true)?);
        bar.set_position(end);
    }
    bar.finish_and_clear();
    let first = &samples[0];
    let clip = &gen.clips()[first.clip as usize].clip;
    println!(
        "rendered {} frames of {} ({} {}, {}) for {} cameras at {}x{} in {:.1} s",
        samples.len(),
        clip.path.display(),
        clip.dataset,
        clip.action,
        clip.licence,
        gen.rig().len(),
        gen.rig().cameras()[0].width(),
        gen.rig().cameras()[0].height(),
        t0.elapsed().as_secs_f64()
    );

    let t0 = Instant::now();
    let mut engine = Engine::new(gen.rig(), options.clone())?;
    println!(
        "engine: x{} ({}^3 volume), {:?} backend, bundled models, loaded in {:.2} s",
        a.scale,
        32 * a.scale,
        options.backend.kind,
        t0.elapsed().as_secs_f64()
    );

    let mattes_of = |s| views_of(gen.rig(), s);
    let mut frames_json = Vec::new();
    // The scene for `pvhpose view`: every frame's people and truth, and its mattes.
    let mut lines = String::new();
    let matte_pattern = "mattes/{camera}/{frame:06}.png";
    pvhpose::files::create_dir(a.out.join("mattes"))?;
    for cam in gen.rig().cameras() {
        pvhpose::files::create_dir(a.out.join("mattes").join(cam.name()))?;
    }
    let (mut sum_ms, mut sum_err, mut sum_raw, mut found) = (0.0, 0.0, 0.0, 0usize);
    // The last frame with a person, for the pictures (the LSTM warm by then).
    let mut last: Option<(usize, Person)> = None;
    for (f, s) in samples.iter().enumerate() {
        let views = mattes_of(s)?;
        let t = Instant::now();
        let people = engine.process(&Frame::new(&views))?;
        let ms = t.elapsed().as_secs_f64() * 1e3;
        sum_ms += ms;
        let matched = people.iter().max_by_key(|p| p.frames_tracked);
        let line = scene::frame_json(
            f as u64,
            &[],
            people,
            Some(ms / 1e3),
            Some(scene::Truth {
                joints: &s.joints_world,
                error_mm: matched.map(|p| scene::joint_errors_mm(&p.joints, &s.joints_world)),
            }),
        );
        lines += &(line.to_string() + "\n");
        for (cam, m) in gen
            .rig()
            .cameras()
            .iter()
            .zip(s.mattes.as_deref().unwrap_or(&[]))
        {
            let name = scene::pattern_name(matte_pattern, cam.name(), f as u64);
            scene::save_matte_png(&a.out.join(name), m, cam.width(), cam.height())?;
        }
        // The established track: a passing ghost blob (a segmentation fault seen by
        // few cameras) may be found as well, but it is new.
        let Some(p) = people.iter().max_by_key(|p| p.frames_tracked) else {
            println!("frame {f:3}: {ms:6.1} ms, nobody found");
            frames_json.push(json!({"frame": f, "ms": ms, "people": 0}));
            continue;
        };
        let err = mpjpe_mm(&p.joints, &s.joints_world);
        let raw = mpjpe_mm(&p.joints_raw, &s.joints_world);
        sum_err += err;
        sum_raw += raw;
        found += 1;
        println!(
            "frame {f:3}: {ms:6.1} ms ({:5.1} fps)  joint error {err:5.1} mm (network alone {raw:5.1} mm)  track {}{}",
            1e3 / ms,
            p.track_id,
            if people.len() > 1 {
                format!(" (+{} other blob)", people.len() - 1)
            } else {
                String::new()
            }
        );
        frames_json.push(json!({
            "frame": f,
            "ms": (ms * 100.0).round() / 100.0,
            "track_id": p.track_id,
            "people": people.len(),
            "joints": pose_json(&p.joints),
            "joints_raw": pose_json(&p.joints_raw),
            "truth": pose_json(&s.joints_world),
            "mpjpe_mm": (err * 100.0).round() / 100.0,
            "mpjpe_raw_mm": (raw * 100.0).round() / 100.0,
        }));
        if f + 1 == samples.len() || last.is_none() {
            last = Some((f, p.clone()));
        }
    }
    let n = samples.len() as f64;
    let summary = json!({
        "frames": samples.len(),
        "frames_with_person": found,
        "mean_ms": sum_ms / n,
        "fps": 1e3 * n / sum_ms,
        "mpjpe_mm": sum_err / found.max(1) as f64,
        "mpjpe_raw_mm": sum_raw / found.max(1) as f64,
    });
    println!(
        "mean over {} frames: {:.1} ms per frame ({:.1} fps), joint error {:.1} mm with the LSTM, {:.1} mm without (person found in {found})",
        samples.len(),
        sum_ms / n,
        1e3 * n / sum_ms,
        sum_err / found.max(1) as f64,
        sum_raw / found.max(1) as f64
    );
    save_json(
        &json!({
            "source": "pvhpose demo: held-out motion capture filmed by a synthetic rig",
            "clip": clip,
            "rig": a.rig,
            "scale": a.scale,
            "joint_names": JOINTS,
            "units": "metres, world frame (z up)",
            "summary": summary,
            "frames": frames_json,
        }),
        &a.out.join("skeletons.json"),
    )?;

    let Some((f, p)) = last else {
        return Err("nobody was found in any frame; nothing to draw"
            .to_string()
            .into());
    };
    let s = &samples[f];
    let p = &p;
    let mut tiles = Vec::new();
    let cams = gen.rig().cameras();
    let mattes = s.mattes.as_deref().unwrap_or(&[]);
    for k in (0..cams.len()).step_by((cams.len() / 4).max(1)).take(4) {
        let cam = &cams[k];
        let mut img = render::matte_image(&mattes[k], cam.width(), cam.height());
        let truth = project(cam, &s.joints_world);
        render::skeleton(&mut img, &truth, 0.35);
        let est = project(cam, &p.joints);
        render::skeleton(&mut img, &est, 1.0);
        tiles.push(render::crop_around(&img, &truth, TILE));
    }
    tiles.extend(volume_tiles(p)?);
    let sheet = a.out.join("contact-sheet.png");
    save_png(&render::row(&tiles), &sheet)?;
    let mesh = p.mesh(0.5)?;
    let ply = a.out.join(format!("volume-x{}.ply", a.scale));
    mesh.save_ply(&ply)?;
    pvhpose::files::write(a.out.join(scene::FRAMES_FILE), lines.as_bytes())?;
    let mut view = scene::Scene::new(
        format!(
            "pvhpose demo: {} ({}), {} rig",
            clip.action, clip.dataset, a.rig
        ),
        "demo",
        30.0,
        gen.rig(),
    );
    view.images = Some(scene::Images {
        root: PathBuf::new(),
        pattern: matte_pattern.into(),
        kind: "matte".into(),
        frames: None,
    });
    pvhpose::files::create_dir(a.out.join("meshes"))?;
    for (label, m) in [
        ("pvh".to_string(), p.input_mesh(0.5)?),
        (format!("x{}", a.scale), mesh.clone()),
    ] {
        let path =
            PathBuf::from("meshes").join(format!("frame{f:06}_track{}_{label}.ply", p.track_id));
        m.save_ply(&a.out.join(&path))?;
        view.meshes.push(scene::MeshFile {
            frame: f as u64,
            track: p.track_id,
            label,
            path,
        });
    }
    view.save(&a.out)?;
    let page = crate::view_cmd::write_view(&a.out)?;
    println!(
        "wrote {} (the scene in 3D: open it in a browser, or `pvhpose view {} --serve`)",
        page.display(),
        a.out.display()
    );
    println!(
        "wrote {} (frame {f}: four mattes with the estimated skeleton, bright, over the truth, dim; \
         the {INPUT_RES}^3 PVH and the x{} volume from a novel viewpoint)",
        sheet.display(),
        a.scale
    );
    println!(
        "wrote {} ({} vertices, {} triangles, {:.1} litres) and {}",
        ply.display(),
        mesh.vertices.len(),
        mesh.triangles.len(),
        mesh.signed_volume() * 1e3,
        a.out.join("skeletons.json").display()
    );
    Ok(())
}

/// Part 2: the real Panoptic frame: background subtraction of real HD images, PVH, pose.
fn panoptic(a: &DemoArgs, options: EngineOptions) -> CliResult {
    let dir = a.panoptic.clone().unwrap_or_else(|| bundled("panoptic"));
    println!(
        "\n== 2. A real CMU Panoptic frame ({}): 150821_dance1, frame 285 ==",
        dir.display()
    );
    let calib_path = dir.join("calibration_150821_dance1_hd.json");
    let full = calib::load(&calib_path, &LoadOptions::default())?;
    let (mut files, mut images, mut plates) = (Vec::new(), Vec::new(), Vec::new());
    for cam in full.cameras() {
        let (ip, bp) = (
            dir.join(format!("{}_frame285.jpg", cam.name())),
            dir.join(format!("{}_frame0.jpg", cam.name())),
        );
        if !(ip.exists() && bp.exists()) {
            continue;
        }
        let img = crate::images::rgb(&ip)?;
        let bg = crate::images::rgb(&bp)?;
        files.push(ImageFile::new(cam, img.width(), img.height(), ip));
        images.push(img);
        plates.push(bg);
    }
    if files.is_empty() {
        return Err(format!(
            "{}: no hd_00_XX_frame285.jpg with its frame0.jpg clean plate",
            dir.display()
        )
        .into());
    }
    let rig = fit_rig(&full, &files)?;
    // 29 views: tolerate three that miss a limb (the bundled frames' mattes are not perfect).
    let options = EngineOptions {
        combine: Combine::Robust { tolerate: 3 },
        smoothing: false,
        ..options
    };
    let mut engine = Engine::new(&rig, options)?;
    let clean = plates
        .iter()
        .zip(rig.cameras())
        .map(|(p, c)| {
            CleanPlate::new(
                c.name(),
                pvhpose::background::RgbImage::packed(p.as_raw(), p.width(), p.height()),
            )
        })
        .collect::<pvhpose::Result<Vec<_>>>()?;
    let views_rgb: Vec<_> = images
        .iter()
        .map(|i| {
            Some(pvhpose::background::RgbImage::packed(
                i.as_raw(),
                i.width(),
                i.height(),
            ))
        })
        .collect();
    let t = Instant::now();
    let people = engine.process_images(&views_rgb, &clean, None)?;
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!(
        "{} cameras at {}x{}: background subtraction, PVH, subject finding and x{} network in {ms:.0} ms; {} person(s) found",
        rig.len(),
        rig.cameras()[0].width(),
        rig.cameras()[0].height(),
        a.scale,
        people.len()
    );
    let Some(p) = people.first().cloned() else {
        return Err("nobody found in the Panoptic frame".to_string().into());
    };
    // The same mattes as the engine's (same subtractor settings), for pictures and a check.
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default())?;
    let mut mattes = Vec::new();
    for (plate, img) in clean.iter().zip(&images) {
        let img = pvhpose::background::RgbImage::packed(img.as_raw(), img.width(), img.height());
        mattes.push(sub.subtract_matte(plate, img)?.0);
    }
    // No 3-D truth is bundled for this frame: check instead that the joints project onto
    // the dancer's silhouette in every camera.
    let (mut inside, mut total) = (0usize, 0usize);
    for (cam, m) in rig.cameras().iter().zip(&mattes) {
        for q in project(cam, &p.joints) {
            if !(q[0].is_finite() && q[1].is_finite()) {
                continue;
            }
            let (x, y) = (q[0].round() as i64, q[1].round() as i64);
            if x < 0 || y < 0 || x >= i64::from(cam.width()) || y >= i64::from(cam.height()) {
                continue;
            }
            total += 1;
            // A joint is on the body if the matte is foreground within 2 pixels.
            let near = (-2i64..=2).any(|dy| {
                (-2i64..=2).any(|dx| {
                    let (u, v) = (x + dx, y + dy);
                    u >= 0
                        && v >= 0
                        && u < i64::from(cam.width())
                        && v < i64::from(cam.height())
                        && m.data()[(v as usize) * cam.width() as usize + u as usize] > 0.5
                })
            });
            inside += usize::from(near);
        }
    }
    let share = inside as f64 / total.max(1) as f64 * 100.0;
    println!(
        "no 3-D truth for this frame: {share:.1} % of the {total} joint projections into the {} cameras fall on the silhouette",
        rig.len()
    );
    let mut tiles = Vec::new();
    for k in (0..rig.len()).step_by((rig.len() / 4).max(1)).take(4) {
        let cam = &rig.cameras()[k];
        let mut img = images[k].clone();
        let px = project(cam, &p.joints);
        render::skeleton(&mut img, &px, 1.0);
        tiles.push(render::crop_around(&img, &px, TILE));
    }
    tiles.extend(volume_tiles(&p)?);
    let sheet = a.out.join("panoptic.png");
    save_png(&render::row(&tiles), &sheet)?;
    let mesh = p.mesh(0.5)?;
    let ply = a.out.join(format!("panoptic-x{}.ply", a.scale));
    mesh.save_ply(&ply)?;
    save_json(
        &json!({
            "source": "CMU Panoptic Studio 150821_dance1 frame 285 (research, non-commercial use)",
            "cameras": rig.names(),
            "joint_names": JOINTS,
            "units": "metres, world frame of the calibration",
            "ms": ms,
            "joints": pose_json(&p.joints),
            "box_center": [p.grid.center().x, p.grid.center().y, p.grid.center().z],
            "joints_on_silhouette_percent": share,
        }),
        &a.out.join("panoptic-skeleton.json"),
    )?;
    println!(
        "wrote {} (four real camera images with the estimated skeleton; the PVH and the x{} volume), {} and {}",
        sheet.display(),
        a.scale,
        ply.display(),
        a.out.join("panoptic-skeleton.json").display()
    );
    Ok(())
}
