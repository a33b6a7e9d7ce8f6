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
