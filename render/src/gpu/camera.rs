//! The camera: named views that frame the unfolded sheet, orbit / pan / zoom, picking rays and projection.
//!
//! Screen pixels have their origin at the viewport's top left, x right, y down. The camera's own axes: it looks
//! along its -z with +y up on screen and +x to the right; `rotation` takes them to world space.

use glam::{DMat4, DQuat, DVec2, DVec3, DVec4, Mat4};

/// The framing leaves this fraction of the fitted extents free on each side.
pub const FRAME_MARGIN: f64 = 0.06;
/// Extra room around a folded model's box, a fraction of its half size, on top of the frame's margin.
const MODEL_BOX_MARGIN: f64 = 0.06;
/// Vertical field of view of the perspective views, in degrees.
pub const FIELD_OF_VIEW_DEG: f64 = 35.0;
/// Orbiting turns the view by this many radians per pixel of drag.
pub const ORBIT_RAD_PER_PX: f64 = 0.008;
/// Zoom stays within these magnifications of the named view's framing.
pub const ZOOM_RANGE: [f64; 2] = [0.05, 200.0];
/// The depth range reaches this far from the target on either side, in sheet diagonals: every point of a folded
/// sheet lies within one diagonal of any other, with room to spare for turns about the model's centre.
const DEPTH_REACH: f64 = 2.0;
/// The perspective near plane never comes closer than this fraction of the eye's distance to the target.
const NEAR_FRACTION: f64 = 0.01;
/// The iso view's tilt from the top view, and its turn about the vertical, in degrees.
const ISO_TILT_DEG: f64 = 50.0;
const ISO_TURN_DEG: f64 = 30.0;

/// How the view maps depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Parallel rays: the top view, where a screen point is a world (x, y).
    Orthographic,
    /// Rays from an eye; `fovy_rad` is the vertical field of view.
    Perspective { fovy_rad: f64 },
}

/// Where the model is seen from and how much of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The point looked at and orbited about, world space.
    pub target: DVec3,
    /// Camera-to-world rotation.
    pub rotation: DQuat,
    /// Half extents, in world units on the plane through `target` facing the camera, that fit the viewport at
    /// zoom 1 (with [`FRAME_MARGIN`] around them).
    pub fit_half: DVec2,
    /// How far the fitted points stand toward the camera from that plane at most (world units); a perspective
    /// view backs off to keep them in the picture too.
    pub fit_rise: f64,
    /// Magnification relative to the framing: 2 shows half as much.
    pub zoom: f64,
    pub projection: Projection,
    /// Depth is resolved within this distance of `target` along the view (world units).
    pub depth_radius: f64,
}

impl Camera {
    /// Looking straight down -z at the sheet, orthographic: x right, y up, sheet (0, 0) at the bottom left.
    pub fn top(sheet_min: DVec2, sheet_max: DVec2) -> Self {
        Self::framing(DQuat::IDENTITY, Projection::Orthographic, sheet_min, sheet_max)
    }

    /// Looking up +z from below, orthographic: the back of the paper, mirrored left-right as turning the sheet
    /// over about the vertical axis (y still up on screen, x to the left).
    pub fn bottom(sheet_min: DVec2, sheet_max: DVec2) -> Self {
        let turned = DQuat::from_rotation_y(std::f64::consts::PI);
        Self::framing(turned, Projection::Orthographic, sheet_min, sheet_max)
    }

    /// From the front right, above the table, in perspective.
    pub fn iso(sheet_min: DVec2, sheet_max: DVec2) -> Self {
        let rotation =
            DQuat::from_rotation_z(ISO_TURN_DEG.to_radians()) * DQuat::from_rotation_x(ISO_TILT_DEG.to_radians());
        Self::framing(rotation, perspective(), sheet_min, sheet_max)
    }

    /// The iso view of the model turned over about the vertical axis: from the back left, below the table, in
    /// perspective (what a diagram step seen from below shows, in 3D).
    pub fn iso_below(sheet_min: DVec2, sheet_max: DVec2) -> Self {
        let rotation = DQuat::from_rotation_y(std::f64::consts::PI)
            * DQuat::from_rotation_z(ISO_TURN_DEG.to_radians())
            * DQuat::from_rotation_x(ISO_TILT_DEG.to_radians());
        Self::framing(rotation, perspective(), sheet_min, sheet_max)
    }

    /// `top`, `bottom`, `iso` or `iso-below`; `None` for any other name.
    pub fn named(view: &str, sheet_min: DVec2, sheet_max: DVec2) -> Option<Self> {
        match view {
            "top" => Some(Self::top(sheet_min, sheet_max)),
            "bottom" => Some(Self::bottom(sheet_min, sheet_max)),
            "iso" => Some(Self::iso(sheet_min, sheet_max)),
            "iso-below" => Some(Self::iso_below(sheet_min, sheet_max)),
            _ => None,
        }
    }

    /// The named view (`top`, `bottom`, `iso`, `iso-below`) that fits a box of the folded model in world space, so a folded
    /// model fills the picture however small it has become; `None` for any other name.
    pub fn named_box(view: &str, min: DVec3, max: DVec3) -> Option<Self> {
        let mut camera = Self::named(view, min.truncate(), max.truncate())?;
        camera.fit_box(min, max);
        Some(camera)
    }

    /// Keeps the view's direction and projection and refits it to a world-space box (zoom 1).
    pub fn fit_box(&mut self, min: DVec3, max: DVec3) {
        let (min, max) = if min.cmple(max).all() && (max - min).is_finite() { (min, max) } else { return };
        // A folded model's points (a tail, a head) reach the box's sides: a little more room than the sheet gets.
        let half = (max - min) / 2.0 * (1.0 + MODEL_BOX_MARGIN);
        let corners: Vec<DVec3> = (0..8)
            .map(|k| {
                let s = |bit: u32| if k & (1 << bit) == 0 { -1.0 } else { 1.0 };
                DVec3::new(s(0) * half.x, s(1) * half.y, s(2) * half.z)
            })
            .collect();
        let (right, up, back) = (self.right(), self.up(), self.rotation * DVec3::Z);
        let fit_half = corners.iter().fold(DVec2::ZERO, |m, c| m.max(DVec2::new(c.dot(right).abs(), c.dot(up).abs())));
        self.target = (min + max) / 2.0;
        self.fit_half = fit_half.max(DVec2::splat(f64::MIN_POSITIVE));
        self.fit_rise = corners.iter().map(|c| c.dot(back)).fold(0.0, f64::max);
        self.zoom = 1.0;
        self.depth_radius = DEPTH_REACH * (max - min).length().max(f64::MIN_POSITIVE);
    }

    /// The names [`Camera::named`] knows.
    pub const VIEW_NAMES: [&'static str; 4] = ["top", "bottom", "iso", "iso-below"];

    /// A view along `rotation` that fits the sheet's box (in z = 0) at zoom 1.
    fn framing(rotation: DQuat, projection: Projection, sheet_min: DVec2, sheet_max: DVec2) -> Self {
        let centre = ((sheet_min + sheet_max) / 2.0).extend(0.0);
        let (right, up) = (rotation * DVec3::X, rotation * DVec3::Y);
        let half = (sheet_max - sheet_min) / 2.0;
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .map(|(sx, sy)| DVec3::new(sx * half.x, sy * half.y, 0.0));
        let fit_half = corners.iter().fold(DVec2::ZERO, |m, c| m.max(DVec2::new(c.dot(right).abs(), c.dot(up).abs())));
        let back = rotation * DVec3::Z;
        let fit_rise = corners.iter().map(|c| c.dot(back)).fold(0.0, f64::max);
        let diagonal = (sheet_max - sheet_min).length();
        Self {
            target: centre,
            rotation,
            fit_half: fit_half.max(DVec2::splat(f64::MIN_POSITIVE)),
            fit_rise,
            zoom: 1.0,
            projection,
            depth_radius: DEPTH_REACH * diagonal.max(f64::MIN_POSITIVE),
        }
    }

    /// The camera's forward direction (world, unit).
    pub fn forward(&self) -> DVec3 {
        self.rotation * DVec3::NEG_Z
    }
    /// Screen right (world, unit).
    pub fn right(&self) -> DVec3 {
        self.rotation * DVec3::X
    }
    /// Screen up (world, unit).
    pub fn up(&self) -> DVec3 {
        self.rotation * DVec3::Y
    }

    /// Half the height of the view on the target plane, world units, for a viewport of this width / height.
    pub fn half_height(&self, aspect: f64) -> f64 {
        let aspect = sane_aspect(aspect);
        let rise = match self.projection {
            Projection::Orthographic => 0.0,
            Projection::Perspective { fovy_rad } => self.fit_rise * (fovy_rad / 2.0).tan(),
        };
        (self.fit_half.y.max(self.fit_half.x / aspect) + rise) * (1.0 + FRAME_MARGIN) / self.zoom
    }

    /// Distance from the eye to the target (perspective), or from the orthographic camera's plane.
    pub fn distance(&self, aspect: f64) -> f64 {
        match self.projection {
            Projection::Orthographic => self.depth_radius,
            Projection::Perspective { fovy_rad } => self.half_height(aspect) / (fovy_rad / 2.0).tan(),
        }
    }

    /// Where the camera is (for the orthographic view, a point behind every part of the model).
    pub fn eye(&self, aspect: f64) -> DVec3 {
        self.target - self.forward() * self.distance(aspect)
    }

    /// World to view space.
    pub fn view(&self, aspect: f64) -> DMat4 {
        DMat4::from_rotation_translation(self.rotation, self.eye(aspect)).inverse()
    }

    /// View to clip space, depth 0 (near) to 1 (far) as wgpu wants.
    pub fn projection_matrix(&self, aspect: f64) -> DMat4 {
        let aspect = sane_aspect(aspect);
        let hh = self.half_height(aspect);
        let d = self.distance(aspect);
        match self.projection {
            Projection::Orthographic => {
                glam::dcamera::rh::proj::directx::orthographic(-hh * aspect, hh * aspect, -hh, hh, 0.0, 2.0 * d)
            }
            Projection::Perspective { fovy_rad } => {
                let near = (d - self.depth_radius).max(d * NEAR_FRACTION);
                glam::dcamera::rh::proj::directx::perspective(fovy_rad, aspect, near, d + self.depth_radius)
            }
        }
    }

    /// World to clip space, in f64.
    pub fn view_proj_f64(&self, aspect: f64) -> DMat4 {
        self.projection_matrix(aspect) * self.view(aspect)
    }

    /// World to clip space for the GPU, for a viewport of this width / height.
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        self.view_proj_f64(f64::from(aspect)).as_mat4()
    }

    /// What the shader needs to point from a surface toward the camera: the eye position with w = 1
    /// (perspective) or the direction toward the camera with w = 0 (orthographic).
    pub fn eye_for_shader(&self, aspect: f64) -> DVec4 {
        match self.projection {
            Projection::Orthographic => (-self.forward()).extend(0.0),
            Projection::Perspective { .. } => self.eye(aspect).extend(1.0),
        }
    }

    /// The picking ray through a screen point: origin and unit direction in world space. The origin lies in
    /// front of every part of the model.
    pub fn ray(&self, screen_px: [f32; 2], viewport_px: [u32; 2]) -> (DVec3, DVec3) {
        let aspect = aspect_of(viewport_px);
        let on_target = self.target_plane_point(screen_px, viewport_px);
        match self.projection {
            Projection::Orthographic => (on_target - self.forward() * self.depth_radius, self.forward()),
            Projection::Perspective { .. } => {
                let eye = self.eye(aspect);
                (eye, (on_target - eye).normalize_or(self.forward()))
            }
        }
    }

    /// The screen point (pixels from the top left) where a world point appears; `None` behind the eye.
    pub fn project(&self, world: DVec3, viewport_px: [u32; 2]) -> Option<[f32; 2]> {
        let clip = self.view_proj_f64(aspect_of(viewport_px)) * world.extend(1.0);
        if clip.w <= 0.0 || !clip.is_finite() {
            return None;
        }
        let ndc = clip.truncate().truncate() / clip.w;
        let [w, h] = viewport_px.map(|v| f64::from(v.max(1)));
        Some([((ndc.x + 1.0) / 2.0 * w) as f32, ((1.0 - ndc.y) / 2.0 * h) as f32])
    }

    /// Turns the view about the target as a drag of (dx, dy) pixels would: right turns the model
    /// counter-clockwise seen from above (about world z), down tips its far side toward the viewer. An
    /// orthographic view becomes perspective.
    pub fn orbit(&mut self, dx_px: f32, dy_px: f32) {
        if self.projection == Projection::Orthographic {
            self.projection = perspective();
        }
        let yaw = DQuat::from_rotation_z(-f64::from(dx_px) * ORBIT_RAD_PER_PX);
        let pitch = DQuat::from_rotation_x(-f64::from(dy_px) * ORBIT_RAD_PER_PX);
        self.rotation = (yaw * self.rotation * pitch).normalize();
    }

    /// Slides the view so that the model follows a drag of (dx, dy) pixels.
    pub fn pan(&mut self, dx_px: f32, dy_px: f32, viewport_px: [u32; 2]) {
        let per_px = self.world_per_px(viewport_px);
        self.target += (-self.right() * f64::from(dx_px) + self.up() * f64::from(dy_px)) * per_px;
    }

    /// Magnifies by `factor` (> 1 closer), keeping the point under `about_px` in place on the target plane.
    pub fn zoom(&mut self, factor: f32, about_px: [f32; 2], viewport_px: [u32; 2]) {
        let factor = f64::from(factor);
        if !factor.is_finite() || factor <= 0.0 {
            return;
        }
        let new_zoom = (self.zoom * factor).clamp(ZOOM_RANGE[0], ZOOM_RANGE[1]);
        let applied = new_zoom / self.zoom;
        let anchor = self.target_plane_point(about_px, viewport_px);
        self.target = anchor + (self.target - anchor) / applied;
        self.zoom = new_zoom;
    }

    /// World units per screen pixel on the target plane.
    pub fn world_per_px(&self, viewport_px: [u32; 2]) -> f64 {
        2.0 * self.half_height(aspect_of(viewport_px)) / f64::from(viewport_px[1].max(1))
    }

    /// The point of the plane through the target, facing the camera, that appears at `screen_px`.
    fn target_plane_point(&self, screen_px: [f32; 2], viewport_px: [u32; 2]) -> DVec3 {
        let [w, h] = viewport_px.map(|v| f64::from(v.max(1)));
        let ndc = DVec2::new(2.0 * f64::from(screen_px[0]) / w - 1.0, 1.0 - 2.0 * f64::from(screen_px[1]) / h);
        let hh = self.half_height(w / h);
        self.target + self.right() * ndc.x * hh * (w / h) + self.up() * ndc.y * hh
    }
}

fn perspective() -> Projection {
    Projection::Perspective { fovy_rad: FIELD_OF_VIEW_DEG.to_radians() }
}

fn aspect_of(viewport_px: [u32; 2]) -> f64 {
    f64::from(viewport_px[0].max(1)) / f64::from(viewport_px[1].max(1))
}

fn sane_aspect(aspect: f64) -> f64 {
    if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    const VIEWPORT: [u32; 2] = [400, 200];

    fn close(a: [f32; 2], b: [f32; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-3 && (a[1] - b[1]).abs() < 1e-3
    }

    #[test]
    fn top_view_puts_sheet_origin_bottom_left_and_centre_in_the_middle() {
        let cam = Camera::top(DVec2::ZERO, DVec2::ONE);
        let centre = cam.project(DVec3::new(0.5, 0.5, 0.0), VIEWPORT).expect("visible");
        assert!(close(centre, [200.0, 100.0]));
        let origin = cam.project(DVec3::ZERO, VIEWPORT).expect("visible");
        let far = cam.project(DVec3::new(1.0, 1.0, 0.0), VIEWPORT).expect("visible");
        assert!(origin[0] < centre[0] && origin[1] > centre[1], "{origin:?}");
        assert!(far[0] > centre[0] && far[1] < centre[1], "{far:?}");
        // The sheet's height fills the viewport's but for the margin.
        assert!((origin[1] - far[1] - 200.0 / (1.0 + FRAME_MARGIN as f32)).abs() < 1e-2);
    }

    #[test]
    fn bottom_view_mirrors_left_and_right() {
        let cam = Camera::bottom(DVec2::ZERO, DVec2::ONE);
        let left = cam.project(DVec3::new(0.0, 0.5, 0.0), VIEWPORT).expect("visible");
        let right = cam.project(DVec3::new(1.0, 0.5, 0.0), VIEWPORT).expect("visible");
        assert!(left[0] > right[0]);
        let high = cam.project(DVec3::new(0.5, 1.0, 0.0), VIEWPORT).expect("visible");
        assert!(high[1] < 100.0);
        assert!(cam.forward().abs_diff_eq(DVec3::Z, 1e-12));
    }

    #[test]
    fn rays_pass_through_the_point_they_were_cast_at() {
        for cam in Camera::VIEW_NAMES.map(|n| Camera::named(n, DVec2::ZERO, DVec2::new(2.0, 1.0)).expect("named")) {
            let world = DVec3::new(1.3, 0.2, 0.1);
            let px = cam.project(world, VIEWPORT).expect("visible");
            let (origin, dir) = cam.ray(px, VIEWPORT);
            let t = (world - origin).dot(dir);
            assert!(t > 0.0);
            assert!((origin + dir * t - world).length() < 1e-4, "{:?}", cam.projection);
        }
    }

    #[test]
    fn iso_below_sees_the_back_as_iso_sees_the_front_turned_over() {
        let (iso, below) = (Camera::iso(DVec2::ZERO, DVec2::ONE), Camera::iso_below(DVec2::ZERO, DVec2::ONE));
        assert!(below.forward().z > 0.0 && iso.forward().z < 0.0, "from below, looking up");
        // The paper turned over about the vertical axis (x mirrored, z negated) looks as it did from above.
        let turn = |p: DVec3| DVec3::new(1.0 - p.x, p.y, -p.z);
        for p in [DVec3::ZERO, DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.3, 0.8, 0.1)] {
            let (a, b) =
                (iso.project(p, VIEWPORT).expect("visible"), below.project(turn(p), VIEWPORT).expect("visible"));
            assert!(close(a, b), "{p}: {a:?} and {b:?}");
        }
    }

    #[test]
    fn iso_view_fits_the_whole_sheet() {
        let cam = Camera::iso(DVec2::ZERO, DVec2::new(2.0, 1.0));
        for corner in [DVec3::ZERO, DVec3::X * 2.0, DVec3::new(2.0, 1.0, 0.0), DVec3::Y] {
            let [x, y] = cam.project(corner, VIEWPORT).expect("visible");
            assert!((0.0..=400.0).contains(&x) && (0.0..=200.0).contains(&y), "{corner} at {x}, {y}");
        }
    }

    #[test]
    fn zoom_keeps_the_point_under_the_finger() {
        let mut cam = Camera::iso(DVec2::ZERO, DVec2::ONE);
        let about = [300.0, 50.0];
        let before = cam.target_plane_point(about, VIEWPORT);
        cam.zoom(2.5, about, VIEWPORT);
        assert!((cam.target_plane_point(about, VIEWPORT) - before).length() < 1e-9);
        assert!((cam.zoom - 2.5).abs() < 1e-12);
    }

    #[test]
    fn pan_moves_the_model_with_the_drag() {
        let mut cam = Camera::top(DVec2::ZERO, DVec2::ONE);
        let p = DVec3::new(0.3, 0.3, 0.0);
        let before = cam.project(p, VIEWPORT).expect("visible");
        cam.pan(12.0, -7.0, VIEWPORT);
        let after = cam.project(p, VIEWPORT).expect("visible");
        assert!(close(after, [before[0] + 12.0, before[1] - 7.0]), "{before:?} -> {after:?}");
    }

    #[test]
    fn orbit_turns_to_perspective_and_keeps_the_target_centred() {
        let mut cam = Camera::top(DVec2::ZERO, DVec2::ONE);
        cam.orbit(40.0, 60.0);
        assert!(matches!(cam.projection, Projection::Perspective { .. }));
        assert!(close(cam.project(cam.target, VIEWPORT).expect("visible"), [200.0, 100.0]));
        assert!((cam.eye(2.0) - cam.target).dot(DVec3::Y) > 0.0, "a drag down brings the far side near");
    }
}
