// Round markers (snap points, pins): instanced quads in pixels, a filled disc with a rim, edges smoothed.

struct PointIn {
    @location(0) centre: vec3<f32>,
    @location(1) radius_px: f32,
    @location(2) fill: vec4<f32>,
    @location(3) rim: vec4<f32>,
};

struct PointOut {
    @builtin(position) clip: vec4<f32>,
    // Pixels from the centre. All four corners share the centre's w, so the default (perspective) interpolation
    // is linear on screen here; no `@interpolate(linear)`, which WebGL2 lacks.
    @location(0) local_px: vec2<f32>,
    @location(1) @interpolate(flat) radius_px: f32,
    @location(2) fill: vec4<f32>,
    @location(3) rim: vec4<f32>,
};

@vertex
fn vs_point(@builtin(vertex_index) index: u32, p: PointIn) -> PointOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0),
        vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let radius = p.radius_px * frame.px_scale;
    // One pixel more, for the smoothed edge.
    let reach = corners[index] * (radius + 1.0);
    let clip = frame.view_proj * vec4<f32>(p.centre, 1.0);
    var out: PointOut;
    out.clip = vec4<f32>(clip.xy + reach / (frame.viewport * 0.5) * clip.w, 0.0, clip.w);
    out.local_px = reach;
    out.radius_px = radius;
    out.fill = p.fill;
    out.rim = p.rim;
    return out;
}

@fragment
fn fs_point(in: PointOut) -> @location(0) vec4<f32> {
    let r = length(in.local_px);
    let coverage = clamp(in.radius_px - r + 0.5, 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    let rim = clamp(r - (in.radius_px - frame.rim_px * frame.px_scale) + 0.5, 0.0, 1.0);
    let color = mix(in.fill, in.rim, rim);
    return encode(vec4<f32>(color.rgb, color.a * coverage));
}
