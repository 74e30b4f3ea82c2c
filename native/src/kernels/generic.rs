//! The reference kernels in plain Rust: any CPU runs them, and every vector kernel must
//! agree with them. Written in independent 8-wide lanes, so that they vectorise without
//! fast-math on any target the compiler knows.

use super::{Tile, TileFn};

/// The lane count of the tile's vectors (one AVX register of f32).
const LANES: usize = 8;

/// The tile for `channels` output channels: (kernel, positions per tile).
pub(crate) fn conv_tile(channels: usize) -> (TileFn, usize) {
    let (k, xb): (TileFn, usize) = match channels {
        1 => (tile::<1, 8>, 8),
        2 => (tile::<2, 6>, 6),
        3 => (tile::<3, 4>, 4),
        _ => (tile::<4, 3>, 3),
    };
    (k, xb * LANES)
}

/// One convolution tile: `OB` output channels x `XB * LANES` consecutive grid positions,
/// accumulated over every input channel and kernel tap, bias first.
///
/// # Safety
/// `a`'s pointers must cover block `blk`'s weights and bias, `cin` channels of the packed
/// input up to `q0 + XB * LANES` past every tap offset, and the block's grid rows.
#[allow(clippy::needless_range_loop)] // the register tile reads clearest indexed
pub(crate) unsafe fn tile<const OB: usize, const XB: usize>(a: &Tile, blk: usize, q0: usize) {
    let mut acc = [[[0.0f32; LANES]; XB]; OB];
    for (o, acc_o) in acc.iter_mut().enumerate() {
        // SAFETY (this and every access below): within the bounds the caller guarantees.
        let b = unsafe { *a.bias.add(blk * OB + o) };
        for v in acc_o.iter_mut() {
            *v = [b; LANES];
        }
    }
    let mut w = unsafe { a.weights.add(blk * a.cin * a.taps * OB) };
    for ic in 0..a.cin {
        let base = unsafe { a.input.add(ic * a.chan_stride + q0) };
        for t in 0..a.taps {
            let src = unsafe { base.add(*a.tap_off.add(t)) };
            let wt: [f32; OB] = std::array::from_fn(|o| unsafe { *w.add(o) });
            for j in 0..XB {
                let v: [f32; LANES] = std::array::from_fn(|l| unsafe { *src.add(j * LANES + l) });
                for o in 0..OB {
                    for l in 0..LANES {
                        acc[o][j][l] += wt[o] * v[l];
                    }
                }
            }
            w = unsafe { w.add(OB) };
        }
    }
    for (o, acc_o) in acc.iter().enumerate() {
        let dst = unsafe { a.grid.add((blk * OB + o) * a.q_round + q0) };
        for (j, v) in acc_o.iter().enumerate() {
            for (l, &x) in v.iter().enumerate() {
                unsafe { *dst.add(j * LANES + l) = x };
            }
        }
    }
}

/// A dot product in 8 independent lanes (so that it vectorises without fast-math).
pub(crate) fn dot(a: &[f32], b: &[f32]) -> f32 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f32 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for l in 0..8 {
            acc[l] += x[l] * y[l];
        }
    }
    acc.iter().sum::<f32>() + tail
}

/// The logistic function, one value at a time with libm's `exp`.
pub(crate) fn sigmoid(x: &[f32], y: &mut [f32]) {
    for (o, &v) in y.iter_mut().zip(x) {
        *o = sigmoid1(v);
    }
}

/// `1 / (1 + exp(-v))`.
pub(crate) fn sigmoid1(v: f32) -> f32 {
    1.0 / (1.0 + (-v).exp())
}

#[cfg(test)]
pub(crate) mod tests {
    /// Deterministic values in [-1, 1] (xorshift).
    pub(crate) fn pseudo(n: usize, seed: u32) -> Vec<f32> {
        let mut s = seed.wrapping_mul(2654435761).wrapping_add(1);
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s % 2001) as f32 / 1000.0 - 1.0
            })
            .collect()
    }
}
