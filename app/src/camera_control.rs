//! The canvas camera: the renderer's [`Camera`] with the canvas's size, framed to leave the side panels free,
//! moved by camera gestures, and seen by the tools through [`ScreenView`].

use glam::{DQuat, DVec2, DVec3};
use kamiori_render::gpu::{Camera, Projection};

use crate::input::CameraMove;
use crate::view::ScreenView;

/// Where a point behind the eye "projects": far off every snap radius.
const BEHIND_EYE_PX: f64 = 1e9;

/// Two-finger twists orbit about the vertical by this many pixels' worth of orbit per radian (the renderer
/// orbits 0.008 rad per pixel, so a twist turns the model as much as the fingers turned).
const TWIST_ORBIT_PX_PER_RAD: f64 = 125.0;

/// The view of the canvas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewCamera {
    pub camera: Camera,
    /// The window's size in physical pixels (the renderer draws the whole window; panels lie over it).
    pub viewport_px: [u32; 2],
    /// The part of the window the panels leave free, in pixels: (min, max).
    pub free_px: [DVec2; 2],
}

/// The named views of the view buttons.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedView {
    Top,
    /// From below: the back of the paper.
    Bottom,
    Iso,
}

impl NamedView {
    /// The renderer's camera of this view, fitting a box of the table (z = 0) at zoom 1.
    fn camera(self, min: DVec2, max: DVec2) -> Camera {
        match self {
            NamedView::Top => Camera::top(min, max),
            NamedView::Bottom => Camera::bottom(min, max),
            NamedView::Iso => Camera::iso(min, max),
        }
    }
}

impl ViewCamera {
    /// The top view of a sheet's box, framed in the free part of the window.
    pub fn new(sheet_min: DVec2, sheet_max: DVec2, viewport_px: [u32; 2], free_px: [DVec2; 2]) -> Self {
        let mut view = Self { camera: Camera::top(sheet_min, sheet_max), viewport_px, free_px };
        view.frame(NamedView::Top, sheet_min, sheet_max);
        view
    }

    /// Frames the sheet's box in a named view, centred in the free part of the window.
    pub fn frame(&mut self, named: NamedView, sheet_min: DVec2, sheet_max: DVec2) {
        self.camera = named.camera(sheet_min, sheet_max);
        self.fit_free();
    }

    /// Frames a folded model's world box in a named view (a little margin round it, as `kamiori render` frames
    /// it), centred in the free part of the window.
    pub fn frame_box(&mut self, named: NamedView, min: DVec3, max: DVec3) {
        self.camera = named.camera(min.truncate(), max.truncate());
        self.camera.fit_box(min, max);
        self.fit_free();
    }

    /// Scales and moves the camera's zoom-1 framing (which fits the whole window) into the free rectangle.
    fn fit_free(&mut self) {
        let [w, h] = self.viewport_px.map(|v| f64::from(v.max(1)));
        let free = (self.free_px[1] - self.free_px[0]).max(DVec2::ONE);
        // Fit in the free part: scale so the framing that fits the window fits the free rectangle instead.
        let fit = self.camera.fit_half;
        let need = |aspect: f64, height: f64| fit.y.max(fit.x / aspect) / height;
        let factor = need(w / h, h) / need(free.x / free.y, free.y);
        self.camera.zoom(factor as f32, [(w / 2.0) as f32, (h / 2.0) as f32], self.viewport_px);
        let offset = (self.free_px[0] + self.free_px[1]) / 2.0 - DVec2::new(w, h) / 2.0;
        self.camera.pan(offset.x as f32, offset.y as f32, self.viewport_px);
    }

    /// Turns back to looking straight down, keeping what is looked at and the magnification.
    pub fn look_down(&mut self) {
        self.camera.rotation = DQuat::IDENTITY;
        self.camera.projection = Projection::Orthographic;
    }

    /// One increment of a camera gesture.
    pub fn apply(&mut self, mv: &CameraMove) {
        let vp = self.viewport_px;
        if mv.orbit_px != DVec2::ZERO {
            self.camera.orbit(mv.orbit_px.x as f32, mv.orbit_px.y as f32);
        }
        if mv.twist_rad != 0.0 {
            self.camera.orbit((mv.twist_rad * TWIST_ORBIT_PX_PER_RAD) as f32, 0.0);
        }
        if mv.pan_px != DVec2::ZERO {
            self.camera.pan(mv.pan_px.x as f32, mv.pan_px.y as f32, vp);
        }
        if mv.zoom != 1.0 && mv.zoom.is_finite() && mv.zoom > 0.0 {
            self.camera.zoom(mv.zoom as f32, [mv.about_px.x as f32, mv.about_px.y as f32], vp);
        }
    }

    /// Tilts the view by `angle_rad` so that it looks a little along `toward` (keeping the target).
    pub fn nudge(&mut self, toward: DVec3, angle_rad: f64) {
        let forward = self.camera.forward();
        let Some(axis) = forward.cross(toward).try_normalize() else { return };
        self.camera.rotation = (DQuat::from_axis_angle(axis, angle_rad) * self.camera.rotation).normalize();
    }
}

impl ScreenView for ViewCamera {
    fn project(&self, world: DVec3) -> DVec2 {
        self.camera
            .project(world, self.viewport_px)
            .map(|[x, y]| DVec2::new(f64::from(x), f64::from(y)))
            .unwrap_or(DVec2::splat(BEHIND_EYE_PX))
    }
    fn ray(&self, screen_px: DVec2) -> (DVec3, DVec3) {
        self.camera.ray([screen_px.x as f32, screen_px.y as f32], self.viewport_px)
    }
}
