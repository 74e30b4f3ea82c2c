//! The scene a run, the demo or an evaluation leaves for `pvhpose view`: `scene.json`
//! (the rig's cameras, up axis, frame rate, where images and meshes are) beside the
//! frames in `people.jsonl` (one line a frame: the people and, where known, the truth,
//! the per-joint error and the engine's time). One writer for the three producers, one
//! reader for the viewer.

use std::path::{Path, PathBuf};

use pvhpose::engine::Person;
use pvhpose::skeleton::{Pose, NUM_JOINTS};
use pvhpose::Rig;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// The scene's description, in the output folder.
pub const SCENE_FILE: &str = "scene.json";
/// The frames, one JSON object a line, in the output folder.
pub const FRAMES_FILE: &str = "people.jsonl";
/// `scene.json`'s `format`.
pub const FORMAT: &str = "pvhpose-scene 1";

pub type Result<T> = std::result::Result<T, String>;

/// Where a frame's camera images are: `root` joined with `pattern`, whose `{camera}` is
/// the camera's name and `{frame}` (or `{frame:0N}`) the frame number.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Images {
    /// A folder: relative paths are relative to the output folder.
    pub root: PathBuf,
    pub pattern: String,
    /// `matte` or `image`.
    pub kind: String,
    /// The frame numbers that have images; None: every frame.
    #[serde(default)]
    pub frames: Option<Vec<u64>>,
}

/// One mesh file of one person in one frame.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct MeshFile {
    pub frame: u64,
    pub track: u64,
    /// What it is: `x1`, `x2`, `x4` (the network's volume) or `pvh` (the input hull).
    pub label: String,
    /// Relative to the output folder.
    pub path: PathBuf,
}

/// One camera as the viewer draws it (OpenCV model, world to camera `x_c = R X + t`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SceneCamera {
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub skew: f64,
    /// k1 k2 p1 p2 k3.
    pub dist: [f64; 5],
    /// Row-major.
    #[serde(rename = "R")]
    pub r: [f64; 9],
    pub t: [f64; 3],
}

impl SceneCamera {
    fn of(c: &pvhpose::Camera) -> SceneCamera {
        let k = c.intrinsics();
        let m = c.rotation().matrix();
        let t = c.translation();
        SceneCamera {
            name: c.name().to_string(),
            width: c.width(),
            height: c.height(),
            fx: k.fx,
            fy: k.fy,
            cx: k.cx,
            cy: k.cy,
            skew: k.skew,
            dist: c.distortion().to_opencv(),
            r: [
                m[(0, 0)],
                m[(0, 1)],
                m[(0, 2)],
                m[(1, 0)],
                m[(1, 1)],
                m[(1, 2)],
                m[(2, 0)],
                m[(2, 1)],
                m[(2, 2)],
            ],
            t: [t.x, t.y, t.z],
        }
    }
}

/// `scene.json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Scene {
    pub format: String,
    pub title: String,
    /// `run`, `demo` or `eval`.
    pub source: String,
    pub fps: f64,
    /// The world's up axis, a unit vector.
    pub up: [f64; 3],
    pub cameras: Vec<SceneCamera>,
    #[serde(default)]
    pub images: Option<Images>,
    #[serde(default)]
    pub meshes: Vec<MeshFile>,
}

impl Scene {
    /// A scene of `rig`'s cameras.
    pub fn new(title: impl Into<String>, source: &str, fps: f64, rig: &Rig) -> Scene {
        let up = rig.up().vector();
        Scene {
            format: FORMAT.to_string(),
            title: title.into(),
            source: source.to_string(),
            fps,
            up: [up.x, up.y, up.z],
            cameras: rig.cameras().iter().map(SceneCamera::of).collect(),
            images: None,
            meshes: Vec::new(),
        }
    }

    /// Writes `dir/scene.json` (whole or not at all).
    pub fn save(&self, dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(|e| e.to_string())? + "\n";
        pvhpose::files::write(dir.join(SCENE_FILE), text.as_bytes()).map_err(|e| e.to_string())
    }

    /// Reads `dir/scene.json`, checking what the viewer relies on.
    pub fn load(dir: &Path) -> Result<Scene> {
        let path = dir.join(SCENE_FILE);
        let text =
            pvhpose::files::read_to_string(&path, pvhpose::files::Limit::Text).map_err(|e| {
                format!(
                    "{e} (is {} what `pvhpose run`, `demo` or `eval` wrote?)",
                    dir.display()
                )
            })?;
        let s: Scene =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        if s.format != FORMAT {
            return Err(format!(
                "{}: format `{}`; expected `{FORMAT}`",
                path.display(),
                s.format
            ));
        }
        if !(s.fps.is_finite() && s.fps > 0.0 && s.fps <= 1000.0) {
            return Err(format!(
                "{}: fps {}; expected 0 to 1000",
                path.display(),
                s.fps
            ));
        }
        let n = (s.up[0].powi(2) + s.up[1].powi(2) + s.up[2].powi(2)).sqrt();
        if n.is_nan() || (n - 1.0).abs() >= 1e-6 {
            return Err(format!(
                "{}: up {:?}; expected a unit vector",
                path.display(),
                s.up
            ));
        }
        for m in &s.meshes {
            crate::paths::check_inside("mesh path", &m.path.to_string_lossy())?;
        }
        if let Some(im) = &s.images {
            crate::paths::check_inside("image pattern", &im.pattern)?;
        }
        Ok(s)
    }
}

/// `pattern`'s file name for `camera` and `frame` (`{camera}`, `{frame}`, `{frame:0N}`).
pub fn pattern_name(pattern: &str, camera: &str, frame: u64) -> String {
    let mut out = pattern
        .replace("{camera}", camera)
        .replace("{frame}", &frame.to_string());
    while let Some(start) = out.find("{frame:0") {
        let Some(len) = out[start..].find('}') else {
            break;
        };
        let width: usize = out[start + 8..start + len].parse().unwrap_or(0);
        out.replace_range(start..start + len + 1, &format!("{frame:0width$}"));
    }
    out
}

/// A matte (foreground probabilities, row-major) as an 8-bit grey PNG.
pub fn save_matte_png(path: &Path, matte: &[f32], width: u32, height: u32) -> Result<()> {
    if matte.len() != width as usize * height as usize {
        return Err(format!(
            "{}: {} matte values; expected {width}x{height}",
            path.display(),
            matte.len()
        ));
    }
    let grey = image::GrayImage::from_fn(width, height, |x, y| {
        let v = matte[(y * width + x) as usize];
        image::Luma([(v.clamp(0.0, 1.0) * 255.0).round() as u8])
    });
    let mut bytes = Vec::new();
    grey.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("{}: {e}", path.display()))?;
    pvhpose::files::write(path, &bytes).map_err(|e| e.to_string())
}

/// One person in a frame line.
pub fn person_json(p: &Person) -> Value {
    json!({
        "track": p.track_id,
        "frames_tracked": p.frames_tracked,
        "joints": p.joints,
        "joints_raw": p.joints_raw,
        "sides_swapped": p.sides_swapped,
        "joints_smoothed": p.joints_smoothed,
        "quality": p.quality,
        "joint_quality": p.joint_quality,
        "box": {
            "center_m": [p.grid.center().x, p.grid.center().y, p.grid.center().z],
            "edge_m": p.grid.edge(),
        },
    })
}

/// The truth of a frame (demo, eval) and the per-joint error of the person matched to it
/// (millimetres; None when nobody was matched).
pub struct Truth<'a> {
    pub joints: &'a Pose,
    pub error_mm: Option<[f64; NUM_JOINTS]>,
}

/// Per-joint distance between `a` and `b`, millimetres.
pub fn joint_errors_mm(a: &Pose, b: &Pose) -> [f64; NUM_JOINTS] {
    let mut e = [0.0; NUM_JOINTS];
    for (k, (p, q)) in a.iter().zip(b).enumerate() {
        let d2: f64 = p
            .iter()
            .zip(q)
            .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
            .sum();
        e[k] = (d2.sqrt() * 1e4).round() / 10.0;
    }
    e
}

/// One frame's line of `people.jsonl`: its number, the cameras absent, the people, the
/// engine's seconds and the truth where there is one.
pub fn frame_json(
    frame: u64,
    absent: &[&str],
    people: &[Person],
    seconds: Option<f64>,
    truth: Option<Truth<'_>>,
) -> Value {
    let mut v = json!({
        "frame": frame,
        "absent": absent,
        "people": people.iter().map(person_json).collect::<Vec<_>>(),
    });
    if let Some(s) = seconds {
        v["seconds"] = json!((s * 1e6).round() / 1e6);
    }
    if let Some(t) = truth {
        v["truth"] = json!(t.joints);
        if let Some(e) = t.error_mm {
            v["error_mm"] = json!(e);
        }
    }
    v
}

/// One person read back: what the viewer draws.
#[derive(Clone, Debug, Deserialize)]
pub struct PersonLine {
    pub track: u64,
    pub joints: Pose,
    #[serde(default)]
    pub quality: Option<f32>,
}

/// One frame read back.
#[derive(Clone, Debug, Deserialize)]
pub struct FrameLine {
    pub frame: u64,
    #[serde(default)]
    pub people: Vec<PersonLine>,
    #[serde(default)]
    pub seconds: Option<f64>,
    #[serde(default)]
    pub truth: Option<Pose>,
    #[serde(default)]
    pub error_mm: Option<[f64; NUM_JOINTS]>,
}

/// Reads `dir/people.jsonl`; an error names the line.
pub fn load_frames(dir: &Path) -> Result<Vec<FrameLine>> {
    let path = dir.join(FRAMES_FILE);
    let text = pvhpose::files::read_to_string(&path, pvhpose::files::Limit::Results)
        .map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let f: FrameLine = serde_json::from_str(line)
            .map_err(|e| format!("{} line {}: {e}", path.display(), i + 1))?;
        let finite = f
            .people
            .iter()
            .flat_map(|p| p.joints.iter())
            .chain(f.truth.iter().flatten())
            .flatten()
            .all(|v| v.is_finite());
        if !finite {
            return Err(format!(
                "{} line {}: a joint that is not a finite number",
                path.display(),
                i + 1
            ));
        }
        out.push(f);
    }
    Ok(out)
}
