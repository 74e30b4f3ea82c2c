//! `pvhpose pvh`: build a PVH from files and write it as `.npy`, with a JSON file that
//! places it in the world and a PNG picture of it.

use std::path::{Path, PathBuf};

use clap::Args;
use nalgebra::Point3;
use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
use pvhpose::locate::{LocateOptions, Locator};
use pvhpose::pvh::{Combine, PvhBuilder, PvhOptions};
use pvhpose::{Camera, Grid, Matte, MatteView, Rig, Volume};

use crate::calib_cmd::LoadArgs;
use crate::{images, render, CliResult};

#[derive(Args)]
pub struct PvhArgs {
    /// Calibration file (any format `pvhpose calib check` reads).
    #[arg(long)]
    calib: PathBuf,
    /// The world's up axis, if the calibration does not fix it.
    #[arg(long)]
    up: Option<pvhpose::Axis>,
    /// Length unit of a calibration that does not say (m, cm, mm).
    #[arg(long)]
    unit: Option<pvhpose::calib::Unit>,
    /// Folder of mattes (grey images, white = foreground), one per camera.
    #[arg(long, conflicts_with_all = ["images", "background"])]
    mattes: Option<PathBuf>,
    /// Folder of camera images, one per camera (needs --background).
    #[arg(long, requires = "background")]
    images: Option<PathBuf>,
    /// Folder of clean plates (the empty scene), one per camera.
    #[arg(long, requires = "images")]
    background: Option<PathBuf>,
    /// File name (without extension) of a camera's matte or image; `{camera}` is the
    /// camera's name.
    #[arg(long, default_value = "{camera}")]
    pattern: String,
    /// File name pattern of the clean plates.
    #[arg(long, default_value = "{camera}")]
    background_pattern: String,
    /// Grid centre in world metres, `X,Y,Z`; found from the mattes if omitted.
    #[arg(long, value_parser = parse_point, allow_hyphen_values = true)]
    center: Option<Point3<f64>>,
    /// Write only this one of the people found (0: the largest; see the list printed).
    /// Without it each is written: to --out when there is one, else to
    /// `<stem>_person<K>.npy` beside it.
    #[arg(long, conflicts_with = "center")]
    person: Option<usize>,
    /// Grid edge, metres.
    #[arg(long, default_value_t = 2.2)]
    edge: f64,
    /// Voxels a side.
    #[arg(long, default_value_t = 32)]
    res: usize,
    /// How views combine: `product`, or `robust:K` to tolerate K disagreeing cameras.
    #[arg(long, default_value = "product", value_parser = parse_combine)]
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
    /// Fewest cameras that must see a voxel.
    #[arg(long, default_value_t = 2)]
    min_views: usize,
    /// Output `.npy`; a `.json` and a `.png` are written beside it. Its folder is made if
    /// missing (not the folders above it).
    #[arg(long)]
    out: PathBuf,
}

fn parse_point(s: &str) -> Result<Point3<f64>, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("`{s}`: {e}; expected X,Y,Z in metres"))?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok(Point3::new(x, y, z)),
        _ => Err(format!(
            "`{s}`; expected three finite numbers X,Y,Z in metres"
        )),
    }
}

pub fn parse_combine(s: &str) -> Result<Combine, String> {
    if s == "product" {
        return Ok(Combine::Product);
    }
    match s.strip_prefix("robust:").map(str::parse::<usize>) {
        Some(Ok(tolerate)) => Ok(Combine::Robust { tolerate }),
        _ => Err(format!(
            "`{s}`; expected `product` or `robust:K` (K a whole number)"
        )),
    }
}

/// A matte read from a file (8-bit, borrowed as is) or made by background subtraction.
pub enum Owned {
    /// An 8-bit grey image, white = foreground.
    Grey(image::GrayImage),
    /// A soft matte.
    Soft(Matte),
}

impl Owned {
    /// Borrow as the SDK's view.
    pub fn view(&self) -> pvhpose::Result<MatteView<'_>> {
        match self {
            Owned::Grey(g) => MatteView::u8(g.as_raw(), g.width(), g.height(), g.width() as usize),
            Owned::Soft(m) => Ok(m.view()),
        }
    }
}

/// Mattes for the cameras that have files, and the rig of those cameras (fitted to the
/// files' sizes: [`Rig::fit_to_images`]).
pub fn load_mattes(rig: &Rig, args: &PvhArgs) -> CliResult<(Rig, Vec<Owned>)> {
    let mut files: Vec<ImageFile> = Vec::new();
    let mut mattes = Vec::new();
    if let Some(dir) = &args.mattes {
        for cam in rig.cameras() {
            let Some(path) = images::find(dir, &args.pattern, cam.name())? else {
                continue;
            };
            let g = images::grey(&path)?;
            files.push(ImageFile::new(cam, g.width(), g.height(), path));
            mattes.push(Owned::Grey(g));
        }
    } else if let (Some(idir), Some(bdir)) = (&args.images, &args.background) {
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default())?;
        for cam in rig.cameras() {
            let Some(ipath) = images::find(idir, &args.pattern, cam.name())? else {
                continue;
            };
            let Some(bpath) = images::find(bdir, &args.background_pattern, cam.name())? else {
                eprintln!(
                    "note: {} has an image but no clean plate; left out",
                    cam.name()
                );
                continue;
            };
            let img = images::rgb(&ipath)?;
            let bg = images::rgb(&bpath)?;
            let plate = CleanPlate::new(
                cam.name(),
                RgbImage::packed(bg.as_raw(), bg.width(), bg.height()),
            )?;
            let (m, _) = sub.subtract_matte(
                &plate,
                RgbImage::packed(img.as_raw(), img.width(), img.height()),
            )?;
            files.push(ImageFile::new(cam, img.width(), img.height(), ipath));
            mattes.push(Owned::Soft(m));
        }
    } else {
        return Err("give --mattes DIR, or --images DIR with --background DIR"
            .to_string()
            .into());
    }
    if files.is_empty() {
        return Err(format!(
            "no camera of the rig ({}) has a file named `{}` with an image extension",
            rig.names().join(", "),
            args.pattern
        )
        .into());
    }
    Ok((fit_rig(rig, &files)?, mattes))
}

/// One camera's image file as read: its size and where it came from.
pub struct ImageFile {
    camera: String,
    width: u32,
    height: u32,
    path: PathBuf,
}

impl ImageFile {
    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn new(camera: &Camera, width: u32, height: u32, path: PathBuf) -> ImageFile {
        ImageFile {
            camera: camera.name().to_string(),
            width,
            height,
            path,
        }
    }
}

/// `rig` fitted to the files ([`Rig::fit_to_images`]: the cameras that have one, each
/// resized to its file when that is a scaled copy); a refused size names the file.
pub fn fit_rig(rig: &Rig, files: &[ImageFile]) -> CliResult<Rig> {
    let sizes: Vec<(&str, u32, u32)> = files
        .iter()
        .map(|f| (f.camera.as_str(), f.width, f.height))
        .collect();
    rig.fit_to_images(&sizes).map_err(|e| {
        let file = match &e {
            pvhpose::Error::InvalidImage { camera, .. } => {
                files.iter().find(|f| &f.camera == camera)
            }
            _ => None,
        };
        match file {
            Some(f) => format!("{}: {e}", f.path.display()).into(),
            None => e.into(),
        }
    })
}

pub fn run(args: PvhArgs) -> CliResult {
    if args.out.extension().and_then(|e| e.to_str()) != Some("npy") {
        return Err(format!(
            "--out {}: expected a file name ending in .npy (the .json and .png are written beside it)",
            args.out.display()
        )
        .into());
    }
    let load = LoadArgs {
        file: args.calib.clone(),
        up: args.up,
        unit: args.unit,
        panoptic_type: None,
    };
    let full = load.load()?;
    let (rig, mattes) = load_mattes(&full, &args)?;
    let views = mattes
        .iter()
        .map(Owned::view)
        .collect::<pvhpose::Result<Vec<_>>>()?;
    if args.min_views > rig.len() {
        return Err(format!(
            "--min-views {} but only {} cameras have files; lower --min-views",
            args.min_views,
            rig.len()
        )
        .into());
    }
    let opts = PvhOptions {
        combine: args.combine,
        min_views: args.min_views,
        threads: 2,
    };
    let builder = PvhBuilder::new(&rig, opts)?;
    let centers: Vec<(Point3<f64>, PathBuf)> = match args.center {
        Some(c) => vec![(c, args.out.clone())],
        None => {
            let mut loc = Locator::new(
                &rig,
                builder.clone(),
                LocateOptions {
                    box_edge: args.edge,
                    min_volume: args.min_volume,
                    max_volume: args.max_volume,
                    min_support: args.min_support,
                    ..Default::default()
                },
            )?;
            let mut found = Vec::new();
            loc.find(&views, &mut found)?;
            if found.is_empty() {
                return Err(
                    "no person found in the capture volume; give --center X,Y,Z, or \
                     lower --min-volume or --min-support"
                        .to_string()
                        .into(),
                );
            }
            eprintln!("found {} person(s), largest first:", found.len());
            for (k, s) in found.iter().enumerate() {
                eprintln!(
                    "  person {k}: centre ({:.3}, {:.3}, {:.3}) m, {:.2} m tall, {:.3} m^3, \
                     supported by {} of {} cameras",
                    s.center.x,
                    s.center.y,
                    s.center.z,
                    s.height,
                    s.volume,
                    s.support.supporting,
                    s.support.seeing
                );
            }
            match args.person {
                Some(k) => {
                    let s = found.get(k).ok_or_else(|| {
                        format!(
                            "--person {k}, but {} person(s) were found (0 to {})",
                            found.len(),
                            found.len() - 1
                        )
                    })?;
                    vec![(s.center, args.out.clone())]
                }
                // One file per person: --out for a lone one, `<stem>_person<k>.npy` each
                // for several.
                None if found.len() == 1 => vec![(found[0].center, args.out.clone())],
                None => found
                    .iter()
                    .enumerate()
                    .map(|(k, s)| {
                        let stem = args
                            .out
                            .file_stem()
                            .map(|f| f.to_string_lossy().into_owned())
                            .unwrap_or_default();
                        (
                            s.center,
                            args.out.with_file_name(format!("{stem}_person{k}.npy")),
                        )
                    })
                    .collect(),
            }
        }
    };
    for (center, out) in centers {
        let grid = Grid::for_rig(&rig, center, args.edge, args.res)?;
        let t0 = std::time::Instant::now();
        let vol = builder.build(&grid, &views)?;
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        write_outputs(&out, &vol, &rig)?;
        let occupied = vol.data.iter().filter(|v| **v >= 0.5).count();
        println!(
            "{}^3 PVH from {} cameras in {ms:.1} ms: {occupied} voxels >= 0.5 ({:.3} m^3); wrote {}",
            args.res,
            rig.len(),
            occupied as f64 * grid.voxel_size().powi(3),
            out.display()
        );
    }
    Ok(())
}

/// Write `out` (.npy), its .json and .png siblings.
pub fn write_outputs(out: &Path, vol: &Volume, rig: &Rig) -> CliResult {
    // Its folder is made if missing, not the folders above it: a mistyped --out is
    // refused, not made (as `pvhpose::files::create_dir` makes output folders).
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        pvhpose::files::create_dir(dir)?;
    }
    pvhpose::files::check_output(out)?;
    let mut npy = Vec::new();
    ndarray_npy::WriteNpyExt::write_npy(&vol.data, &mut npy)
        .map_err(|e| format!("{}: {e}", out.display()))?;
    pvhpose::files::write(out, &npy)?;
    let g = vol.grid;
    let m = g.index_to_world_matrix();
    let r = g.rotation().matrix();
    let meta = serde_json::json!({
        "file": out.file_name().map(|f| f.to_string_lossy().to_string()),
        "layout": "[z][y][x] float32, occupancy in [0, 1]; grid z is the world's up",
        "res": g.res(),
        "edge_m": g.edge(),
        "voxel_m": g.voxel_size(),
        "center_m": [g.center().x, g.center().y, g.center().z],
        "up": rig.up().as_str(),
        "grid_to_world_rotation": (0..3).map(|i| (0..3).map(|j| r[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "index_to_world": (0..4).map(|i| (0..4).map(|j| m[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "cameras": rig.names(),
    });
    let json = out.with_extension("json");
    pvhpose::files::write(
        &json,
        (serde_json::to_string_pretty(&meta).unwrap_or_default() + "\n").as_bytes(),
    )?;
    let png = out.with_extension("png");
    crate::images::save_png(&render::overview(&vol.data.view(), 256), &png)?;
    Ok(())
}
