//! diffusers' config.json files, read with diffusers' defaults. Options this engine does not
//! implement are refused by name (a silently different model would be worse than an error).
use crate::error::{Error, Result};
use serde_json::Value;
use std::path::Path;

/// A parsed config.json and the file it came from (for errors).
pub(crate) struct Json<'a> {
    pub what: &'a str,
    pub v: &'a Value,
}

impl Json<'_> {
    fn bad<T>(&self, msg: String) -> Result<T> {
        Err(Error::Format { path: self.what.to_string(), msg })
    }
    fn get(&self, key: &str) -> Option<&Value> {
        self.v.get(key).filter(|v| !v.is_null())
    }
    pub fn has(&self, key: &str) -> bool {
        self.get(key).is_some()
    }
    pub fn usize(&self, key: &str, default: usize) -> Result<usize> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => {
                v.as_u64().map(|x| x as usize).map_or_else(|| self.bad(format!("{key} must be a non-negative integer, got {v}")), Ok)
            }
        }
    }
    pub fn f64(&self, key: &str, default: f64) -> Result<f64> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => v.as_f64().map_or_else(|| self.bad(format!("{key} must be a number, got {v}")), Ok),
        }
    }
    pub fn bool(&self, key: &str, default: bool) -> Result<bool> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => v.as_bool().map_or_else(|| self.bad(format!("{key} must be true or false, got {v}")), Ok),
        }
    }
    pub fn str(&self, key: &str, default: &str) -> Result<String> {
        match self.get(key) {
            None => Ok(default.to_string()),
            Some(v) => v.as_str().map(str::to_string).map_or_else(|| self.bad(format!("{key} must be a string, got {v}")), Ok),
        }
    }
    pub fn strs(&self, key: &str, default: &[&str]) -> Result<Vec<String>> {
        match self.get(key) {
            None => Ok(default.iter().map(|s| s.to_string()).collect()),
            Some(Value::Array(a)) => a
                .iter()
                .map(|x| x.as_str().map(str::to_string))
                .collect::<Option<_>>()
                .map_or_else(|| self.bad(format!("{key} must be a list of strings")), Ok),
            Some(v) => self.bad(format!("{key} must be a list of strings, got {v}")),
        }
    }
    /// An integer per block, given as one integer for all or as a list of `n`.
    pub fn per_block(&self, key: &str, default: Option<usize>, n: usize) -> Result<Option<Vec<usize>>> {
        match self.get(key) {
            None => Ok(default.map(|d| vec![d; n])),
            Some(Value::Number(x)) => match x.as_u64() {
                Some(x) => Ok(Some(vec![x as usize; n])),
                None => self.bad(format!("{key} must be a positive integer")),
            },
            Some(Value::Array(a)) if a.len() == n => a
                .iter()
                .map(|x| x.as_u64().map(|x| x as usize))
                .collect::<Option<Vec<_>>>()
                .map(Some)
                .map_or_else(|| self.bad(format!("{key} must hold integers")), Ok),
            Some(v) => self.bad(format!("{key} must be an integer or a list of {n} (one per block), got {v}")),
        }
    }
    pub fn list(&self, key: &str, default: &[usize]) -> Result<Vec<usize>> {
        match self.get(key) {
            None => Ok(default.to_vec()),
            Some(Value::Array(a)) => a
                .iter()
                .map(|x| x.as_u64().map(|x| x as usize))
                .collect::<Option<Vec<_>>>()
                .map_or_else(|| self.bad(format!("{key} must be a list of integers")), Ok),
            Some(v) => self.bad(format!("{key} must be a list of integers, got {v}")),
        }
    }
    /// Refuses a config whose `_class_name` (when given) is another model's.
    pub fn class(&self, want: &str) -> Result<()> {
        match self.get("_class_name").and_then(|v| v.as_str()) {
            Some(c) if c != want => self.bad(format!("this is the config of a {c}, not of a {want}")),
            _ => Ok(()),
        }
    }
    /// Refuses a key unless it is absent, null or equal to `ok`.
    pub fn only(&self, key: &str, ok: &Value) -> Result<()> {
        match self.get(key) {
            Some(v) if v != ok => self.bad(format!("{key} = {v} is not supported (only {ok})")),
            _ => Ok(()),
        }
    }
}

/// Reads and parses `path` (config.json).
pub(crate) fn read_json(path: &Path) -> Result<Value> {
    let what = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io { path: what.clone(), msg: e.to_string() })?;
    serde_json::from_str(&text).map_err(|e| Error::Format { path: what, msg: format!("not valid JSON: {e}") })
}

/// UNet2DConditionModel's config (SD 1.x / 2.x shapes).
#[derive(Debug, Clone, PartialEq)]
pub struct UNetConfig {
    pub in_channels: usize,
    pub out_channels: usize,
    pub center_input_sample: bool,
    pub flip_sin_to_cos: bool,
    pub freq_shift: f64,
    /// true: CrossAttnDownBlock2D, false: DownBlock2D (and the same for the up blocks).
    pub down_attn: Vec<bool>,
    pub up_attn: Vec<bool>,
    pub block_out_channels: Vec<usize>,
    pub layers_per_block: Vec<usize>,
    pub downsample_padding: usize,
    pub norm_num_groups: usize,
    pub norm_eps: f64,
    pub cross_attention_dim: Vec<usize>,
    pub transformer_layers_per_block: Vec<usize>,
    /// Heads per block (diffusers reads `attention_head_dim` as the head count when
    /// `num_attention_heads` is not given, as SD 2.x configs do).
    pub heads: Vec<usize>,
    pub use_linear_projection: bool,
    pub time_embed_dim: usize,
    pub conv_in_kernel: usize,
    pub conv_out_kernel: usize,
}

impl UNetConfig {
    pub fn from_json(what: &str, v: &Value) -> Result<UNetConfig> {
        let j = Json { what, v };
        j.class("UNet2DConditionModel")?;
        let down = j.strs("down_block_types", &["CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "DownBlock2D"])?;
        let up = j.strs("up_block_types", &["UpBlock2D", "CrossAttnUpBlock2D", "CrossAttnUpBlock2D", "CrossAttnUpBlock2D"])?;
        let n = down.len();
        let boc = j.list("block_out_channels", &[320, 640, 1280, 1280])?;
        if up.len() != n || boc.len() != n || n == 0 {
            return j.bad(format!(
                "down_block_types ({n}), up_block_types ({}) and block_out_channels ({}) must have one length",
                up.len(),
                boc.len()
            ));
        }
        let kind = |t: &String, attn: &str, plain: &str| -> Result<bool> {
            match t.as_str() {
                a if a == attn => Ok(true),
                p if p == plain => Ok(false),
                other => j.bad(format!("block type {other} is not supported (only {attn} and {plain})")),
            }
        };
        let down_attn = down.iter().map(|t| kind(t, "CrossAttnDownBlock2D", "DownBlock2D")).collect::<Result<Vec<_>>>()?;
        let up_attn = up.iter().map(|t| kind(t, "CrossAttnUpBlock2D", "UpBlock2D")).collect::<Result<Vec<_>>>()?;
        match j.str("mid_block_type", "UNetMidBlock2DCrossAttn")?.as_str() {
            "UNetMidBlock2DCrossAttn" => {}
            other => return j.bad(format!("mid_block_type {other} is not supported (only UNetMidBlock2DCrossAttn)")),
        }
        for (key, ok) in [
            ("class_embed_type", Value::Null),
            ("addition_embed_type", Value::Null),
            ("encoder_hid_dim", Value::Null),
            ("time_cond_proj_dim", Value::Null),
            ("time_embedding_act_fn", Value::Null),
            ("timestep_post_act", Value::Null),
            ("cross_attention_norm", Value::Null),
            ("reverse_transformer_layers_per_block", Value::Null),
            ("num_class_embeds", Value::Null),
            ("dual_cross_attention", Value::Bool(false)),
            ("only_cross_attention", Value::Bool(false)),
            ("resnet_skip_time_act", Value::Bool(false)),
            ("class_embeddings_concat", Value::Bool(false)),
            ("mid_block_only_cross_attention", Value::Bool(false)),
            ("act_fn", Value::String("silu".into())),
            ("resnet_time_scale_shift", Value::String("default".into())),
            ("time_embedding_type", Value::String("positional".into())),
            ("attention_type", Value::String("default".into())),
        ] {
            j.only(key, &ok)?;
        }
        for key in ["resnet_out_scale_factor", "mid_block_scale_factor"] {
            if j.f64(key, 1.0)? != 1.0 {
                return j.bad(format!("{key} other than 1 is not supported"));
            }
        }
        let heads = match j.per_block("num_attention_heads", None, n)? {
            Some(h) => h,
            None => j.per_block("attention_head_dim", Some(8), n)?.expect("a default"),
        };
        let groups = j.usize("norm_num_groups", 32)?;
        for (i, &c) in boc.iter().enumerate() {
            if groups == 0 || c % groups != 0 || heads[i] == 0 || c % heads[i] != 0 {
                return j.bad(format!(
                    "block_out_channels[{i}] = {c} must be divisible by norm_num_groups ({groups}) and by the head count ({})",
                    heads[i]
                ));
            }
        }
        let conv_in_kernel = j.usize("conv_in_kernel", 3)?;
        let conv_out_kernel = j.usize("conv_out_kernel", 3)?;
        if conv_in_kernel % 2 == 0 || conv_out_kernel % 2 == 0 {
            return j.bad("conv_in_kernel and conv_out_kernel must be odd".into());
        }
        Ok(UNetConfig {
            in_channels: j.usize("in_channels", 4)?,
            out_channels: j.usize("out_channels", 4)?,
            center_input_sample: j.bool("center_input_sample", false)?,
            flip_sin_to_cos: j.bool("flip_sin_to_cos", true)?,
            freq_shift: j.f64("freq_shift", 0.0)?,
            down_attn,
            up_attn,
            layers_per_block: j.per_block("layers_per_block", Some(2), n)?.expect("a default"),
            downsample_padding: j.usize("downsample_padding", 1)?,
            norm_num_groups: groups,
            norm_eps: j.f64("norm_eps", 1e-5)?,
            cross_attention_dim: j.per_block("cross_attention_dim", Some(1280), n)?.expect("a default"),
            transformer_layers_per_block: j.per_block("transformer_layers_per_block", Some(1), n)?.expect("a default"),
            heads,
            use_linear_projection: j.bool("use_linear_projection", false)?,
            time_embed_dim: j.usize("time_embedding_dim", boc[0] * 4)?,
            conv_in_kernel,
            conv_out_kernel,
            block_out_channels: boc,
        })
    }
}

/// AutoencoderKL's config.
#[derive(Debug, Clone, PartialEq)]
pub struct VaeConfig {
    pub in_channels: usize,
    pub out_channels: usize,
    pub block_out_channels: Vec<usize>,
    pub layers_per_block: usize,
    pub latent_channels: usize,
    pub norm_num_groups: usize,
    pub scaling_factor: f64,
    pub use_quant_conv: bool,
    pub use_post_quant_conv: bool,
    pub mid_block_add_attention: bool,
}

impl VaeConfig {
    pub fn from_json(what: &str, v: &Value) -> Result<VaeConfig> {
        let j = Json { what, v };
        j.class("AutoencoderKL")?;
        let boc = j.list("block_out_channels", &[64])?;
        let n = boc.len();
        for (key, want) in [("down_block_types", "DownEncoderBlock2D"), ("up_block_types", "UpDecoderBlock2D")] {
            let t = j.strs(key, &vec![want; n])?;
            if t.len() != n || t.iter().any(|x| x != want) {
                return j.bad(format!("{key} must be {n} x {want} (one per block_out_channels), got {t:?}"));
            }
        }
        j.only("act_fn", &Value::String("silu".into()))?;
        j.only("shift_factor", &Value::Null)?;
        let groups = j.usize("norm_num_groups", 32)?;
        if n == 0 || boc.iter().any(|c| groups == 0 || c % groups != 0) {
            return j.bad(format!("block_out_channels {boc:?} must be non-empty and divisible by norm_num_groups ({groups})"));
        }
        Ok(VaeConfig {
            in_channels: j.usize("in_channels", 3)?,
            out_channels: j.usize("out_channels", 3)?,
            layers_per_block: j.usize("layers_per_block", 1)?,
            latent_channels: j.usize("latent_channels", 4)?,
            norm_num_groups: groups,
            scaling_factor: j.f64("scaling_factor", 0.18215)?,
            use_quant_conv: j.bool("use_quant_conv", true)?,
            use_post_quant_conv: j.bool("use_post_quant_conv", true)?,
            mid_block_add_attention: j.bool("mid_block_add_attention", true)?,
            block_out_channels: boc,
        })
    }
}

/// AutoencoderTiny's config (TAESD).
#[derive(Debug, Clone, PartialEq)]
pub struct TinyVaeConfig {
    pub in_channels: usize,
    pub out_channels: usize,
    pub encoder_block_out_channels: Vec<usize>,
    pub decoder_block_out_channels: Vec<usize>,
    pub num_encoder_blocks: Vec<usize>,
    pub num_decoder_blocks: Vec<usize>,
    pub latent_channels: usize,
    pub upsampling_scaling_factor: usize,
    pub scaling_factor: f64,
}

impl TinyVaeConfig {
    pub fn from_json(what: &str, v: &Value) -> Result<TinyVaeConfig> {
        let j = Json { what, v };
        j.class("AutoencoderTiny")?;
        j.only("act_fn", &Value::String("relu".into()))?;
        j.only("upsample_fn", &Value::String("nearest".into()))?;
        let c = TinyVaeConfig {
            in_channels: j.usize("in_channels", 3)?,
            out_channels: j.usize("out_channels", 3)?,
            encoder_block_out_channels: j.list("encoder_block_out_channels", &[64, 64, 64, 64])?,
            decoder_block_out_channels: j.list("decoder_block_out_channels", &[64, 64, 64, 64])?,
            num_encoder_blocks: j.list("num_encoder_blocks", &[1, 3, 3, 3])?,
            num_decoder_blocks: j.list("num_decoder_blocks", &[3, 3, 3, 1])?,
            latent_channels: j.usize("latent_channels", 4)?,
            upsampling_scaling_factor: j.usize("upsampling_scaling_factor", 2)?,
            scaling_factor: j.f64("scaling_factor", 1.0)?,
        };
        if c.encoder_block_out_channels.len() != c.num_encoder_blocks.len()
            || c.decoder_block_out_channels.len() != c.num_decoder_blocks.len()
        {
            return j.bad("each *_block_out_channels needs one entry per num_*_blocks".into());
        }
        Ok(c)
    }
}
