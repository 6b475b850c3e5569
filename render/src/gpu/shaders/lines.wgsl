// Lines with a screen-space width: each segment is an instanced quad, widened and capped in pixels.

struct LineIn {
    @location(0) p0: vec3<f32>,
    @location(1) width_px: f32,
    @location(2) p1: vec3<f32>,
    @location(3) dash_px: f32,
    @location(4) color: vec4<f32>,
    @location(5) up: vec3<f32>,
    @location(6) layer_min: f32,
    @location(7) layer_max: f32,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Pixels along the line, times the corner's clip w, and that w: their perspective-correct interpolations
    // divide to the screen-linear distance (WebGL2 has no `@interpolate(linear)`).
    @location(1) along_px_w: f32,
    @location(2) @interpolate(flat) dash_px: f32,
    @location(3) w: f32,
};

// A model edge lies this many layers above the nearer face beside it, so that face does not hide it.
const LINE_LIFT: f32 = 0.5;
// The drawn fraction of a dash period.
const DASH_ON: f32 = 0.6;

fn widened(line: LineIn, index: u32, lift: f32) -> LineOut {
    // Two triangles; per corner: which end (0 = p0, 1 = p1) and which side of the line.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, -1.0), vec2<f32>(0.0, 1.0), vec2<f32>(1.0, -1.0),
        vec2<f32>(1.0, -1.0), vec2<f32>(0.0, 1.0), vec2<f32>(1.0, 1.0),
    );
    let corner = corners[index];
    let c0 = lifted_clip(line.p0, lift);
    let c1 = lifted_clip(line.p1, lift);
    let half_viewport = frame.viewport * 0.5;
    let delta = (c1.xy / c1.w - c0.xy / c0.w) * half_viewport;
    let len = length(delta);
    let dir = select(vec2<f32>(1.0, 0.0), delta / len, len > 1e-6);
    let half_width = line.width_px * frame.px_scale * 0.5;
    let ahead = corner.x * 2.0 - 1.0;
    let offset_px = vec2<f32>(-dir.y, dir.x) * corner.y * half_width + dir * ahead * half_width;
    let clip = select(c0, c1, corner.x > 0.5);
    var out: LineOut;
    out.clip = vec4<f32>(clip.xy + offset_px / half_viewport * clip.w, clip.zw);
    out.color = line.color;
    out.along_px_w = (corner.x * len + ahead * half_width) * clip.w;
    out.w = clip.w;
    out.dash_px = line.dash_px * frame.px_scale;
    return out;
}

// Outline and creases: depth-tested, just above the nearer of the faces beside them.
@vertex
fn vs_model_line(@builtin(vertex_index) index: u32, line: LineIn) -> LineOut {
    let above = seen_from_above(line.up, (line.p0 + line.p1) * 0.5);
    let nearer = select(-line.layer_min, line.layer_max, above > 0.0);
    return widened(line, index, (nearer + LINE_LIFT) * frame.layer_gap);
}

// Overlays: over everything, and never clipped by depth.
@vertex
fn vs_overlay_line(@builtin(vertex_index) index: u32, line: LineIn) -> LineOut {
    var out = widened(line, index, 0.0);
    out.clip.z = 0.0;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    let along_px = in.along_px_w / in.w;
    if in.dash_px > 0.0 && fract(along_px / in.dash_px) > DASH_ON {
        discard;
    }
    return encode(in.color);
}
