//! The op registry behind `geostereo kernel`: every op with its PyTorch argument names, its
//! attributes (PyTorch keyword arguments) and how to run it. The fixture tests call `run_op`
//! too, so the command line and the tests exercise the same path.
use crate::error::{Error, Result};
use crate::io::safetensors::HostTensor;
use crate::ops::PadMode;
use crate::{Device, Tensor};
use std::collections::BTreeMap;

pub struct Attr {
    pub name: &'static str,
    /// Default value as written on the command line; None = required.
    pub default: Option<&'static str>,
}

pub struct OpSpec {
    pub name: &'static str,
    /// Ops with results besides `output` (batch_norm's updated running statistics).
    pub multi: Option<Multi>,
    /// Required tensor inputs. A name ending in `*` takes `name.0`, `name.1`, ... (lists, e.g. cat).
    pub inputs: &'static [&'static str],
    pub optional: &'static [&'static str],
    pub attrs: &'static [Attr],
    pub run: fn(&Args) -> Result<Tensor>,
}

/// The extra results of an op: their names (for `--list`) and a run that returns the output and
/// each extra result (None when the call does not produce it), computed once.
pub struct Multi {
    pub names: &'static [&'static str],
    pub run: fn(&Args) -> Result<OutputAndExtras>,
}

/// An op's output and its extra results (None when the call does not produce one).
pub type OutputAndExtras = (Tensor, Vec<Option<Tensor>>);

fn warp_call(x: &Args) -> Result<OutputAndExtras> {
    let (y, mask) = x.t("image")?.warp_right_to_left(x.t("disparity")?)?;
    Ok((y, vec![Some(mask)]))
}

fn plane_fits_call(x: &Args) -> Result<OutputAndExtras> {
    let camera =
        crate::ops::stereo::coupling::Camera { fx: x.f("fx")?, fy: x.f("fy")?, cx: x.f("cx")?, cy: x.f("cy")?, doffs: x.f("doffs")? };
    let fits = x.t("disparity")?.plane_fits(camera, x.positive("window")?, x.f("temperature")?)?;
    Ok((fits.normals, vec![Some(fits.residual)]))
}

fn batch_norm_call(x: &Args) -> Result<OutputAndExtras> {
    // Running statistics are state, not differentiable inputs: use their values only.
    let rm = x.opt("running_mean").map(|t| t.detach());
    let rv = x.opt("running_var").map(|t| t.detach());
    let (y, rm, rv) = x.t("input")?.batch_norm(
        rm.as_ref(),
        rv.as_ref(),
        x.opt("weight"),
        x.opt("bias"),
        x.b("training")?,
        x.f("momentum")?,
        x.f("eps")?,
    )?;
    Ok((y, vec![rm, rv]))
}

/// The inputs and (defaulted) attributes of one call.
pub struct Args {
    pub tensors: BTreeMap<String, Tensor>,
    pub attrs: Attrs,
}

/// Attribute values of one call, every default filled in, with typed accessors.
pub struct Attrs {
    pub op: &'static str,
    pub values: BTreeMap<String, String>,
}

impl std::ops::Deref for Args {
    type Target = Attrs;
    fn deref(&self) -> &Attrs {
        &self.attrs
    }
}

fn bad(op: &str, msg: String) -> Error {
    Error::Argument { op: op.into(), msg }
}

impl Args {
    pub fn t(&self, name: &str) -> Result<&Tensor> {
        let op = self.attrs.op;
        self.tensors.get(name).ok_or_else(|| bad(op, format!("missing tensor '{name}'")))
    }
    pub fn opt(&self, name: &str) -> Option<&Tensor> {
        self.tensors.get(name)
    }
    /// The list input `name.0`, `name.1`, ... in order.
    pub fn list(&self, name: &str) -> Vec<Tensor> {
        (0..).map_while(|i| self.tensors.get(&format!("{name}.{i}")).cloned()).collect()
    }
}

impl Attrs {
    fn raw(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(|s| s.as_str())
    }
    pub fn s(&self, name: &str) -> Result<String> {
        self.raw(name).map(|s| s.to_string()).ok_or_else(|| bad(self.op, format!("missing attribute '{name}'")))
    }
    pub fn is_none(&self, name: &str) -> bool {
        matches!(self.raw(name), None | Some("none") | Some("None"))
    }
    pub fn f(&self, name: &str) -> Result<f32> {
        let s = self.s(name)?;
        s.parse::<f32>().map_err(|_| bad(self.op, format!("attribute {name}={s} is not a number")))
    }
    pub fn opt_f(&self, name: &str) -> Result<Option<f32>> {
        if self.is_none(name) {
            Ok(None)
        } else {
            self.f(name).map(Some)
        }
    }
    pub fn i(&self, name: &str) -> Result<i64> {
        let s = self.s(name)?;
        s.parse::<i64>().map_err(|_| bad(self.op, format!("attribute {name}={s} is not an integer")))
    }
    /// A comma-separated tuple of integers ("" or "none" = empty).
    pub fn ints(&self, name: &str) -> Result<Vec<i64>> {
        if self.is_none(name) || self.raw(name) == Some("") {
            return Ok(Vec::new());
        }
        let s = self.s(name)?;
        s.split(',')
            .map(|x| {
                x.trim().parse::<i64>().map_err(|_| bad(self.op, format!("attribute {name}={s} is not a comma-separated list of integers")))
            })
            .collect()
    }
    /// An int or a triple of non-negative ints, as PyTorch's _triple.
    pub fn triple(&self, name: &str) -> Result<[usize; 3]> {
        let v = self.ints(name)?;
        let ok = |x: i64| usize::try_from(x).map_err(|_| bad(self.op, format!("attribute {name} must not be negative")));
        match v.as_slice() {
            [a] => Ok([ok(*a)?; 3]),
            [a, b, c] => Ok([ok(*a)?, ok(*b)?, ok(*c)?]),
            _ => Err(bad(self.op, format!("attribute {name} takes one or three integers"))),
        }
    }
    /// A comma-separated tuple of numbers.
    pub fn floats(&self, name: &str) -> Result<Vec<f64>> {
        let s = self.s(name)?;
        s.split(',')
            .map(|x| x.trim().parse::<f64>().map_err(|_| bad(self.op, format!("attribute {name}={s} is not a list of numbers"))))
            .collect()
    }
    /// The `groups` attribute of the convolutions: a positive integer.
    pub fn groups(&self) -> Result<usize> {
        self.positive("groups")
    }
    /// A positive integer attribute.
    pub fn positive(&self, name: &str) -> Result<usize> {
        let g = self.i(name)?;
        usize::try_from(g).ok().filter(|&g| g > 0).ok_or_else(|| bad(self.op, format!("{name} must be positive, got {g}")))
    }
    /// A non-negative integer attribute.
    pub fn count(&self, name: &str) -> Result<usize> {
        let g = self.i(name)?;
        usize::try_from(g).map_err(|_| bad(self.op, format!("{name} must not be negative, got {g}")))
    }
    /// An int or a pair of non-negative ints ("1" or "1,2"), as PyTorch's _pair.
    pub fn pair(&self, name: &str) -> Result<[usize; 2]> {
        let v = self.ints(name)?;
        let ok = |x: i64| usize::try_from(x).map_err(|_| bad(self.op, format!("attribute {name} must not be negative")));
        match v.as_slice() {
            [a] => Ok([ok(*a)?; 2]),
            [a, b] => Ok([ok(*a)?, ok(*b)?]),
            _ => Err(bad(self.op, format!("attribute {name} takes one or two integers"))),
        }
    }
    pub fn b(&self, name: &str) -> Result<bool> {
        match self.s(name)?.as_str() {
            "true" | "True" | "1" => Ok(true),
            "false" | "False" | "0" => Ok(false),
            s => Err(bad(self.op, format!("attribute {name}={s} is not true or false"))),
        }
    }
}

const fn a(name: &'static str, default: &'static str) -> Attr {
    Attr { name, default: Some(default) }
}
const fn req(name: &'static str) -> Attr {
    Attr { name, default: None }
}

macro_rules! unary_spec {
    ($name:literal, $method:ident) => {
        OpSpec { multi: None, name: $name, inputs: &["input"], optional: &[], attrs: &[], run: |x| x.t("input")?.$method() }
    };
}
macro_rules! binary_spec {
    ($name:literal, $method:ident) => {
        OpSpec {
            multi: None,
            name: $name,
            inputs: &["input", "other"],
            optional: &[],
            attrs: &[],
            run: |x| x.t("input")?.$method(x.t("other")?),
        }
    };
}

fn usizes(op: &str, v: Vec<i64>) -> Result<Vec<usize>> {
    v.into_iter().map(|d| usize::try_from(d).map_err(|_| bad(op, format!("negative size {d}")))).collect()
}

pub static OPS: &[OpSpec] = &[
    unary_spec!("neg", neg),
    unary_spec!("relu", relu),
    unary_spec!("relu6", relu6),
    OpSpec {
        multi: None,
        name: "leaky_relu",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("negative_slope", "0.01")],
        run: |x| x.t("input")?.leaky_relu(x.f("negative_slope")?),
    },
    OpSpec {
        multi: None,
        name: "gelu",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("approximate", "none")],
        run: |x| x.t("input")?.gelu(&x.s("approximate")?),
    },
    unary_spec!("silu", silu),
    unary_spec!("sigmoid", sigmoid),
    unary_spec!("tanh", tanh),
    unary_spec!("exp", exp),
    unary_spec!("log", log),
    unary_spec!("sqrt", sqrt),
    unary_spec!("abs", abs),
    unary_spec!("round", round),
    OpSpec {
        multi: None,
        name: "clamp",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("min", "none"), a("max", "none")],
        run: |x| x.t("input")?.clamp(x.opt_f("min")?, x.opt_f("max")?),
    },
    OpSpec {
        multi: None,
        name: "pow",
        inputs: &["input"],
        optional: &["exponent"],
        attrs: &[a("exponent", "none")],
        run: |x| match x.opt("exponent") {
            Some(e) => x.t("input")?.pow(e),
            None => x.t("input")?.pow_scalar(x.f("exponent")?),
        },
    },
    OpSpec {
        multi: None,
        name: "add",
        inputs: &["input", "other"],
        optional: &[],
        attrs: &[a("alpha", "1")],
        run: |x| x.t("input")?.binary(x.t("other")?, crate::ops::BinaryOp::Add { alpha: x.f("alpha")? }),
    },
    OpSpec {
        multi: None,
        name: "sub",
        inputs: &["input", "other"],
        optional: &[],
        attrs: &[a("alpha", "1")],
        run: |x| x.t("input")?.binary(x.t("other")?, crate::ops::BinaryOp::Sub { alpha: x.f("alpha")? }),
    },
    binary_spec!("mul", mul),
    binary_spec!("div", div),
    binary_spec!("maximum", maximum),
    binary_spec!("minimum", minimum),
    OpSpec {
        multi: None,
        name: "smooth_l1_loss",
        inputs: &["input", "target"],
        optional: &[],
        attrs: &[a("beta", "1.0")],
        run: |x| crate::nn::loss::smooth_l1_loss(x.t("input")?, x.t("target")?, x.f("beta")?),
    },
    OpSpec {
        multi: None,
        name: "sum",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("dim", "none"), a("keepdim", "false")],
        run: |x| x.t("input")?.sum_dims(&x.ints("dim")?, x.b("keepdim")?),
    },
    OpSpec {
        multi: None,
        name: "mean",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("dim", "none"), a("keepdim", "false")],
        run: |x| x.t("input")?.mean_dims(&x.ints("dim")?, x.b("keepdim")?),
    },
    OpSpec {
        multi: None,
        name: "amax",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("dim", "none"), a("keepdim", "false")],
        run: |x| x.t("input")?.max_dims(&x.ints("dim")?, x.b("keepdim")?),
    },
    OpSpec {
        multi: None,
        name: "softmax",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dim")],
        run: |x| x.t("input")?.softmax(x.i("dim")?),
    },
    OpSpec {
        multi: None,
        name: "normalize",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("p", "2.0"), a("dim", "1"), a("eps", "1e-12")],
        run: |x| x.t("input")?.normalize(x.f("p")?, x.i("dim")?, x.f("eps")?),
    },
    OpSpec {
        multi: None,
        name: "log_softmax",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dim")],
        run: |x| x.t("input")?.log_softmax(x.i("dim")?),
    },
    binary_spec!("matmul", matmul),
    OpSpec {
        multi: None,
        name: "linear",
        inputs: &["input", "weight"],
        optional: &["bias"],
        attrs: &[],
        run: |x| x.t("input")?.linear(x.t("weight")?, x.opt("bias")),
    },
    OpSpec {
        multi: None,
        name: "permute",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dims")],
        run: |x| x.t("input")?.permute(&x.ints("dims")?),
    },
    OpSpec {
        multi: None,
        name: "flip",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dims")],
        run: |x| x.t("input")?.flip(&x.ints("dims")?),
    },
    OpSpec {
        multi: None,
        name: "transpose",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dim0"), req("dim1")],
        run: |x| x.t("input")?.transpose(x.i("dim0")?, x.i("dim1")?),
    },
    OpSpec {
        multi: None,
        name: "reshape",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("shape")],
        run: |x| x.t("input")?.reshape_infer(&x.ints("shape")?),
    },
    OpSpec {
        multi: None,
        name: "expand",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("size")],
        run: |x| x.t("input")?.expand(&usizes("expand", x.ints("size")?)?),
    },
    OpSpec {
        multi: None,
        name: "cat",
        inputs: &["tensors*"],
        optional: &[],
        attrs: &[a("dim", "0")],
        run: |x| Tensor::cat(&x.list("tensors"), x.i("dim")?),
    },
    OpSpec {
        multi: None,
        name: "slice",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("dim", "0"), a("start", "0"), a("end", "9223372036854775807"), a("step", "1")],
        run: |x| {
            let step = x.i("step")?;
            if step <= 0 {
                return Err(bad("slice", format!("step must be positive, got {step}")));
            }
            x.t("input")?.slice(x.i("dim")?, x.i("start")?, x.i("end")?, step as usize)
        },
    },
    OpSpec {
        multi: None,
        name: "conv2d",
        inputs: &["input", "weight"],
        optional: &["bias"],
        attrs: &[a("stride", "1"), a("padding", "0"), a("dilation", "1"), a("groups", "1")],
        run: |x| {
            let padding = match x.s("padding")?.as_str() {
                "same" => crate::ops::conv::Padding::Same,
                "valid" => crate::ops::conv::Padding::Valid,
                _ => crate::ops::conv::Padding::Explicit(x.pair("padding")?),
            };
            let groups = x.groups()?;
            x.t("input")?.conv2d(x.t("weight")?, x.opt("bias"), x.pair("stride")?, padding, x.pair("dilation")?, groups)
        },
    },
    OpSpec {
        multi: None,
        name: "conv3d",
        inputs: &["input", "weight"],
        optional: &["bias"],
        attrs: &[a("stride", "1"), a("padding", "0"), a("dilation", "1"), a("groups", "1")],
        run: |x| {
            let groups = x.groups()?;
            x.t("input")?.conv3d(x.t("weight")?, x.opt("bias"), x.triple("stride")?, x.triple("padding")?, x.triple("dilation")?, groups)
        },
    },
    OpSpec {
        multi: None,
        name: "conv_transpose3d",
        inputs: &["input", "weight"],
        optional: &["bias"],
        attrs: &[a("stride", "1"), a("padding", "0"), a("output_padding", "0"), a("groups", "1"), a("dilation", "1")],
        run: |x| {
            let groups = x.groups()?;
            x.t("input")?.conv_transpose3d(
                x.t("weight")?,
                x.opt("bias"),
                x.triple("stride")?,
                x.triple("padding")?,
                x.triple("output_padding")?,
                groups,
                x.triple("dilation")?,
            )
        },
    },
    OpSpec {
        multi: None,
        name: "conv_transpose2d",
        inputs: &["input", "weight"],
        optional: &["bias"],
        attrs: &[a("stride", "1"), a("padding", "0"), a("output_padding", "0"), a("groups", "1"), a("dilation", "1")],
        run: |x| {
            let groups = x.groups()?;
            x.t("input")?.conv_transpose2d(
                x.t("weight")?,
                x.opt("bias"),
                x.pair("stride")?,
                x.pair("padding")?,
                x.pair("output_padding")?,
                groups,
                x.pair("dilation")?,
            )
        },
    },
    OpSpec {
        multi: Some(Multi { names: &["running_mean", "running_var"], run: batch_norm_call }),
        name: "batch_norm",
        inputs: &["input"],
        optional: &["running_mean", "running_var", "weight", "bias"],
        attrs: &[a("training", "false"), a("momentum", "0.1"), a("eps", "1e-05")],
        run: |x| Ok(batch_norm_call(x)?.0),
    },
    OpSpec {
        multi: None,
        name: "group_norm",
        inputs: &["input"],
        optional: &["weight", "bias"],
        attrs: &[req("num_groups"), a("eps", "1e-05")],
        run: |x| {
            let g = x.i("num_groups")?;
            if g <= 0 {
                return Err(bad("group_norm", format!("num_groups must be positive, got {g}")));
            }
            x.t("input")?.group_norm(g as usize, x.opt("weight"), x.opt("bias"), x.f("eps")?)
        },
    },
    OpSpec {
        multi: None,
        name: "layer_norm",
        inputs: &["input"],
        optional: &["weight", "bias"],
        attrs: &[req("normalized_shape"), a("eps", "1e-05")],
        run: |x| x.t("input")?.layer_norm(&usizes("layer_norm", x.ints("normalized_shape")?)?, x.opt("weight"), x.opt("bias"), x.f("eps")?),
    },
    OpSpec {
        multi: None,
        name: "instance_norm",
        inputs: &["input"],
        optional: &["weight", "bias"],
        attrs: &[a("eps", "1e-05")],
        run: |x| x.t("input")?.instance_norm(x.opt("weight"), x.opt("bias"), x.f("eps")?),
    },
    OpSpec {
        multi: None,
        name: "scaled_dot_product_attention",
        inputs: &["query", "key", "value"],
        optional: &["attn_mask"],
        attrs: &[a("is_causal", "false"), a("scale", "none"), a("dropout_p", "0")],
        run: |x| {
            if x.f("dropout_p")? != 0.0 {
                return Err(bad("scaled_dot_product_attention", "dropout_p must be 0 (no dropout in this engine)".into()));
            }
            x.t("query")?.scaled_dot_product_attention(x.t("key")?, x.t("value")?, x.opt("attn_mask"), x.b("is_causal")?, x.opt_f("scale")?)
        },
    },
    OpSpec {
        multi: None,
        name: "interpolate",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("size", "none"), a("scale_factor", "none"), a("mode", "nearest"), a("align_corners", "none")],
        run: |x| {
            let size = if x.is_none("size") { None } else { Some(usizes("interpolate", x.ints("size")?)?) };
            let sf = if x.is_none("scale_factor") { None } else { Some(x.floats("scale_factor")?) };
            let ac = if x.is_none("align_corners") { None } else { Some(x.b("align_corners")?) };
            x.t("input")?.interpolate(size.as_deref(), sf.as_deref(), &x.s("mode")?, ac)
        },
    },
    OpSpec {
        multi: None,
        name: "avg_pool2d",
        inputs: &["input"],
        optional: &[],
        attrs: &[
            req("kernel_size"),
            a("stride", "none"),
            a("padding", "0"),
            a("ceil_mode", "false"),
            a("count_include_pad", "true"),
            a("divisor_override", "none"),
        ],
        run: |x| {
            let stride = if x.is_none("stride") { None } else { Some(x.pair("stride")?) };
            let div = if x.is_none("divisor_override") { None } else { Some(x.i("divisor_override")?.max(0) as usize) };
            x.t("input")?.avg_pool2d(x.pair("kernel_size")?, stride, x.pair("padding")?, x.b("ceil_mode")?, x.b("count_include_pad")?, div)
        },
    },
    OpSpec {
        multi: None,
        name: "avg_pool3d",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("kernel_size"), a("stride", "none"), a("padding", "0")],
        run: |x| {
            let stride = if x.is_none("stride") { None } else { Some(x.triple("stride")?) };
            x.t("input")?.avg_pool3d(x.triple("kernel_size")?, stride, x.triple("padding")?)
        },
    },
    OpSpec {
        multi: None,
        name: "max_pool2d",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("kernel_size"), a("stride", "none"), a("padding", "0"), a("dilation", "1"), a("ceil_mode", "false")],
        run: |x| {
            let stride = if x.is_none("stride") { None } else { Some(x.pair("stride")?) };
            x.t("input")?.max_pool2d(x.pair("kernel_size")?, stride, x.pair("padding")?, x.pair("dilation")?, x.b("ceil_mode")?)
        },
    },
    OpSpec {
        multi: None,
        name: "adaptive_avg_pool2d",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("output_size")],
        run: |x| x.t("input")?.adaptive_avg_pool2d(x.pair("output_size")?),
    },
    OpSpec {
        multi: None,
        name: "unfold",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("kernel_size"), a("dilation", "1"), a("padding", "0"), a("stride", "1")],
        run: |x| x.t("input")?.unfold(x.pair("kernel_size")?, x.pair("dilation")?, x.pair("padding")?, x.pair("stride")?),
    },
    OpSpec {
        multi: None,
        name: "pixel_shuffle",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("upscale_factor")],
        run: |x| x.t("input")?.pixel_shuffle(x.i("upscale_factor")?.max(0) as usize),
    },
    OpSpec {
        multi: None,
        name: "pixel_unshuffle",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("downscale_factor")],
        run: |x| x.t("input")?.pixel_unshuffle(x.i("downscale_factor")?.max(0) as usize),
    },
    OpSpec {
        multi: None,
        name: "grid_sample",
        inputs: &["input", "grid"],
        optional: &[],
        attrs: &[a("mode", "bilinear"), a("padding_mode", "zeros"), a("align_corners", "false")],
        run: |x| x.t("input")?.grid_sample(x.t("grid")?, &x.s("mode")?, &x.s("padding_mode")?, x.b("align_corners")?),
    },
    OpSpec {
        multi: None,
        name: "to",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("dtype")],
        run: |x| {
            let d = match x.s("dtype")?.as_str() {
                "float16" | "torch.float16" | "half" => crate::DType::F16,
                "float32" | "torch.float32" | "float" => crate::DType::F32,
                other => return Err(bad("to", format!("dtype must be float16 or float32, got '{other}'"))),
            };
            x.t("input")?.to_dtype(d)
        },
    },
    OpSpec {
        multi: None,
        name: "pad",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("pad"), a("mode", "constant"), a("value", "0")],
        run: |x| x.t("input")?.pad(&x.ints("pad")?, PadMode::parse(&x.s("mode")?)?, x.f("value")?),
    },
    // ---- stereo branch and geometry couplings (src/ops/stereo)
    OpSpec {
        multi: None,
        name: "group_corr",
        inputs: &["left", "right"],
        optional: &[],
        attrs: &[req("groups"), req("max_disp"), a("normalize", "false")],
        run: |x| x.t("left")?.group_corr(x.t("right")?, x.positive("groups")?, x.positive("max_disp")?, x.b("normalize")?),
    },
    OpSpec {
        multi: None,
        name: "concat_volume",
        inputs: &["left", "right"],
        optional: &[],
        attrs: &[req("max_disp")],
        run: |x| x.t("left")?.concat_volume(x.t("right")?, x.positive("max_disp")?),
    },
    OpSpec {
        multi: None,
        name: "corr_volume_1d",
        inputs: &["left", "right"],
        optional: &[],
        attrs: &[],
        run: |x| x.t("left")?.corr_volume_1d(x.t("right")?),
    },
    OpSpec {
        multi: None,
        name: "corr_lookup",
        inputs: &["volume", "coords"],
        optional: &[],
        attrs: &[req("radius")],
        run: |x| x.t("volume")?.corr_lookup(x.t("coords")?, x.count("radius")?),
    },
    OpSpec {
        multi: None,
        name: "soft_argmin",
        inputs: &["input"],
        optional: &[],
        attrs: &[a("radius", "0")],
        run: |x| x.t("input")?.soft_argmin_window(x.count("radius")?),
    },
    OpSpec {
        multi: None,
        name: "lr_consistency_fill",
        inputs: &["disparity", "right_disparity"],
        optional: &[],
        attrs: &[a("max_diff", "3")],
        run: |x| x.t("disparity")?.lr_consistency_fill(x.t("right_disparity")?, x.f("max_diff")?),
    },
    OpSpec {
        multi: None,
        name: "subpixel_argmin",
        inputs: &["costs"],
        optional: &[],
        attrs: &[],
        run: |x| x.t("costs")?.subpixel_argmin(),
    },
    OpSpec {
        multi: None,
        name: "census_costs",
        inputs: &["left", "right", "disparity"],
        optional: &[],
        attrs: &[a("radius", "5"), a("census_radius", "3")],
        run: |x| x.t("left")?.census_costs(x.t("right")?, x.t("disparity")?, x.count("radius")?, x.count("census_radius")?),
    },
    OpSpec {
        multi: None,
        name: "sgm_path",
        inputs: &["costs", "disparity"],
        optional: &[],
        attrs: &[req("direction"), a("p1", "0.04"), a("p2", "0.8")],
        run: |x| x.t("costs")?.sgm_path(x.t("disparity")?, x.count("direction")? as u32, x.f("p1")?, x.f("p2")?),
    },
    OpSpec {
        multi: None,
        name: "disparity_prior",
        inputs: &["costs", "disparity"],
        optional: &["weights"],
        attrs: &[req("weight"), req("truncation")],
        run: |x| x.t("costs")?.disparity_prior(x.t("disparity")?, x.f("weight")?, x.f("truncation")?, x.opt("weights")),
    },
    OpSpec {
        multi: None,
        name: "median_blur",
        inputs: &["input"],
        optional: &[],
        attrs: &[req("kernel_size")],
        run: |x| x.t("input")?.median_blur(x.pair("kernel_size")?),
    },
    OpSpec {
        multi: None,
        name: "weighted_median_filter",
        inputs: &["input", "joint"],
        optional: &[],
        attrs: &[req("r"), req("sigma"), a("dilation", "1"), a("max_diff", "0")],
        run: |x| x.t("input")?.weighted_median_filter(x.t("joint")?, x.count("r")?, x.f("sigma")?, x.count("dilation")?, x.f("max_diff")?),
    },
    OpSpec {
        multi: None,
        name: "conv_gru",
        inputs: &["h", "z", "q"],
        optional: &[],
        attrs: &[],
        run: |x| x.t("h")?.conv_gru(x.t("z")?, x.t("q")?),
    },
    OpSpec {
        multi: None,
        name: "context_upsample",
        inputs: &["disparity", "mask"],
        optional: &[],
        attrs: &[],
        run: |x| x.t("disparity")?.context_upsample(x.t("mask")?),
    },
    OpSpec {
        multi: None,
        name: "d2n",
        inputs: &["disparity"],
        optional: &[],
        attrs: &[req("max_disp"), a("eps", "0.001"), a("kernel_size", "3")],
        run: |x| x.t("disparity")?.d2n(x.f("max_disp")?, x.f("eps")?, x.positive("kernel_size")?),
    },
    OpSpec {
        multi: Some(Multi { names: &["residual"], run: plane_fits_call }),
        name: "plane_normals",
        inputs: &["disparity"],
        optional: &[],
        attrs: &[req("fx"), req("fy"), req("cx"), req("cy"), a("doffs", "0"), req("window"), a("temperature", "0.1")],
        run: |x| Ok(plane_fits_call(x)?.0),
    },
    OpSpec {
        multi: Some(Multi { names: &["mask"], run: warp_call }),
        name: "warp_right_to_left",
        inputs: &["image", "disparity"],
        optional: &[],
        attrs: &[],
        run: |x| Ok(warp_call(x)?.0),
    },
    OpSpec {
        multi: None,
        name: "fuse_plane_fits",
        inputs: &["normals", "plane"],
        optional: &[],
        attrs: &[req("scale"), a("eps", "1e-6")],
        run: |x| x.t("normals")?.fuse_plane_fits(x.t("plane")?, x.f("scale")?, x.f("eps")?),
    },
];

pub fn find(name: &str) -> Option<&'static OpSpec> {
    OPS.iter().find(|o| o.name == name)
}

/// One line per op for `--list`.
pub fn list() -> String {
    let mut s = String::new();
    for o in OPS {
        let mut ins: Vec<String> = o.inputs.iter().map(|i| i.replace('*', ".0, .1, ...")).collect();
        ins.extend(o.optional.iter().map(|i| format!("[{i}]")));
        let attrs: Vec<String> = o
            .attrs
            .iter()
            .map(|a| match a.default {
                Some(d) => format!("{}={d}", a.name),
                None => format!("{}=<required>", a.name),
            })
            .collect();
        s += &format!(
            "{:<12} inputs: {:<28} attrs: {}   outputs: output\n",
            o.name,
            ins.join(", "),
            if attrs.is_empty() { "-".into() } else { attrs.join(" ") }
        );
    }
    s
}

/// Checks tensor names against the spec: every required input present, nothing unexpected.
fn check_names(spec: &OpSpec, names: &[&String]) -> Result<()> {
    let mut known: Vec<String> = Vec::new();
    for i in spec.inputs {
        if let Some(base) = i.strip_suffix('*') {
            let n = (0..).take_while(|k| names.iter().any(|x| **x == format!("{base}.{k}"))).count();
            if n == 0 {
                return Err(bad(spec.name, format!("missing tensor '{base}.0' (a list: {base}.0, {base}.1, ...)")));
            }
            known.extend((0..n).map(|k| format!("{base}.{k}")));
        } else {
            if !names.iter().any(|x| x.as_str() == *i) {
                return Err(bad(spec.name, format!("missing tensor '{i}'")));
            }
            known.push(i.to_string());
        }
    }
    known.extend(spec.optional.iter().map(|s| s.to_string()));
    if let Some(extra) = names.iter().find(|n| !known.contains(n)) {
        return Err(bad(spec.name, format!("unexpected tensor '{extra}' (expected {})", known.join(", "))));
    }
    Ok(())
}

/// Runs `op` on host tensors. With `grad_output`, also returns `grad_<name>` for every input,
/// computed by the backward kernels. Everything is read back in one submission.
pub fn run_op(
    dev: &Device,
    op: &str,
    inputs: &BTreeMap<String, HostTensor>,
    attrs: &BTreeMap<String, String>,
    grad_output: Option<&HostTensor>,
) -> Result<BTreeMap<String, HostTensor>> {
    let spec = find(op).ok_or_else(|| bad(op, format!("unknown op '{op}' (see `geostereo kernel --list`)")))?;
    check_names(spec, &inputs.keys().collect::<Vec<_>>())?;
    let attrs = resolve_attrs(spec, attrs)?;
    let mut tensors = BTreeMap::new();
    for (k, h) in inputs {
        if h.data.iter().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { what: format!("{op}: input '{k}'") });
        }
        let t = Tensor::from_slice(dev, &h.data, &h.shape)?.requires_grad_(grad_output.is_some());
        tensors.insert(k.clone(), t);
    }
    let args = Args { tensors, attrs };
    let (out, extra) = match &spec.multi {
        Some(m) => {
            let (y, extra) = (m.run)(&args)?;
            (y, m.names.iter().zip(extra).filter_map(|(n, t)| t.map(|t| (n.to_string(), t))).collect())
        }
        None => ((spec.run)(&args)?, Vec::new()),
    };
    let mut names = vec!["output".to_string()];
    let mut outs = vec![out.clone()];
    for (n, t) in extra {
        names.push(n);
        outs.push(t);
    }
    if let Some(g) = grad_output {
        if g.shape != out.shape() {
            return Err(Error::Shape {
                op: op.into(),
                msg: format!("grad output 'output' has shape {:?}, the output has {:?}", g.shape, out.shape()),
            });
        }
        if g.data.iter().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { what: format!("{op}: grad output 'output'") });
        }
        // The upstream gradient has the output's dtype, as in PyTorch.
        let gt = Tensor::from_slice_as(dev, &g.data, &g.shape, out.dtype())?;
        if out.requires_grad() {
            out.backward_with(&gt)?;
        }
        for (k, t) in &args.tensors {
            let grad = match t.grad() {
                Some(g) => g,
                None => Tensor::zeros(dev, t.shape())?,
            };
            names.push(format!("grad_{k}"));
            outs.push(grad);
        }
    }
    let refs: Vec<&Tensor> = outs.iter().collect();
    let vals = dev.read(&refs)?;
    Ok(names.into_iter().zip(outs.iter().zip(vals)).map(|(n, (t, data))| (n, HostTensor { shape: t.shape().to_vec(), data })).collect())
}

/// Checks attribute names against the spec and fills in the defaults.
pub fn resolve_attrs(spec: &OpSpec, attrs: &BTreeMap<String, String>) -> Result<Attrs> {
    let op = spec.name;
    let mut full = BTreeMap::new();
    for (k, v) in attrs {
        if !spec.attrs.iter().any(|a| a.name == k) {
            let names: Vec<&str> = spec.attrs.iter().map(|a| a.name).collect();
            return Err(bad(
                op,
                format!("unknown attribute '{k}' (expected {})", if names.is_empty() { "none".into() } else { names.join(", ") }),
            ));
        }
        full.insert(k.clone(), v.clone());
    }
    for at in spec.attrs {
        if !full.contains_key(at.name) {
            match at.default {
                Some(d) => {
                    full.insert(at.name.to_string(), d.to_string());
                }
                None => return Err(bad(op, format!("missing attribute '{}'", at.name))),
            }
        }
    }
    Ok(Attrs { op: spec.name, values: full })
}
