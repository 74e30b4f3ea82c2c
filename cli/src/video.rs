//! Per-camera video files (`{camera}.mp4` and the like), decoded by the `ffmpeg` program
//! into raw frames on a pipe: pvhpose links no codec, and users who have video have
//! ffmpeg or can install it.

use std::io::Read;
use std::path::Path;
use std::process::{Child, ChildStdout, Command, Stdio};

use crate::CliResult;

/// Extensions read as video.
pub const EXTENSIONS: [&str; 6] = ["mp4", "mov", "avi", "mkv", "webm", "m4v"];

/// Whether a pattern names video files.
pub fn is_video(pattern: &str) -> bool {
    Path::new(pattern)
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}

fn missing(program: &str, path: &Path) -> String {
    format!(
        "{}: reading video needs the `{program}` program, which is not installed (Debian and \
         Ubuntu: `apt install ffmpeg`; macOS: `brew install ffmpeg`); or give one image per \
         frame (`--pattern '{{camera}}/{{frame:06}}'`)",
        path.display()
    )
}

/// Width, height and frame count (None when the container does not say) of `path`.
pub fn probe(path: &Path) -> CliResult<(u32, u32, Option<u64>)> {
    // ffprobe and ffmpeg would wait on a FIFO or read a device for ever: regular files
    // only, as everything else pvhpose reads (`pvhpose::files`).
    let meta = std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!(
            "{}: not a regular file; expected a video file",
            path.display()
        )
        .into());
    }
    let out = Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-select_streams",
            "v:0",
            "-show_entries",
            "stream=width,height,nb_frames",
            "-of",
            "csv=p=0",
        ])
        .arg(path)
        .output()
        .map_err(|_| missing("ffprobe", path))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let fields: Vec<&str> = text.trim().split(',').collect();
    let num = |i: usize| fields.get(i).and_then(|v| v.trim().parse::<u64>().ok());
    match (out.status.success(), num(0), num(1)) {
        (true, Some(w), Some(h)) if w > 0 && h > 0 => {
            Ok((w as u32, h as u32, num(2).or_else(|| count_packets(path))))
        }
        _ => Err(format!(
            "{}: not a video ffprobe can read: {}",
            path.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )
        .into()),
    }
}

/// The video stream's packet count (a frame each), for containers whose header does
/// not say (Matroska): read from the container without decoding.
fn count_packets(path: &Path) -> Option<u64> {
    let out = Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-select_streams",
            "v:0",
            "-count_packets",
            "-show_entries",
            "stream=nb_read_packets",
            "-of",
            "csv=p=0",
        ])
        .arg(path)
        .output()
        .ok()?;
    String::from_utf8_lossy(&out.stdout)
        .trim()
        .trim_end_matches(',')
        .parse()
        .ok()
}

/// One camera's video, decoded frame by frame.
pub struct VideoReader {
    child: Child,
    stdout: ChildStdout,
    frame_bytes: usize,
    /// The number of the frame the next read returns.
    next: u64,
    done: bool,
}

impl VideoReader {
    /// Start decoding `path` (`width x height`) to RGB, or to grey for mattes.
    pub fn open(path: &Path, width: u32, height: u32, grey: bool) -> CliResult<VideoReader> {
        let mut child = Command::new("ffmpeg")
            .args(["-v", "error", "-nostdin", "-i"])
            .arg(path)
            .args([
                "-f",
                "rawvideo",
                "-pix_fmt",
                if grey { "gray" } else { "rgb24" },
                "-",
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|_| missing("ffmpeg", path))?;
        let stdout = child
            .stdout
            .take()
            .ok_or_else(|| format!("{}: no output from ffmpeg", path.display()))?;
        Ok(VideoReader {
            child,
            stdout,
            frame_bytes: width as usize * height as usize * if grey { 1 } else { 3 },
            next: 0,
            done: false,
        })
    }

    /// Frame `f` (frames before it are skipped; asking for an earlier one than the last
    /// gives None), or None once the video has ended.
    pub fn frame(&mut self, f: u64) -> Option<Vec<u8>> {
        let mut buf = vec![0u8; self.frame_bytes];
        while !self.done && self.next <= f {
            if self.stdout.read_exact(&mut buf).is_err() {
                self.done = true;
                return None;
            }
            self.next += 1;
            if self.next - 1 == f {
                return Some(buf);
            }
        }
        None
    }
}

impl VideoReader {
    /// Whether the video has ended.
    pub fn ended(&self) -> bool {
        self.done
    }
}

impl Drop for VideoReader {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// `count` frames spread evenly over the `total` frames of `path`, as RGB images (for a
/// background estimated from the recording).
pub fn spread(
    path: &Path,
    width: u32,
    height: u32,
    total: u64,
    count: usize,
) -> CliResult<Vec<image::RgbImage>> {
    let step = (total / count.max(1) as u64).max(1);
    let mut r = VideoReader::open(path, width, height, false)?;
    let mut out = Vec::with_capacity(count);
    for i in 0..count as u64 {
        match r.frame(i * step) {
            Some(b) => out.extend(image::RgbImage::from_raw(width, height, b)),
            None => break,
        }
    }
    Ok(out)
}
