//! File formats (PFM, NPY, PNG in and out, Middlebury and KITTI folders) and the evaluation
//! metrics, on hand-made files and hand-computed values; malformed files are errors naming them.
use geostereo::data::middlebury;
use geostereo::eval::metrics;
use geostereo::io::pfm::{self, FloatImage};
use geostereo::io::{image as img, npy};
use geostereo::Error;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("geostereo-io-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn pfm_round_trips_and_reads_both_byte_orders() {
    let d = tmp("pfm");
    for channels in [1, 3] {
        let (w, h) = (5, 3);
        let mut data: Vec<f32> = (0..channels * w * h).map(|i| i as f32 * 0.5 - 3.0).collect();
        data[4] = f32::INFINITY;
        let im = FloatImage { channels, height: h, width: w, data };
        let p = d.join(format!("x{channels}.pfm"));
        pfm::write(&p, &im).unwrap();
        assert_eq!(pfm::read(&p).unwrap(), im);
    }
    // Big-endian (positive scale), rows bottom to top: a 2x2 with the top row 1, 2.
    let mut b = b"Pf\n2 2\n1.0\n".to_vec();
    for v in [3.0f32, 4.0, 1.0, 2.0] {
        b.extend_from_slice(&v.to_be_bytes());
    }
    assert_eq!(pfm::parse("be.pfm", &b).unwrap().data, [1.0, 2.0, 3.0, 4.0]);
    for (bytes, word) in
        [(&b"P6\n2 2\n255\n"[..], "magic"), (&b"Pf\n2 x\n-1.0\n"[..], "height"), (&b"Pf\n4 4\n-1.0\n\0\0\0\0"[..], "short")]
    {
        match pfm::parse("bad.pfm", bytes) {
            Err(Error::Format { path, msg }) => assert!(path == "bad.pfm" && msg.contains(word), "{msg}"),
            other => panic!("{word}: {:?}", other.map(|_| ())),
        }
    }
    assert!(matches!(pfm::read(d.join("absent.pfm")), Err(Error::Io { .. })));
    std::fs::remove_dir_all(&d).unwrap();
}

fn npy_bytes(descr: &str, shape: &str, payload: &[u8]) -> Vec<u8> {
    let mut header = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}");
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut b = b"\x93NUMPY\x01\x00".to_vec();
    b.extend_from_slice(&(header.len() as u16).to_le_bytes());
    b.extend_from_slice(header.as_bytes());
    b.extend_from_slice(payload);
    b
}

#[test]
fn npy_reads_float32_and_float64_and_refuses_the_rest() {
    let f4: Vec<u8> = [1.5f32, -2.0, 3.25, 0.0, 7.0, 8.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    assert_eq!(npy::parse("a.npy", &npy_bytes("<f4", "(2, 3)", &f4)).unwrap(), (vec![2, 3], vec![1.5, -2.0, 3.25, 0.0, 7.0, 8.0]));
    let f8: Vec<u8> = [0.5f64, 9.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    assert_eq!(npy::parse("b.npy", &npy_bytes("<f8", "(2,)", &f8)).unwrap(), (vec![2], vec![0.5, 9.0]));
    for (bytes, word) in [
        (npy_bytes("<i8", "(1,)", &[0; 8]), "dtype"),
        (npy_bytes("<f4", "(4,)", &[0; 8]), "short"),
        (b"PK\x03\x04 not npy".to_vec(), "magic"),
    ] {
        match npy::parse("c.npy", &bytes) {
            Err(Error::Format { msg, .. }) => assert!(msg.contains(word), "{msg}"),
            other => panic!("{word}: {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn pngs_in_and_out() {
    let d = tmp("png");
    // RGB round trip (8-bit quantization).
    let (w, h) = (4, 3);
    let rgb = FloatImage { channels: 3, height: h, width: w, data: (0..3 * w * h).map(|i| i as f32 / 35.0).collect() };
    img::write_rgb(d.join("rgb.png"), &rgb).unwrap();
    let back = img::read_rgb(d.join("rgb.png")).unwrap();
    assert!(back.data.iter().zip(&rgb.data).all(|(a, b)| (a - b).abs() <= 0.5 / 255.0 + 1e-6));
    // Normals: round(255 (n + 1) / 2).
    let n = FloatImage { channels: 3, height: 1, width: 1, data: vec![-1.0, 0.0, 1.0] };
    img::write_normals_png(d.join("n.png"), &n).unwrap();
    let px = image::open(d.join("n.png")).unwrap().to_rgb8();
    assert_eq!(px.get_pixel(0, 0).0, [0, 128, 255]);
    // Disparity visualization: right size, invalid pixels black.
    let disp = FloatImage { channels: 1, height: 2, width: 3, data: vec![0.0, 10.0, 20.0, f32::INFINITY, 5.0, 1.0] };
    img::write_disparity_png(d.join("d.png"), &disp, None).unwrap();
    let v = image::open(d.join("d.png")).unwrap().to_rgb8();
    assert_eq!((v.width(), v.height()), (3, 2));
    assert_eq!(v.get_pixel(0, 1).0, [0, 0, 0]);
    // KITTI disparity: 16-bit, value / 256, 0 = invalid; an 8-bit PNG is refused.
    let k = image::ImageBuffer::<image::Luma<u16>, _>::from_raw(2, 1, vec![0u16, 2560]).unwrap();
    k.save(d.join("k.png")).unwrap();
    assert_eq!(img::read_kitti_disparity(d.join("k.png")).unwrap().data, [f32::INFINITY, 10.0]);
    assert!(matches!(img::read_kitti_disparity(d.join("n.png")), Err(Error::Format { .. })));
    std::fs::write(d.join("junk.png"), b"not a png").unwrap();
    match img::read_rgb(d.join("junk.png")) {
        Err(Error::Format { path, .. }) => assert!(path.ends_with("junk.png")),
        other => panic!("{:?}", other.map(|_| ())),
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn middlebury_and_kitti_folders_are_read_and_checked() {
    let d = tmp("mb");
    let scene = d.join("Toy");
    std::fs::create_dir_all(&scene).unwrap();
    let rgb = FloatImage { channels: 3, height: 2, width: 3, data: vec![0.5; 18] };
    img::write_rgb(scene.join("im0.png"), &rgb).unwrap();
    img::write_rgb(scene.join("im1.png"), &rgb).unwrap();
    pfm::write(
        scene.join("disp0.pfm"),
        &FloatImage { channels: 1, height: 2, width: 3, data: vec![1.0, 2.0, f32::INFINITY, 3.0, 4.0, 5.0] },
    )
    .unwrap();
    std::fs::write(
        scene.join("calib.txt"),
        "cam0=[1000 0 1.5; 0 1000 1; 0 0 1]\ncam1=[1000 0 11.5; 0 1000 1; 0 0 1]\ndoffs=10\nbaseline=200\nwidth=3\nheight=2\n",
    )
    .unwrap();
    let s = middlebury::read_middlebury(&scene).unwrap();
    assert_eq!((s.name.as_str(), s.left.width, s.disparity.as_ref().unwrap().data[2]), ("Toy", 3, f32::INFINITY));
    assert!(s.intrinsics.is_some());
    // A ground truth of another size is an error naming the file.
    pfm::write(scene.join("disp0.pfm"), &FloatImage { channels: 1, height: 1, width: 3, data: vec![1.0; 3] }).unwrap();
    assert!(matches!(middlebury::read_middlebury(&scene), Err(Error::Format { path, .. }) if path.ends_with("disp0.pfm")));
    // Left and right of different sizes.
    img::write_rgb(scene.join("im1.png"), &FloatImage { channels: 3, height: 2, width: 4, data: vec![0.5; 24] }).unwrap();
    assert!(matches!(middlebury::read_middlebury(&scene), Err(Error::Shape { .. })));

    let k = d.join("kitti");
    for sub in ["image_2", "image_3"] {
        std::fs::create_dir_all(k.join(sub)).unwrap();
        img::write_rgb(k.join(sub).join("000000_10.png"), &rgb).unwrap();
    }
    std::fs::create_dir_all(k.join("disp_occ_0")).unwrap();
    image::ImageBuffer::<image::Luma<u16>, _>::from_raw(3, 2, vec![256u16, 0, 512, 768, 1024, 1280])
        .unwrap()
        .save(k.join("disp_occ_0/000000_10.png"))
        .unwrap();
    let ks = middlebury::read_kitti(&k).unwrap();
    assert_eq!(ks.len(), 1);
    assert_eq!(ks[0].disparity.as_ref().unwrap().data[..3], [1.0, f32::INFINITY, 2.0]);
    assert!(matches!(middlebury::read_kitti(d.join("nothing")), Err(Error::Io { .. })));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn metrics_match_hand_computed_values() {
    // Errors 0.5, 2.5, 4 (gt 10: D1 needs > 3 and > 0.5), 1 (masked out), gt inf (skipped).
    let gt = [10.0, 10.0, 10.0, 10.0, f32::INFINITY];
    let pred = [10.5, 12.5, 6.0, 11.0, 3.0];
    let mask = [1.0, 1.0, 1.0, 0.0, 1.0];
    let m = metrics::disparity(&pred, &gt, Some(&mask));
    assert_eq!(m.pixels, 3);
    assert!((m.epe - 7.0 / 3.0).abs() < 1e-9);
    assert!((m.d1 - 100.0 / 3.0).abs() < 1e-9 && (m.bad2 - 200.0 / 3.0).abs() < 1e-9);
    // Normals: 0, 90 and 45 degrees; a zero ground truth is skipped.
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let gt = [0.0, 0.0, 0.0, 0.0, /* y */ 0.0, 0.0, 0.0, 0.0, /* z */ -1.0, -1.0, -1.0, 0.0];
    let pred = [0.0, 1.0, s, 0.3, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, -s, 0.0];
    let n = metrics::normals(&pred, &gt, None);
    assert_eq!(n.pixels, 3);
    assert!((n.mean - 45.0).abs() < 1e-4 && (n.median - 45.0).abs() < 1e-4);
    assert!((n.within_11_25 - 100.0 / 3.0).abs() < 1e-9 && (n.within_30 - 100.0 / 3.0).abs() < 1e-9);
}

/// Images as they come: JPEG (the camera and phone format), 8- and 16-bit PNG, grayscale (as
/// three equal channels) and RGBA (alpha dropped) all read as (3, H, W) in [0, 1]; anything
/// else is an error naming the file.
#[test]
fn images_read_as_they_come() {
    let d = tmp("formats");
    let (w, h) = (16u32, 8u32);
    let rgb = ::image::RgbImage::from_fn(w, h, |x, y| ::image::Rgb([(x * 15) as u8, (y * 30) as u8, 128]));
    rgb.save(d.join("a.jpg")).unwrap();
    let jpg = img::read_rgb(d.join("a.jpg")).unwrap();
    assert_eq!((jpg.channels, jpg.height, jpg.width), (3, 8, 16));
    let n = (w * h) as usize;
    // JPEG is lossy: within a few levels of the original on this smooth image.
    let worst = (0..n).map(|i| (jpg.data[i] - (i as u32 % w * 15) as f32 / 255.0).abs()).fold(0.0f32, f32::max);
    assert!(worst < 12.0 / 255.0, "JPEG red channel off by {worst}");
    // Grayscale: three equal channels.
    ::image::GrayImage::from_fn(w, h, |x, _| ::image::Luma([(x * 16) as u8])).save(d.join("g.png")).unwrap();
    let g = img::read_rgb(d.join("g.png")).unwrap();
    assert!((0..n).all(|i| g.data[i] == g.data[n + i]
        && g.data[i] == g.data[2 * n + i]
        && (g.data[i] - (i as u32 % w * 16) as f32 / 255.0).abs() < 1e-6));
    // RGBA: alpha dropped, colour kept.
    ::image::RgbaImage::from_fn(w, h, |_, _| ::image::Rgba([10, 20, 30, 0])).save(d.join("a.png")).unwrap();
    let a = img::read_rgb(d.join("a.png")).unwrap();
    assert!([(0, 10.0), (n, 20.0), (2 * n, 30.0)].iter().all(|&(i, v)| (a.data[i] - v / 255.0).abs() < 1e-6));
    // 16-bit: full precision.
    ::image::ImageBuffer::<::image::Rgb<u16>, _>::from_fn(w, h, |_, _| ::image::Rgb([65535u16, 32768, 1])).save(d.join("s.png")).unwrap();
    let s = img::read_rgb(d.join("s.png")).unwrap();
    assert!((s.data[0] - 1.0).abs() < 1e-7);
    assert!((s.data[n] - 32768.0 / 65535.0).abs() < 1e-6 && (s.data[2 * n] - 1.0 / 65535.0).abs() < 1e-7);
    // Not an image this build reads: a clear error naming the file.
    std::fs::write(d.join("x.gif"), b"GIF89a\x01\x00\x01\x00\x00\x00\x00;").unwrap();
    match img::read_rgb(d.join("x.gif")) {
        Err(Error::Format { path, msg }) => assert!(path.ends_with("x.gif") && msg.contains("not a readable image"), "{msg}"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    std::fs::remove_dir_all(&d).unwrap();
}
