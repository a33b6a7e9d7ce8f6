//! The synthetic scenes are consistent stereo pairs: warping the right view by the exact left
//! disparity reproduces the left view wherever the left pixel is visible.
mod common;
use common::device;
use geostereo::data::synthetic;
use geostereo::Tensor;

#[test]
fn synthetic_right_views_warp_onto_the_left_views() {
    let dev = device();
    for seed in 0..4 {
        let p = synthetic::plane_and_box(48, 96, 40.0, seed);
        let (h, w) = (p.height, p.width);
        let r = Tensor::from_slice(&dev, &p.right, &[1, 3, h, w]).unwrap();
        let d = Tensor::from_slice(&dev, &p.disparity, &[1, 1, h, w]).unwrap();
        let (warped, _) = r.warp_right_to_left(&d).unwrap();
        let v = warped.to_vec().unwrap();
        let (mut err, mut n) = (0f64, 0usize);
        for c in 0..3 {
            for i in 0..h * w {
                if p.visible[i] > 0.0 {
                    err += (v[c * h * w + i] - p.left[c * h * w + i]).abs() as f64;
                    n += 1;
                }
            }
        }
        let mean = err / n as f64;
        assert!(n > h * w, "seed {seed}: too few visible pixels");
        assert!(mean < 0.02, "seed {seed}: mean |warp(right) - left| over visible pixels is {mean}");
    }
}
