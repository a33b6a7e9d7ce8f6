//! The `geostereo` Python module: `GeoStereo(weights=None).predict(left, right, intrinsics=None)`
//! on numpy arrays, and `kernel(op, inputs, grad_output=None, **attrs)` for one op with PyTorch's
//! names. The engine's `Device` is single-threaded (`Rc` inside), so each model, and the kernel
//! runner, owns a worker thread that holds its device; a call sends the work there and waits with
//! the GIL released, so other Python threads run while the device works.
use geostereo::geometry::Intrinsics;
use geostereo::io::pfm::FloatImage;
use geostereo::io::safetensors::HostTensor;
use geostereo::pipeline::{GeoStereo as Model, Options, Prediction, Sampling, NOISE_SEED};
use geostereo::{Device, Error};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::mpsc;
use std::sync::{Mutex, OnceLock};

/// Engine errors as Python exceptions, with the CLI's messages: files that cannot be read are
/// OSError, everything else (bad arrays, shapes, attributes, formats) ValueError.
fn py_err(e: Error) -> PyErr {
    match e {
        Error::Io { .. } => PyOSError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

type Job<S> = Box<dyn FnOnce(&mut S) + Send>;

/// A thread that owns the engine state `S` (built on it by `init`) and runs jobs on it in order.
struct Worker<S> {
    tx: Mutex<mpsc::Sender<Job<S>>>,
}

impl<S: 'static> Worker<S> {
    fn spawn(init: impl FnOnce() -> Result<S, Error> + Send + 'static) -> Result<Worker<S>, Error> {
        let (tx, rx) = mpsc::channel::<Job<S>>();
        let (ready_tx, ready_rx) = mpsc::channel();
        std::thread::Builder::new()
            .name("geostereo-device".into())
            .spawn(move || {
                let mut state = match init() {
                    Ok(s) => {
                        let _ = ready_tx.send(Ok(()));
                        s
                    }
                    Err(e) => {
                        let _ = ready_tx.send(Err(e));
                        return;
                    }
                };
                // Ends when the Python object (the sender) is dropped.
                for job in rx {
                    job(&mut state);
                }
            })
            .map_err(|e| Error::Io { path: "geostereo-device thread".into(), msg: e.to_string() })?;
        ready_rx.recv().map_err(|_| Error::Io { path: "geostereo-device thread".into(), msg: "it stopped while starting".into() })??;
        Ok(Worker { tx: Mutex::new(tx) })
    }

    /// Runs `f` on the worker's state and returns its result; the caller waits with the GIL released.
    fn call<R: Send + 'static>(&self, py: Python<'_>, f: impl FnOnce(&mut S) -> Result<R, Error> + Send + 'static) -> PyResult<R> {
        let (tx, rx) = mpsc::channel();
        let job: Job<S> = Box::new(move |s| {
            let _ = tx.send(f(s));
        });
        self.tx
            .lock()
            .map_err(|_| PyOSError::new_err("the geostereo device thread panicked"))?
            .send(job)
            .map_err(|_| PyOSError::new_err("the geostereo device thread has stopped"))?;
        py.allow_threads(move || rx.recv())
            .map_err(|_| PyOSError::new_err("the geostereo device thread stopped during the call"))?
            .map_err(py_err)
    }
}

/// An (H, W), (H, W, 1), (H, W, 3) or (H, W, 4) array as a (3, H, W) image in [0, 1]: uint8 / 255,
/// uint16 / 65535, floats as they are; grey repeated, alpha dropped.
fn image(py: Python<'_>, what: &str, obj: &Bound<'_, PyAny>) -> PyResult<FloatImage> {
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (obj,))?;
    let dtype: String = arr.getattr("dtype")?.getattr("name")?.extract()?;
    // Divided as the engine's PNG reader divides, so arrays and files give the same bits.
    let (scale, arr) = match dtype.as_str() {
        "uint8" => (255.0, arr.call_method1("astype", ("float32",))?),
        "uint16" => (65535.0, arr.call_method1("astype", ("float32",))?),
        "float32" | "float64" | "float16" => (1.0, arr.call_method1("astype", ("float32",))?),
        other => {
            return Err(PyValueError::new_err(format!("{what}: expected a uint8, uint16 or float array, got dtype {other}")));
        }
    };
    let a: PyReadonlyArrayDyn<'_, f32> = arr.extract()?;
    let shape = a.shape().to_vec();
    let (h, w, c) = match shape.as_slice() {
        [h, w] => (*h, *w, 1),
        [h, w, c] if [1, 3, 4].contains(c) => (*h, *w, *c),
        _ => return Err(PyValueError::new_err(format!("{what}: expected an H x W x 3 array (or H x W, H x W x 4), got shape {shape:?}"))),
    };
    let v = a.as_array();
    let flat: Vec<f32> = v.iter().copied().collect();
    let mut data = vec![0.0f32; 3 * h * w];
    for y in 0..h {
        for x in 0..w {
            for k in 0..3 {
                let src = if c == 1 { 0 } else { k };
                data[k * h * w + y * w + x] = flat[(y * w + x) * c + src] / scale;
            }
        }
    }
    Ok(FloatImage { channels: 3, height: h, width: w, data })
}

/// A (C, H, W) image as an (H, W) array (C = 1) or an (H, W, C) array.
fn to_numpy<'py>(py: Python<'py>, im: &FloatImage) -> PyResult<Bound<'py, PyAny>> {
    let (c, h, w) = (im.channels, im.height, im.width);
    let mut hwc = vec![0.0f32; c * h * w];
    for k in 0..c {
        for i in 0..h * w {
            hwc[i * c + k] = im.data[k * h * w + i];
        }
    }
    let shape: Vec<usize> = if c == 1 { vec![h, w] } else { vec![h, w, c] };
    Ok(PyArray1::from_vec(py, hwc).reshape(shape)?.into_any())
}

/// Intrinsics from None, a path (calib.txt or K.txt) or a dict {fx, fy, cx, cy, baseline, doffs}.
fn intrinsics(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Intrinsics>> {
    let Some(o) = obj.filter(|o| !o.is_none()) else { return Ok(None) };
    if let Ok(d) = o.downcast::<PyDict>() {
        let get = |k: &str, default: Option<f64>| -> PyResult<f64> {
            match d.get_item(k)? {
                Some(v) => v.extract(),
                None => default
                    .ok_or_else(|| PyValueError::new_err(format!("intrinsics: missing '{k}' (fx, fy, cx, cy, baseline; doffs optional)"))),
            }
        };
        return Ok(Some(Intrinsics {
            fx: get("fx", None)?,
            fy: get("fy", None)?,
            cx: get("cx", None)?,
            cy: get("cy", None)?,
            baseline: get("baseline", None)?,
            doffs: get("doffs", Some(0.0))?,
        }));
    }
    let path: PathBuf =
        o.extract().map_err(|_| PyValueError::new_err("intrinsics: expected None, a path to calib.txt / K.txt, or a dict"))?;
    Intrinsics::load(&path).map(Some).map_err(py_err)
}

fn prediction<'py>(py: Python<'py>, p: &Prediction) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("disparity", to_numpy(py, &p.disparity)?)?;
    d.set_item("normals", to_numpy(py, &p.normals)?)?;
    d.set_item("normals_init", to_numpy(py, &p.normals_init)?)?;
    d.set_item("normals_plane", to_numpy(py, &p.normals_plane)?)?;
    d.set_item("from_normal_branch", p.from_normal_branch)?;
    d.set_item("depth", p.depth.as_ref().map(|x| to_numpy(py, x)).transpose()?)?;
    match &p.points {
        Some(pc) => {
            let n = pc.xyz.len();
            let xyz: Vec<f32> = pc.xyz.iter().flatten().copied().collect();
            let rgb: Vec<u8> = pc.rgb.iter().flatten().copied().collect();
            d.set_item("points", PyArray1::from_vec(py, xyz).reshape(vec![n, 3])?)?;
            d.set_item("colors", PyArray1::from_vec(py, rgb).reshape(vec![n, 3])?)?;
        }
        None => {
            d.set_item("points", py.None())?;
            d.set_item("colors", py.None())?;
        }
    }
    let t = PyDict::new(py);
    for (stage, s) in &p.timings {
        t.set_item(*stage, *s)?;
    }
    d.set_item("timings", t)?;
    d.set_item("max_disp", p.max_disp)?;
    Ok(d)
}

/// A GeoStereo model on its own device thread.
#[pyclass(name = "GeoStereo", module = "geostereo")]
struct PyGeoStereo {
    worker: Worker<Model>,
    weights: String,
}

#[pymethods]
impl PyGeoStereo {
    /// GeoStereo(weights=None): the bundled model, or the model folder (or stereo.safetensors) at
    /// `weights`, on the default adapter (GEOSTEREO_ADAPTER / GEOSTEREO_BACKEND pick another).
    #[new]
    #[pyo3(signature = (weights=None))]
    fn new(py: Python<'_>, weights: Option<PathBuf>) -> PyResult<Self> {
        let path = weights.unwrap_or_else(|| PathBuf::from(geostereo::pipeline::BUNDLED));
        let shown = path.display().to_string();
        let worker = py.allow_threads(move || Worker::spawn(move || Model::load(&path))).map_err(py_err)?;
        Ok(PyGeoStereo { worker, weights: shown })
    }

    /// predict(left, right, intrinsics=None, *, stereo_only=False, normal_steps=None,
    /// normal_seed=None, normal_downscale=None, max_disp=None, lr_check=None, subpixel=True,
    /// smooth_textureless=True, z_far=inf) -> dict
    ///
    /// left, right: H x W x 3 arrays (uint8, uint16, or float in [0, 1]; H x W grey and H x W x 4
    /// RGBA accepted). Returns disparity (H, W), normals, normals_init and normals_plane (H, W, 3), depth (H, W),
    /// points (N, 3) and colors (N, 3) uint8 (None without intrinsics), from_normal_branch,
    /// max_disp and the stage timings (seconds). lr_check: the left-right consistency check's
    /// largest difference in pixels (the CLI's --lr-check; None: off). subpixel: the matching
    /// step on the disparity (census and SGM over the whole range at half size with the network's
    /// disparity as a prior, then within 5 px of that; False: the CLI's --no-subpixel).
    /// smooth_textureless: the normals blended with a wide box mean of themselves where the left
    /// view has no texture above its noise (False: the CLI's --no-textureless-smoothing).
    #[pyo3(signature = (left, right, intrinsics=None, *, stereo_only=false, normal_steps=None, normal_seed=None, normal_downscale=None, max_disp=None, lr_check=None, subpixel=true, smooth_textureless=true, z_far=f32::INFINITY))]
    #[allow(clippy::too_many_arguments)]
    fn predict<'py>(
        &self,
        py: Python<'py>,
        left: &Bound<'py, PyAny>,
        right: &Bound<'py, PyAny>,
        intrinsics: Option<&Bound<'py, PyAny>>,
        stereo_only: bool,
        normal_steps: Option<usize>,
        normal_seed: Option<u64>,
        normal_downscale: Option<usize>,
        max_disp: Option<usize>,
        lr_check: Option<f32>,
        subpixel: bool,
        smooth_textureless: bool,
        z_far: f32,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (l, r) = (image(py, "left", left)?, image(py, "right", right)?);
        let sampling = match (normal_steps, normal_seed) {
            (Some(0), _) => return Err(PyValueError::new_err("normal_steps must be positive")),
            (Some(steps), seed) => Sampling::Ddim { steps, seed: seed.unwrap_or(NOISE_SEED) },
            (None, Some(_)) => {
                return Err(PyValueError::new_err("normal_seed needs normal_steps (the default one-step mode uses no noise)"))
            }
            (None, None) => Sampling::OneStep,
        };
        if z_far.is_nan() || z_far <= 0.0 {
            return Err(PyValueError::new_err(format!("z_far must be a positive number, got {z_far}")));
        }
        let o = Options {
            stereo_only,
            sampling,
            normal_downscale,
            max_disp,
            lr_check,
            subpixel,
            smooth_textureless,
            intrinsics: self::intrinsics(intrinsics)?,
            z_far,
        };
        let p = self.worker.call(py, move |m| m.predict(&l, &r, &o))?;
        prediction(py, &p)
    }

    fn __repr__(&self) -> String {
        format!("GeoStereo(weights={:?})", self.weights)
    }
}

/// The device of `kernel` calls: one worker for the process, started on first use.
fn kernel_worker() -> PyResult<&'static Worker<Device>> {
    static W: OnceLock<Worker<Device>> = OnceLock::new();
    if let Some(w) = W.get() {
        return Ok(w);
    }
    let w = Worker::spawn(Device::new).map_err(py_err)?;
    Ok(W.get_or_init(|| w))
}

/// A keyword argument as the runner's attribute text (what `geostereo kernel --attr` takes).
fn attr_text(v: &Bound<'_, PyAny>) -> PyResult<String> {
    if v.is_none() {
        return Ok("none".into());
    }
    if let Ok(b) = v.extract::<bool>() {
        return Ok(b.to_string());
    }
    if v.downcast::<PyList>().is_ok() || v.downcast::<PyTuple>().is_ok() {
        let items: Vec<String> = v.try_iter()?.map(|x| attr_text(&x?)).collect::<PyResult<_>>()?;
        return Ok(items.join(","));
    }
    Ok(v.str()?.to_string())
}

/// kernel(op, inputs, grad_output=None, **attrs) -> dict of arrays
///
/// Runs one engine op with PyTorch's argument names, e.g. kernel("conv2d", {"input": x,
/// "weight": w}, stride=2, padding=1). A list input (cat's `tensors`) is a Python list. With
/// `grad_output` it also returns `grad_<input>` for every input from the backward kernels.
/// `geostereo kernel --list` (or `kernels()`) names every op and attribute.
#[pyfunction]
#[pyo3(signature = (op, inputs, grad_output=None, **attrs))]
fn kernel<'py>(
    py: Python<'py>,
    op: String,
    inputs: &Bound<'py, PyDict>,
    grad_output: Option<&Bound<'py, PyAny>>,
    attrs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let np = py.import("numpy")?;
    let host = |what: &str, v: &Bound<'py, PyAny>| -> PyResult<HostTensor> {
        let a = np.call_method1("asarray", (v, "float32")).map_err(|e| PyValueError::new_err(format!("{op}: {what}: {e}")))?;
        let a: PyReadonlyArrayDyn<'_, f32> = a.extract()?;
        Ok(HostTensor { shape: a.shape().to_vec(), data: a.as_array().iter().copied().collect() })
    };
    let mut ins = BTreeMap::new();
    for (k, v) in inputs.iter() {
        let k: String = k.extract()?;
        if v.downcast::<PyList>().is_ok() {
            for (i, x) in v.try_iter()?.enumerate() {
                ins.insert(format!("{k}.{i}"), host(&format!("input '{k}.{i}'"), &x?)?);
            }
        } else {
            ins.insert(k.clone(), host(&format!("input '{k}'"), &v)?);
        }
    }
    let mut at = BTreeMap::new();
    if let Some(a) = attrs {
        for (k, v) in a.iter() {
            at.insert(k.extract::<String>()?, attr_text(&v)?);
        }
    }
    let g = grad_output.filter(|g| !g.is_none()).map(|g| host("grad_output", g)).transpose()?;
    let out = kernel_worker()?.call(py, move |dev| geostereo::ops::registry::run_op(dev, &op, &ins, &at, g.as_ref()))?;
    let d = PyDict::new(py);
    for (k, t) in out {
        d.set_item(k, PyArray1::from_vec(py, t.data).reshape(t.shape)?)?;
    }
    Ok(d)
}

/// kernels() -> str: every op with its PyTorch argument and attribute names (as `geostereo kernel --list`).
#[pyfunction]
fn kernels() -> String {
    geostereo::ops::registry::list()
}

#[pymodule]
#[pyo3(name = "geostereo")]
fn geostereo_python(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyGeoStereo>()?;
    m.add_function(wrap_pyfunction!(kernel, m)?)?;
    m.add_function(wrap_pyfunction!(kernels, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("BUNDLED", geostereo::pipeline::BUNDLED)?;
    Ok(())
}
