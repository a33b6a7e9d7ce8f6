// Prelude shared by every kernel family (prepended at build time).
// Binding 0 of each module is its uniform parameter block; storage buffers are bound at 1..=n.
// Grids are folded into x and y (no dimension over 65535): see `grid` in src/graph/kernel.rs.

fn lin_id(gid: vec3<u32>, nwg: vec3<u32>, wg: u32) -> u32 {
    return gid.x + gid.y * nwg.x * wg;
}

// Element i of an 8-entry index array packed as two vec4 (uniform arrays need a 16-byte stride).
fn at8(a: array<vec4<u32>, 2>, i: u32) -> u32 {
    return a[i / 4u][i % 4u];
}

// x^e with PyTorch's results for negative bases and integer exponents, and for zero.
fn powf_(x: f32, e: f32) -> f32 {
    if (e == 0.0) {
        return 1.0;
    }
    if (x == 0.0) {
        return select(bitcast<f32>(0x7f800000u), 0.0, e > 0.0);
    }
    if (x < 0.0) {
        if (e == round(e)) {
            let r = pow(-x, e);
            let odd = abs(e - 2.0 * floor(e / 2.0)) == 1.0;
            return select(r, -r, odd);
        }
        return bitcast<f32>(0x7fc00000u);
    }
    return pow(x, e);
}
