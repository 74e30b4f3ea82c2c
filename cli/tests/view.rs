//! `pvhpose view` in a real browser: headless Chromium (Debian's `chromium`, installed by
//! test.sh) opens the page written for a bundled demo result (tests/data/view-demo) and
//! the test reads the rendered screenshot. The canvas is not blank; the pixels of the
//! skeleton are where the page's own camera (its view-projection matrix, from the probe)
//! puts that frame's joints, as this test projects them from `people.jsonl` itself;
//! scrubbing to another frame moves them; a camera's panel opens; no console errors. Also
//! `--serve` (what it serves and refuses) and bad inputs.
//!
//! Without Chromium the browser tests are skipped with a note, unless
//! PVHPOSE_REQUIRE_CHROMIUM=1 (test.sh sets it), which makes its absence a failure.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

const WIDTH: u32 = 1000;
const HEIGHT: u32 = 700;

fn pvhpose(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pvhpose"))
        .args(args)
        .output()
        .expect("run pvhpose")
}

/// A fresh folder, removed when the test ends (passed or not).
fn tmp(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("pvhpose-view-{name}-"))
        .tempdir()
        .unwrap()
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// The bundled demo result, copied and viewed: the page's path.
fn demo_page(name: &str) -> (tempfile::TempDir, PathBuf) {
    let fixture = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/view-demo");
    let dir = tmp(name);
    copy_dir(&fixture, dir.path());
    let o = pvhpose(&["view", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = dir.path().join("view/index.html");
    assert!(page.is_file());
    (dir, page)
}

fn chromium() -> Option<PathBuf> {
    let p = PathBuf::from("/usr/bin/chromium");
    if p.is_file() {
        return Some(p);
    }
    assert!(
        std::env::var("PVHPOSE_REQUIRE_CHROMIUM").as_deref() != Ok("1"),
        "PVHPOSE_REQUIRE_CHROMIUM=1 and /usr/bin/chromium is missing (apt-get install chromium)"
    );
    eprintln!("note: no /usr/bin/chromium; the browser tests are skipped");
    None
}

/// Chromium headless on `url` with `extra` flags: (stdout, stderr). Software WebGL
/// (SwiftShader); no network of its own (this machine has none).
fn browse(chrome: &Path, url: &str, extra: &[&str]) -> (String, String) {
    // A profile of its own per browser: tests run in parallel.
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let profile = tmp(&format!("profile-{n}"));
    let o = Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            &format!("--window-size={WIDTH},{HEIGHT}"),
            &format!("--user-data-dir={}", profile.path().display()),
        ])
        .args(extra)
        .arg(url)
        .stdin(Stdio::null())
        .output()
        .expect("run chromium");
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The page's console messages at error level, from Chromium's log.
fn console_errors(log: &str) -> Vec<String> {
    log.lines()
        .filter(|l| l.contains("CONSOLE") || l.contains(":CONSOLE("))
        .filter(|l| {
            let l = l.to_lowercase();
            l.contains("error") || l.contains("uncaught") || l.contains("warn")
        })
        .map(str::to_string)
        .collect()
}

/// The probe the page writes with `?probe=1`, from the dumped DOM.
fn probe(chrome: &Path, page: &Path, query: &str) -> Value {
    dump(chrome, page, query).0
}

/// The probe and the DOM after load.
fn dump(chrome: &Path, page: &Path, query: &str) -> (Value, String) {
    let url = format!("file://{}?probe=1&{query}", page.display());
    let (dom, log) = browse(chrome, &url, &["--dump-dom", "--virtual-time-budget=3000"]);
    let errs = console_errors(&log);
    assert!(errs.is_empty(), "console errors: {errs:#?}");
    let start = dom.find("<pre id=\"probe\"").unwrap_or_else(|| {
        panic!(
            "no probe element for {query}: {} bytes of DOM, log:\n{log}",
            dom.len()
        )
    });
    let start = start + dom[start..].find('>').unwrap() + 1;
    let end = start + dom[start..].find("</pre>").unwrap();
    let text = dom[start..end]
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    let v: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}"));
    assert_eq!(
        v["errors"].as_array().map(Vec::len),
        Some(0),
        "page errors: {}",
        v["errors"]
    );
    (v, dom)
}

/// The opening tag of the element with `id` in `dom`.
fn tag<'a>(dom: &'a str, id: &str) -> &'a str {
    let at = dom
        .find(&format!("id=\"{id}\""))
        .unwrap_or_else(|| panic!("no #{id}"));
    let start = dom[..at].rfind('<').unwrap();
    let end = at + dom[at..].find('>').unwrap();
    &dom[start..=end]
}

fn screenshot(chrome: &Path, page: &Path, query: &str, name: &str) -> image::RgbImage {
    let shot = tmp(name);
    let png = shot.path().join("shot.png");
    let url = format!("file://{}?probe=1&{query}", page.display());
    let (_, log) = browse(
        chrome,
        &url,
        &[
            &format!("--screenshot={}", png.display()),
            "--virtual-time-budget=3000",
        ],
    );
    let errs = console_errors(&log);
    assert!(errs.is_empty(), "console errors: {errs:#?}");
    image::open(&png).expect("a screenshot").to_rgb8()
}

/// The frames' people as the test reads them from `people.jsonl` (not through the page).
fn joints_of(dir: &Path, index: usize) -> Vec<[f64; 3]> {
    let text = std::fs::read_to_string(dir.join("people.jsonl")).unwrap();
    let line: Value = serde_json::from_str(text.lines().nth(index).unwrap()).unwrap();
    line["people"][0]["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| {
            let a = j.as_array().unwrap();
            [
                a[0].as_f64().unwrap(),
                a[1].as_f64().unwrap(),
                a[2].as_f64().unwrap(),
            ]
        })
        .collect()
}

/// Screenshot pixel of world point `x` through the probe's matrix (column-major) and
/// canvas rectangle.
fn project(probe: &Value, x: [f64; 3]) -> (f64, f64) {
    let m: Vec<f64> = probe["view_projection"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(m.len(), 16);
    let c = |r: usize| m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r];
    let (cx, cy, cw) = (c(0), c(1), c(3));
    assert!(cw > 0.0, "behind the camera");
    let rect = &probe["canvas"];
    let f = |k: &str| rect[k].as_f64().unwrap();
    (
        f("left") + (cx / cw + 1.0) / 2.0 * f("width"),
        f("top") + (1.0 - cy / cw) / 2.0 * f("height"),
    )
}

fn near(a: [u8; 3], b: [u8; 3], tol: i32) -> bool {
    a.iter()
        .zip(&b)
        .all(|(x, y)| (*x as i32 - *y as i32).abs() <= tol)
}

/// Whether a pixel of colour `c` is within `r` pixels of (x, y).
fn colour_near(img: &image::RgbImage, (x, y): (f64, f64), c: [u8; 3], r: i64) -> bool {
    let (x, y) = (x.round() as i64, y.round() as i64);
    (-r..=r).any(|dy| {
        (-r..=r).any(|dx| {
            let (px, py) = (x + dx, y + dy);
            px >= 0
                && py >= 0
                && (px as u32) < img.width()
                && (py as u32) < img.height()
                && near(img.get_pixel(px as u32, py as u32).0, c, 40)
        })
    })
}

fn track_colour(probe: &Value) -> [u8; 3] {
    let c = probe["people"][0]["color"]
        .as_array()
        .expect("the person's colour");
    [0, 1, 2].map(|k| c[k].as_u64().unwrap() as u8)
}

#[test]
fn the_skeleton_is_drawn_where_the_pages_camera_projects_the_joints_and_scrubbing_moves_it() {
    let Some(chrome) = chromium() else { return };
    let (dir, page) = demo_page("skeleton");
    let dir = dir.path();
    let mut seen = Vec::new();
    for (index, name) in [(2usize, "a"), (18, "b")] {
        // Both pages framed on frame 10's person, so that the view is the same.
        let q = format!("frame={index}&focus=people&focus_at=10");
        let p = probe(&chrome, &page, &q);
        assert_eq!(p["frame"].as_u64(), Some(index as u64));
        let img = screenshot(&chrome, &page, &q, name);
        assert_eq!((img.width(), img.height()), (WIDTH, HEIGHT));
        // Not blank: many colours, not one.
        let bg = img.get_pixel(WIDTH / 2, HEIGHT / 2 - 200).0;
        let differing = img.pixels().filter(|p| !near(p.0, bg, 8)).count();
        assert!(
            differing > 5_000,
            "{differing} pixels differ from the background"
        );
        let colour = track_colour(&p);
        let joints = joints_of(dir, index);
        let at: Vec<(f64, f64)> = joints.iter().map(|&j| project(&p, j)).collect();
        let hits = at
            .iter()
            .filter(|&&q| colour_near(&img, q, colour, 2))
            .count();
        assert!(
            hits >= 24,
            "frame {index}: {hits} of 26 joints have the track's colour {colour:?} where the \
             page's camera puts them"
        );
        seen.push((img, at, colour));
    }
    // Scrubbing moved the skeleton (the legs swing; the tired walk barely moves the
    // pelvis in these frames), and where a joint was in the first frame the second
    // picture has no skeleton.
    let (ref img_b, ref at_b, colour) = seen[1];
    let (_, ref at_a, _) = seen[0];
    let moved = at_a
        .iter()
        .zip(at_b)
        .map(|(a, b)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt())
        .fold(0.0, f64::max);
    println!("largest joint move between frames 2 and 18: {moved:.1} px");
    assert!(
        moved > 10.0,
        "no joint moved more than {moved:.1} px between frames 2 and 18"
    );
    // Where frame 2's joints were, away from frame 18's, frame 18's picture has no
    // skeleton (a bone may pass near one such place, not near all).
    let far_from_b: Vec<_> = at_a
        .iter()
        .filter(|a| {
            at_b.iter()
                .all(|b| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt() > 8.0)
        })
        .collect();
    assert!(
        !far_from_b.is_empty(),
        "frame 2's joints all lie near frame 18's"
    );
    let empty = far_from_b
        .iter()
        .filter(|&&&a| !colour_near(img_b, a, colour, 1))
        .count();
    assert!(
        empty * 2 >= far_from_b.len(),
        "frame 18's picture still has the skeleton at {} of frame 2's {} joints away from it",
        far_from_b.len() - empty,
        far_from_b.len()
    );
}

#[test]
fn a_cameras_panel_shows_its_matte_at_that_frame() {
    let Some(chrome) = chromium() else { return };
    let (_dir, page) = demo_page("panel");
    let (_, dom) = dump(&chrome, &page, "frame=10&camera=ring8_0");
    let panel = tag(&dom, "panel");
    assert!(!panel.contains("hidden"), "{panel}");
    assert!(dom.contains("ring8_0"));
    let img = tag(&dom, "pimg");
    assert!(
        img.contains("mattes/ring8_0/000010.png") && !img.contains("hidden"),
        "{img}"
    );
    // A frame without an image says so, without a failed load (no console error).
    let (_, dom) = dump(&chrome, &page, "frame=11&camera=ring8_0");
    let none = tag(&dom, "pnone");
    assert!(!none.contains("hidden"), "{none}");
    assert!(tag(&dom, "pimg").contains("hidden"));
}

#[test]
fn serve_gives_the_page_and_refuses_paths_outside_the_folder() {
    let (dir, _) = demo_page("serve");
    let dir = dir.path();
    let mut child = Command::new(env!("CARGO_BIN_EXE_pvhpose"))
        .args(["view", dir.to_str().unwrap(), "--serve", "--port", "0"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    let mut port = None;
    let mut line = String::new();
    while port.is_none() && out.read_line(&mut line).unwrap() > 0 {
        if let Some(rest) = line.split("http://127.0.0.1:").nth(1) {
            port = rest.split('/').next().and_then(|p| p.parse::<u16>().ok());
        }
        line.clear();
    }
    let port = port.expect("the port printed");
    let get = |path: &str| {
        let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
        write!(
            s,
            "GET {path} HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut r = String::new();
        let mut bytes = Vec::new();
        s.read_to_end(&mut bytes).unwrap();
        r.push_str(&String::from_utf8_lossy(&bytes));
        r
    };
    let page = get("/view/index.html");
    let data = get("/view/data.js");
    let matte = get("/mattes/ring8_0/000010.png");
    let outside = get("/../../etc/passwd");
    let encoded = get("/view/%2e%2e/%2e%2e/%2e%2e/etc/passwd");
    let _ = child.kill();
    let _ = child.wait();
    assert!(page.starts_with("HTTP/1.1 200"), "{page}");
    assert!(page.contains("<html"));
    assert!(data.contains("window.PVHPOSE_SCENE"));
    assert!(
        matte.contains("image/png"),
        "{}",
        &matte[..200.min(matte.len())]
    );
    assert!(outside.starts_with("HTTP/1.1 404"), "{outside}");
    assert!(encoded.starts_with("HTTP/1.1 404"), "{encoded}");
}

#[test]
fn bad_scenes_are_refused_with_what_was_expected() {
    let empty = tmp("empty");
    let o = pvhpose(&["view", empty.path().to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("no scene.json"));
    // A mesh path that leaves the folder.
    let (dir, _) = demo_page("bad-mesh");
    let dir = dir.path();
    let text = std::fs::read_to_string(dir.join("scene.json")).unwrap();
    let bad = text.replace("meshes/frame000019", "../../frame000019");
    std::fs::write(dir.join("scene.json"), bad).unwrap();
    let o = pvhpose(&["view", dir.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("leaves the folder"),
        "{o:?}"
    );
    // A frame line that is not one.
    let (dir, _) = demo_page("bad-line");
    let dir = dir.path();
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .open(dir.join("people.jsonl"))
        .unwrap();
    writeln!(
        f,
        "{{\"frame\": 99, \"people\": [{{\"track\": 1, \"joints\": [1, 2]}}]}}"
    )
    .unwrap();
    let o = pvhpose(&["view", dir.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("line 21"),
        "{o:?}"
    );
}

/// Large inputs: a 10,000-frame run of four people (the bundled scene's cameras, people
/// walking in circles), its load time and the time per rendered frame in the page, as
/// the page measures them (`?bench=`). Timings, so not part of the suite:
/// `cargo test -p pvhpose-cli --test view -- --ignored --nocapture`.
#[test]
#[ignore]
fn ten_thousand_frames_of_four_people_load_and_play() {
    let Some(chrome) = chromium() else { return };
    let fixture = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/view-demo");
    let scratch = tmp("large");
    let dir = scratch.path();
    let mut scene: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture.join("scene.json")).unwrap())
            .unwrap();
    scene["meshes"] = serde_json::json!([]);
    scene["images"] = Value::Null;
    std::fs::write(dir.join("scene.json"), scene.to_string()).unwrap();
    let base = joints_of(&fixture, 0);
    let mut lines = String::new();
    for f in 0..10_000u64 {
        let people: Vec<Value> = (0..4u64)
            .map(|k| {
                let a = f as f64 / 60.0 + k as f64 * std::f64::consts::FRAC_PI_2;
                let (dx, dy) = (1.5 * a.cos() - base[0][0], 1.5 * a.sin() - base[0][1]);
                let joints: Vec<[f64; 3]> =
                    base.iter().map(|j| [j[0] + dx, j[1] + dy, j[2]]).collect();
                serde_json::json!({"track": k + 1, "joints": joints, "quality": 0.9})
            })
            .collect();
        lines += &serde_json::json!({"frame": f, "people": people, "seconds": 0.02}).to_string();
        lines.push('\n');
    }
    std::fs::write(dir.join("people.jsonl"), lines).unwrap();
    let t = std::time::Instant::now();
    let o = pvhpose(&["view", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let write_s = t.elapsed().as_secs_f64();
    let page = dir.join("view/index.html");
    let p = probe(&chrome, &page, "frame=5000&bench=600");
    let load = p["load_ms"].as_f64().unwrap();
    let per = p["bench_ms_per_frame"].as_f64().unwrap();
    let size = std::fs::metadata(dir.join("view/data.js")).unwrap().len();
    println!(
        "10,000 frames x 4 people: pvhpose view {write_s:.1} s, data.js {:.1} MB; page loaded in \
         {load:.0} ms, {per:.2} ms a rendered frame ({:.0} fps)",
        size as f64 / 1e6,
        1e3 / per
    );
    assert!(load < 5000.0, "loaded in {load} ms");
    assert!(per < 1000.0 / 30.0, "{per} ms a frame");
}
