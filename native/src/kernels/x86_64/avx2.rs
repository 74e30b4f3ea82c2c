//! AVX2 + FMA kernels (8 lanes, 16 registers): the convolution tile, the dot product and
//! the logistic function.
//!
//! The safe `dot` and `sigmoid` here call `#[target_feature]` code: they are sound because
//! they are reached only through the `AVX2` and `AVX512` statics, which
//! `Kernels::for_isa` hands out after checking that the CPU has AVX2 and FMA.

use std::arch::x86_64::*;

use crate::kernels::generic;
use crate::kernels::{Tile, TileFn};

super::simd_tile!(
    "The convolution tile with AVX2 + FMA.",
    "avx2,fma",
    8,
    __m256,
    _mm256_setzero_ps,
    _mm256_set1_ps,
    _mm256_loadu_ps,
    _mm256_fmadd_ps,
    _mm256_storeu_ps
);

/// The tile for `channels` output channels: (kernel, positions per tile), about 12
/// accumulators.
pub(super) fn conv_tile(channels: usize) -> (TileFn, usize) {
    let (k, xb): (TileFn, usize) = match channels {
        1 => (tile::<1, 8>, 8),
        2 => (tile::<2, 6>, 6),
        3 => (tile::<3, 4>, 4),
        _ => (tile::<4, 3>, 3),
    };
    (k, xb * LANES)
}

/// [`generic::dot`] with two 8-lane FMA accumulators.
pub(super) fn dot(a: &[f32], b: &[f32]) -> f32 {
    // SAFETY: the CPU has AVX2 and FMA (see the module's note).
    unsafe { dot_avx2(a, b) }
}

#[target_feature(enable = "avx2,fma")]
unsafe fn dot_avx2(a: &[f32], b: &[f32]) -> f32 {
    let n = a.len().min(b.len());
    let (mut acc0, mut acc1) = (_mm256_setzero_ps(), _mm256_setzero_ps());
    let mut i = 0;
    // SAFETY: every load is of 8 values starting below n - 7.
    unsafe {
        while i + 16 <= n {
            acc0 = _mm256_fmadd_ps(
                _mm256_loadu_ps(a.as_ptr().add(i)),
                _mm256_loadu_ps(b.as_ptr().add(i)),
                acc0,
            );
            acc1 = _mm256_fmadd_ps(
                _mm256_loadu_ps(a.as_ptr().add(i + 8)),
                _mm256_loadu_ps(b.as_ptr().add(i + 8)),
                acc1,
            );
            i += 16;
        }
        if i + 8 <= n {
            acc0 = _mm256_fmadd_ps(
                _mm256_loadu_ps(a.as_ptr().add(i)),
                _mm256_loadu_ps(b.as_ptr().add(i)),
                acc0,
            );
            i += 8;
        }
        let mut lanes = [0.0f32; 8];
        _mm256_storeu_ps(lanes.as_mut_ptr(), _mm256_add_ps(acc0, acc1));
        lanes.iter().sum::<f32>()
            + a[i..n]
                .iter()
                .zip(&b[i..n])
                .map(|(x, y)| x * y)
                .sum::<f32>()
    }
}

/// The logistic function 8 at a time (the x4 volume is 2 M values, where libm's `expf`
/// one by one cost 9 % of the run); the last few values by [`generic::sigmoid1`].
pub(super) fn sigmoid(x: &[f32], y: &mut [f32]) {
    let n = x.len().min(y.len());
    // SAFETY: the CPU has AVX2 and FMA (see the module's note); it reads and writes below n.
    let done = unsafe { sigmoid_avx2(&x[..n], &mut y[..n]) };
    for (o, &v) in y[done..n].iter_mut().zip(&x[done..n]) {
        *o = generic::sigmoid1(v);
    }
}

/// `1 / (1 + exp(-x))` for the whole 8-value chunks of `x`; returns how many were done.
/// exp by Cody-Waite range reduction and Cephes' degree-5 polynomial (relative error about
/// 2e-7, against 1e-4 allowed on the volume).
#[target_feature(enable = "avx2,fma")]
unsafe fn sigmoid_avx2(x: &[f32], y: &mut [f32]) -> usize {
    let n = x.len().min(y.len()) / 8 * 8;
    let c = |v: f32| _mm256_set1_ps(v);
    for i in (0..n).step_by(8) {
        // SAFETY: i + 8 <= n <= both lengths.
        unsafe {
            let v = _mm256_loadu_ps(x.as_ptr().add(i));
            // e = exp(-v), with -v clamped where expf over/underflows.
            let t = _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(c(0.0), v), c(-87.3)), c(88.3));
            let k = _mm256_round_ps(
                _mm256_mul_ps(t, c(std::f32::consts::LOG2_E)),
                _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC,
            );
            let r = _mm256_fnmadd_ps(k, c(0.693_359_4), t);
            let r = _mm256_fnmadd_ps(k, c(-2.121_944_4e-4), r);
            let mut p = c(1.987_569_1e-4);
            p = _mm256_fmadd_ps(p, r, c(1.398_2e-3));
            p = _mm256_fmadd_ps(p, r, c(8.333_452e-3));
            p = _mm256_fmadd_ps(p, r, c(4.166_579_6e-2));
            p = _mm256_fmadd_ps(p, r, c(0.166_666_65));
            p = _mm256_fmadd_ps(p, r, c(0.5));
            let e = _mm256_fmadd_ps(_mm256_mul_ps(p, r), r, _mm256_add_ps(r, c(1.0)));
            let scale = _mm256_castsi256_ps(_mm256_slli_epi32(
                _mm256_add_epi32(_mm256_cvtps_epi32(k), _mm256_set1_epi32(127)),
                23,
            ));
            let e = _mm256_mul_ps(e, scale);
            _mm256_storeu_ps(
                y.as_mut_ptr().add(i),
                _mm256_div_ps(c(1.0), _mm256_add_ps(c(1.0), e)),
            );
        }
    }
    n
}
