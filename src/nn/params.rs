//! Named parameters, as a PyTorch state_dict: a model declares `ParamSpec`s (dotted name, shape,
//! initializer) when it is built, and reads its tensors from a `Params` store by name at forward
//! time. The optimizer replaces the store's tensors; loading checks a file against the specs.
use crate::error::{Error, Result};
use crate::io::safetensors::{self, HostTensor};
use crate::tensor::{numel, Tensor};
use crate::Device;
use std::collections::BTreeMap;
use std::path::Path;

/// How a parameter starts before training.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Init {
    /// U(-bound, bound): PyTorch's default for conv and linear weights and biases, bound = 1 / sqrt(fan_in).
    Uniform(f32),
    /// Every element the same (norm weights 1, norm biases 0).
    Const(f32),
    /// N(0, std) (embeddings).
    Normal(f32),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParamSpec {
    pub name: String,
    pub shape: Vec<usize>,
    pub init: Init,
}

/// The parameter declarations of a model, in declaration order.
#[derive(Debug, Clone, Default)]
pub struct Specs(pub Vec<ParamSpec>);

impl Specs {
    pub fn add(&mut self, name: String, shape: Vec<usize>, init: Init) -> String {
        debug_assert!(!self.0.iter().any(|s| s.name == name), "parameter {name} declared twice");
        self.0.push(ParamSpec { name: name.clone(), shape, init });
        name
    }
    pub fn num_elements(&self) -> usize {
        self.0.iter().map(|s| numel(&s.shape)).sum()
    }
}

/// A deterministic stream per parameter (splitmix64 seeded from the model seed and the name), so
/// adding a parameter does not change how the others start.
struct Rng(u64);

impl Rng {
    fn new(seed: u64, name: &str) -> Rng {
        let h = name.bytes().fold(0xcbf29ce484222325u64, |h, b| (h ^ b as u64).wrapping_mul(0x100000001b3));
        Rng(seed ^ h)
    }
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e3779b97f4a7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d049bb133111eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

pub(crate) fn init_values(spec: &ParamSpec, seed: u64) -> Vec<f32> {
    let n = numel(&spec.shape);
    let mut rng = Rng::new(seed, &spec.name);
    match spec.init {
        Init::Const(v) => vec![v; n],
        Init::Uniform(b) => (0..n).map(|_| ((rng.uniform() * 2.0 - 1.0) * b as f64) as f32).collect(),
        Init::Normal(std) => (0..n)
            .map(|_| {
                let (u1, u2) = (rng.uniform().max(1e-300), rng.uniform());
                ((-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos() * std as f64) as f32
            })
            .collect(),
    }
}

/// Named device tensors (sorted by name, as safetensors stores them).
#[derive(Clone, Default)]
pub struct Params {
    map: BTreeMap<String, Tensor>,
}

impl Params {
    /// Every declared parameter, initialized from `seed`, as a leaf that requires grad.
    pub fn init(dev: &Device, specs: &Specs, seed: u64) -> Result<Params> {
        let mut map = BTreeMap::new();
        for s in &specs.0 {
            let t = Tensor::from_slice(dev, &init_values(s, seed), &s.shape)?.requires_grad_(true);
            map.insert(s.name.clone(), t);
        }
        Ok(Params { map })
    }

    /// Reads a safetensors file and checks it against the specs: every missing, unexpected or
    /// mis-shaped tensor is listed by name in one `Error::Format`, so a user sees all that is wrong.
    pub fn load(dev: &Device, path: impl AsRef<Path>, specs: &Specs) -> Result<Params> {
        let path = path.as_ref();
        let (host, _) = safetensors::read(path)?;
        Self::from_host(dev, &path.display().to_string(), host, specs)
    }

    /// `load` for tensors already on the host (`what` names their source in errors).
    pub fn from_host(dev: &Device, what: &str, mut host: BTreeMap<String, HostTensor>, specs: &Specs) -> Result<Params> {
        let (mut missing, mut misshaped) = (Vec::new(), Vec::new());
        let mut map = BTreeMap::new();
        for s in &specs.0 {
            match host.remove(&s.name) {
                None => missing.push(format!("{} {:?}", s.name, s.shape)),
                Some(h) if h.shape != s.shape => misshaped.push(format!("{} is {:?}, expected {:?}", s.name, h.shape, s.shape)),
                Some(h) => {
                    if let Some(i) = h.data.iter().position(|v| !v.is_finite()) {
                        return Err(Error::NonFinite { what: format!("{what}: tensor '{}' (element {i})", s.name) });
                    }
                    map.insert(s.name.clone(), Tensor::from_slice(dev, &h.data, &h.shape)?.requires_grad_(true));
                }
            }
        }
        let unexpected: Vec<String> = host.keys().cloned().collect();
        if missing.is_empty() && misshaped.is_empty() && unexpected.is_empty() {
            return Ok(Params { map });
        }
        let mut msg = String::from("the weights do not match the model");
        for (label, list) in [("missing", &missing), ("unexpected", &unexpected), ("mis-shaped", &misshaped)] {
            if !list.is_empty() {
                msg.push_str(&format!("; {} {label}: {}", list.len(), list.join(", ")));
            }
        }
        Err(Error::Format { path: what.to_string(), msg })
    }

    /// Writes every tensor (f32) and `metadata` atomically.
    pub fn save(&self, path: impl AsRef<Path>, metadata: BTreeMap<String, String>) -> Result<()> {
        let dev = match self.map.values().next() {
            Some(t) => t.device().clone(),
            None => return safetensors::write(path, &BTreeMap::new(), Some(metadata)),
        };
        let names: Vec<&String> = self.map.keys().collect();
        let tensors: Vec<&Tensor> = self.map.values().collect();
        let data = dev.read(&tensors)?;
        let host = names
            .into_iter()
            .zip(tensors.iter().zip(data))
            .map(|(n, (t, d))| (n.clone(), HostTensor { shape: t.shape().to_vec(), data: d }))
            .collect();
        safetensors::write(path, &host, Some(metadata))
    }

    /// The tensor called `name`; an error naming it when the model asks for one it did not declare.
    pub fn get(&self, name: &str) -> Result<&Tensor> {
        self.map.get(name).ok_or_else(|| Error::Argument { op: "params".into(), msg: format!("no parameter named '{name}'") })
    }

    pub fn set(&mut self, name: &str, t: Tensor) {
        self.map.insert(name.to_string(), t);
    }

    pub fn iter(&self) -> impl Iterator<Item = (&String, &Tensor)> {
        self.map.iter()
    }

    pub fn len(&self) -> usize {
        self.map.len()
    }

    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    pub fn num_elements(&self) -> usize {
        self.map.values().map(|t| t.numel()).sum()
    }

    /// A copy whose tensors neither require grad nor keep backward state (inference).
    pub fn frozen(&self) -> Params {
        Params { map: self.map.iter().map(|(k, t)| (k.clone(), t.detach())).collect() }
    }
}
