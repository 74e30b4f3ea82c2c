//! Writing samples as shards that Python reads with numpy alone, and the manifest.
//!
//! A data set folder holds `manifest.json` and `shard-NNNNN/` folders. Each shard of
//! `S` samples holds:
//!
//! | file | dtype, shape | what |
//! |---|---|---|
//! | `input.npy` | uint8 (S, n, n, n) | input PVH (n = the manifest's `input_res`, 32 by default), occupancy x 255, `[z][y][x]` |
//! | `truth64_offsets.npy` | int64 (S + 1,) | sample `i`'s non-zero voxels are entries `o[i]..o[i+1]` of the two files below |
//! | `truth64_index.npy` | uint32 (nnz,) | flat `[z][y][x]` index of each non-zero truth voxel |
//! | `truth64_value.npy` | uint8 (nnz,) | its occupancy x 255 |
//! | `truth128_*.npy` | as above | when 128^3 truth was asked for |
//! | `native64_*.npy`, `native128_*.npy` | as above | the native PVH: the hull built at 64^3 / 128^3 on the same box from the same scene filmed again at the manifest's `native_matte_scale` of the rig's resolution (1: the cameras' full resolution) with the same faults, when asked for (the paper's reference volume) |
//! | `absent.npy` | uint8 (S, cameras) | 1 where the camera was absent (only in sets with a scene: absent cameras, props or augmented poses) |
//! | `props.npy`, `augmented.npy` | uint8 (S,) | props in the scene; 1 for an augmented pose (same condition) |
//! | `joints.npy` | float32 (S, 26, 3) | joints in the box frame, metres (origin at the box centre, z up) |
//! | `joints_world.npy` | float32 (S, 26, 3) | joints in the world, metres |
//! | `center.npy` | float64 (S, 3) | box centre in the world, metres |
//! | `box_edge.npy` | float32 (S,) | box edge, metres: the manifest's `edge_m`, or less where a small person's box shrank to their size (the pose target is `joints / (edge_m / 2 * box_edge / edge_m)`) |
//! | `clip.npy`, `frame.npy`, `subject.npy` | int32 (S,) | which clip (index into the manifest's `clips`), frame, subject |
//! | `yaw.npy` | float32 (S,) | rotation about the vertical applied to the motion, radians |
//! | `located.npy` | uint8 (S,) | 1 if the SDK's subject finder found the person |
//! | `faults.npy` | uint16 (S, cameras) | faults applied per camera (bits named in the manifest) |
//!
//! Reading a 64^3 truth volume:
//!
//! ```python
//! o = np.load("truth64_offsets.npy"); ix = np.load("truth64_index.npy"); v = np.load("truth64_value.npy")
//! vol = np.zeros(64**3, np.float32); vol[ix[o[i]:o[i+1]]] = v[o[i]:o[i+1]] / 255.0
//! vol = vol.reshape(64, 64, 64)
//! ```
//!
//! A shard is written to `shard-NNNNN.partial/` and renamed when complete, so a failed
//! or interrupted run never leaves a half-written shard under its final name.

use std::path::{Path, PathBuf};

use ndarray::{Array1, Array2, Array3, Array4};

use crate::sample::Sample;
use crate::{Error, Result};

fn q8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn write<T: ndarray_npy::WritableElement, D: ndarray::Dimension>(
    dir: &Path,
    name: &str,
    a: &ndarray::Array<T, D>,
) -> Result<()> {
    let p = dir.join(name);
    ndarray_npy::write_npy(&p, a).map_err(|e| Error::io(&p, std::io::Error::other(e.to_string())))
}

/// Write `samples` as shard `index` under `root`. Returns the shard's folder.
pub fn write_shard(
    root: &Path,
    index: usize,
    samples: &[Sample],
    truth_res: &[usize],
    native_res: &[usize],
) -> Result<PathBuf> {
    let name = format!("shard-{index:05}");
    let fin = root.join(&name);
    let tmp = root.join(format!("{name}.partial"));
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).map_err(|e| Error::io(&tmp, e))?;
    }
    std::fs::create_dir_all(&tmp).map_err(|e| Error::io(&tmp, e))?;
    let result = write_contents(&tmp, samples, truth_res, native_res);
    if let Err(e) = result {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    if fin.exists() {
        std::fs::remove_dir_all(&fin).map_err(|e| Error::io(&fin, e))?;
    }
    std::fs::rename(&tmp, &fin).map_err(|e| Error::io(&fin, e))?;
    Ok(fin)
}

/// A sparse volume per sample as `NAME_offsets`, `NAME_index`, `NAME_value` (see the
/// module docs).
fn write_sparse<'a>(
    dir: &Path,
    name: &str,
    samples: &'a [Sample],
    res: usize,
    volume: impl Fn(&'a Sample) -> Option<&'a Vec<f32>>,
) -> Result<()> {
    let mut offsets = Vec::with_capacity(samples.len() + 1);
    let mut index = Vec::new();
    let mut value = Vec::new();
    offsets.push(0i64);
    for smp in samples {
        let vol = volume(smp)
            .ok_or_else(|| Error::arg("samples", format!("a sample without its {name} volume")))?;
        if vol.len() != res * res * res {
            return Err(Error::arg(
                "samples",
                format!("a {name} volume of {} voxels; expected {res}^3", vol.len()),
            ));
        }
        for (ix, v) in vol.iter().enumerate() {
            let q = q8(*v);
            if q > 0 {
                index.push(ix as u32);
                value.push(q);
            }
        }
        offsets.push(index.len() as i64);
    }
    write(dir, &format!("{name}_offsets.npy"), &Array1::from(offsets))?;
    write(dir, &format!("{name}_index.npy"), &Array1::from(index))?;
    write(dir, &format!("{name}_value.npy"), &Array1::from(value))
}

fn write_contents(
    dir: &Path,
    samples: &[Sample],
    truth_res: &[usize],
    native_res: &[usize],
) -> Result<()> {
    let s = samples.len();
    let Some(first) = samples.first() else {
        return Err(Error::arg(
            "samples",
            "an empty shard; expected at least one sample",
        ));
    };
    let n = (first.input.len() as f64).cbrt().round() as usize;
    let mut input = Array4::<u8>::zeros((s, n, n, n));
    for (i, smp) in samples.iter().enumerate() {
        if smp.input.len() != n * n * n {
            return Err(Error::arg(
                "samples",
                "samples of different input sizes in one shard",
            ));
        }
        let slot = input.index_axis_mut(ndarray::Axis(0), i);
        for (o, v) in slot.into_iter().zip(&smp.input) {
            *o = q8(*v);
        }
    }
    write(dir, "input.npy", &input)?;
    for (t, &res) in truth_res.iter().enumerate() {
        write_sparse(dir, &format!("truth{res}"), samples, res, |x| {
            x.truth.get(t)
        })?;
    }
    for (t, &res) in native_res.iter().enumerate() {
        write_sparse(dir, &format!("native{res}"), samples, res, |x| {
            x.native.get(t)
        })?;
    }
    // Absent cameras, props and augmentation: written only when some sample has them,
    // so a plain set's shards are what they were.
    if samples
        .iter()
        .any(|x| x.absent.iter().any(|a| *a) || !x.props.is_empty() || x.augmented)
    {
        let cams = first.absent.len();
        write(
            dir,
            "absent.npy",
            &Array2::from_shape_fn((s, cams), |(i, c)| {
                u8::from(samples[i].absent.get(c).copied().unwrap_or(false))
            }),
        )?;
        write(
            dir,
            "props.npy",
            &Array1::from_iter(samples.iter().map(|x| x.props.len() as u8)),
        )?;
        write(
            dir,
            "augmented.npy",
            &Array1::from_iter(samples.iter().map(|x| u8::from(x.augmented))),
        )?;
    }
    let joints = |f: fn(&Sample) -> &pvhpose::skeleton::Pose| {
        Array3::from_shape_fn((s, 26, 3), |(i, j, a)| f(&samples[i])[j][a])
    };
    write(dir, "joints.npy", &joints(|x| &x.joints))?;
    write(dir, "joints_world.npy", &joints(|x| &x.joints_world))?;
    write(
        dir,
        "center.npy",
        &Array2::from_shape_fn((s, 3), |(i, a)| samples[i].center[a]),
    )?;
    write(
        dir,
        "box_edge.npy",
        &Array1::from_iter(samples.iter().map(|x| x.box_edge as f32)),
    )?;
    write(
        dir,
        "clip.npy",
        &Array1::from_iter(samples.iter().map(|x| x.clip as i32)),
    )?;
    write(
        dir,
        "frame.npy",
        &Array1::from_iter(samples.iter().map(|x| x.frame as i32)),
    )?;
    write(
        dir,
        "subject.npy",
        &Array1::from_iter(samples.iter().map(|x| x.subject as i32)),
    )?;
    write(
        dir,
        "yaw.npy",
        &Array1::from_iter(samples.iter().map(|x| x.yaw)),
    )?;
    write(
        dir,
        "located.npy",
        &Array1::from_iter(samples.iter().map(|x| x.located as u8)),
    )?;
    let cams = first.faults.len();
    if samples.iter().any(|x| x.faults.len() != cams) {
        return Err(Error::arg(
            "samples",
            "samples of different camera counts in one shard",
        ));
    }
    write(
        dir,
        "faults.npy",
        &Array2::from_shape_fn((s, cams), |(i, c)| {
            samples[i].faults.get(c).copied().unwrap_or_default()
        }),
    )?;
    Ok(())
}
