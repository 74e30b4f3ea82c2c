//! The CPU kernels, and the one place that picks them.
//!
//! Laid out as tract-linalg lays out its own: a reference in plain Rust that any CPU runs
//! ([`generic`]), one folder per architecture with its vector kernels (`x86_64/avx2.rs`,
//! `x86_64/avx512.rs`), and every kernel tested against the reference (the tests below).
//! Three loops are worth a kernel: the convolution tile, the dot product (Gemm, LSTM) and
//! the logistic function (the volume head, 2 M values at x4).
//!
//! [`Isa::selected`] decides which set a process runs, once: the best this CPU has
//! ([`Isa::detected`]), or the one the `PVHPOSE_KERNEL` variable names (`portable`, `avx2`,
//! `avx512`), so that each set can be tested and measured on a CPU that has a better one.
//! The only way to a set of kernels is [`Kernels::for_isa`], which checks the CPU first:
//! that check is what makes calling a vector kernel sound.

pub(crate) mod generic;
#[cfg(target_arch = "x86_64")]
mod x86_64;

use std::sync::OnceLock;

use crate::error::KernelError;

/// The environment variable that overrides [`Isa::detected`] for the whole process.
pub const KERNEL_VAR: &str = "PVHPOSE_KERNEL";

/// A set of kernels, named by the instructions it needs. Every variant exists on every
/// target (so that `PVHPOSE_KERNEL=avx2` on an ARM CPU is an error that says why, not an
/// unknown name); [`Isa::check`] says whether this CPU runs it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Isa {
    /// Plain Rust: any CPU (the compiler's own vectorisation for the target, no more).
    Portable,
    /// x86-64 with AVX2 and FMA: 8-lane tiles in 16 registers.
    Avx2,
    /// x86-64 with AVX-512F (and AVX2 + FMA, which every such CPU has): 16-lane
    /// convolution tiles in 32 registers; the dot product and logistic are AVX2's.
    Avx512,
}

impl Isa {
    /// Every set, slowest first.
    pub const ALL: [Isa; 3] = [Isa::Portable, Isa::Avx2, Isa::Avx512];

    /// `portable`, `avx2` or `avx512`: the name `PVHPOSE_KERNEL` takes.
    pub fn as_str(self) -> &'static str {
        match self {
            Isa::Portable => "portable",
            Isa::Avx2 => "avx2",
            Isa::Avx512 => "avx512",
        }
    }

    /// The set of that name (as [`Isa::as_str`] writes it, any case).
    pub fn parse(name: &str) -> Option<Isa> {
        Isa::ALL
            .into_iter()
            .find(|i| i.as_str().eq_ignore_ascii_case(name.trim()))
    }

    /// Ok when this CPU runs the set; else why not (e.g. `CPU lacks avx512f`).
    pub fn check(self) -> Result<(), String> {
        match self {
            Isa::Portable => Ok(()),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => x86_64::missing(&["avx2", "fma"]),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => x86_64::missing(&["avx512f", "avx2", "fma"]),
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx2 | Isa::Avx512 => Err(format!(
                "not an x86_64 CPU (this build is for {})",
                std::env::consts::ARCH
            )),
        }
    }

    /// Every set this CPU runs, slowest first.
    pub fn available() -> Vec<Isa> {
        Isa::ALL.into_iter().filter(|i| i.check().is_ok()).collect()
    }

    /// The fastest set this CPU runs (detected once).
    pub fn detected() -> Isa {
        static BEST: OnceLock<Isa> = OnceLock::new();
        *BEST.get_or_init(|| {
            Isa::ALL
                .into_iter()
                .rev()
                .find(|i| i.check().is_ok())
                .unwrap_or(Isa::Portable)
        })
    }

    /// Whether the set has vector kernels of its own (all but [`Isa::Portable`]).
    pub fn is_vector(self) -> bool {
        self != Isa::Portable
    }

    /// The set this process runs: the one `PVHPOSE_KERNEL` names, if set, else
    /// [`Isa::detected`]. Read once; an unknown name, or a set this CPU cannot run, is an
    /// error (every load of a native network reports it) rather than a silent fallback.
    /// Cheap after the first call (nothing is allocated).
    pub fn selected() -> Result<Isa, &'static KernelError> {
        static SELECTED: OnceLock<Result<Isa, KernelError>> = OnceLock::new();
        SELECTED
            .get_or_init(|| match std::env::var(KERNEL_VAR) {
                Ok(v) if !v.trim().is_empty() => Isa::from_override(&v),
                _ => Ok(Isa::detected()),
            })
            .as_ref()
            .copied()
    }

    /// The set `value` (a `PVHPOSE_KERNEL` value) names, checked against this CPU.
    fn from_override(value: &str) -> Result<Isa, KernelError> {
        let isa = Isa::parse(value).ok_or_else(|| KernelError::Unknown {
            value: value.to_owned(),
        })?;
        isa.check()
            .map_err(|reason| KernelError::unavailable(isa, reason))?;
        Ok(isa)
    }
}

impl std::fmt::Display for Isa {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Block `blk`'s tile of output channels at grid position `q0`: see `generic::tile`.
pub(crate) type TileFn = unsafe fn(&Tile, usize, usize);

/// What a convolution tile kernel reads and writes: raw pointers into buffers the layer
/// sized (`conv.rs`).
pub(crate) struct Tile {
    pub input: *const f32,
    pub weights: *const f32,
    pub bias: *const f32,
    pub grid: *mut f32,
    pub tap_off: *const usize,
    pub taps: usize,
    pub cin: usize,
    pub chan_stride: usize,
    pub q_round: usize,
}

// SAFETY: a Tile is shared by the workers of one layer's run; each task writes a disjoint
// part of `grid` (its block's channels x its positions) and only reads the rest.
unsafe impl Sync for Tile {}

/// A convolution tile kernel and its shape.
#[derive(Clone, Copy)]
pub(crate) struct ConvTile {
    /// The kernel; sound to call for the CPU [`Kernels::for_isa`] checked.
    pub kernel: TileFn,
    /// Output channels per tile.
    pub channels: usize,
    /// Grid positions per tile (vectors x lanes).
    pub positions: usize,
}

/// One set of kernels. Only [`Kernels::for_isa`] hands one out, after checking the CPU.
pub(crate) struct Kernels {
    isa: Isa,
    /// The tile for `channels` output channels (1 to 4): (kernel, positions per tile).
    conv_tile: fn(channels: usize) -> (TileFn, usize),
    dot: fn(&[f32], &[f32]) -> f32,
    /// Logistic over `min(x.len(), y.len())` values.
    sigmoid: fn(&[f32], &mut [f32]),
}

impl std::fmt::Debug for Kernels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Kernels({})", self.isa)
    }
}

static PORTABLE: Kernels = Kernels {
    isa: Isa::Portable,
    conv_tile: generic::conv_tile,
    dot: generic::dot,
    sigmoid: generic::sigmoid,
};

impl Kernels {
    /// The kernels of `isa`, or why this CPU cannot run them.
    pub(crate) fn for_isa(isa: Isa) -> Result<&'static Kernels, KernelError> {
        isa.check()
            .map_err(|reason| KernelError::unavailable(isa, reason))?;
        Ok(match isa {
            Isa::Portable => &PORTABLE,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => &x86_64::AVX2,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => &x86_64::AVX512,
            // check() refused them above on any other target.
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx2 | Isa::Avx512 => &PORTABLE,
        })
    }

    /// Which set these are.
    pub(crate) fn isa(&self) -> Isa {
        self.isa
    }

    /// The convolution tile for `cout` output channels. The channels per tile are picked
    /// to waste the fewest padded channels; tiles hold about 12 accumulators of the 16
    /// AVX registers, 24 of the 32 AVX-512 ones.
    pub(crate) fn conv_tile(&self, cout: usize) -> ConvTile {
        let channels = match cout {
            1..=3 => cout,
            c if c % 4 == 0 => 4,
            c if c % 3 == 0 => 3,
            c if c % 2 == 0 => 2,
            _ => 4,
        };
        let (kernel, positions) = (self.conv_tile)(channels);
        ConvTile {
            kernel,
            channels,
            positions,
        }
    }

    /// `sum a[i] b[i]` over the shorter of the two.
    pub(crate) fn dot(&self, a: &[f32], b: &[f32]) -> f32 {
        (self.dot)(a, b)
    }

    /// `y[i] = 1 / (1 + exp(-x[i]))`.
    pub(crate) fn sigmoid(&self, x: &[f32], y: &mut [f32]) {
        (self.sigmoid)(x, y)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every set this CPU runs; prints a line for each one it skips and why, so that a
    /// kernel left untested on this host says so in the test output.
    pub(crate) fn every_kernel() -> Vec<&'static Kernels> {
        Isa::ALL
            .into_iter()
            .filter_map(|isa| match Kernels::for_isa(isa) {
                Ok(k) => Some(k),
                Err(_) => {
                    let why = isa.check().err().unwrap_or_default();
                    // Straight to stderr, past the test harness's capture: a skipped kernel is
                    // named in every run's output, not only in a failing one.
                    use std::io::Write as _;
                    let _ = writeln!(std::io::stderr(), "skipped {isa}: {why}");
                    None
                }
            })
            .collect()
    }

    fn pseudo(n: usize, seed: u32) -> Vec<f32> {
        generic::tests::pseudo(n, seed)
    }

    #[test]
    fn names_parse_and_the_cpu_check_agrees_with_detection() {
        for isa in Isa::ALL {
            assert_eq!(Isa::parse(isa.as_str()), Some(isa));
            assert_eq!(Isa::parse(&isa.as_str().to_uppercase()), Some(isa));
        }
        assert_eq!(Isa::parse("neon"), None);
        assert_eq!(Isa::available().first(), Some(&Isa::Portable));
        assert_eq!(Isa::available().last(), Some(&Isa::detected()));
        assert!(Isa::from_override("avx3").is_err());
        assert_eq!(Isa::from_override("portable"), Ok(Isa::Portable));
        for isa in Isa::ALL {
            assert_eq!(
                Isa::from_override(isa.as_str()).is_ok(),
                isa.check().is_ok()
            );
            assert_eq!(Kernels::for_isa(isa).is_ok(), isa.check().is_ok());
        }
        #[cfg(target_arch = "x86_64")]
        {
            let has = |f| x86_64::missing(&[f]).is_ok();
            assert_eq!(Isa::Avx2.check().is_ok(), has("avx2") && has("fma"));
        }
    }

    #[test]
    fn every_dot_product_matches_the_reference() {
        for k in every_kernel() {
            for n in [0, 1, 7, 8, 9, 15, 16, 17, 31, 40, 206, 1000] {
                let (a, b) = (pseudo(n, n as u32), pseudo(n + 3, 7 + n as u32));
                let want: f64 = a.iter().zip(&b).map(|(&x, &y)| x as f64 * y as f64).sum();
                let got = k.dot(&a, &b);
                assert!(
                    (got as f64 - want).abs() <= 1e-5 * (1.0 + n as f64),
                    "{}: dot of {n} = {got}, expected {want}",
                    k.isa()
                );
            }
            // Integers are exact whatever the order of the sums.
            let long: Vec<f32> = (0..21).map(|i| i as f32).collect();
            assert_eq!(
                k.dot(&long, &long),
                (0..21).map(|i| i * i).sum::<i32>() as f32
            );
        }
    }

    #[test]
    fn every_logistic_matches_the_definition_everywhere() {
        let x: Vec<f32> = (-2000..=2000)
            .map(|i| i as f32 * 0.05)
            .chain([
                f32::MAX,
                f32::MIN,
                1e-30,
                -1e-30,
                0.0,
                89.0,
                -89.0,
                200.0,
                -200.0,
            ])
            .collect();
        for k in every_kernel() {
            let mut y = vec![f32::NAN; x.len()];
            k.sigmoid(&x, &mut y);
            for (&v, &s) in x.iter().zip(&y) {
                let want = 1.0 / (1.0 + (-(v as f64)).exp());
                assert!(
                    (s as f64 - want).abs() <= 1e-6 * want.max(1e-30) + 1e-37 && s.is_finite(),
                    "{}: sigmoid({v}) = {s}, expected {want}",
                    k.isa()
                );
            }
        }
    }
}
