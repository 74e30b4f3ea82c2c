//! A recording on disk: one file per camera and frame, named by a pattern such as
//! `{camera}/{frame:06}` or `{camera}_frame{frame}`. Finds the frames there are, the
//! file of each camera and frame, and says what it expected and what is there when
//! nothing matches.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::images::EXTENSIONS;
use crate::CliResult;

/// A file-name pattern: `{camera}` (required) is the camera's name, `{frame}` the frame
/// number, `{frame:0N}` the number zero-padded to N digits. Without an extension, any
/// image extension matches.
#[derive(Clone, Debug)]
pub struct Pattern {
    text: String,
    /// The text before and after the frame placeholder, and its width (0: unpadded);
    /// None: the pattern has no frame number (one frame, number 0).
    frame: Option<(String, String, usize)>,
}

impl Pattern {
    /// Parse `text`; `{camera}` is required, `{frame}` may appear once, in the file name.
    pub fn new(text: &str) -> CliResult<Pattern> {
        if !text.contains("{camera}") {
            return Err(format!(
                "--pattern `{text}` does not name the camera; expected `{{camera}}` in it, \
                 for example `{{camera}}/{{frame:06}}` or `{{camera}}_frame{{frame}}`"
            )
            .into());
        }
        crate::images::check_inside("--pattern", text)?;
        let frame = match text.find("{frame") {
            None => None,
            Some(start) => {
                let end = text[start..]
                    .find('}')
                    .map(|e| start + e + 1)
                    .ok_or_else(|| format!("--pattern `{text}`: `{{frame` is not closed"))?;
                let spec = &text[start + 6..end - 1];
                let width = match spec {
                    "" => 0,
                    s => s
                        .strip_prefix(":0")
                        .and_then(|w| w.parse::<usize>().ok())
                        .filter(|w| (1..=12).contains(w))
                        .ok_or_else(|| {
                            format!(
                                "--pattern `{text}`: `{{frame{spec}}}`; expected `{{frame}}` \
                                 or `{{frame:0N}}` with N digits, 1 to 12"
                            )
                        })?,
                };
                let (before, after) = (&text[..start], &text[end..]);
                if after.contains('/') || after.contains("{frame") {
                    return Err(format!(
                        "--pattern `{text}`: the frame number must appear once, in the file \
                         name (not in a folder name)"
                    )
                    .into());
                }
                Some((before.to_string(), after.to_string(), width))
            }
        };
        Ok(Pattern {
            text: text.to_string(),
            frame,
        })
    }

    /// Whether the pattern names its extension.
    fn has_extension(&self) -> bool {
        Path::new(&self.text)
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
    }

    /// Whether the pattern has a frame number.
    pub fn numbers_frames(&self) -> bool {
        self.frame.is_some()
    }

    /// The pattern as given.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The name for `camera` and `frame`, relative to the recording's folder.
    pub fn name(&self, camera: &str, frame: u64) -> String {
        match &self.frame {
            None => self.text.replace("{camera}", camera),
            Some((before, after, width)) => format!(
                "{}{frame:0width$}{}",
                before.replace("{camera}", camera),
                after.replace("{camera}", camera),
                width = *width
            ),
        }
    }

    /// The file of `camera` and `frame` in `dir`: the name, with any image extension
    /// if the pattern gives none. None when there is no such file.
    pub fn find(&self, dir: &Path, camera: &str, frame: u64) -> Option<PathBuf> {
        // Whatever is at the name counts: a folder or FIFO there is refused when read, not
        // skipped as if the camera had no frame.
        let there = |p: &PathBuf| std::fs::symlink_metadata(p).is_ok();
        let name = dir.join(self.name(camera, frame));
        if self.has_extension() {
            return there(&name).then_some(name);
        }
        EXTENSIONS
            .iter()
            .flat_map(|e| [e.to_string(), e.to_uppercase()])
            .map(|e| PathBuf::from(format!("{}.{e}", name.display())))
            .find(there)
    }

    /// The frame numbers with a file for `camera` in `dir` (`{0}` for a pattern without
    /// frames, when the file exists).
    pub fn frames(&self, dir: &Path, camera: &str) -> BTreeSet<u64> {
        let Some((before, after, _)) = &self.frame else {
            return self.find(dir, camera, 0).into_iter().map(|_| 0).collect();
        };
        let prefix = dir.join(before.replace("{camera}", camera));
        let after = after.replace("{camera}", camera);
        // The folder is everything up to the last separator of the prefix.
        let (folder, stem) = match prefix.to_str() {
            Some(p) if p.ends_with('/') => (PathBuf::from(p), String::new()),
            _ => (
                prefix.parent().map(Path::to_path_buf).unwrap_or_default(),
                prefix
                    .file_name()
                    .map(|f| f.to_string_lossy().into_owned())
                    .unwrap_or_default(),
            ),
        };
        let Ok(entries) = std::fs::read_dir(&folder) else {
            return BTreeSet::new();
        };
        let ext_ok = |rest: &str| {
            if self.has_extension() {
                rest.is_empty()
            } else {
                rest.strip_prefix('.')
                    .is_some_and(|e| EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
            }
        };
        entries
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let name = e.file_name().to_string_lossy().into_owned();
                let rest = name.strip_prefix(&stem)?;
                let digits =
                    rest.len() - rest.trim_start_matches(|c: char| c.is_ascii_digit()).len();
                let (num, tail) = rest.split_at(digits);
                let tail = tail.strip_prefix(after.as_str())?;
                (ext_ok(tail) && !num.is_empty()).then(|| num.parse::<u64>().ok())?
            })
            .collect()
    }

    /// Why nothing matched: the pattern, one name it expected, and the closest name in
    /// that folder.
    pub fn nothing_matches(&self, dir: &Path, camera: &str, frame: u64) -> String {
        let expected = dir.join(self.name(camera, frame));
        let folder = expected.parent().map(Path::to_path_buf).unwrap_or_default();
        let want = expected
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        let closest = std::fs::read_dir(&folder).ok().and_then(|entries| {
            entries
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .min_by_key(|n| edit_distance(&stem_of(n), &want))
        });
        let ext = if self.has_extension() {
            String::new()
        } else {
            format!(" (.{})", EXTENSIONS.join(", ."))
        };
        let there = match (closest, folder.is_dir()) {
            (_, false) => format!("the folder {} does not exist", folder.display()),
            (None, true) => format!("{} is empty", folder.display()),
            (Some(c), true) => format!("the closest name there is `{c}`"),
        };
        format!(
            "no file matches --pattern `{}` in {}: expected for example `{}`{ext}; {there}",
            self.text,
            dir.display(),
            expected.display()
        )
    }
}

/// A file name without its image extension.
fn stem_of(name: &str) -> String {
    match name.rsplit_once('.') {
        Some((s, e)) if EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()) => s.to_string(),
        _ => name.to_string(),
    }
}

/// Levenshtein distance in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + (ca != *cb) as usize).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// A frame range from `--frames`: `A..B` (both included), `A..`, `..B` or `N`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameRange {
    /// First frame.
    pub first: u64,
    /// Last frame, included.
    pub last: u64,
}

impl FrameRange {
    /// Whether `f` lies in the range.
    pub fn contains(&self, f: u64) -> bool {
        (self.first..=self.last).contains(&f)
    }
}

/// Parse `--frames`.
pub fn parse_frames(s: &str) -> Result<FrameRange, String> {
    let num = |t: &str, default: u64| -> Result<u64, String> {
        if t.is_empty() {
            Ok(default)
        } else {
            t.trim().parse::<u64>().map_err(|e| format!("`{t}`: {e}"))
        }
    };
    let r = match s.split_once("..") {
        Some((a, b)) => FrameRange {
            first: num(a, 0)?,
            last: num(b.trim_start_matches('='), u64::MAX)?,
        },
        None => {
            let n = num(s, 0)?;
            FrameRange { first: n, last: n }
        }
    };
    if r.first > r.last {
        return Err(format!(
            "`{s}`: the first frame is after the last; expected A..B with A <= B"
        ));
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_name_cameras_and_frames() {
        let p = Pattern::new("{camera}/{frame:06}").unwrap();
        assert_eq!(p.name("c1", 42), "c1/000042");
        let p = Pattern::new("{camera}_frame{frame}").unwrap();
        assert_eq!(p.name("hd_00_01", 285), "hd_00_01_frame285");
        assert!(Pattern::new("{camera}").unwrap().frame.is_none());
        for bad in [
            "frame{frame}",
            "{camera}_{frame:6}",
            "{frame}/{camera}",
            "{camera}{frame",
        ] {
            assert!(Pattern::new(bad).is_err(), "{bad}");
        }
        // Outside the recording's folder (an outside probe's `../`).
        for out in [
            "../{camera}/{frame}",
            "/etc/{camera}{frame}",
            "{camera}/../../{frame}",
        ] {
            let e = Pattern::new(out).unwrap_err().to_string();
            assert!(e.contains("leaves the folder"), "{out}: {e}");
        }
        let e = Pattern::new("img_{frame}").unwrap_err().to_string();
        assert!(e.contains("expected `{camera}`"), "{e}");
    }

    #[test]
    fn frames_are_found_and_misses_explained() {
        let dir = std::env::temp_dir().join(format!("pvhpose-rec-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("cam0")).unwrap();
        for f in [3, 4, 10] {
            std::fs::write(dir.join(format!("cam0/{f:06}.png")), b"x").unwrap();
        }
        std::fs::write(dir.join("cam0/notes.txt"), b"x").unwrap();
        let p = Pattern::new("{camera}/{frame:06}").unwrap();
        assert_eq!(p.frames(&dir, "cam0"), BTreeSet::from([3, 4, 10]));
        assert_eq!(p.find(&dir, "cam0", 4), Some(dir.join("cam0/000004.png")));
        assert_eq!(p.find(&dir, "cam0", 5), None);
        assert!(p.frames(&dir, "cam1").is_empty());
        let wrong = Pattern::new("{camera}/{frame:05}").unwrap();
        let why = wrong.nothing_matches(&dir, "cam0", 3);
        assert!(why.contains("--pattern `{camera}/{frame:05}`"), "{why}");
        assert!(why.contains("cam0/00003"), "{why}");
        assert!(
            why.contains("the closest name there is `000003.png`"),
            "{why}"
        );
        let why = p.nothing_matches(&dir, "cam7", 0);
        assert!(why.contains("does not exist"), "{why}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn frame_ranges() {
        assert_eq!(parse_frames("3..9"), Ok(FrameRange { first: 3, last: 9 }));
        assert_eq!(parse_frames("5"), Ok(FrameRange { first: 5, last: 5 }));
        assert_eq!(parse_frames("..9"), Ok(FrameRange { first: 0, last: 9 }));
        assert_eq!(parse_frames("7..").unwrap().last, u64::MAX);
        assert!(parse_frames("9..3").is_err());
        assert!(parse_frames("a..3").is_err());
    }
}
