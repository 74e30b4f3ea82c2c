//! 3-D convolution (batch 1, group 1, any kernel size, stride and padding), direct, with
//! every buffer sized at load.
//!
//! Why direct and not im2col + GEMM: pvhpose's layers have few channels (1 to 64) and up
//! to 64^3 voxels, so an im2col matrix would be up to 27x the activation it is made from,
//! and the 1-2 channel head layers, which are memory-bound, were the slowest nodes in
//! tract's profile. Here the input is copied once into a zero-padded grid; for stride s it
//! is split into s^3 phase grids, so that every kernel tap reads a contiguous run of that
//! grid at a fixed offset from the output position. An output tile (a few output channels
//! x a few 8-wide vectors of consecutive grid positions) then stays in registers while
//! the kernel loops over input channels and taps: one vector load feeds several output
//! channels. Positions that fall in the padding are computed and dropped when the tile
//! grid is copied to the dense output (bias added in the accumulator, Relu in the copy).

use crate::workers::Workers;

/// The lane count of the tile's vectors (one AVX register of f32).
const LANES: usize = 8;

/// One convolution layer: shapes, weights re-laid for the tile kernel, and its kernel.
pub(super) struct Conv3d {
    cin: usize,
    cout: usize,
    /// Output channels per tile (the weights are padded with zeros to a multiple).
    ob: usize,
    /// Grid positions per tile (vectors per tile x lanes).
    tile: usize,
    blocks: usize,
    stride: usize,
    in_dims: [usize; 3],
    out_dims: [usize; 3],
    pad_begin: [usize; 3],
    /// Each phase grid's dims (the padded input's, divided by the stride, rounded up).
    grid_dims: [usize; 3],
    phase_len: usize,
    /// One input channel's share of the packed input: `stride^3` phase grids plus slack.
    chan_stride: usize,
    /// Grid positions computed per output channel (a whole number of tiles).
    q_round: usize,
    tap_off: Vec<usize>,
    /// `[block][cin][tap][ob]`.
    weights: Vec<f32>,
    /// Per output channel, padded to `blocks * ob`.
    bias: Vec<f32>,
    relu: bool,
    kernel: Kernel,
}

impl std::fmt::Debug for Conv3d {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Conv3d")
            .field("cin", &self.cin)
            .field("cout", &self.cout)
            .field("in_dims", &self.in_dims)
            .field("out_dims", &self.out_dims)
            .field("stride", &self.stride)
            .field("tile", &(self.ob, self.tile))
            .field("relu", &self.relu)
            .finish_non_exhaustive()
    }
}

/// What a tile kernel reads and writes: raw pointers into buffers the layer sized.
struct Tile {
    input: *const f32,
    weights: *const f32,
    bias: *const f32,
    grid: *mut f32,
    tap_off: *const usize,
    taps: usize,
    cin: usize,
    chan_stride: usize,
    q_round: usize,
}

// SAFETY: a Tile is shared by the workers of one layer's run; each task writes a disjoint
// part of `grid` (its block's channels x its positions) and only reads the rest.
unsafe impl Sync for Tile {}

type KernelFn = unsafe fn(&Tile, usize, usize);

#[derive(Clone, Copy)]
struct Kernel(KernelFn);

impl Conv3d {
    /// `in_shape` `[1, cin, d, h, w]`, weights `[cout, cin, k, k, k]` (any k per axis),
    /// `pads` ONNX order (begins then ends; empty = 0), `strides` (empty = 1).
    pub(super) fn new(
        in_shape: &[usize],
        w_shape: &[usize],
        w: &[f32],
        bias: Option<&[f32]>,
        strides: &[i64],
        pads: &[i64],
        relu: bool,
    ) -> Result<Conv3d, String> {
        Conv3d::with_isa(in_shape, w_shape, w, bias, strides, pads, relu, Isa::best())
    }

    /// As [`Conv3d::new`] with the tile kernel for `isa` (tests compare them all).
    #[allow(clippy::too_many_arguments)]
    fn with_isa(
        in_shape: &[usize],
        w_shape: &[usize],
        w: &[f32],
        bias: Option<&[f32]>,
        strides: &[i64],
        pads: &[i64],
        relu: bool,
        isa: Isa,
    ) -> Result<Conv3d, String> {
        if in_shape.len() != 5 || in_shape[0] != 1 {
            return Err(format!(
                "input {in_shape:?}: only 3-D convolution at batch 1 ([1, c, d, h, w]) is supported"
            ));
        }
        if w_shape.len() != 5 || w_shape[1] != in_shape[1] {
            return Err(format!(
                "weights {w_shape:?} do not fit input {in_shape:?} (expected [cout, {}, kd, kh, kw])",
                in_shape[1]
            ));
        }
        let (cin, cout) = (in_shape[1], w_shape[0]);
        let k = [w_shape[2], w_shape[3], w_shape[4]];
        let stride = match strides {
            [] => 1,
            [a, b, c] if a == b && b == c && (1..=4).contains(a) => *a as usize,
            s => {
                return Err(format!(
                    "strides {s:?}: only equal strides of 1 to 4 are supported"
                ))
            }
        };
        let (pb, pe) = match pads {
            [] => ([0; 3], [0; 3]),
            p if p.len() == 6 && p.iter().all(|&x| (0..=8).contains(&x)) => (
                [p[0] as usize, p[1] as usize, p[2] as usize],
                [p[3] as usize, p[4] as usize, p[5] as usize],
            ),
            p => return Err(format!("pads {p:?}: expected 6 values of 0 to 8")),
        };
        if let Some(b) = bias {
            if b.len() != cout {
                return Err(format!(
                    "{} bias values for {cout} output channels",
                    b.len()
                ));
            }
        }
        let in_dims = [in_shape[2], in_shape[3], in_shape[4]];
        let mut out_dims = [0; 3];
        let mut padded = [0; 3];
        let mut grid_dims = [0; 3];
        for a in 0..3 {
            padded[a] = in_dims[a] + pb[a] + pe[a];
            if k[a] == 0 || padded[a] < k[a] {
                return Err(format!(
                    "kernel {k:?} does not fit the padded input {padded:?}"
                ));
            }
            out_dims[a] = (padded[a] - k[a]) / stride + 1;
            grid_dims[a] = padded[a].div_ceil(stride);
        }
        let phase_len = grid_dims.iter().product::<usize>();
        let plane = grid_dims[1] * grid_dims[2];
        let mut tap_off = Vec::with_capacity(k.iter().product());
        for dz in 0..k[0] {
            for dy in 0..k[1] {
                for dx in 0..k[2] {
                    let phase = ((dz % stride) * stride + dy % stride) * stride + dx % stride;
                    tap_off.push(
                        phase * phase_len
                            + (dz / stride) * plane
                            + (dy / stride) * grid_dims[2]
                            + dx / stride,
                    );
                }
            }
        }
        let taps = tap_off.len();
        if w.len() != cout * cin * taps {
            return Err(format!("{} weights for shape {w_shape:?}", w.len()));
        }
        let (kernel, ob, tile) = isa.kernel(cout);
        let blocks = cout.div_ceil(ob);
        let q_len = (out_dims[0] - 1) * plane + (out_dims[1] - 1) * grid_dims[2] + out_dims[2];
        let q_round = q_len.div_ceil(tile) * tile;
        // A tile may read past its channel's phase grids by up to one tile: slack.
        let chan_stride = stride.pow(3) * phase_len + tile;
        let mut weights = vec![0.0; blocks * ob * cin * taps];
        for oc in 0..cout {
            let (blk, o) = (oc / ob, oc % ob);
            for ic in 0..cin {
                for t in 0..taps {
                    weights[((blk * cin + ic) * taps + t) * ob + o] = w[(oc * cin + ic) * taps + t];
                }
            }
        }
        let mut b = vec![0.0; blocks * ob];
        if let Some(bias) = bias {
            b[..cout].copy_from_slice(bias);
        }
        Ok(Conv3d {
            cin,
            cout,
            ob,
            blocks,
            stride,
            in_dims,
            out_dims,
            pad_begin: pb,
            grid_dims,
            phase_len,
            chan_stride,
            q_round,
            tap_off,
            weights,
            bias: b,
            relu,
            tile,
            kernel,
        })
    }

    pub(super) fn output_shape(&self) -> Vec<usize> {
        vec![
            1,
            self.cout,
            self.out_dims[0],
            self.out_dims[1],
            self.out_dims[2],
        ]
    }

    /// Scratch this layer needs: (packed input, tile grid), in f32s.
    pub(super) fn scratch(&self) -> (usize, usize) {
        (
            self.cin * self.chan_stride,
            self.blocks * self.ob * self.q_round,
        )
    }

    fn input_len(&self) -> usize {
        self.cin * self.in_dims.iter().product::<usize>()
    }

    fn output_len(&self) -> usize {
        self.cout * self.out_dims.iter().product::<usize>()
    }

    /// `output = conv(input)`; `packed` and `grid` are scratch of at least [`Self::scratch`].
    pub(super) fn run(
        &self,
        input: &[f32],
        output: &mut [f32],
        packed: &mut [f32],
        grid: &mut [f32],
        workers: &Workers,
    ) {
        let (np, ng) = self.scratch();
        assert!(
            input.len() == self.input_len()
                && output.len() == self.output_len()
                && packed.len() >= np
                && grid.len() >= ng,
            "conv buffers do not match the plan"
        );
        let packed = &mut packed[..np];
        self.pack(input, packed, workers);
        let tile = Tile {
            input: packed.as_ptr(),
            weights: self.weights.as_ptr(),
            bias: self.bias.as_ptr(),
            grid: grid.as_mut_ptr(),
            tap_off: self.tap_off.as_ptr(),
            taps: self.tap_off.len(),
            cin: self.cin,
            chan_stride: self.chan_stride,
            q_round: self.q_round,
        };
        let tile_len = self.tile;
        let per_block = self.q_round / tile_len;
        // Tasks of several tiles each, enough of them to balance two or more workers.
        let chunk = per_block.div_ceil(16).max(1);
        let chunks = per_block.div_ceil(chunk);
        let kernel = self.kernel.0;
        workers.run(self.blocks * chunks, &|task| {
            let (blk, c) = (task / chunks, task % chunks);
            let end = ((c + 1) * chunk).min(per_block);
            for t in c * chunk..end {
                // SAFETY: every pointer was sized at load for exactly this layer
                // (asserted above); tiles of different tasks write disjoint positions.
                unsafe { kernel(&tile, blk, t * tile_len) };
            }
        });
        self.unpack(grid, output, workers);
    }

    /// Input into the zero-padded phase grids (zeroed first: the scratch is shared), one
    /// channel per task.
    fn pack(&self, input: &[f32], packed: &mut [f32], workers: &Workers) {
        let [d, h, w] = self.in_dims;
        let [_, gh, gw] = self.grid_dims;
        let s = self.stride;
        workers.for_each_chunk(packed, self.chan_stride, &|c, dst| {
            dst.fill(0.0);
            for z in 0..d {
                let pz = z + self.pad_begin[0];
                for y in 0..h {
                    let py = y + self.pad_begin[1];
                    let src = &input[((c * d + z) * h + y) * w..][..w];
                    if s == 1 {
                        let at = (pz * gh + py) * gw + self.pad_begin[2];
                        dst[at..at + w].copy_from_slice(src);
                    } else {
                        let phase_zy = (pz % s) * s + py % s;
                        let row = ((pz / s) * gh + py / s) * gw;
                        for (x, &v) in src.iter().enumerate() {
                            let px = x + self.pad_begin[2];
                            dst[(phase_zy * s + px % s) * self.phase_len + row + px / s] = v;
                        }
                    }
                }
            }
        });
    }

    /// The valid grid positions into the dense output, Relu applied if fused; one output
    /// channel per task.
    fn unpack(&self, grid: &[f32], output: &mut [f32], workers: &Workers) {
        let [od, oh, ow] = self.out_dims;
        let [_, gh, gw] = self.grid_dims;
        workers.for_each_chunk(output, od * oh * ow, &|c, dst| {
            let src = &grid[c * self.q_round..];
            for z in 0..od {
                for y in 0..oh {
                    let row = &src[(z * gh + y) * gw..][..ow];
                    let out = &mut dst[(z * oh + y) * ow..][..ow];
                    if self.relu {
                        for (d, &v) in out.iter_mut().zip(row) {
                            *d = v.max(0.0);
                        }
                    } else {
                        out.copy_from_slice(row);
                    }
                }
            }
        });
    }
}

/// Which tile kernel: chosen once at load from what the CPU has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Isa {
    Portable,
    #[cfg(target_arch = "x86_64")]
    Avx2,
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

impl Isa {
    fn best() -> Isa {
        Isa::available().last().copied().unwrap_or(Isa::Portable)
    }

    /// Every kernel this CPU can run, slowest first.
    fn available() -> Vec<Isa> {
        #[allow(unused_mut)]
        let mut v = vec![Isa::Portable];
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("fma") {
                v.push(Isa::Avx2);
            }
            if has!("avx512f") {
                v.push(Isa::Avx512);
            }
        }
        v
    }

    /// The kernel for `cout` output channels: (kernel, channels per tile, positions per
    /// tile). Tiles hold about 12 accumulators of the 16 AVX registers, 24 of the 32
    /// AVX-512 ones; the channel count is picked to waste the fewest padded channels.
    fn kernel(self, cout: usize) -> (Kernel, usize, usize) {
        let ob = match cout {
            1..=3 => cout,
            c if c % 4 == 0 => 4,
            c if c % 3 == 0 => 3,
            c if c % 2 == 0 => 2,
            _ => 4,
        };
        match self {
            Isa::Portable => {
                let (k, xb): (KernelFn, usize) = match ob {
                    1 => (portable_tile::<1, 8>, 8),
                    2 => (portable_tile::<2, 6>, 6),
                    3 => (portable_tile::<3, 4>, 4),
                    _ => (portable_tile::<4, 3>, 3),
                };
                (Kernel(k), ob, xb * LANES)
            }
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => {
                let (k, xb): (KernelFn, usize) = match ob {
                    1 => (avx2::tile::<1, 8>, 8),
                    2 => (avx2::tile::<2, 6>, 6),
                    3 => (avx2::tile::<3, 4>, 4),
                    _ => (avx2::tile::<4, 3>, 3),
                };
                (Kernel(k), ob, xb * avx2::LANES)
            }
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                let (k, xb): (KernelFn, usize) = match ob {
                    1 => (avx512::tile::<1, 12>, 12),
                    2 => (avx512::tile::<2, 10>, 10),
                    3 => (avx512::tile::<3, 8>, 8),
                    _ => (avx512::tile::<4, 6>, 6),
                };
                (Kernel(k), ob, xb * avx512::LANES)
            }
        }
    }
}

/// The tile kernel in plain Rust (any CPU; what the AVX2 one must agree with).
///
/// # Safety
/// `a`'s pointers must cover block `blk`'s weights and bias, `cin` channels of the packed
/// input up to `q0 + XB * LANES` past every tap offset, and the block's grid rows.
#[allow(clippy::needless_range_loop)] // the register tile reads clearest indexed
unsafe fn portable_tile<const OB: usize, const XB: usize>(a: &Tile, blk: usize, q0: usize) {
    let mut acc = [[[0.0f32; LANES]; XB]; OB];
    for (o, acc_o) in acc.iter_mut().enumerate() {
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

/// One SIMD tile kernel: the same loop as [`portable_tile`] over `$lanes`-wide vectors.
/// The AVX2 and AVX-512 kernels differ only in their vector type and intrinsics.
#[cfg(target_arch = "x86_64")]
macro_rules! simd_tile {
    ($module:ident, $doc:literal, $feature:literal, $lanes:expr, $vec:ty,
     $zero:ident, $set1:ident, $load:ident, $fma:ident, $store:ident) => {
        mod $module {
            use super::Tile;
            use std::arch::x86_64::*;

            pub(super) const LANES: usize = $lanes;

            #[doc = $doc]
            ///
            /// # Safety
            /// As [`super::portable_tile`] with `LANES`-wide vectors, and the CPU must
            /// support the target features named in the attribute.
            #[target_feature(enable = $feature)]
            #[allow(clippy::needless_range_loop)]
            pub(super) unsafe fn tile<const OB: usize, const XB: usize>(
                a: &Tile,
                blk: usize,
                q0: usize,
            ) {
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
        }
    };
}

#[cfg(target_arch = "x86_64")]
simd_tile!(
    avx2,
    "The tile kernel with AVX2 + FMA (8 lanes, 16 registers; chosen at load when the CPU has them).",
    "avx2,fma",
    8,
    __m256,
    _mm256_setzero_ps,
    _mm256_set1_ps,
    _mm256_loadu_ps,
    _mm256_fmadd_ps,
    _mm256_storeu_ps
);

#[cfg(target_arch = "x86_64")]
simd_tile!(
    avx512,
    "The tile kernel with AVX-512F (16 lanes, 32 registers; chosen at load when the CPU has it).",
    "avx512f",
    16,
    __m512,
    _mm512_setzero_ps,
    _mm512_set1_ps,
    _mm512_loadu_ps,
    _mm512_fmadd_ps,
    _mm512_storeu_ps
);

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition, voxel by voxel: the reference every layout trick must match.
    #[allow(clippy::too_many_arguments)]
    fn reference(
        input: &[f32],
        dims: [usize; 3],
        cin: usize,
        w: &[f32],
        cout: usize,
        k: usize,
        bias: &[f32],
        stride: usize,
        pad: usize,
    ) -> (Vec<f32>, [usize; 3]) {
        let od = dims.map(|d| (d + 2 * pad - k) / stride + 1);
        let mut out = vec![0.0; cout * od.iter().product::<usize>()];
        for oc in 0..cout {
            for z in 0..od[0] {
                for y in 0..od[1] {
                    for x in 0..od[2] {
                        let mut s = bias[oc] as f64;
                        for ic in 0..cin {
                            for dz in 0..k {
                                for dy in 0..k {
                                    for dx in 0..k {
                                        let iz = (z * stride + dz) as isize - pad as isize;
                                        let iy = (y * stride + dy) as isize - pad as isize;
                                        let ix = (x * stride + dx) as isize - pad as isize;
                                        if iz < 0
                                            || iy < 0
                                            || ix < 0
                                            || iz >= dims[0] as isize
                                            || iy >= dims[1] as isize
                                            || ix >= dims[2] as isize
                                        {
                                            continue;
                                        }
                                        let i = ((ic * dims[0] + iz as usize) * dims[1]
                                            + iy as usize)
                                            * dims[2]
                                            + ix as usize;
                                        let wi = (((oc * cin + ic) * k + dz) * k + dy) * k + dx;
                                        s += (input[i] * w[wi]) as f64;
                                    }
                                }
                            }
                        }
                        out[((oc * od[0] + z) * od[1] + y) * od[2] + x] = s as f32;
                    }
                }
            }
        }
        (out, od)
    }

    fn pseudo(n: usize, seed: u32) -> Vec<f32> {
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

    #[test]
    fn every_kernel_matches_the_definition_for_every_tile_shape_stride_and_size() {
        // The CPUs here have AVX-512: all three kernels are checked (printed).
        println!("kernels: {:?}", Isa::available());
        let workers = Workers::new(2).unwrap();
        // (cin, cout, dims, k, stride, pad): odd sizes, every tile shape, strides 1 and 2.
        let cases = [
            (1, 8, [7, 5, 9], 3, 1, 1),
            (3, 1, [6, 6, 6], 3, 1, 1),
            (2, 2, [5, 8, 4], 3, 2, 1),
            (4, 3, [4, 4, 4], 3, 1, 1),
            (5, 6, [9, 7, 6], 3, 2, 1),
            (2, 5, [6, 5, 7], 3, 1, 0),
            (3, 7, [8, 8, 8], 5, 2, 2),
            (16, 16, [8, 8, 8], 3, 1, 1),
        ];
        for (n, &(cin, cout, dims, k, stride, pad)) in cases.iter().enumerate() {
            let input = pseudo(cin * dims.iter().product::<usize>(), n as u32);
            let w = pseudo(cout * cin * k * k * k, 100 + n as u32);
            let bias = pseudo(cout, 200 + n as u32);
            let (want, od) = reference(&input, dims, cin, &w, cout, k, &bias, stride, pad);
            for (relu, isa) in [false, true]
                .into_iter()
                .flat_map(|r| Isa::available().into_iter().map(move |i| (r, i)))
            {
                let conv = Conv3d::with_isa(
                    &[1, cin, dims[0], dims[1], dims[2]],
                    &[cout, cin, k, k, k],
                    &w,
                    Some(&bias),
                    &[stride as i64; 3],
                    &[pad as i64; 6],
                    relu,
                    isa,
                )
                .unwrap();
                assert_eq!(conv.output_shape(), vec![1, cout, od[0], od[1], od[2]]);
                let (np, ng) = conv.scratch();
                // Dirty scratch: the layer must not depend on what is left in it.
                let mut packed = vec![f32::NAN; np + 5];
                let mut grid = vec![f32::NAN; ng + 5];
                let mut out = vec![f32::NAN; want.len()];
                for _ in 0..2 {
                    conv.run(&input, &mut out, &mut packed, &mut grid, &workers);
                    for (i, (&g, &r)) in out.iter().zip(&want).enumerate() {
                        let r = if relu { r.max(0.0) } else { r };
                        assert!(
                            (g - r).abs() <= 1e-4 * (1.0 + r.abs()),
                            "case {n} relu {relu} {isa:?}: out[{i}] = {g}, expected {r}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn refuses_what_it_cannot_run() {
        let w = vec![0.0; 27];
        let ok = |s: &[i64], p: &[i64], shape: &[usize]| {
            Conv3d::new(shape, &[1, 1, 3, 3, 3], &w, None, s, p, false).is_ok()
        };
        assert!(ok(&[], &[1; 6], &[1, 1, 4, 4, 4]));
        assert!(!ok(&[1, 2, 1], &[1; 6], &[1, 1, 4, 4, 4]));
        assert!(!ok(&[], &[1; 6], &[2, 1, 4, 4, 4]));
        assert!(!ok(&[], &[1; 6], &[1, 2, 4, 4, 4]));
        assert!(!ok(&[], &[0; 6], &[1, 1, 2, 4, 4]));
        assert!(!ok(&[], &[-1; 6], &[1, 1, 4, 4, 4]));
    }
}
