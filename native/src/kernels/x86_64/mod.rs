//! x86-64: AVX2 + FMA and AVX-512F kernels. Their statics are reached only through
//! [`super::Kernels::for_isa`], after [`super::Isa::check`] found the features: that is
//! what makes the safe wrappers around the `#[target_feature]` functions sound.

mod avx2;
mod avx512;

use super::{Isa, Kernels};

pub(super) static AVX2: Kernels = Kernels {
    isa: Isa::Avx2,
    conv_tile: avx2::conv_tile,
    dot: avx2::dot,
    sigmoid: avx2::sigmoid,
};

/// AVX-512's own convolution tile; the dot product and logistic are AVX2's (the LSTM's
/// vectors are 78 to 256 long, and the logistic is memory-bound).
pub(super) static AVX512: Kernels = Kernels {
    isa: Isa::Avx512,
    conv_tile: avx512::conv_tile,
    dot: avx2::dot,
    sigmoid: avx2::sigmoid,
};

/// Ok when the CPU has every one of `features`, else which it lacks.
pub(super) fn missing(features: &[&str]) -> Result<(), String> {
    let lacks: Vec<&str> = features.iter().copied().filter(|&f| !has(f)).collect();
    if lacks.is_empty() {
        Ok(())
    } else {
        Err(format!("CPU lacks {}", lacks.join(", ")))
    }
}

/// Whether the CPU (and the OS, for the wider registers) supports `feature`; std caches
/// the detection.
fn has(feature: &str) -> bool {
    use std::arch::is_x86_feature_detected as d;
    match feature {
        "avx2" => d!("avx2"),
        "fma" => d!("fma"),
        "avx512f" => d!("avx512f"),
        _ => false,
    }
}

/// One SIMD tile kernel: the loop of [`super::generic::tile`] over `$lanes`-wide vectors.
/// The AVX2 and AVX-512 kernels differ only in their vector type and intrinsics.
macro_rules! simd_tile {
    ($doc:literal, $feature:literal, $lanes:expr, $vec:ty,
     $zero:ident, $set1:ident, $load:ident, $fma:ident, $store:ident) => {
        /// f32 lanes per vector.
        const LANES: usize = $lanes;

        #[doc = $doc]
        ///
        /// # Safety
        /// As [`crate::kernels::generic::tile`] with `LANES`-wide vectors, and the CPU must
        /// support the target features named in the attribute.
        #[target_feature(enable = $feature)]
        #[allow(clippy::needless_range_loop)]
        unsafe fn tile<const OB: usize, const XB: usize>(a: &Tile, blk: usize, q0: usize) {
            use std::arch::x86_64::*;
            // SAFETY: the pointers cover what the caller guarantees (see `# Safety`).
            unsafe {
                let mut acc: [[$vec; XB]; OB] = [[$zero(); XB]; OB];
                for (o, acc_o) in acc.iter_mut().enumerate() {
                    let b = $set1(*a.bias.add(blk * OB + o));
                    for v in acc_o.iter_mut() {
                        *v = b;
                    }
                }
                let mut w = a.weights.add(blk * a.cin * a.taps * OB);
                for ic in 0..a.cin {
                    let base = a.input.add(ic * a.chan_stride + q0);
                    for t in 0..a.taps {
                        let src = base.add(*a.tap_off.add(t));
                        let wt: [$vec; OB] = std::array::from_fn(|o| $set1(*w.add(o)));
                        for j in 0..XB {
                            let v = $load(src.add(j * LANES));
                            for o in 0..OB {
                                acc[o][j] = $fma(wt[o], v, acc[o][j]);
                            }
                        }
                        w = w.add(OB);
                    }
                }
                for (o, acc_o) in acc.iter().enumerate() {
                    let dst = a.grid.add((blk * OB + o) * a.q_round + q0);
                    for (j, v) in acc_o.iter().enumerate() {
                        $store(dst.add(j * LANES), *v);
                    }
                }
            }
        }
    };
}
use simd_tile;
