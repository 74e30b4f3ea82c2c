//! The AVX-512F convolution tile (16 lanes, 32 registers).

use crate::kernels::{Tile, TileFn};

super::simd_tile!(
    "The convolution tile with AVX-512F.",
    "avx512f",
    16,
    __m512,
    _mm512_setzero_ps,
    _mm512_set1_ps,
    _mm512_loadu_ps,
    _mm512_fmadd_ps,
    _mm512_storeu_ps
);

/// The tile for `channels` output channels: (kernel, positions per tile), about 24
/// accumulators.
pub(super) fn conv_tile(channels: usize) -> (TileFn, usize) {
    let (k, xb): (TileFn, usize) = match channels {
        1 => (tile::<1, 12>, 12),
        2 => (tile::<2, 10>, 10),
        3 => (tile::<3, 8>, 8),
        _ => (tile::<4, 6>, 6),
    };
    (k, xb * LANES)
}
