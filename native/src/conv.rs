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

use crate::kernels::{ConvTile, Kernels, Tile};
use crate::workers::Workers;

/// One convolution layer: shapes, weights re-laid for the tile kernel, and its kernel.
pub(crate) struct Conv3d {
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
    kernel: ConvTile,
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

impl Conv3d {
    /// `in_shape` `[1, cin, d, h, w]`, weights `[cout, cin, k, k, k]` (any k per axis),
    /// `pads` ONNX order (begins then ends; empty = 0), `strides` (empty = 1); the tile
    /// kernel from `kernels`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        in_shape: &[usize],
        w_shape: &[usize],
        w: &[f32],
        bias: Option<&[f32]>,
        strides: &[i64],
        pads: &[i64],
        relu: bool,
        kernels: &Kernels,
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
        let kernel = kernels.conv_tile(cout);
        let (ob, tile) = (kernel.channels, kernel.positions);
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

    pub(crate) fn output_shape(&self) -> Vec<usize> {
        vec![
            1,
            self.cout,
            self.out_dims[0],
            self.out_dims[1],
            self.out_dims[2],
        ]
    }

    /// Multiply-adds of one run: every output value reads `cin` x taps weights.
    pub(crate) fn multiply_adds(&self) -> u64 {
        (self.output_len() * self.cin * self.tap_off.len()) as u64
    }

    /// Scratch this layer needs: (packed input, tile grid), in f32s.
    pub(crate) fn scratch(&self) -> (usize, usize) {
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
    pub(crate) fn run(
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
        let kernel = self.kernel.kernel;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernels::generic::tests::pseudo;
    use crate::kernels::tests::every_kernel;
    use crate::kernels::Isa;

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

    #[test]
    fn every_kernel_matches_the_definition_for_every_tile_shape_stride_and_size() {
        // Every tile kernel this CPU runs (a line is printed for each one skipped).
        let kernels = every_kernel();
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
            for (relu, kern) in [false, true]
                .into_iter()
                .flat_map(|r| kernels.iter().map(move |k| (r, *k)))
            {
                let conv = Conv3d::new(
                    &[1, cin, dims[0], dims[1], dims[2]],
                    &[cout, cin, k, k, k],
                    &w,
                    Some(&bias),
                    &[stride as i64; 3],
                    &[pad as i64; 6],
                    relu,
                    kern,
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
                            "case {n} relu {relu} {}: out[{i}] = {g}, expected {r}",
                            kern.isa()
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
            let k = Kernels::for_isa(Isa::Portable).unwrap();
            Conv3d::new(shape, &[1, 1, 3, 3, 3], &w, None, s, p, false, k).is_ok()
        };
        assert!(ok(&[], &[1; 6], &[1, 1, 4, 4, 4]));
        assert!(!ok(&[1, 2, 1], &[1; 6], &[1, 1, 4, 4, 4]));
        assert!(!ok(&[], &[1; 6], &[2, 1, 4, 4, 4]));
        assert!(!ok(&[], &[1; 6], &[1, 2, 4, 4, 4]));
        assert!(!ok(&[], &[0; 6], &[1, 1, 2, 4, 4]));
        assert!(!ok(&[], &[-1; 6], &[1, 1, 4, 4, 4]));
    }
}
