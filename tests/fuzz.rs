//! The file readers under a bounded fuzzer (proptest): random bytes, and valid files with random
//! mutations (flipped bytes, truncation, headers claiming huge sizes). Every input must give a
//! value or an error naming the file, never a panic, and no header may make a reader allocate what
//! it claims (a huge claimed size with little data is an error, fast). PROPTEST_CASES raises the
//! number of cases (CI runs the default below).
use geostereo::geometry::Intrinsics;
use geostereo::io::{image, npy, pfm, safetensors};
use proptest::prelude::*;
use std::path::Path;

const CASES: u32 = 256;

fn valid_pfm() -> Vec<u8> {
    let mut b = b"Pf\n3 2\n-1.0\n".to_vec();
    for v in [1.0f32, 2.0, 3.0, 4.0, 5.0, f32::INFINITY] {
        b.extend(v.to_le_bytes());
    }
    b
}

fn valid_npy() -> Vec<u8> {
    npy_with_shape("(2, 3)")
}

fn npy_with_shape(shape: &str) -> Vec<u8> {
    let mut h = format!("{{'descr': '<f4', 'fortran_order': False, 'shape': {shape}, }}");
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    let mut b = b"\x93NUMPY\x01\x00".to_vec();
    b.extend((h.len() as u16).to_le_bytes());
    b.extend(h.as_bytes());
    for v in 0..6 {
        b.extend((v as f32).to_le_bytes());
    }
    b
}

fn valid_safetensors() -> Vec<u8> {
    let header = r#"{"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},"__metadata__":{"k":"v"}}"#;
    let mut b = (header.len() as u64).to_le_bytes().to_vec();
    b.extend(header.as_bytes());
    for v in [1.0f32, 2.0, 3.0, 4.0] {
        b.extend(v.to_le_bytes());
    }
    b
}

fn valid_png() -> Vec<u8> {
    let img = ::image::RgbImage::from_fn(5, 4, |x, y| ::image::Rgb([x as u8 * 40, y as u8 * 60, 7]));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, ::image::ImageFormat::Png).unwrap();
    out.into_inner()
}

const CALIB: &str = "cam0=[994.978 0 311.193; 0 994.978 254.877; 0 0 1]\ncam1=[994.978 0 342.279; 0 994.978 254.877; 0 0 1]\ndoffs=31.086\nbaseline=193.001\nwidth=741\nheight=500\n";
const K_TXT: &str = "700.0 0 320.0 0 700.0 240.0 0 0 1\n0.12\n";

/// A valid file with up to 8 random byte edits, then cut at a random length.
fn mutated(base: Vec<u8>) -> impl Strategy<Value = Vec<u8>> {
    let n = base.len();
    (proptest::collection::vec((0..n, any::<u8>()), 0..8), 0..=n + 8).prop_map(move |(edits, cut)| {
        let mut b = base.clone();
        for (i, v) in edits {
            b[i] = v;
        }
        b.truncate(cut.min(b.len()));
        b
    })
}

fn bytes() -> impl Strategy<Value = Vec<u8>> {
    proptest::collection::vec(any::<u8>(), 0..256)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, ..ProptestConfig::default() })]

    #[test]
    fn pfm_never_panics(b in prop_oneof![bytes(), mutated(valid_pfm())]) {
        let _ = pfm::parse("x.pfm", &b);
    }

    #[test]
    fn npy_never_panics(b in prop_oneof![bytes(), mutated(valid_npy())]) {
        let _ = npy::parse("x.npy", &b);
    }

    #[test]
    fn safetensors_never_panics(b in prop_oneof![bytes(), mutated(valid_safetensors())]) {
        let _ = safetensors::parse("x.safetensors", &b);
    }

    #[test]
    fn png_never_panics(b in prop_oneof![bytes(), mutated(valid_png())]) {
        let _ = image::decode("x.png", &b);
    }

    #[test]
    fn calibration_never_panics(s in prop_oneof![".{0,200}", mutated(CALIB.as_bytes().to_vec()).prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
                                                 mutated(K_TXT.as_bytes().to_vec()).prop_map(|b| String::from_utf8_lossy(&b).into_owned())]) {
        let _ = Intrinsics::parse_middlebury(Path::new("calib.txt"), &s);
        let _ = Intrinsics::parse_k_txt(Path::new("K.txt"), &s);
    }
}

/// Headers that claim far more than the file holds are errors naming the file, not allocations.
#[test]
fn headers_claiming_huge_sizes_are_refused() {
    let e = pfm::parse("big.pfm", b"PF\n4000000000 4000000000\n-1.0\n\0\0\0\0").unwrap_err().to_string();
    assert!(e.contains("big.pfm") && (e.contains("too large") || e.contains("short")), "{e}");
    let e = pfm::parse("big.pfm", b"Pf\n100000 100000\n-1.0\n\0\0\0\0").unwrap_err().to_string();
    assert!(e.contains("short"), "{e}");
    let e = npy::parse("big.npy", &npy_with_shape("(99999999999, 99999999999)")).unwrap_err().to_string();
    assert!(e.contains("big.npy") && (e.contains("too large") || e.contains("short")), "{e}");
    let header = r#"{"a":{"dtype":"F32","shape":[100000,100000],"data_offsets":[0,40000000000]}}"#;
    let mut st = (header.len() as u64).to_le_bytes().to_vec();
    st.extend(header.as_bytes());
    assert!(safetensors::parse("big.safetensors", &st).is_err());
    let mut st = u64::MAX.to_le_bytes().to_vec();
    st.extend(b"{}");
    assert!(safetensors::parse("big.safetensors", &st).is_err());
    // A PNG whose header claims 100000 x 100000 pixels.
    let mut png = valid_png();
    png[16..20].copy_from_slice(&100000u32.to_be_bytes());
    png[20..24].copy_from_slice(&100000u32.to_be_bytes());
    let e = image::decode("big.png", &png).unwrap_err().to_string();
    assert!(e.contains("big.png"), "{e}");
    // The valid files read.
    assert_eq!(pfm::parse("x.pfm", &valid_pfm()).unwrap().data.len(), 6);
    assert_eq!(npy::parse("x.npy", &valid_npy()).unwrap().0, vec![2, 3]);
    assert_eq!(safetensors::parse("x.safetensors", &valid_safetensors()).unwrap().0["a"].shape, vec![2, 2]);
    assert_eq!(image::decode("x.png", &valid_png()).unwrap().width(), 5);
}
