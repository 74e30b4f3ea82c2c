//! Shape arithmetic at load: reshapes, squeezes, broadcasts, and the small constant
//! gathers and concatenations of an exported LSTM's shape chains.

use super::Known;

pub(super) fn reshape(src: &[usize], spec: &[i64], allowzero: bool) -> Result<Vec<usize>, String> {
    let n: usize = src.iter().product();
    let mut out = Vec::with_capacity(spec.len());
    let mut infer = None;
    for (i, &d) in spec.iter().enumerate() {
        match d {
            -1 if infer.is_none() => {
                infer = Some(i);
                out.push(1);
            }
            0 if !allowzero => out
                .push(*src.get(i).ok_or_else(|| {
                    format!("0 at position {i} copies a dimension {src:?} lacks")
                })?),
            d if d >= 0 => out.push(d as usize),
            d => return Err(format!("reshape to {spec:?}: bad dimension {d}")),
        }
    }
    let known: usize = out.iter().product();
    if let Some(i) = infer {
        if known == 0 || !n.is_multiple_of(known) {
            return Err(format!("cannot reshape {src:?} to {spec:?}"));
        }
        out[i] = n / known;
    }
    if out.iter().product::<usize>() != n {
        return Err(format!("cannot reshape {src:?} ({n} values) to {spec:?}"));
    }
    Ok(out)
}

fn norm_axes(axes: &[i64], rank: usize) -> Result<Vec<usize>, String> {
    axes.iter()
        .map(|&a| {
            let b = if a < 0 { a + rank as i64 } else { a };
            if (0..rank as i64).contains(&b) {
                Ok(b as usize)
            } else {
                Err(format!("axis {a} out of range for rank {rank}"))
            }
        })
        .collect()
}

pub(super) fn squeeze(shape: &[usize], axes: &[i64]) -> Result<Vec<usize>, String> {
    let axes = if axes.is_empty() {
        (0..shape.len()).filter(|&i| shape[i] == 1).collect()
    } else {
        norm_axes(axes, shape.len())?
    };
    if let Some(&a) = axes.iter().find(|&&a| shape[a] != 1) {
        return Err(format!("cannot squeeze axis {a} of {shape:?}"));
    }
    Ok((0..shape.len())
        .filter(|i| !axes.contains(i))
        .map(|i| shape[i])
        .collect())
}

pub(super) fn unsqueeze(shape: &[usize], axes: &[i64]) -> Result<Vec<usize>, String> {
    let rank = shape.len() + axes.len();
    let axes = norm_axes(axes, rank)?;
    let mut src = shape.iter();
    (0..rank)
        .map(|i| {
            if axes.contains(&i) {
                Ok(1)
            } else {
                src.next().copied().ok_or_else(|| "bad axes".to_owned())
            }
        })
        .collect()
}

pub(super) fn concat(parts: &[Known], axis: i64) -> Result<Known, String> {
    // Only what shape arithmetic needs: 1-D int64 (or f32) constants.
    let mut ints = Vec::new();
    let mut floats = Vec::new();
    for p in parts {
        match p {
            Known::I64 { shape, data } if shape.len() == 1 => ints.extend_from_slice(data),
            Known::F32 { shape, data } if shape.len() == 1 => floats.extend_from_slice(data),
            _ => {
                return Err(format!(
                    "only 1-D constants can be concatenated (axis {axis}); got {:?}",
                    p.shape()
                ))
            }
        }
    }
    match (ints.is_empty(), floats.is_empty()) {
        (false, true) => Ok(Known::I64 {
            shape: vec![ints.len()],
            data: ints,
        }),
        (true, _) => Ok(Known::F32 {
            shape: vec![floats.len()],
            data: floats,
        }),
        _ => Err("mixed element types".into()),
    }
}

/// Numpy broadcasting of two shapes.
/// Most values any tensor of a plan may hold: 2^26 (256 MiB of f32), 32 times the largest
/// of pvhpose's networks (a 128^3 volume, intermediates of 8 M values). A file that folds
/// or declares more (an `Expand` to 10^17 values, say) is refused at load instead of
/// asking the allocator for it.
pub const MAX_ELEMENTS: usize = 1 << 26;

/// The number of values of `shape`, or why it is too many.
pub(super) fn elements(shape: &[usize]) -> Result<usize, String> {
    shape
        .iter()
        .try_fold(1usize, |n, &d| n.checked_mul(d))
        .filter(|&n| n <= MAX_ELEMENTS)
        .ok_or_else(|| {
            format!("a tensor of shape {shape:?}; expected at most {MAX_ELEMENTS} values")
        })
}

pub(super) fn broadcast_shape(a: &[usize], b: &[i64]) -> Result<Vec<usize>, String> {
    let out = broadcast_dims(a, &b.iter().map(|&d| d.max(0) as usize).collect::<Vec<_>>())?;
    elements(&out)?;
    Ok(out)
}

pub(super) fn broadcast_dims(a: &[usize], b: &[usize]) -> Result<Vec<usize>, String> {
    let r = a.len().max(b.len());
    (0..r)
        .map(|i| {
            let x = if i + a.len() >= r {
                a[i + a.len() - r]
            } else {
                1
            };
            let y = if i + b.len() >= r {
                b[i + b.len() - r]
            } else {
                1
            };
            match (x, y) {
                (x, y) if x == y => Ok(x),
                (1, y) => Ok(y),
                (x, 1) => Ok(x),
                _ => Err(format!("shapes {a:?} and {b:?} do not broadcast")),
            }
        })
        .collect()
}

/// `data` of `shape` broadcast to `out` (small constants only).
pub(super) fn expand(data: &[f32], shape: &[usize], out: &[usize]) -> Vec<f32> {
    let r = out.len();
    let pad = r - shape.len();
    let dims: Vec<usize> = (0..r)
        .map(|i| if i < pad { 1 } else { shape[i - pad] })
        .collect();
    let mut strides = vec![0usize; r];
    let mut s = 1;
    for i in (0..r).rev() {
        strides[i] = if dims[i] == 1 { 0 } else { s };
        s *= dims[i];
    }
    let n: usize = out.iter().product();
    let mut v = Vec::with_capacity(n);
    let mut idx = vec![0usize; r];
    for _ in 0..n {
        v.push(data[idx.iter().zip(&strides).map(|(i, s)| i * s).sum::<usize>()]);
        for d in (0..r).rev() {
            idx[d] += 1;
            if idx[d] < out[d] {
                break;
            }
            idx[d] = 0;
        }
    }
    v
}

pub(super) fn gather<T: Copy>(
    data: &[T],
    outer: usize,
    len: usize,
    inner: usize,
    idx: &[usize],
) -> Vec<T> {
    let mut v = Vec::with_capacity(outer * idx.len() * inner);
    for o in 0..outer {
        for &i in idx {
            let s = (o * len + i) * inner;
            v.extend_from_slice(&data[s..s + inner]);
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reshape_infers_and_copies() {
        assert_eq!(
            reshape(&[1, 32, 4, 4, 4], &[1, -1], false).unwrap(),
            vec![1, 2048]
        );
        assert_eq!(reshape(&[2, 3, 4], &[0, 12], false).unwrap(), vec![2, 12]);
        assert!(reshape(&[2, 3], &[4, -1], false).is_err());
        assert!(reshape(&[2, 3], &[-1, -1], false).is_err());
    }

    #[test]
    fn squeeze_unsqueeze_broadcast_expand() {
        assert_eq!(squeeze(&[5, 1, 1, 128], &[1]).unwrap(), vec![5, 1, 128]);
        assert!(squeeze(&[5, 2], &[1]).is_err());
        assert_eq!(unsqueeze(&[3], &[0]).unwrap(), vec![1, 3]);
        assert_eq!(broadcast_dims(&[1, 1, 3], &[2, 1]).unwrap(), vec![1, 2, 3]);
        assert!(broadcast_dims(&[2], &[3]).is_err());
        assert_eq!(
            expand(&[1.0, 2.0], &[2, 1], &[2, 3]),
            vec![1.0, 1.0, 1.0, 2.0, 2.0, 2.0]
        );
        assert_eq!(gather(&[1, 2, 3, 4, 5, 6], 2, 3, 1, &[2]), vec![3, 6]);
    }
}
