//! What the app draws over the paper while a tool is in use: strokes, cuts, snaps, the touched face, the fold
//! axis, the rotation circle and pins. All in world space; drawn on top of the paper, never hidden by it.

use glam::DVec3;
use kamiori_core::FaceId;

/// A circle in 3D: the rotation guide of a fold, drawn on the plane through `centre` perpendicular to `normal`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// World space.
    pub centre: DVec3,
    /// The circle's axis (need not be unit length).
    pub normal: DVec3,
    /// World units.
    pub radius: f64,
}

/// The app's overlays for one frame; everything empty by default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overlays {
    /// The stroke being drawn, start and end in world space.
    pub stroke: Option<[DVec3; 2]>,
    /// The cut the stroke will make, one segment per face it crosses (drawn dashed).
    pub cut_preview: Vec<[DVec3; 2]>,
    /// Points the stroke can snap to.
    pub snap_markers: Vec<DVec3>,
    /// The face under the finger, tinted.
    pub highlight_face: Option<FaceId>,
    /// The fold axis chosen for the touch.
    pub axis: Option<[DVec3; 2]>,
    /// The circle the fold's angle follows.
    pub rotation_circle: Option<Circle>,
    /// Where fingers hold the paper.
    pub pins: Vec<DVec3>,
}
