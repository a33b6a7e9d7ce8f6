//! Host geometry: intrinsics files, depth from disparity, point clouds and PLY.
use geostereo::geometry::{depth_from_disparity, point_cloud, Intrinsics, PointCloud};
use geostereo::Error;

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("geostereo-geometry-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

const CALIB: &str = "cam0=[994.978 0 311.193; 0 994.978 254.877; 0 0 1]\ncam1=[994.978 0 342.279; 0 994.978 254.877; 0 0 1]\n\
doffs=31.086\nbaseline=193.001\nwidth=741\nheight=500\nndisp=70\n";

#[test]
fn intrinsics_from_middlebury_calib_and_k_txt() {
    let p = tmp("calib.txt");
    std::fs::write(&p, CALIB).unwrap();
    let k = Intrinsics::load(&p).unwrap();
    assert_eq!((k.fx, k.fy, k.cx, k.cy, k.doffs), (994.978, 994.978, 311.193, 254.877, 31.086));
    assert!((k.baseline - 0.193001).abs() < 1e-12, "baseline is read in mm and kept in metres");
    let p = tmp("K.txt");
    std::fs::write(&p, "754.668 0.0 489.379 0.0 754.668 265.162 0.0 0.0 1.0\n0.063\n").unwrap();
    let k = Intrinsics::load(&p).unwrap();
    assert_eq!((k.fx, k.cx, k.cy, k.baseline, k.doffs), (754.668, 489.379, 265.162, 0.063, 0.0));
    let half = k.scaled(0.5);
    assert_eq!((half.fx, half.cx, half.baseline), (377.334, 244.6895, 0.063));
}

#[test]
fn malformed_intrinsics_name_the_file() {
    for (name, text) in [
        ("short_k.txt", "1 0 2 0 1 3\n0.1\n"),
        ("no_baseline.txt", "1 0 2 0 1 3 0 0 1\n"),
        ("word.txt", "1 0 x 0 1 3 0 0 1\n0.1\n"),
        ("negative.txt", "1 0 2 0 1 3 0 0 1\n-0.1\n"),
        ("calib_no_doffs.txt", "cam0=[1 0 2; 0 1 3; 0 0 1]\nbaseline=100\n"),
    ] {
        let p = tmp(name);
        std::fs::write(&p, text).unwrap();
        match Intrinsics::load(&p) {
            Err(e @ Error::Format { .. }) => assert!(e.to_string().contains(name), "{e}"),
            other => panic!("{name}: expected a format error, got {other:?}"),
        }
    }
    assert!(matches!(Intrinsics::load(tmp("missing.txt")), Err(Error::Io { .. })));
}

#[test]
fn depth_and_point_cloud_follow_the_pinhole_model() {
    let k = Intrinsics { fx: 500.0, fy: 400.0, cx: 2.0, cy: 1.0, baseline: 0.1, doffs: 10.0 };
    let (w, h) = (4, 3);
    let disp = [40.0, 15.0, f32::INFINITY, -10.0, 90.0, 5.0, 40.0, f32::NAN, 0.0, 20.0, 30.0, 40.0];
    let depth = depth_from_disparity(&disp, &k);
    assert_eq!(depth[0], 1.0); // 500 * 0.1 / (40 + 10)
    assert!(depth[2].is_infinite() && depth[3].is_infinite() && depth[7].is_infinite(), "invalid disparities give +inf");
    assert_eq!(depth[8], 5.0); // d = 0 is still in front of the camera with doffs
    let rgb: Vec<[u8; 3]> = (0..w * h).map(|q| [q as u8, 2 * q as u8, 255]).collect();
    let pc = point_cloud(&depth, &rgb, w, &k, 3.0);
    // dropped: the three invalid pixels and those past z_far (d = 15 -> 2 m kept; d = 5 -> 3.33 m; d = 0 -> 5 m)
    let kept: Vec<usize> = (0..w * h).filter(|&q| depth[q].is_finite() && depth[q] <= 3.0).collect();
    assert_eq!(pc.xyz.len(), kept.len());
    for (p, &q) in pc.xyz.iter().zip(&kept) {
        let (u, v) = ((q % w) as f64, (q / w) as f64);
        assert!(((p[0] as f64) * k.fx / p[2] as f64 + k.cx - u).abs() < 1e-5, "reprojects to its column");
        assert!(((p[1] as f64) * k.fy / p[2] as f64 + k.cy - v).abs() < 1e-5, "reprojects to its row");
    }
    assert_eq!(pc.rgb[0], rgb[kept[0]]);
    for ascii in [false, true] {
        let path = tmp(if ascii { "pc_ascii.ply" } else { "pc.ply" });
        pc.write_ply(&path, ascii).unwrap();
        let back = PointCloud::read_ply(&path).unwrap();
        assert_eq!(back, pc, "PLY round trip (ascii = {ascii})");
    }
}
