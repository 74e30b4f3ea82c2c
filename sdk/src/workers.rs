//! The fixed thread team of the per-frame work (the PVH, the subject search, a native
//! network): one type, kept by the native executor that needs it most.

pub(crate) use pvhpose_native::Workers;
