//! One error type for the whole engine: every failure names the op, tensor, file or limit involved.
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// No usable adapter, device request failed, or the driver reported a validation/out-of-memory error.
    Device(String),
    /// An op got tensors whose shapes do not fit together.
    Shape { op: String, msg: String },
    /// A bad argument or attribute value (a dim out of range, an unknown mode, ...).
    Argument { op: String, msg: String },
    /// A tensor is larger than a device limit and the op cannot split it.
    Limit { op: String, limit: &'static str, requested: u64, max: u64 },
    /// A file could not be read or written.
    Io { path: String, msg: String },
    /// A file was read but its content is malformed (corrupt safetensors, wrong dtype, missing tensor).
    Format { path: String, msg: String },
    /// Input data holds NaN or infinity where finite values are required.
    NonFinite { what: String },
    /// Data-parallel training: a rank failed, the ranks disagree, or MPI is missing.
    Distributed(String),
}

pub type Result<T> = std::result::Result<T, Error>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Device(m) => write!(f, "device error: {m}"),
            Error::Shape { op, msg } => write!(f, "{op}: shape error: {msg}"),
            Error::Argument { op, msg } => write!(f, "{op}: {msg}"),
            Error::Limit { op, limit, requested, max } => {
                write!(f, "{op}: needs {requested} bytes but the device limit {limit} is {max} bytes")
            }
            Error::Io { path, msg } => write!(f, "{path}: {msg}"),
            Error::Format { path, msg } => write!(f, "{path}: {msg}"),
            Error::NonFinite { what } => write!(f, "{what} holds non-finite values (NaN or infinity)"),
            Error::Distributed(m) => write!(f, "distributed training: {m}"),
        }
    }
}

impl std::error::Error for Error {}

pub(crate) fn shape_err<T>(op: &str, msg: impl Into<String>) -> Result<T> {
    Err(Error::Shape { op: op.to_string(), msg: msg.into() })
}

pub(crate) fn arg_err<T>(op: &str, msg: impl Into<String>) -> Result<T> {
    Err(Error::Argument { op: op.to_string(), msg: msg.into() })
}
