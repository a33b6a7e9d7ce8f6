"""The register tile shared by the subgroup GEMM generators (matmul_sg.py, conv2d_sg.py): RB
groups of 8 A rows per workgroup of 8 lanes, BNV vec4 of B columns per lane, one named variable
per accumulator (lavapipe keeps loop-indexed arrays in memory). Lane l holds A rows l + 8 q and
hands them to every lane by subgroupBroadcast; b{j}{c} are the 4 k-rows of the lane's B columns."""


def declare_accumulators(w, rb, bnv):
    for q in range(rb):
        for r in range(8):
            w("    " + " ".join(f"var acc{q}_{r}_{c} = vec4<f32>(0.0);" for c in range(bnv)))


def k_step(w, rb, bnv, load_a, indent="        "):
    """One step of 4 k: load_a(q) is the expression of this lane's A row group q (a vec4 along k)."""
    for q in range(rb):
        w(f"{indent}let av{q} = {load_a(q)};")
        for r in range(8):
            w(f"{indent}let r{r}_{q} = subgroupBroadcast(av{q}, {r}u);")
        for r in range(8):
            for c in range(bnv):
                a = f"acc{q}_{r}_{c}"
                w(f"{indent}{a} = mac({a}, r{r}_{q}, b0{c}, b1{c}, b2{c}, b3{c});")
