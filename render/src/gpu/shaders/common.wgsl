// Shared by every Kamiori pipeline: the frame's uniforms, the layer lift and the output encoding.

struct Frame {
    view_proj: mat4x4<f32>,
    // The eye (w = 1, perspective) or the direction toward the camera (w = 0, orthographic), world space.
    eye: vec4<f32>,
    // Unit vector toward the light, world space.
    light_dir: vec4<f32>,
    // Linear RGB.
    front: vec4<f32>,
    back: vec4<f32>,
    // Linear RGB and strength.
    highlight: vec4<f32>,
    viewport: vec2<f32>,
    // World distance between adjacent layers of one plane.
    layer_gap: f32,
    // 1 when the target stores raw values and the shader must encode sRGB itself.
    encode_srgb: f32,
    // Physical pixels per logical pixel of the style's widths.
    px_scale: f32,
    ambient: f32,
    diffuse: f32,
    rim_px: f32,
};

@group(0) @binding(0) var<uniform> frame: Frame;

fn toward_camera(p: vec3<f32>) -> vec3<f32> {
    return normalize(frame.eye.xyz - p * frame.eye.w);
}

// The clip position of `p`, with the depth of a point `lift` world units nearer the camera: the picture does not
// move, only what hides what.
fn lifted_clip(p: vec3<f32>, lift: f32) -> vec4<f32> {
    let clip = frame.view_proj * vec4<f32>(p, 1.0);
    let nudged = frame.view_proj * vec4<f32>(p + toward_camera(p) * lift, 1.0);
    return vec4<f32>(clip.xy, nudged.z / nudged.w * clip.w, clip.w);
}

// +1 when the camera sees the side of a plane that `up` points to (the side facing +z), -1 otherwise.
fn seen_from_above(up: vec3<f32>, p: vec3<f32>) -> f32 {
    return select(-1.0, 1.0, dot(up, toward_camera(p)) >= 0.0);
}

fn encode(color: vec4<f32>) -> vec4<f32> {
    if frame.encode_srgb < 0.5 {
        return color;
    }
    let c = clamp(color.rgb, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return vec4<f32>(select(high, low, c <= vec3<f32>(0.0031308)), color.a);
}
