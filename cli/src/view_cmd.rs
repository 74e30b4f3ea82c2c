//! `pvhpose view DIR`: a self-contained 3D page of what `pvhpose run`, `demo` or `eval`
//! wrote (`DIR/view/index.html`, opening from the file system, nothing fetched), and with
//! `--serve` a server for it on 127.0.0.1. The page is `viewer/` (three.js, bundled);
//! this file turns the scene (`pvhpose_cli::scene`) into the page's data.

use std::path::{Path, PathBuf};

use base64::Engine as _;
use clap::Args;
use pvhpose::mesh::Mesh;
use pvhpose::skeleton::{BONES, JOINTS, NUM_JOINTS};
use pvhpose_cli::scene::{self, FrameLine, Scene};
use serde_json::json;

use crate::CliResult;

/// The page and its script, built from `viewer/` (see viewer/README.md).
const INDEX_HTML: &str = include_str!("../../viewer/index.html");
const VIEWER_JS: &str = include_str!("../../viewer/dist/pvhpose-viewer.js");

#[derive(Args)]
pub struct ViewArgs {
    /// What `pvhpose run`, `pvhpose demo` or `pvhpose eval` wrote (a folder with
    /// scene.json, or an evaluation's folder of one per split).
    dir: PathBuf,
    /// Serve the page on 127.0.0.1 after writing it (until interrupted).
    #[arg(long)]
    serve: bool,
    /// Port for --serve (0: any free port; the one taken is printed).
    #[arg(long, default_value_t = 8765)]
    port: u16,
}

pub fn run(a: ViewArgs) -> CliResult {
    let dirs = scene_dirs(&a.dir)?;
    for d in &dirs {
        let page = write_view(d)?;
        println!("wrote {}", page.display());
    }
    if a.serve {
        serve(&dirs[0], a.port)?;
    }
    Ok(())
}

/// `dir` itself when it holds a scene; else its sub-folders that do (an evaluation's).
fn scene_dirs(dir: &Path) -> CliResult<Vec<PathBuf>> {
    if dir.join(scene::SCENE_FILE).is_file() {
        return Ok(vec![dir.to_path_buf()]);
    }
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join(scene::SCENE_FILE).is_file())
        .collect();
    found.sort();
    if found.is_empty() {
        return Err(format!(
            "{}: no {} in it or in its folders; expected what `pvhpose run`, `pvhpose demo` \
             or `pvhpose eval` wrote",
            dir.display(),
            scene::SCENE_FILE
        )
        .into());
    }
    Ok(found)
}

fn b64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

fn f32s(v: &[f32]) -> String {
    b64(&v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>())
}

fn u32s(v: &[u32]) -> String {
    b64(&v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>())
}

/// The page's `window.PVHPOSE_SCENE` (the contract in viewer/README.md).
fn page_data(
    s: &Scene,
    frames: &[FrameLine],
    mesh_scripts: &[(usize, u64, String, String)],
) -> serde_json::Value {
    let n = frames.len();
    let mut offsets = Vec::with_capacity(n + 1);
    let (mut track, mut joints, mut quality) = (Vec::new(), Vec::new(), Vec::new());
    offsets.push(0u32);
    for f in frames {
        for p in &f.people {
            track.push(p.track as u32);
            joints.extend(p.joints.iter().flatten());
            quality.push(p.quality.unwrap_or(f32::NAN));
        }
        offsets.push(track.len() as u32);
    }
    let has_truth = frames.iter().any(|f| f.truth.is_some());
    let truth = has_truth.then(|| {
        let v: Vec<f32> = frames
            .iter()
            .flat_map(|f| match &f.truth {
                Some(t) => t.iter().flatten().copied().collect::<Vec<_>>(),
                None => vec![f32::NAN; NUM_JOINTS * 3],
            })
            .collect();
        json!({ "joints": f32s(&v) })
    });
    let has_error = frames.iter().any(|f| f.error_mm.is_some());
    let error = has_error.then(|| {
        let v: Vec<f32> = frames
            .iter()
            .flat_map(|f| match &f.error_mm {
                Some(e) => e.iter().map(|&x| x as f32).collect::<Vec<_>>(),
                None => vec![f32::NAN; NUM_JOINTS],
            })
            .collect();
        f32s(&v)
    });
    let has_seconds = frames.iter().any(|f| f.seconds.is_some());
    let seconds = has_seconds.then(|| {
        f32s(
            &frames
                .iter()
                .map(|f| f.seconds.map_or(f32::NAN, |s| s as f32))
                .collect::<Vec<_>>(),
        )
    });
    let images = s.images.as_ref().map(|im| {
        let base = if im.root.as_os_str().is_empty() {
            "../".to_string()
        } else if im.root.is_absolute() {
            format!("file://{}/", im.root.display())
        } else {
            format!("../{}/", im.root.display())
        };
        json!({
            "base": base,
            "pattern": im.pattern,
            "kind": im.kind,
            "frames": match &im.frames { Some(f) => json!(f), None => json!("all") },
        })
    });
    json!({
        "format": "pvhpose-view 1",
        "title": s.title,
        "source": s.source,
        "fps": s.fps,
        "up": s.up,
        "joint_names": JOINTS,
        "bones": BONES.iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>(),
        "cameras": s.cameras,
        "images": images,
        "frames": n,
        "frame_ids": u32s(&frames.iter().map(|f| f.frame as u32).collect::<Vec<_>>()),
        "seconds": seconds,
        "people": {
            "offsets": u32s(&offsets),
            "track": u32s(&track),
            "joints": f32s(&joints),
            "quality": f32s(&quality),
        },
        "truth": truth,
        "error_mm": error,
        "meshes": mesh_scripts.iter().map(|(i, t, label, script)| json!({
            "frame": i, "track": t, "label": label, "script": script,
        })).collect::<Vec<_>>(),
    })
}

/// Writes `dir/view/`: the page, its script, its data and one script per mesh.
pub fn write_view(dir: &Path) -> CliResult<PathBuf> {
    let s = Scene::load(dir)?;
    let frames = scene::load_frames(dir)?;
    if frames.is_empty() {
        return Err(format!("{}: no frames in {}", dir.display(), scene::FRAMES_FILE).into());
    }
    if frames.len() > u32::MAX as usize {
        return Err("more frames than the page can index".into());
    }
    let view = dir.join("view");
    pvhpose::files::create_dir(&view)?;
    let mut scripts = Vec::new();
    if !s.meshes.is_empty() {
        pvhpose::files::create_dir(view.join("meshes"))?;
    }
    for m in &s.meshes {
        let Some(index) = frames.iter().position(|f| f.frame == m.frame) else {
            eprintln!(
                "note: mesh {} is of frame {}, which {} does not hold; left out",
                m.path.display(),
                m.frame,
                scene::FRAMES_FILE
            );
            continue;
        };
        let mesh = Mesh::read_ply(&dir.join(&m.path))?;
        let stem = m
            .path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| format!("mesh{}", scripts.len()));
        let script = format!("meshes/{stem}.js");
        let positions: Vec<f32> = mesh.vertices.iter().flatten().copied().collect();
        let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
        let text = format!(
            "PVHPOSE_MESH({}, {{positions: \"{}\", indices: \"{}\"}});\n",
            json!(script),
            f32s(&positions),
            u32s(&indices)
        );
        pvhpose::files::write(view.join(&script), text.as_bytes())?;
        scripts.push((index, m.track, m.label.clone(), script));
    }
    let data = page_data(&s, &frames, &scripts);
    // `</` never appears in JSON of numbers and base64, but a title could hold it.
    let text = format!(
        "window.PVHPOSE_SCENE = {};\n",
        data.to_string().replace("</", "<\\/")
    );
    pvhpose::files::write(view.join("data.js"), text.as_bytes())?;
    pvhpose::files::write(view.join("pvhpose-viewer.js"), VIEWER_JS.as_bytes())?;
    let page = view.join("index.html");
    pvhpose::files::write(&page, INDEX_HTML.as_bytes())?;
    Ok(page)
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("json") | Some("jsonl") => "application/json",
        Some("png") => "image/png",
        Some("jpg") | Some("jpeg") => "image/jpeg",
        Some("ply") => "application/octet-stream",
        _ => "application/octet-stream",
    }
}

/// The file a request names: under `dir`, or under the inputs' folder for `/input/`;
/// None for anything that would leave them.
fn resolve(dir: &Path, inputs: Option<&Path>, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("");
    let path = percent_decode(path)?;
    let rel = path.trim_start_matches('/');
    if rel.split('/').any(|c| c == ".." || c.contains('\\')) {
        return None;
    }
    match rel.strip_prefix("input/") {
        Some(r) => inputs.map(|i| i.join(r)),
        None if rel.is_empty() => Some(dir.join("view/index.html")),
        None => Some(dir.join(rel)),
    }
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Serves `dir` (its `view/` page) on 127.0.0.1 until the process is stopped.
fn serve(dir: &Path, port: u16) -> CliResult {
    let s = Scene::load(dir)?;
    let inputs = s
        .images
        .as_ref()
        .filter(|i| i.root.is_absolute())
        .map(|i| i.root.clone());
    let server = tiny_http::Server::http(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    let port = server
        .server_addr()
        .to_ip()
        .map(|a| a.port())
        .unwrap_or(port);
    println!("serving http://127.0.0.1:{port}/view/index.html (Ctrl-C to stop)");
    use std::io::Write as _;
    let _ = std::io::stdout().flush();
    for req in server.incoming_requests() {
        let file = (req.method() == &tiny_http::Method::Get)
            .then(|| resolve(dir, inputs.as_deref(), req.url()))
            .flatten();
        let bytes = file
            .as_ref()
            .and_then(|f| pvhpose::files::read(f, pvhpose::files::Limit::Results).ok());
        let response = match (file, bytes) {
            (Some(f), Some(b)) => {
                let header = tiny_http::Header::from_bytes("Content-Type", content_type(&f))
                    .map_err(|_| "a bad header")?;
                tiny_http::Response::from_data(b).with_header(header)
            }
            _ => tiny_http::Response::from_data(b"not found".to_vec()).with_status_code(404),
        };
        // A client that went away is its own business.
        let _ = req.respond(response);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_stay_inside_the_folder() {
        let d = Path::new("/out/run");
        let i = Some(Path::new("/rec"));
        assert_eq!(
            resolve(d, i, "/view/index.html"),
            Some(d.join("view/index.html"))
        );
        assert_eq!(resolve(d, i, "/"), Some(d.join("view/index.html")));
        assert_eq!(
            resolve(d, i, "/input/c0/000001.png?x=1"),
            Some(PathBuf::from("/rec/c0/000001.png"))
        );
        assert_eq!(resolve(d, None, "/input/c0/1.png"), None);
        assert_eq!(resolve(d, i, "/../etc/passwd"), None);
        assert_eq!(resolve(d, i, "/view/%2e%2e/%2e%2e/etc/passwd"), None);
        assert_eq!(resolve(d, i, "/input/../../etc/passwd"), None);
        assert_eq!(resolve(d, i, "/bad%zz"), None);
    }
}
