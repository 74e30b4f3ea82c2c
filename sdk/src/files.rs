//! The one way the SDK and the CLI read and write files. Calibrations, models, BVH and
//! images come from integrators and from the internet. A path may name a FIFO, a device
//! or `/dev/zero` instead of a file; an output path may be a planted link. So:
//!
//! - **Reads** take regular files only, opened without blocking (a FIFO is refused, not
//!   waited on), and read under a size cap per kind of file ([`Limit`]). A file past
//!   its cap is refused before it is read.
//! - **Writes** go to an unpredictable temporary file, created exclusively (`O_EXCL`, by
//!   the `tempfile` crate) in the target's folder, then renamed over the target. A link
//!   planted at any predictable name is never followed. A target that exists and is not a
//!   regular file (a link, a device, a folder, a FIFO) is refused and left as it was.
//!   Readers of the target see the old file or the whole new one, never part of one.
//!
//! Errors are [`Error::Io`]: `InvalidInput` for a path that is not a regular file,
//! `FileTooLarge` for one over its cap, with a message that names both.

use std::fs::File;
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// A kind of input file and the most bytes pvhpose reads of it. Each cap is far above
/// the largest real file of its kind, and far below what would exhaust a small host.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// Calibration files (pvhpose JSON, Panoptic JSON, TotalCapture text): 16 MiB. Panoptic's
    /// 531-camera file is 0.4 MB.
    Calibration,
    /// Motion files (BVH, DeepMimic JSON): 256 MiB. CMU's longest BVH is about 10 MB.
    Motion,
    /// ONNX models: 512 MiB. pvhpose's are under 16 MB.
    Model,
    /// Encoded images and mattes (PNG, JPEG, PNM): 256 MiB. An 8K PNG is about 100 MB.
    Image,
    /// Any other text pvhpose reads (JSON manifests, lists): 64 MiB.
    Text,
    /// pvhpose's own results read back (a run's `people.jsonl`, PLY meshes): 1 GiB. A
    /// 10,000-frame run of four people writes about 160 MB of JSON lines.
    Results,
}

impl Limit {
    /// The cap, in bytes.
    pub const fn bytes(self) -> u64 {
        match self {
            Limit::Calibration => 16 << 20,
            Limit::Motion => 256 << 20,
            Limit::Model => 512 << 20,
            Limit::Image => 256 << 20,
            Limit::Text => 64 << 20,
            Limit::Results => 1 << 30,
        }
    }

    fn what(self) -> &'static str {
        match self {
            Limit::Calibration => "calibration files",
            Limit::Motion => "motion files",
            Limit::Model => "models",
            Limit::Image => "images",
            Limit::Text => "text files",
            Limit::Results => "results",
        }
    }
}

fn io_error(path: &Path, kind: io::ErrorKind, message: String) -> Error {
    Error::io(path, io::Error::new(kind, message))
}

/// What a file type is, for messages.
fn describe(ft: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    if ft.is_dir() {
        "a folder"
    } else if ft.is_symlink() {
        "a symbolic link"
    } else if ft.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// Opens `path` for reading without blocking on a FIFO or a device.
fn open_nonblocking(path: &Path) -> io::Result<File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NONBLOCK);
    }
    o.open(path)
}

/// The whole of the regular file `path` (links followed), at most `limit`'s cap.
pub fn read(path: impl AsRef<Path>, limit: Limit) -> Result<Vec<u8>> {
    let path = path.as_ref();
    let file = open_nonblocking(path).map_err(|e| Error::io(path, e))?;
    let meta = file.metadata().map_err(|e| Error::io(path, e))?;
    if !meta.is_file() {
        return Err(io_error(
            path,
            io::ErrorKind::InvalidInput,
            format!("{}; expected a regular file", describe(&meta.file_type())),
        ));
    }
    let cap = limit.bytes();
    let too_large = |len: u64| {
        io_error(
            path,
            io::ErrorKind::FileTooLarge,
            format!(
                "{len} bytes or more; pvhpose reads {} of at most {cap} bytes ({} MiB)",
                limit.what(),
                cap >> 20
            ),
        )
    };
    if meta.len() > cap {
        return Err(too_large(meta.len()));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // The file may grow while it is read: read one byte past the cap to tell.
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > cap {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// [`read`] as UTF-8 text.
pub fn read_to_string(path: impl AsRef<Path>, limit: Limit) -> Result<String> {
    let path = path.as_ref();
    String::from_utf8(read(path, limit)?).map_err(|e| {
        io_error(
            path,
            io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (invalid byte at offset {}); expected a text file",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// Refuses an output path that exists and is not a regular file (a link, a folder, a
/// device, a FIFO), and one whose folder does not exist.
pub fn check_output(path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    if path.as_os_str().is_empty() || path.file_name().is_none() {
        return Err(io_error(
            path,
            io::ErrorKind::InvalidInput,
            "names no file; expected a path ending in a file name".into(),
        ));
    }
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_file() => {}
        Ok(m) => {
            return Err(io_error(
                path,
                io::ErrorKind::InvalidInput,
                format!(
                    "is {}; pvhpose writes only to a new path or over a regular file",
                    describe(&m.file_type())
                ),
            ))
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(Error::io(path, e)),
    }
    let dir = folder_of(path);
    match std::fs::metadata(&dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(m) => Err(io_error(
            path,
            io::ErrorKind::InvalidInput,
            format!(
                "its folder {} is {}; expected a folder",
                dir.display(),
                describe(&m.file_type())
            ),
        )),
        Err(e) => Err(io_error(
            path,
            e.kind(),
            format!(
                "its folder {} cannot be used ({e}); expected an existing folder",
                dir.display()
            ),
        )),
    }
}

fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A file being written: an exclusive temporary file in the target's folder, which
/// replaces the target on [`Output::commit`] and is removed if dropped uncommitted (see
/// the module's notes). The new file's mode is `0666` less the umask, as a plain create
/// gives.
pub struct Output {
    w: io::BufWriter<tempfile::NamedTempFile>,
    path: PathBuf,
}

impl Output {
    /// Starts writing `path`; refuses a target that is not a regular file
    /// ([`check_output`]).
    pub fn create(path: impl AsRef<Path>) -> Result<Output> {
        let path = path.as_ref();
        check_output(path)?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let prefix = format!(".{name}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".tmp");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(std::fs::Permissions::from_mode(0o666));
        }
        let tmp = builder
            .tempfile_in(folder_of(path))
            .map_err(|e| Error::io(path, e))?;
        Ok(Output {
            w: io::BufWriter::new(tmp),
            path: path.to_path_buf(),
        })
    }

    /// The target path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flushes and puts the file in place of the target.
    pub fn commit(self) -> Result<()> {
        let path = self.path;
        let tmp = self
            .w
            .into_inner()
            .map_err(|e| Error::io(&path, e.into_error()))?;
        // A link or device planted at `path` since the check is replaced, never written
        // through.
        tmp.persist(&path).map_err(|e| Error::io(&path, e.error))?;
        Ok(())
    }
}

impl Write for Output {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.w.write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.w.flush()
    }
}

/// Writes `path` whole or not at all: what `fill` writes goes to an [`Output`], committed
/// when `fill` succeeds.
pub fn write_with(
    path: impl AsRef<Path>,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<()> {
    let mut out = Output::create(path)?;
    fill(&mut out).map_err(|e| Error::io(out.path(), e))?;
    out.commit()
}

/// [`write_with`] for bytes already in memory.
pub fn write(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    write_with(path, |w| w.write_all(bytes))
}

/// Makes the folder `dir` if it is missing; its parent must exist (a mistyped path is
/// refused, not made). An existing folder is fine; anything else at `dir` is refused.
pub fn create_dir(dir: impl AsRef<Path>) -> Result<()> {
    let dir = dir.as_ref();
    match std::fs::symlink_metadata(dir) {
        Ok(m) if m.is_dir() => return Ok(()),
        // A link to a folder is the caller's own choice of where outputs go.
        Ok(m) if m.file_type().is_symlink() && dir.is_dir() => return Ok(()),
        Ok(m) => {
            return Err(io_error(
                dir,
                io::ErrorKind::InvalidInput,
                format!("is {}; expected a folder", describe(&m.file_type())),
            ))
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(Error::io(dir, e)),
    }
    std::fs::create_dir(dir).map_err(|e| {
        if e.kind() == io::ErrorKind::NotFound {
            io_error(
                dir,
                e.kind(),
                format!(
                    "its parent {} does not exist; pvhpose makes the output folder, not its parents",
                    folder_of(dir).display()
                ),
            )
        } else {
            Error::io(dir, e)
        }
    })
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    /// A fresh folder, removed when the test ends (passed or not).
    fn scratch(name: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("pvhpose-files-{name}-"))
            .tempdir()
            .unwrap()
    }

    fn mkfifo(p: &Path) {
        let c = std::ffi::CString::new(p.as_os_str().as_encoded_bytes()).unwrap();
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    }

    #[test]
    fn an_output_path_without_a_file_name_is_refused() {
        for p in ["", "/", "out/.."] {
            let e = check_output(p).unwrap_err().to_string();
            assert!(e.contains("names no file"), "{p}: {e}");
        }
    }

    #[test]
    fn a_fifo_is_refused_at_once_not_waited_on() {
        let dir = scratch("fifo");
        let d = dir.path();
        let f = d.join("calib.json");
        mkfifo(&f);
        let e = read(&f, Limit::Calibration).unwrap_err().to_string();
        assert!(e.contains("a FIFO; expected a regular file"), "{e}");
        let e = read(d, Limit::Calibration).unwrap_err().to_string();
        assert!(e.contains("folder"), "{e}");
    }

    #[test]
    fn dev_zero_stops_at_the_cap() {
        let e = read("/dev/zero", Limit::Calibration).unwrap_err();
        assert!(e.to_string().contains("character device"), "{e}");
        let dir = scratch("cap");
        let d = dir.path();
        let f = d.join("big.json");
        std::fs::write(&f, vec![b' '; (Limit::Calibration.bytes() + 1) as usize]).unwrap();
        let e = read(&f, Limit::Calibration).unwrap_err();
        let Error::Io { source, .. } = &e else {
            panic!("{e}")
        };
        assert_eq!(source.kind(), io::ErrorKind::FileTooLarge, "{e}");
        assert_eq!(
            read(&f, Limit::Motion).unwrap().len() as u64,
            Limit::Calibration.bytes() + 1
        );
    }

    #[test]
    fn a_planted_link_at_the_temporary_name_is_not_followed() {
        let dir = scratch("plant");
        let d = dir.path();
        let victim = d.join("victim");
        std::fs::write(&victim, b"precious").unwrap();
        // Every name a predictable writer might use.
        for n in [
            "out.ply.partial",
            "out.ply.part",
            "out.ply.tmp",
            ".out.ply.tmp",
        ] {
            symlink(&victim, d.join(n)).unwrap();
        }
        write(d.join("out.ply"), b"ply data").unwrap();
        assert_eq!(std::fs::read(&victim).unwrap(), b"precious");
        assert_eq!(std::fs::read(d.join("out.ply")).unwrap(), b"ply data");
        // Over an existing regular file: replaced whole.
        write(d.join("out.ply"), b"second").unwrap();
        assert_eq!(std::fs::read(d.join("out.ply")).unwrap(), b"second");
        // No temporary left behind.
        let left: Vec<_> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp") && n.starts_with(".out.ply.") && n != ".out.ply.tmp")
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }

    #[test]
    fn links_devices_folders_and_fifos_are_not_replaced() {
        let dir = scratch("special");
        let d = dir.path();
        let victim = d.join("victim");
        std::fs::write(&victim, b"precious").unwrap();
        let link = d.join("link.ply");
        symlink(&victim, &link).unwrap();
        let fifo = d.join("fifo.ply");
        mkfifo(&fifo);
        for target in [link.as_path(), fifo.as_path(), d, Path::new("/dev/null")] {
            let e = write(target, b"x").unwrap_err().to_string();
            assert!(e.contains("pvhpose writes only to a new path"), "{e}");
        }
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&victim).unwrap(), b"precious");
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device());
        // A missing folder is not made.
        let e = write(d.join("no/such/out.ply"), b"x")
            .unwrap_err()
            .to_string();
        assert!(e.contains("expected an existing folder"), "{e}");
        assert!(!d.join("no").exists());
    }

    #[test]
    fn create_dir_makes_one_level_only() {
        let dir = scratch("mkdir");
        let d = dir.path();
        create_dir(d.join("out")).unwrap();
        create_dir(d.join("out")).unwrap();
        let e = create_dir(d.join("a/b")).unwrap_err().to_string();
        assert!(
            e.contains("makes the output folder, not its parents"),
            "{e}"
        );
        assert!(!d.join("a").exists());
        std::fs::write(d.join("f"), b"").unwrap();
        assert!(create_dir(d.join("f")).is_err());
    }
}
