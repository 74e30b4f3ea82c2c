//! The small ops: fully connected layers, transposes (the sub-voxel shuffle), one-index
//! gathers, element-wise ops and the LSTM. Each is sized at load and writes into buffers
//! it is given, so a run allocates nothing. Their inner loops are the kernels' (`dot`,
//! `sigmoid`), picked with the rest at load.

use crate::kernels::generic::sigmoid1;
use crate::kernels::Kernels;

/// `y = alpha * x B' + beta * c` for a constant `B` (stored as `[n][k]`, rows contiguous).
#[derive(Debug)]
pub(crate) struct Gemm {
    kernels: &'static Kernels,
    pub m: usize,
    pub n: usize,
    k: usize,
    /// `[n][k]`, alpha folded in.
    w: Vec<f32>,
    /// `[m][n]` (a bias row repeated), beta folded in; zeros when absent.
    c: Vec<f32>,
}

impl Gemm {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        a_shape: &[usize],
        b_shape: &[usize],
        b: &[f32],
        c: Option<Vec<f32>>,
        alpha: f32,
        beta: f32,
        trans_b: bool,
        kernels: &'static Kernels,
    ) -> Result<Gemm, String> {
        let (m, k) = match a_shape {
            [m, k] => (*m, *k),
            s => return Err(format!("A is {s:?}; expected a matrix")),
        };
        let (kb, n) = match (b_shape, trans_b) {
            ([n, k], true) => (*k, *n),
            ([k, n], false) => (*k, *n),
            (s, _) => return Err(format!("B is {s:?}; expected a matrix")),
        };
        if kb != k {
            return Err(format!(
                "A {a_shape:?} and B {b_shape:?} (transB {trans_b}) do not fit"
            ));
        }
        let mut w = vec![0.0; n * k];
        for i in 0..n {
            for j in 0..k {
                w[i * k + j] = alpha * if trans_b { b[i * k + j] } else { b[j * n + i] };
            }
        }
        let c = match c {
            None => vec![0.0; m * n],
            Some(c) if c.len() == n => (0..m * n).map(|i| beta * c[i % n]).collect(),
            Some(c) if c.len() == m * n => c.iter().map(|v| beta * v).collect(),
            Some(c) => {
                return Err(format!(
                    "C has {} values; expected {n} or {}",
                    c.len(),
                    m * n
                ))
            }
        };
        Ok(Gemm {
            kernels,
            m,
            n,
            k,
            w,
            c,
        })
    }

    pub(crate) fn run(&self, x: &[f32], y: &mut [f32]) {
        for r in 0..self.m {
            let xr = &x[r * self.k..][..self.k];
            for (i, out) in y[r * self.n..][..self.n].iter_mut().enumerate() {
                *out =
                    self.c[r * self.n + i] + self.kernels.dot(xr, &self.w[i * self.k..][..self.k]);
            }
        }
    }

    /// Multiply-adds of one run.
    pub(crate) fn multiply_adds(&self) -> u64 {
        (self.m * self.n * self.k) as u64
    }
}

/// A transpose by a gather table made at load (4 bytes per element): the 8-D sub-voxel
/// shuffle has a 2-long innermost axis, where a strided loop would spend its time on
/// index arithmetic.
#[derive(Debug)]
pub(crate) struct Transpose {
    out_shape: Vec<usize>,
    table: Vec<u32>,
}

impl Transpose {
    pub(crate) fn new(shape: &[usize], perm: &[usize]) -> Result<Transpose, String> {
        let r = shape.len();
        let mut seen = vec![false; r];
        if perm.len() != r
            || perm
                .iter()
                .any(|&p| p >= r || std::mem::replace(&mut seen[p], true))
        {
            return Err(format!("perm {perm:?} is not a permutation of {r} axes"));
        }
        let n: usize = shape.iter().product();
        if n > u32::MAX as usize {
            return Err(format!("{n} elements is too many to transpose"));
        }
        let mut strides = vec![1usize; r];
        for i in (0..r.saturating_sub(1)).rev() {
            strides[i] = strides[i + 1] * shape[i + 1];
        }
        let out_shape: Vec<usize> = perm.iter().map(|&p| shape[p]).collect();
        let out_strides: Vec<usize> = perm.iter().map(|&p| strides[p]).collect();
        let mut table = Vec::with_capacity(n);
        let mut idx = vec![0usize; r];
        for _ in 0..n {
            table.push(
                idx.iter()
                    .zip(&out_strides)
                    .map(|(i, s)| i * s)
                    .sum::<usize>() as u32,
            );
            for d in (0..r).rev() {
                idx[d] += 1;
                if idx[d] < out_shape[d] {
                    break;
                }
                idx[d] = 0;
            }
        }
        Ok(Transpose { out_shape, table })
    }

    pub(crate) fn output_shape(&self) -> Vec<usize> {
        self.out_shape.clone()
    }

    pub(crate) fn run(&self, x: &[f32], y: &mut [f32]) {
        for (o, &i) in y.iter_mut().zip(&self.table) {
            *o = x[i as usize];
        }
    }
}

pub(crate) fn relu(x: &[f32], y: &mut [f32]) {
    for (o, &v) in y.iter_mut().zip(x) {
        *o = v.max(0.0);
    }
}

/// One ONNX LSTM layer, forward, batch 1, default activations (sigmoid, tanh, tanh).
#[derive(Debug)]
pub(crate) struct Lstm {
    kernels: &'static Kernels,
    pub seq: usize,
    pub hidden: usize,
    input: usize,
    /// `[4h][input]`, gate order i, o, f, c as in ONNX.
    w: Vec<f32>,
    /// `[4h][h]`.
    r: Vec<f32>,
    /// `Wb + Rb`, `[4h]`.
    b: Vec<f32>,
    h0: Vec<f32>,
    c0: Vec<f32>,
    gates: Vec<f32>,
    h: Vec<f32>,
    c: Vec<f32>,
}

impl Lstm {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        x_shape: &[usize],
        w_shape: &[usize],
        w: &[f32],
        r_shape: &[usize],
        r: &[f32],
        bias: Option<&[f32]>,
        h0: Option<&[f32]>,
        c0: Option<&[f32]>,
        hidden_size: i64,
        kernels: &'static Kernels,
    ) -> Result<Lstm, String> {
        let (seq, input) = match x_shape {
            [s, 1, i] => (*s, *i),
            s => return Err(format!("X is {s:?}; expected [seq, 1, input] (batch 1)")),
        };
        let h = usize::try_from(hidden_size)
            .ok()
            .filter(|&h| h > 0)
            .ok_or_else(|| format!("hidden_size {hidden_size}"))?;
        if w_shape != [1, 4 * h, input] || r_shape != [1, 4 * h, h] {
            return Err(format!(
                "W {w_shape:?} and R {r_shape:?} do not fit hidden {h}, input {input} (expected [1, {}, {input}] and [1, {}, {h}])",
                4 * h,
                4 * h
            ));
        }
        let b = match bias {
            None => vec![0.0; 4 * h],
            Some(b) if b.len() == 8 * h => (0..4 * h).map(|i| b[i] + b[4 * h + i]).collect(),
            Some(b) => return Err(format!("B has {} values; expected {}", b.len(), 8 * h)),
        };
        let state = |v: Option<&[f32]>, what: &str| match v {
            None => Ok(vec![0.0; h]),
            Some(v) if v.len() == h => Ok(v.to_vec()),
            Some(v) => Err(format!("{what} has {} values; expected {h}", v.len())),
        };
        Ok(Lstm {
            kernels,
            seq,
            hidden: h,
            input,
            w: w.to_vec(),
            r: r.to_vec(),
            b,
            h0: state(h0, "initial_h")?,
            c0: state(c0, "initial_c")?,
            gates: vec![0.0; 4 * h],
            h: vec![0.0; h],
            c: vec![0.0; h],
        })
    }

    /// Multiply-adds of one run: per step, four gates of `hidden` dot products over the
    /// input and the hidden state.
    pub(crate) fn multiply_adds(&self) -> u64 {
        (self.seq * 4 * self.hidden * (self.input + self.hidden)) as u64
    }

    /// `x` `[seq][input]`; writes Y `[seq][h]`, Y_h and Y_c `[h]` where given.
    pub(crate) fn run(
        &mut self,
        x: &[f32],
        mut y: Option<&mut [f32]>,
        y_h: Option<&mut [f32]>,
        y_c: Option<&mut [f32]>,
    ) {
        let h = self.hidden;
        self.h.copy_from_slice(&self.h0);
        self.c.copy_from_slice(&self.c0);
        for t in 0..self.seq {
            let xt = &x[t * self.input..][..self.input];
            for (g, out) in self.gates.iter_mut().enumerate() {
                *out = self.b[g]
                    + self
                        .kernels
                        .dot(xt, &self.w[g * self.input..][..self.input])
                    + self.kernels.dot(&self.h, &self.r[g * h..][..h]);
            }
            for j in 0..h {
                let i = sigmoid1(self.gates[j]);
                let o = sigmoid1(self.gates[h + j]);
                let f = sigmoid1(self.gates[2 * h + j]);
                let g = self.gates[3 * h + j].tanh();
                self.c[j] = f * self.c[j] + i * g;
                self.h[j] = o * self.c[j].tanh();
            }
            if let Some(y) = y.as_deref_mut() {
                y[t * h..][..h].copy_from_slice(&self.h);
            }
        }
        if let Some(v) = y_h {
            v.copy_from_slice(&self.h);
        }
        if let Some(v) = y_c {
            v.copy_from_slice(&self.c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernels::tests::every_kernel;

    #[test]
    fn gemm_both_layouts_and_bias() {
        for k in every_kernel() {
            gemm_with(k);
        }
    }

    fn gemm_with(kernels: &'static Kernels) {
        // x [1,3], B [2,3] transposed; y = x B' + c.
        let g = Gemm::new(
            &[1, 3],
            &[2, 3],
            &[1., 2., 3., 4., 5., 6.],
            Some(vec![1., -1.]),
            1.0,
            1.0,
            true,
            kernels,
        )
        .unwrap();
        assert_eq!(g.multiply_adds(), 6);
        let mut y = [0.0; 2];
        g.run(&[1., 0., 2.], &mut y);
        assert_eq!(y, [1. + 7., -1. + 16.]);
        let g = Gemm::new(
            &[1, 3],
            &[3, 2],
            &[1., 4., 2., 5., 3., 6.],
            None,
            2.0,
            1.0,
            false,
            kernels,
        )
        .unwrap();
        g.run(&[1., 0., 2.], &mut y);
        assert_eq!(y, [14., 32.]);
        assert!(Gemm::new(&[1, 4], &[2, 3], &[0.; 6], None, 1.0, 1.0, true, kernels).is_err());
    }

    #[test]
    fn transpose_is_the_permutation() {
        // [2,3,4] -> perm [2,0,1]: out[c][a][b] = in[a][b][c].
        let x: Vec<f32> = (0..24).map(|i| i as f32).collect();
        let t = Transpose::new(&[2, 3, 4], &[2, 0, 1]).unwrap();
        assert_eq!(t.output_shape(), vec![4, 2, 3]);
        let mut y = vec![0.0; 24];
        t.run(&x, &mut y);
        for c in 0..4 {
            for a in 0..2 {
                for b in 0..3 {
                    assert_eq!(y[(c * 2 + a) * 3 + b], x[(a * 3 + b) * 4 + c]);
                }
            }
        }
        assert!(Transpose::new(&[2, 3], &[0, 0]).is_err());
    }

    #[test]
    fn lstm_one_cell_by_hand() {
        for k in every_kernel() {
            lstm_with(k);
        }
    }

    fn lstm_with(kernels: &'static Kernels) {
        // hidden 1, input 1: gates i, o, f, c with weights 1, 2, 3, 4 and recurrent 0.5.
        let mut l = Lstm::new(
            &[2, 1, 1],
            &[1, 4, 1],
            &[1., 2., 3., 4.],
            &[1, 4, 1],
            &[0.5; 4],
            Some(&[0.1, 0.2, 0.3, 0.4, 0., 0., 0., 0.]),
            None,
            None,
            1,
            kernels,
        )
        .unwrap();
        assert_eq!(l.multiply_adds(), 2 * 4 * (1 + 1));
        let (mut y, mut yh, mut yc) = ([0.0; 2], [0.0], [0.0]);
        l.run(&[1.0, -1.0], Some(&mut y), Some(&mut yh), Some(&mut yc));
        let s = |v: f64| 1.0 / (1.0 + (-v).exp());
        let (mut h, mut c) = (0.0f64, 0.0f64);
        let mut want = [0.0; 2];
        for (t, x) in [1.0f64, -1.0].into_iter().enumerate() {
            let i = s(x + 0.5 * h + 0.1);
            let o = s(2. * x + 0.5 * h + 0.2);
            let f = s(3. * x + 0.5 * h + 0.3);
            let g = (4. * x + 0.5 * h + 0.4).tanh();
            c = f * c + i * g;
            h = o * c.tanh();
            want[t] = h;
        }
        for t in 0..2 {
            assert!((y[t] as f64 - want[t]).abs() < 1e-6, "{y:?} vs {want:?}");
        }
        assert_eq!(yh[0], y[1]);
        assert!((yc[0] as f64 - c).abs() < 1e-6);
    }
}
