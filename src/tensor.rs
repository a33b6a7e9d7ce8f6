//! The tensor handle: shape, device, and either a pending graph node or a ready pooled buffer.
//! Tensors are lazy: an op records a node; nothing runs until a result is read or `Device::run`
//! realizes it. Layout is always contiguous row-major; the storage is f32 or f16 (`DType`).
use crate::error::{shape_err, Error, Result};
use crate::gpu::{BufKind, Device, PooledBuffer};
use crate::graph::Kernel;
use std::cell::{Cell, RefCell};
use std::rc::Rc;

#[derive(Clone)]
pub struct Tensor(pub(crate) Rc<TensorInner>);

/// Element type on the device. F16 is storage only (two halves packed per u32, converted with
/// WGSL's pack2x16float / unpack2x16float, so no device feature is needed); kernels compute in f32.
/// Ops take f32 unless they say otherwise; `to_dtype` converts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DType {
    F32,
    F16,
}

impl DType {
    /// Bytes of `n` elements on the device, rounded up to whole 32-bit words.
    pub fn bytes(self, n: usize) -> u64 {
        match self {
            DType::F32 => n as u64 * 4,
            DType::F16 => (n as u64).div_ceil(2) * 4,
        }
    }
}

pub(crate) struct TensorInner {
    pub(crate) id: u64,
    pub(crate) shape: Vec<usize>,
    pub(crate) dtype: DType,
    pub(crate) dev: Device,
    pub(crate) state: RefCell<State>,
    /// Byte offset of this tensor's data in its buffer (non-zero for views such as a slice of a
    /// contiguous block, which share their source's buffer).
    pub(crate) offset: Cell<u64>,
    /// The node that produced this tensor, kept for backward while autodiff records.
    pub(crate) grad_fn: RefCell<Option<Node>>,
    pub(crate) requires_grad: Cell<bool>,
    pub(crate) grad: RefCell<Option<Tensor>>,
}

pub(crate) enum State {
    Pending(Node),
    Ready(Rc<PooledBuffer>),
    /// Transient while the executor holds the node.
    Running,
}

#[derive(Clone)]
pub(crate) struct Node {
    pub(crate) kernel: Rc<dyn Kernel>,
    pub(crate) inputs: Vec<Tensor>,
    /// The scope path it was recorded in (`Device::scope`), for the profile.
    pub(crate) scope: Option<Rc<str>>,
}

pub fn numel(shape: &[usize]) -> usize {
    shape.iter().product()
}

/// Row-major strides in elements.
pub fn strides(shape: &[usize]) -> Vec<usize> {
    let mut s = vec![1; shape.len()];
    for i in (0..shape.len().saturating_sub(1)).rev() {
        s[i] = s[i + 1] * shape[i + 1];
    }
    s
}

/// Normalizes a possibly negative dim (PyTorch style) against a rank.
pub fn norm_dim(op: &str, dim: i64, rank: usize) -> Result<usize> {
    let r = rank.max(1) as i64;
    let d = if dim < 0 { dim + r } else { dim };
    if d < 0 || d >= r {
        return Err(Error::Argument { op: op.into(), msg: format!("dim {dim} is out of range for a tensor of rank {rank}") });
    }
    Ok(d as usize)
}

impl Tensor {
    fn make(dev: &Device, shape: Vec<usize>, dtype: DType, state: State) -> Tensor {
        Tensor(Rc::new(TensorInner {
            id: dev.inner.fresh_id(),
            shape,
            dtype,
            dev: dev.clone(),
            state: RefCell::new(state),
            offset: Cell::new(0),
            grad_fn: RefCell::new(None),
            requires_grad: Cell::new(false),
            grad: RefCell::new(None),
        }))
    }

    pub(crate) fn check_size(dev: &Device, op: &str, shape: &[usize], dtype: DType) -> Result<u64> {
        let bytes = dtype.bytes(numel(shape));
        let max = dev.limits().max_buffer_size;
        if bytes > max {
            return Err(Error::Limit { op: op.into(), limit: "max_buffer_size", requested: bytes, max });
        }
        Ok(bytes)
    }

    /// Uploads host data. `data.len()` must equal the product of `shape`.
    pub fn from_slice(dev: &Device, data: &[f32], shape: &[usize]) -> Result<Tensor> {
        Self::from_slice_as(dev, data, shape, DType::F32)
    }

    /// Uploads host data stored as `dtype` (f32 values are rounded to f16 for DType::F16).
    pub fn from_slice_as(dev: &Device, data: &[f32], shape: &[usize], dtype: DType) -> Result<Tensor> {
        if data.len() != numel(shape) {
            return shape_err("from_slice", format!("{} values do not fill shape {:?}", data.len(), shape));
        }
        let bytes = Self::check_size(dev, "from_slice", shape, dtype)?;
        let buf = PooledBuffer::new(&dev.inner, bytes, BufKind::Storage);
        if bytes > 0 {
            match dtype {
                DType::F32 => dev.inner.queue.write_buffer(&buf.buffer, 0, bytemuck::cast_slice(data)),
                DType::F16 => {
                    let mut h: Vec<half::f16> = data.iter().map(|&v| half::f16::from_f32(v)).collect();
                    h.resize(bytes as usize / 2, half::f16::ZERO);
                    dev.inner.queue.write_buffer(&buf.buffer, 0, bytemuck::cast_slice(&h));
                }
            }
        }
        Ok(Self::make(dev, shape.to_vec(), dtype, State::Ready(Rc::new(buf))))
    }

    pub fn dtype(&self) -> DType {
        self.0.dtype
    }

    /// Bytes of the tensor's data on the device.
    pub fn nbytes(&self) -> u64 {
        self.0.dtype.bytes(self.numel())
    }

    pub fn full(dev: &Device, shape: &[usize], value: f32) -> Result<Tensor> {
        Self::from_slice(dev, &vec![value; numel(shape)], shape)
    }

    pub fn zeros(dev: &Device, shape: &[usize]) -> Result<Tensor> {
        Self::full(dev, shape, 0.0)
    }

    pub fn ones(dev: &Device, shape: &[usize]) -> Result<Tensor> {
        Self::full(dev, shape, 1.0)
    }

    pub fn scalar(dev: &Device, value: f32) -> Result<Tensor> {
        Self::from_slice(dev, &[value], &[])
    }

    /// Records a node with an f32 output. Autodiff state is kept when grad mode is on and an
    /// input requires grad.
    pub(crate) fn record(kernel: Rc<dyn Kernel>, inputs: Vec<Tensor>, shape: Vec<usize>) -> Result<Tensor> {
        Self::record_as(kernel, inputs, shape, DType::F32)
    }

    pub(crate) fn record_as(kernel: Rc<dyn Kernel>, inputs: Vec<Tensor>, shape: Vec<usize>, dtype: DType) -> Result<Tensor> {
        let dev = inputs[0].0.dev.clone();
        if let Some(bad) = inputs.iter().find(|t| !Rc::ptr_eq(&t.0.dev.inner, &dev.inner)) {
            return shape_err(kernel.name(), format!("input {:?} lives on another device", bad.shape()));
        }
        if !kernel.accepts_f16() {
            if let Some(bad) = inputs.iter().find(|t| t.dtype() != DType::F32) {
                return Err(Error::Argument {
                    op: kernel.name().into(),
                    msg: format!("takes f32 tensors, got {:?} {:?}; convert with .to_dtype(DType::F32)", bad.dtype(), bad.shape()),
                });
            }
        }
        let dtype = if kernel.is_alias() { inputs[0].dtype() } else { dtype };
        Self::check_size(&dev, kernel.name(), &shape, dtype)?;
        let track = dev.grad_enabled() && inputs.iter().any(|t| t.requires_grad());
        let node = Node { kernel, inputs, scope: dev.current_scope() };
        let t = Self::make(&dev, shape, dtype, State::Pending(node.clone()));
        if track {
            *t.0.grad_fn.borrow_mut() = Some(node);
            t.0.requires_grad.set(true);
        }
        Ok(t)
    }

    /// `e` applied to this tensor by the kernel that computes it (`Kernel::with_epilogue`), where
    /// no gradient is tracked through it, it is still pending and its kernel fuses `e`; else None.
    /// The pending node stays as it is: another consumer computes it on its own.
    pub(crate) fn fused_epilogue(&self, e: crate::graph::Epilogue) -> Result<Option<Tensor>> {
        let dev = &self.0.dev;
        if !dev.epilogue_fusion() || (dev.grad_enabled() && self.requires_grad()) {
            return Ok(None);
        }
        let fused = match &*self.0.state.borrow() {
            State::Pending(node) => node.kernel.with_epilogue(e).map(|k| (k, node.inputs.clone())),
            _ => None,
        };
        fused.map(|(k, inputs)| Tensor::record_as(k, inputs, self.shape().to_vec(), self.dtype())).transpose()
    }

    pub fn shape(&self) -> &[usize] {
        &self.0.shape
    }

    pub fn rank(&self) -> usize {
        self.0.shape.len()
    }

    pub fn numel(&self) -> usize {
        numel(&self.0.shape)
    }

    pub fn device(&self) -> &Device {
        &self.0.dev
    }

    pub fn id(&self) -> u64 {
        self.0.id
    }

    /// Size of `dim` (negative counts from the end).
    pub fn size(&self, dim: i64) -> Result<usize> {
        Ok(self.0.shape[norm_dim("size", dim, self.rank())?])
    }

    pub fn requires_grad(&self) -> bool {
        self.0.requires_grad.get()
    }

    /// Marks a leaf as a parameter whose gradient is accumulated by `backward`.
    pub fn requires_grad_(self, on: bool) -> Tensor {
        self.0.requires_grad.set(on);
        self
    }

    pub fn is_leaf(&self) -> bool {
        self.0.grad_fn.borrow().is_none()
    }

    /// The accumulated gradient of a leaf, if backward has reached it.
    pub fn grad(&self) -> Option<Tensor> {
        self.0.grad.borrow().clone()
    }

    /// Replaces the accumulated gradient of a leaf (e.g. with one summed over data-parallel ranks).
    pub fn set_grad(&self, grad: Option<Tensor>) {
        *self.0.grad.borrow_mut() = grad;
    }

    pub fn zero_grad(&self) {
        *self.0.grad.borrow_mut() = None;
    }

    /// A tensor with the same value that autodiff does not see through.
    pub fn detach(&self) -> Tensor {
        let t = Self::make(&self.0.dev, self.0.shape.clone(), self.0.dtype, State::Running);
        *t.0.state.borrow_mut() = match &*self.0.state.borrow() {
            State::Ready(b) => {
                t.0.offset.set(self.0.offset.get());
                State::Ready(b.clone())
            }
            _ => State::Pending(Node { kernel: Rc::new(crate::graph::Alias), inputs: vec![self.clone()], scope: None }),
        };
        t
    }

    pub fn is_ready(&self) -> bool {
        matches!(&*self.0.state.borrow(), State::Ready(_))
    }

    pub(crate) fn buffer(&self) -> Option<Rc<PooledBuffer>> {
        match &*self.0.state.borrow() {
            State::Ready(b) => Some(b.clone()),
            _ => None,
        }
    }
}

impl std::fmt::Debug for Tensor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Tensor(id={}, shape={:?}, ready={})", self.0.id, self.0.shape, self.is_ready())
    }
}
