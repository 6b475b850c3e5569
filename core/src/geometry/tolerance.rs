//! Every geometric tolerance of the core, relative to the sheet's size unless said otherwise.

/// Points of a cut closer than this (times the sheet size) to an existing vertex reuse that vertex.
pub const WELD_EPS: f64 = 1e-7;

/// A vertex closer than this (times the sheet size) to a cutting plane counts as lying on it.
pub const PLANE_EPS: f64 = 1e-9;

/// Faces whose heights under a pick differ by less than this (times the sheet size) are coincident layers;
/// their stack order decides which is on top.
pub const STACK_EPS: f64 = 1e-7;

/// An edge whose two ends lie within this distance (times the sheet size) of a fold axis lies on that axis.
pub const AXIS_EPS: f64 = 1e-6;

/// A projected face area below this (times the sheet area) is seen edge-on and cannot be picked from above.
pub const EDGE_ON_AREA_EPS: f64 = 1e-10;

/// Sheet areas that add up to the sheet within this fraction pass validation.
pub const AREA_EPS: f64 = 1e-9;

/// A turn of a face's outline counts as convex down to this (negative, relative) cross product.
pub const CONVEX_EPS: f64 = 1e-12;

/// A stroke shorter than this (times the sheet size) has no direction and is refused.
pub const MIN_STROKE: f64 = 1e-6;

/// How far (times the sheet size) from a pin an `unpin` may touch and still take it.
pub const PIN_PICK_RADIUS: f64 = 0.02;

/// A crease whose fold angle is within this many degrees of zero is flat (assignment `F`).
pub const FLAT_ANGLE_EPS_DEG: f64 = 1e-4;

/// Faces whose unit upper-side normals differ by less than this (in length) are parallel: they may stack.
pub const COPLANAR_NORMAL_EPS: f64 = 1e-7;

/// The angle (radians) a fold is turned back by to see from which side its flap came down onto a layer.
pub const APPROACH_ANGLE: f64 = 1e-3;

/// A flap whose turned-back centre lies within this (times the sheet size) of a layer's plane came from no side
/// that can be told; the fold's direction (toward the viewer or away) decides.
pub const APPROACH_EPS: f64 = 1e-9;

/// Points of an imported crease pattern closer than this (times the sheet size) are one vertex, and a point this
/// close to a segment splits it. Files from ORIPA and Oriedita carry rounding noise near 1e-16 of their size; real
/// features are far above 1e-6.
pub const IMPORT_WELD_EPS: f64 = 1e-8;

/// A face corner whose turn is below this (times the sheet size squared) is straight: it is left out when a
/// non-convex face is split into convex pieces, and put back on the piece's side afterwards.
pub const STRAIGHT_TURN_EPS: f64 = 1e-12;
