// The paper: two-sided, lit, each face's depth lifted by its layer.

struct PaperIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) layer: f32,
    @location(3) up_sign: f32,
};

struct PaperOut {
    // Invariant: the highlight pass draws the same triangles and must land on exactly the same depth.
    @invariant @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
};

@vertex
fn vs_paper(v: PaperIn) -> PaperOut {
    let up = v.normal * v.up_sign;
    let lift = seen_from_above(up, v.position) * v.layer * frame.layer_gap;
    var out: PaperOut;
    out.clip = lifted_clip(v.position, lift);
    out.normal = v.normal;
    return out;
}

@fragment
fn fs_paper(in: PaperOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // The side we see: its colour, and its normal turned toward us.
    let n = normalize(in.normal) * select(-1.0, 1.0, front);
    let base = select(frame.back.rgb, frame.front.rgb, front);
    let light = frame.ambient + frame.diffuse * max(dot(n, frame.light_dir.xyz), 0.0);
    return encode(vec4<f32>(base * light, 1.0));
}

@fragment
fn fs_highlight(in: PaperOut) -> @location(0) vec4<f32> {
    return encode(frame.highlight);
}
