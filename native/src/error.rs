//! What can go wrong loading or running a native network. Each message says what was
//! found and what was expected; the SDK shows them as its `Error::Backend` problem.

use crate::kernels::{Isa, KERNEL_VAR};

/// A native network's error.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The model proto holds no graph.
    #[error("the model has no graph")]
    NoGraph,
    /// The graph uses an op, attribute or shape this executor does not run (it refuses
    /// rather than run approximately), or is inconsistent.
    #[error("cannot run this graph: {problem}")]
    Graph {
        /// Which node, and what about it.
        problem: String,
    },
    /// The graph computes another size than the caller declared for an input or output.
    #[error("the graph computes {computed} values for {what} `{name}`; the metadata declares {declared:?}")]
    Size {
        /// `input` or `output`.
        what: &'static str,
        /// The tensor's name.
        name: String,
        /// Values the graph computes.
        computed: usize,
        /// The shape the caller declared.
        declared: Vec<usize>,
    },
    /// The worker threads could not be started.
    #[error("could not start {threads} threads: {source}")]
    Threads {
        /// Threads asked for.
        threads: usize,
        /// What the OS said.
        source: std::io::Error,
    },
    /// The kernels asked for cannot run here.
    #[error(transparent)]
    Kernel(#[from] KernelError),
    /// A run was handed another number of output buffers than the network has outputs.
    #[error("{got} output buffers; expected {expected}, one per output")]
    Outputs {
        /// Outputs of the network.
        expected: usize,
        /// Buffers given.
        got: usize,
    },
    /// A buffer handed to a run has the wrong length.
    #[error("{what} buffer of {got} values; expected {expected}")]
    Length {
        /// `input` or `output #k`.
        what: String,
        /// Values the network reads or writes there.
        expected: usize,
        /// The buffer's length.
        got: usize,
    },
}

/// Why a set of kernels cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum KernelError {
    /// `PVHPOSE_KERNEL` names no set.
    #[error("{KERNEL_VAR}=`{value}`: expected portable, avx2 or avx512 (or unset: the best this CPU runs)")]
    Unknown {
        /// The variable's value.
        value: String,
    },
    /// This CPU cannot run the set asked for.
    #[error(
        "the {isa} kernels cannot run here: {reason} (this CPU runs {runs}; see {KERNEL_VAR})"
    )]
    Unavailable {
        /// The set asked for.
        isa: Isa,
        /// Why not, e.g. `CPU lacks avx512f`.
        reason: String,
        /// The sets this CPU runs, comma-separated.
        runs: String,
    },
}

impl KernelError {
    pub(crate) fn unavailable(isa: Isa, reason: String) -> KernelError {
        let runs: Vec<&str> = Isa::available().iter().map(|i| i.as_str()).collect();
        KernelError::Unavailable {
            isa,
            reason,
            runs: runs.join(", "),
        }
    }
}

pub(crate) fn graph(problem: impl Into<String>) -> Error {
    Error::Graph {
        problem: problem.into(),
    }
}
