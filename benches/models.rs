//! Whole-branch cases: the stereo branches' inference forward at 640x480 (tiny and small sizes)
//! and one tiny training step (forward, backward, clipping, AdamW), random weights and images.
use super::{rand, Case};
use geostereo::models::stereo::{StereoBranch, StereoConfig};
use geostereo::nn::Params;
use geostereo::optim::AdamW;
use geostereo::{Device, Tensor};
use std::cell::RefCell;
use std::rc::Rc;

/// The stereo branch of the bundled training recipe (stereo-v3's config), at its crop size.
const RECIPE: &str = "assets/training/stereo-v3-ft/train.json";
const RECIPE_HW: (usize, usize) = (128, 256);

fn recipe_config() -> StereoConfig {
    let text = std::fs::read_to_string(RECIPE).expect("the recipe's train.json (run from the repository root)");
    let v: serde_json::Value = serde_json::from_str(&text).expect("the recipe is JSON");
    serde_json::from_value(v["model"].clone()).expect("the recipe's model is a stereo config")
}

fn branch(dev: &Device, name: &'static str, b: &str, size: &str, hw: (usize, usize), train: bool) -> Case {
    let cfg = if size == "recipe" { recipe_config() } else { StereoConfig::named(b, size).expect("a named config") };
    let net = Rc::new(StereoBranch::new(&cfg));
    let params = Rc::new(RefCell::new(Params::init(dev, net.specs(), 1).expect("initializing the parameters")));
    let opt = Rc::new(RefCell::new(AdamW::new(1e-4)));
    let (h, w) = hw;
    let img = |seed| rand(dev, &[1, 3, h, w], seed, false).add_scalar(0.5).expect("an image");
    let inputs = vec![img(1), img(2), Tensor::full(dev, &[1, 1, h, w], 8.0).expect("a target")];
    let np = params.borrow().num_elements();
    Case {
        name,
        shape: format!("{size} {h}x{w} ({:.2} M params){}", np as f64 / 1e6, if train { " fwd+bwd+adamw" } else { "" }),
        flops: 0.0,
        bytes: 0.0,
        inputs,
        run: Box::new(move |x| {
            let dev = x[0].device().clone();
            if !train {
                let p = params.borrow().frozen();
                let out = dev.no_grad(|| net.forward(&p, &x[0], &x[1]))?;
                return Ok(vec![out.d_final]);
            }
            let mut p = params.borrow_mut();
            let total = geostereo::train::step(&net, &mut p, &mut opt.borrow_mut(), [&x[0], &x[1], &x[2]], 1.0, 0.9, 1.0)?;
            let mut outs: Vec<Tensor> = p.iter().map(|(_, t)| t.clone()).collect();
            outs.push(total);
            Ok(outs)
        }),
    }
}

/// The bundled model, or the model at `weights` (stereo and normal branch, as `geostereo predict`
/// runs it) at `hw`, padded as predict pads: the Motorcycle example's size unless `--quick`.
fn bundled(dev: &Device, hw: (usize, usize), weights: Option<&std::path::Path>) -> Case {
    use geostereo::pipeline::{self, Model, Options, Plan, Sampling};
    let path = weights.unwrap_or(std::path::Path::new(pipeline::BUNDLED));
    let m = Rc::new(Model::load(dev, path, true).expect("the model loads"));
    // Planned and padded as `pipeline::infer` does (the downscales of the unpadded size).
    let plan = Plan::new(&m, &Options::default(), hw.0, hw.1).expect("a plan");
    let mult = pipeline::size_multiple(&m, &plan);
    let (h, w) = (hw.0.next_multiple_of(mult), hw.1.next_multiple_of(mult));
    let img = |seed| rand(dev, &[1, 3, h, w], seed, false).add_scalar(0.5).expect("an image");
    let np = m.num_parameters();
    let steps = match plan.sampling {
        _ if !plan.normals => "stereo only".to_string(),
        Sampling::OneStep => "one-step normal branch".to_string(),
        Sampling::Ddim { steps, .. } => format!("{steps} DDIM steps"),
    };
    Case {
        name: "geostereo_bundled",
        shape: format!("{h}x{w} ({:.2} M params, {steps})", np as f64 / 1e6),
        flops: 0.0,
        bytes: 0.0,
        inputs: vec![img(1), img(2)],
        run: Box::new(move |x| pipeline::forward_at(x[0].device(), &m, &x[0], &x[1], &plan)),
    }
}

/// A case built only when it runs, so that its weights are not resident while others are measured.
pub type LazyCase<'a> = (&'static str, Box<dyn Fn() -> Case + 'a>);

pub fn cases<'a>(dev: &'a Device, quick: bool, weights: Option<&'a std::path::Path>) -> Vec<LazyCase<'a>> {
    let hw = if quick { (64, 128) } else { (480, 640) };
    let all: [(&'static str, &'static str, &'static str, bool); 7] = [
        ("stereo_light", "light", "tiny", false),
        ("stereo_light", "light", "small", false),
        ("stereo_foundation", "foundation", "tiny", false),
        ("stereo_foundation", "foundation", "small", false),
        ("stereo_light_train", "light", "tiny", true),
        ("stereo_foundation_train", "foundation", "tiny", true),
        // The training step of the recipe (issue 13's steps-per-hour case), at its crop size.
        ("stereo_recipe_train", "light", "recipe", true),
    ];
    let mut v: Vec<LazyCase<'_>> = all
        .into_iter()
        .map(|(name, b, size, train)| {
            let at = if size == "recipe" && !quick { RECIPE_HW } else { hw };
            (name, Box::new(move || branch(dev, name, b, size, at, train)) as Box<dyn Fn() -> Case>)
        })
        .collect();
    let example = if quick { hw } else { (500, 741) };
    v.push(("geostereo_bundled", Box::new(move || bundled(dev, example, weights))));
    v
}
