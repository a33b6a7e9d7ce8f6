//! The graph executor. Ops record `Node`s (a kernel and its input tensors); `exec` realizes the
//! pending nodes reachable from what is asked for, as one command encoder and one submission;
//! `autodiff` walks the recorded nodes backward, calling each kernel's hand-written backward.
pub mod autodiff;
pub(crate) mod exec;
mod kernel;
mod launch;

pub(crate) use kernel::Alias;
pub use kernel::{grid, BufView, EncodeCtx, Epilogue, Kernel};
pub use launch::{Backward, Launch};
