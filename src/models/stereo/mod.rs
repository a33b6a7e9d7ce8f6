//! The stereo branch (paper section 3.3) in two flavours: `light` (LightStereo-like, 2-D
//! aggregation) and `foundation` (FoundationStereo-like, hybrid 3-D volume plus ConvGRU). Both take
//! the rectified pair as (B, 3, H, W) in [0, 1] and return D_init and D_final.
pub mod foundation;
pub mod light;
pub mod refine;
pub mod subpixel;

use crate::error::{shape_err, Error, Result};
use crate::nn::{Conv2d, Params, Specs};
use crate::tensor::Tensor;
use serde::{Deserialize, Serialize};

pub use foundation::{Foundation, FoundationConfig};
pub use light::{Light, LightConfig};
pub use refine::RefineConfig;

/// What a stereo branch returns. Disparities are in pixels of the left view at the resolution of
/// the tensor (`d_init_low` at 1/4: quarter-resolution pixels).
pub struct StereoOutput {
    /// Soft-argmin of the aggregated volume, (B, 1, H / 4, W / 4).
    pub d_init_low: Tensor,
    /// D_init context-upsampled to (B, 1, H, W).
    pub d_init: Tensor,
    /// The refined disparity, (B, 1, H, W) (equal to `d_init` for a branch without refinement).
    pub d_final: Tensor,
    /// Every refinement iterate at full resolution, first to last (empty without refinement).
    pub iterates: Vec<Tensor>,
}

impl StereoOutput {
    /// The disparity loss of the paper: smooth-L1 (beta 1) of D_init times `lambda_init`, plus each
    /// refinement iterate's, weighted gamma^(n - 1 - i) (the last iterate weighs 1).
    pub fn loss(&self, gt: &Tensor, lambda_init: f32, gamma: f32) -> Result<Tensor> {
        let mut total = crate::nn::loss::smooth_l1_loss(&self.d_init, gt, 1.0)?.mul_scalar(lambda_init)?;
        let n = self.iterates.len();
        for (i, it) in self.iterates.iter().enumerate() {
            total = total.add(&crate::nn::loss::smooth_l1_loss(it, gt, 1.0)?.mul_scalar(gamma.powi((n - 1 - i) as i32))?)?;
        }
        Ok(total)
    }
}

/// A branch's config file (JSON): `{"format": "geostereo-stereo", "version": 1, "branch":
/// "light" | "foundation", "config": {...}}`; also stored in a weights file's metadata.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "branch", content = "config", rename_all = "lowercase")]
pub enum StereoConfig {
    Light(LightConfig),
    Foundation(FoundationConfig),
}

pub const FORMAT: &str = "geostereo-stereo";
pub const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct ConfigFile {
    format: String,
    version: u32,
    #[serde(flatten)]
    model: StereoConfig,
}

impl StereoConfig {
    /// A named size: `tiny` (trains on a CPU) or `small`, for `branch` light or foundation.
    pub fn named(branch: &str, size: &str) -> Result<StereoConfig> {
        match (branch, size) {
            ("light", "tiny") => Ok(StereoConfig::Light(LightConfig::tiny())),
            ("light", "small") => Ok(StereoConfig::Light(LightConfig::small())),
            ("foundation", "tiny") => Ok(StereoConfig::Foundation(FoundationConfig::tiny())),
            ("foundation", "small") => Ok(StereoConfig::Foundation(FoundationConfig::small())),
            _ => Err(Error::Argument {
                op: "stereo config".into(),
                msg: format!("unknown branch/size {branch}/{size} (branches: light, foundation; sizes: tiny, small)"),
            }),
        }
    }

    pub fn to_json(&self) -> String {
        let f = ConfigFile { format: FORMAT.into(), version: VERSION, model: self.clone() };
        serde_json::to_string_pretty(&f).expect("configs serialize")
    }

    /// Parses a config file's text; `what` names the file in errors.
    pub fn from_json(what: &str, text: &str) -> Result<StereoConfig> {
        let bad = |msg: String| Error::Format { path: what.into(), msg };
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(format!("not valid JSON: {e}")))?;
        match v.get("format").and_then(|f| f.as_str()) {
            Some(FORMAT) => {}
            other => return Err(bad(format!("format must be \"{FORMAT}\", got {other:?}"))),
        }
        match v.get("version").and_then(|f| f.as_u64()) {
            Some(1) => {}
            other => return Err(bad(format!("version {other:?} is not supported (this engine reads version {VERSION})"))),
        }
        let f: ConfigFile = serde_json::from_value(v).map_err(|e| bad(format!("bad stereo config: {e}")))?;
        f.model.validate().map_err(bad)?;
        Ok(f.model)
    }

    fn validate(&self) -> std::result::Result<(), String> {
        match self {
            StereoConfig::Light(c) => c.validate(),
            StereoConfig::Foundation(c) => c.validate(),
        }
    }

    /// The side lengths H and W must be multiples of this.
    pub fn size_multiple(&self) -> usize {
        match self {
            StereoConfig::Light(c) => c.size_multiple(),
            StereoConfig::Foundation(c) => c.size_multiple(),
        }
    }

    pub fn max_disp(&self) -> usize {
        match self {
            StereoConfig::Light(c) => c.max_disp,
            StereoConfig::Foundation(c) => c.max_disp,
        }
    }
}

/// A built branch: its parameter declarations and its forward.
pub enum StereoBranch {
    Light(Box<Light>),
    Foundation(Box<Foundation>),
}

impl StereoBranch {
    pub fn new(config: &StereoConfig) -> StereoBranch {
        match config {
            StereoConfig::Light(c) => StereoBranch::Light(Box::new(Light::new(c.clone()))),
            StereoConfig::Foundation(c) => StereoBranch::Foundation(Box::new(Foundation::new(c.clone()))),
        }
    }
    pub fn specs(&self) -> &Specs {
        match self {
            StereoBranch::Light(m) => &m.specs,
            StereoBranch::Foundation(m) => &m.specs,
        }
    }
    pub fn config(&self) -> StereoConfig {
        match self {
            StereoBranch::Light(m) => StereoConfig::Light(m.config.clone()),
            StereoBranch::Foundation(m) => StereoConfig::Foundation(m.config.clone()),
        }
    }
    /// Sets the light branch's `argmin_radius` (D_init's soft-argmin over that many candidates
    /// either side of the most likely one; 0: all of them). It changes no weights.
    pub fn set_argmin_radius(&mut self, radius: usize) -> Result<()> {
        match self {
            StereoBranch::Light(m) => {
                m.config.argmin_radius = radius;
                Ok(())
            }
            StereoBranch::Foundation(_) => crate::error::arg_err("argmin_radius", "only the light branch has an argmin window"),
        }
    }
    /// Disparities of the pair `left`, `right` ((B, 3, H, W) in [0, 1]).
    pub fn forward(&self, p: &Params, left: &Tensor, right: &Tensor) -> Result<StereoOutput> {
        check_pair(left, right, self.config().size_multiple())?;
        match self {
            StereoBranch::Light(m) => m.forward(p, left, right),
            StereoBranch::Foundation(m) => m.forward(p, left, right),
        }
    }
    /// Loads weights, checking names and shapes against this branch.
    pub fn load(&self, dev: &crate::Device, path: impl AsRef<std::path::Path>) -> Result<Params> {
        Params::load(dev, path, self.specs())
    }
    /// The weights file's tensors, one per line: name, shape, dtype (tab-separated), as listed
    /// in weights-format/stereo/.
    pub fn listing(&self) -> String {
        let mut v: Vec<_> = self.specs().0.iter().collect();
        v.sort_by(|a, b| a.name.cmp(&b.name));
        v.iter().map(|s| format!("{}\t{:?}\tF32\n", s.name, s.shape)).collect()
    }
    /// Saves `p` with the config in the metadata (`geostereo.config`).
    pub fn save(&self, p: &Params, path: impl AsRef<std::path::Path>) -> Result<()> {
        let meta = [("geostereo.config".to_string(), self.config().to_json())].into_iter().collect();
        p.save(path, meta)
    }
}

/// The grey view (B, 1, H, W) of images (B, 3, H, W), the mean of their channels, as the sum of
/// the three channel slices: the same arithmetic as the channel mean, ((r + g) + b) / 3, and on
/// lavapipe several times faster than the reduction (one invocation per pixel for three values).
pub(crate) fn grey(x: &Tensor) -> Result<Tensor> {
    let c = |i: i64| x.slice(1, i, i + 1, 1);
    c(0)?.add(&c(1)?)?.add(&c(2)?)?.mul_scalar(1.0 / 3.0)
}

/// The pair must be (B, 3, H, W), the same shape, with H and W multiples of the branch's stride.
fn check_pair(left: &Tensor, right: &Tensor, multiple: usize) -> Result<()> {
    let op = "stereo";
    let l = crate::ops::dims4(op, "left", left)?;
    if left.shape() != right.shape() {
        return shape_err(op, format!("left {:?} and right {:?} must have the same shape", left.shape(), right.shape()));
    }
    if l[1] != 3 {
        return shape_err(op, format!("images must have 3 channels (B, 3, H, W), got {:?}", left.shape()));
    }
    if !l[2].is_multiple_of(multiple) || !l[3].is_multiple_of(multiple) {
        return shape_err(op, format!("H x W = {} x {} must be multiples of {multiple} for this config (pad the pair)", l[2], l[3]));
    }
    Ok(())
}

/// The convex-upsampling mask of D_init (RAFT / FoundationStereo's `spx`): a 3x3 conv of the
/// 1/4 left features to 9 x 16 logits per cell, pixel-shuffled to (B, 9, H, W).
#[derive(Debug, Clone)]
pub(crate) struct SpxHead {
    conv: Conv2d,
}

impl SpxHead {
    pub fn new(s: &mut Specs, name: &str, cin: usize) -> SpxHead {
        SpxHead { conv: Conv2d::new(s, &format!("{name}.conv"), cin, 9 * 16, 3, 1) }
    }
    /// `disp` (B, 1, h, w) in quarter-resolution pixels -> (B, 1, 4h, 4w) in full-resolution pixels.
    pub fn upsample(&self, p: &Params, feat: &Tensor, disp: &Tensor) -> Result<Tensor> {
        disp.context_upsample(&self.conv.forward(p, feat)?.pixel_shuffle(4)?)
    }
}

/// Images in [0, 1] to the networks' [-1, 1].
pub(crate) fn normalize_image(x: &Tensor) -> Result<Tensor> {
    x.mul_scalar(2.0)?.add_scalar(-1.0)
}

/// Runs `f` once on left and right stacked along the batch (one set of dispatches for both views;
/// the norms are per sample, so this equals two runs) and splits the result.
pub(crate) fn pair_features(left: &Tensor, right: &Tensor, f: impl Fn(&Tensor) -> Result<Tensor>) -> Result<(Tensor, Tensor)> {
    let b = left.shape()[0] as i64;
    let both = f(&Tensor::cat(&[left.clone(), right.clone()], 0)?)?;
    Ok((both.slice(0, 0, b, 1)?, both.slice(0, b, 2 * b, 1)?))
}
