//! The `capi` fuzz target's body (see fuzz_targets/capi.rs).

use std::ffi::{c_char, CString};
use std::ptr;
use std::sync::Mutex;

use crate::abi::*;

/// The rig: four 64x48 cameras on a 4 m ring looking at the origin, z up.
const W: u32 = 64;
const H: u32 = 48;

struct Held {
    rig: *mut pvh_rig,
    engine: *mut pvh_engine,
}
// SAFETY: the handles are used under the mutex only, one thread at a time (the header's
// rule for engines; rigs are immutable).
unsafe impl Send for Held {}

static HELD: Mutex<Option<Held>> = Mutex::new(None);

/// The engine's network: the model fuzz target's tiny autoencoder (the shipped x1's
/// metadata, inputs and outputs; 25 KB). This target fuzzes call sequences, not the
/// network's numbers (the `model` target and the parity tests do those), and the bundled
/// x1 under the sanitizer made it a run a second.
const TINY_X1: &[u8] = include_bytes!("../corpus/model/tiny-x1.onnx");

/// A folder of this process's own holding `pvhpose-x1.onnx` (the tiny model), removed by
/// the caller once the engine has read it.
fn tiny_model_dir() -> (std::path::PathBuf, CString) {
    let dir = std::env::temp_dir().join(format!("pvhpose-fuzz-capi-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    std::fs::write(dir.join("pvhpose-x1.onnx"), TINY_X1).expect("the tiny model written");
    let c = CString::new(dir.to_string_lossy().into_owned()).expect("no NUL in a temporary path");
    (dir, c)
}

fn ring_camera(k: usize, name: &CString) -> pvh_camera_params {
    let a = k as f64 * std::f64::consts::FRAC_PI_2;
    let eye = [4.0 * a.cos(), 4.0 * a.sin(), 1.0];
    // Look at (0, 0, 1): forward f, right r = f x z, down d = f x r.
    let f = [-a.cos(), -a.sin(), 0.0];
    let r = [f[1], -f[0], 0.0];
    let d = [0.0, 0.0, -1.0];
    let rot = [r[0], r[1], r[2], d[0], d[1], d[2], f[0], f[1], f[2]];
    let t = [
        -(rot[0] * eye[0] + rot[1] * eye[1] + rot[2] * eye[2]),
        -(rot[3] * eye[0] + rot[4] * eye[1] + rot[5] * eye[2]),
        -(rot[6] * eye[0] + rot[7] * eye[1] + rot[8] * eye[2]),
    ];
    pvh_camera_params {
        name: name.as_ptr(),
        width: W,
        height: H,
        fx: 60.0,
        fy: 60.0,
        cx: 31.5,
        cy: 23.5,
        skew: 0.0,
        distortion: [0.0; 5],
        rotation: rot,
        translation: t,
    }
}

fn names() -> Vec<CString> {
    (0..4)
        .map(|k| CString::new(format!("c{k}")).unwrap())
        .collect()
}

fn held() -> std::sync::MutexGuard<'static, Option<Held>> {
    let mut g = HELD.lock().unwrap_or_else(|p| p.into_inner());
    if g.is_none() {
        let n = names();
        let cams: Vec<pvh_camera_params> = (0..4).map(|k| ring_camera(k, &n[k])).collect();
        let mut rig = ptr::null_mut();
        let mut opts = ptr::null_mut();
        let mut engine = ptr::null_mut();
        // SAFETY: valid arrays and out-pointers, as the header asks.
        unsafe {
            assert_eq!(
                pvh_rig_new(cams.as_ptr(), 4, 5, &mut rig),
                pvh_status::PVH_STATUS_OK
            );
            assert_eq!(pvh_engine_options_new(&mut opts), pvh_status::PVH_STATUS_OK);
            pvh_engine_options_set_backend(opts, 2); // native
            pvh_engine_options_set_network_threads(opts, 1);
            // x1 and two people at most: more boxes than two are then the error path.
            pvh_engine_options_set_scale(opts, 1);
            pvh_engine_options_set_max_people(opts, 2);
            pvh_engine_options_set_pvh_threads(opts, 1);
            // Smoothing off: the folder holds no LSTM.
            pvh_engine_options_set_smoothing(opts, false);
            let (dir, c_dir) = tiny_model_dir();
            pvh_engine_options_set_model_dir(opts, c_dir.as_ptr());
            let s = pvh_engine_new(rig, opts, &mut engine);
            // The engine holds the model in memory from here on.
            let _ = std::fs::remove_dir_all(&dir);
            assert_eq!(s, pvh_status::PVH_STATUS_OK, "{}", last_error());
            pvh_engine_options_free(opts);
        }
        *g = Some(Held { rig, engine });
    }
    g
}

fn last_error() -> String {
    let mut buf = vec![0u8; 512];
    let mut n = 0usize;
    // SAFETY: buf holds 512 bytes.
    unsafe { pvh_last_error(buf.as_mut_ptr().cast::<c_char>(), buf.len(), &mut n) };
    String::from_utf8_lossy(&buf[..n.min(buf.len())]).into_owned()
}

/// The input, read a value at a time (zeros once it runs out).
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((b, rest)) => {
                self.0 = rest;
                *b
            }
            None => 0,
        }
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn f64(&mut self) -> f64 {
        // Mostly ordinary numbers; sometimes the raw bits (NaN, inf, subnormal, huge).
        match self.u8() % 4 {
            0 => f64::from_bits(u64::from(self.u32()) << 32 | u64::from(self.u32())),
            _ => (self.u8() as f64 - 128.0) / 16.0,
        }
    }
    fn done(&self) -> bool {
        self.0.is_empty()
    }
}

fn status_ok_or_typed(s: pvh_status) {
    // Every status names itself; a panic is the one that must never come back.
    assert_ne!(s, pvh_status::PVH_STATUS_PANIC, "{}", last_error());
    assert!(!pvh_status_str(s as u32).is_null());
}

fn rig_from_params(b: &mut Bytes) {
    let n = names();
    let count = (b.u8() % 5) as usize;
    let mut cams: Vec<pvh_camera_params> = (0..count.max(1))
        .map(|k| ring_camera(k % 4, &n[k % 4]))
        .collect();
    for c in cams.iter_mut() {
        match b.u8() % 8 {
            0 => c.fx = b.f64(),
            1 => c.translation[(b.u8() % 3) as usize] = b.f64(),
            2 => c.rotation[(b.u8() % 9) as usize] = b.f64(),
            3 => c.distortion[(b.u8() % 5) as usize] = b.f64(),
            4 => c.width = b.u32(),
            5 => c.cx = b.f64(),
            6 => c.name = ptr::null(),
            _ => {}
        }
    }
    let mut rig = ptr::null_mut();
    let up = b.u32() % 9;
    // SAFETY: `count` (0 to 4) entries are valid (names are valid C strings or NULL).
    let s = unsafe { pvh_rig_new(cams.as_ptr(), count, up, &mut rig) };
    status_ok_or_typed(s);
    if s == pvh_status::PVH_STATUS_OK {
        let mut k = 0usize;
        let (mut w, mut h) = (0u32, 0u32);
        // SAFETY: a rig just made; out-pointers valid.
        unsafe {
            status_ok_or_typed(pvh_rig_camera_count(rig, &mut k));
            status_ok_or_typed(pvh_rig_camera_size(rig, b.u8() as usize, &mut w, &mut h));
            pvh_rig_free(rig);
        }
    }
}

fn options(b: &mut Bytes, engine_rig: *const pvh_rig) {
    let mut o = ptr::null_mut();
    // SAFETY: out-pointer valid; `o` is a live options handle below.
    unsafe {
        status_ok_or_typed(pvh_engine_options_new(&mut o));
        for _ in 0..(b.u8() % 6) {
            let s = match b.u8() % 12 {
                0 => pvh_engine_options_set_scale(o, b.u32()),
                1 => pvh_engine_options_set_backend(o, b.u32()),
                2 => pvh_engine_options_set_network_threads(o, b.u32()),
                3 => pvh_engine_options_set_pvh_threads(o, b.u32()),
                4 => pvh_engine_options_set_smoothing(o, b.u8() & 1 == 1),
                5 => pvh_engine_options_set_max_people(o, b.u32()),
                6 => pvh_engine_options_set_full_search_every(o, b.u32()),
                7 => pvh_engine_options_set_min_volume(o, b.f64()),
                8 => pvh_engine_options_set_max_volume(o, b.f64()),
                9 => pvh_engine_options_set_min_support(o, b.f64()),
                10 => pvh_engine_options_set_tolerate(o, b.u32()),
                _ => pvh_engine_options_set_model_dir(o, c"/nonexistent".as_ptr()),
            };
            status_ok_or_typed(s);
        }
        // An engine from these options only on the error paths (NULLs, a refused model
        // folder): a valid one would load the networks, seconds per input.
        let mut e = ptr::null_mut();
        status_ok_or_typed(pvh_engine_new(ptr::null(), o, &mut e));
        status_ok_or_typed(pvh_engine_new(engine_rig, o, ptr::null_mut()));
        pvh_engine_options_set_model_dir(o, c"/nonexistent".as_ptr());
        let s = pvh_engine_new(engine_rig, o, &mut e);
        status_ok_or_typed(s);
        if s == pvh_status::PVH_STATUS_OK {
            pvh_engine_free(e);
        }
        pvh_engine_options_free(o);
    }
}

/// One frame's mattes: each camera absent, lit, dark, NaN or patterned, of the camera's
/// size or of a size the input picks, with a stride it picks (the buffers always as
/// large as the matte claims).
fn frame(b: &mut Bytes, engine: *mut pvh_engine) {
    let count = match b.u8() % 8 {
        0 => (b.u8() % 6) as usize,
        _ => 4,
    };
    let mut bufs: Vec<Vec<u32>> = Vec::with_capacity(count);
    let mut mattes: Vec<pvh_matte> = Vec::with_capacity(count);
    for _ in 0..count {
        let how = b.u8();
        let f32_format = how & 0x80 != 0;
        let (w, h) = match how & 0x60 {
            0x60 => (1 + (b.u8() as u32 % 80), 1 + (b.u8() as u32 % 60)),
            _ => (W, H),
        };
        let px = if f32_format { 4 } else { 1 };
        let stride = w as usize * px + (b.u8() % 3) as usize * px;
        let bytes = stride * (h as usize - 1) + w as usize * px;
        let mut buf = vec![0u32; bytes.div_ceil(4)];
        let fill: Box<dyn Fn(usize, usize) -> f32> = match how & 0x7 {
            0 => Box::new(|_, _| 1.0),
            1 => Box::new(|_, _| 0.0),
            2 => Box::new(|_, _| f32::NAN),
            3 => {
                let (cx, cy, r) = (
                    b.u8() as f32 % 64.0,
                    b.u8() as f32 % 48.0,
                    b.u8() as f32 % 24.0,
                );
                Box::new(move |x, y| {
                    let d = ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt();
                    if d < r {
                        1.0
                    } else {
                        0.0
                    }
                })
            }
            _ => {
                let seed = b.u8() as usize;
                Box::new(move |x, y| ((x * 31 + y * 17 + seed) % 7) as f32 / 6.0)
            }
        };
        {
            // SAFETY: `buf` holds at least `bytes` bytes; u8 views of u32 are defined.
            let raw = unsafe {
                std::slice::from_raw_parts_mut(buf.as_mut_ptr().cast::<u8>(), buf.len() * 4)
            };
            for y in 0..h as usize {
                for x in 0..w as usize {
                    let v = fill(x, y);
                    let at = y * stride + x * px;
                    if f32_format {
                        raw[at..at + 4].copy_from_slice(&v.to_ne_bytes());
                    } else {
                        raw[at] = if v.is_nan() { 0 } else { (v * 255.0) as u8 };
                    }
                }
            }
        }
        let absent = how & 0x7 == 7;
        mattes.push(pvh_matte {
            data: if absent {
                ptr::null()
            } else {
                buf.as_ptr().cast()
            },
            width: w,
            height: h,
            stride_bytes: stride,
            format: if f32_format {
                pvh_pixel_format::PVH_PIXEL_F32
            } else {
                pvh_pixel_format::PVH_PIXEL_U8
            },
        });
        bufs.push(buf);
    }
    if count > 0 && b.u8().is_multiple_of(16) {
        // An unknown pixel format, written as the integer C may put there.
        // SAFETY: `format` is a u32-sized field.
        unsafe { ptr::addr_of_mut!(mattes[0].format).cast::<u32>().write(7) };
    }
    let box_count = match b.u8() % 4 {
        0 => (b.u8() % 5) as usize,
        _ => 0,
    };
    let boxes: Vec<f64> = (0..3 * box_count).map(|_| b.f64()).collect();
    let mut people = usize::MAX;
    // SAFETY: `mattes` holds `count` entries whose buffers are as large as they claim;
    // `boxes` holds 3 x box_count values.
    let s = unsafe {
        pvh_engine_process(
            engine,
            if count == 0 && b.u8() & 1 == 0 {
                ptr::null()
            } else {
                mattes.as_ptr()
            },
            count,
            if box_count == 0 {
                ptr::null()
            } else {
                boxes.as_ptr()
            },
            box_count,
            &mut people,
        )
    };
    status_ok_or_typed(s);
    if s == pvh_status::PVH_STATUS_OK {
        assert!(people <= 2, "{people}");
        for i in 0..people + 1 {
            let mut p = std::mem::MaybeUninit::<pvh_person>::zeroed();
            // SAFETY: a live engine; out-pointer to a whole pvh_person.
            let s = unsafe { pvh_engine_person(engine, i, p.as_mut_ptr()) };
            status_ok_or_typed(s);
            assert_eq!(
                s == pvh_status::PVH_STATUS_OK,
                i < people,
                "person {i} of {people}"
            );
            if s == pvh_status::PVH_STATUS_OK {
                // SAFETY: OK means the person was written whole.
                let person = unsafe { p.assume_init() };
                assert!(person.joints.iter().all(|v| v.is_finite()));
                assert!((0.0..=1.0).contains(&person.quality), "{}", person.quality);
            }
        }
    } else {
        assert_eq!(people, usize::MAX, "people written on failure");
    }
    drop(bufs);
}

/// Most frames one input processes. A frame costs a few box hulls (milliseconds); every
/// other call, microseconds. The engine lives across inputs, so its frames still form
/// one long sequence, its tracks carried from one input to the next.
const FRAMES_PER_INPUT: usize = 1;

/// One input.
pub fn run(data: &[u8]) {
    let guard = held();
    let Some(h) = guard.as_ref() else { return };
    let mut b = Bytes(data);
    let (mut steps, mut frames) = (0, 0);
    while !b.done() && steps < 16 {
        steps += 1;
        match b.u8() % 8 {
            0 => rig_from_params(&mut b),
            1 => options(&mut b, h.rig),
            2..=4 if frames < FRAMES_PER_INPUT => {
                frames += 1;
                frame(&mut b, h.engine)
            }
            2..=4 => {}
            5 => {
                // SAFETY: a live engine.
                status_ok_or_typed(unsafe { pvh_engine_reset(h.engine) });
            }
            6 => {
                let mut name = ptr::null();
                // SAFETY: out-pointer valid; then a NULL one.
                unsafe {
                    status_ok_or_typed(pvh_joint_name(b.u32() % 40, &mut name));
                    status_ok_or_typed(pvh_joint_name(0, ptr::null_mut()));
                    status_ok_or_typed(pvh_engine_person(h.engine, 0, ptr::null_mut()));
                    status_ok_or_typed(pvh_engine_process(
                        h.engine,
                        ptr::null(),
                        4,
                        ptr::null(),
                        0,
                        ptr::null_mut(),
                    ));
                }
                let mut buf = [0 as c_char; 8];
                let mut n = 0;
                let len = (b.u8() % 9) as usize;
                // SAFETY: `len` <= 8 bytes of `buf`.
                unsafe { pvh_last_error(buf.as_mut_ptr(), len, &mut n) };
            }
            _ => {
                // A mesh of a person who may not exist, to a path that may not be a file.
                let path = match b.u8() % 4 {
                    0 => c"/dev/null",
                    1 => c"/nonexistent/folder/out.ply",
                    2 => c"/tmp",
                    _ => c"",
                };
                // SAFETY: a live engine and a C string.
                let s = unsafe {
                    pvh_engine_write_mesh(h.engine, b.u8() as usize % 3, 0.5, path.as_ptr())
                };
                assert_ne!(s, pvh_status::PVH_STATUS_OK);
                status_ok_or_typed(s);
            }
        }
    }
}
