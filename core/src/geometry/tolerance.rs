//! Every tolerance of the core, each with what it measures; lengths are relative to the sheet's size unless said
//! otherwise. (Step sizes and tunables live with their code: `solver::SolverParams`, `SWEEP_STEP_RAD`.)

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

/// Two faces of a frame of a named fold's motion cross when each passes more than this (times the sheet size)
/// through the other.
pub const MOTION_CROSSING_EPS: f64 = 1e-6;

/// A crease whose fold angle is within this many degrees of zero is flat (assignment `F`).
pub const FLAT_ANGLE_EPS_DEG: f64 = 1e-4;

/// A fold angle measured on a folded form within this many degrees of ±180 is folded flat: its two faces lie on
/// each other, so whether it is a valley or a mountain is the layers' to say, not the geometry's.
pub const FOLDED_FLAT_EPS_DEG: f64 = 1e-3;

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

/// [`IMPORT_WELD_EPS`] for SVG crease patterns: drawing tools round coordinates to a few decimals and write
/// paths as relative steps, so ends meant to meet miss by up to about 3e-4 of the sheet (0.16 px on the
/// 588-px traditional crane of Origami Simulator). A thousandth of the sheet (0.6 px there); Origami Simulator
/// itself merges within 3 px.
pub const SVG_WELD_EPS: f64 = 1e-3;

/// A face corner whose turn is below this (times the sheet size squared) is straight: it is left out when a
/// non-convex face is split into convex pieces, and put back on the piece's side afterwards.
pub const STRAIGHT_TURN_EPS: f64 = 1e-12;

/// Overlaps smaller than this (times the sheet area) are faces touching along an edge, not layers.
pub const OVERLAP_AREA_EPS: f64 = 1e-9;

/// A normal's component below this counts as zero when choosing a plane's upper side.
pub const UPRIGHT_EPS: f64 = 1e-9;

/// How far a dragged point may stay from its target (times the sheet size) and still count as there.
pub const DRAG_REACHED: f64 = 1e-6;

/// A drag's result must be rigid to this (times the sheet size), else it is retried with a nearer goal (halving
/// the way, a few times).
pub const DRAG_RIGID: f64 = 1e-7;

/// Two faces may place a shared vertex this far apart (times the model's extent) and still count as one sheet;
/// simulated folded forms (Origami Simulator's springs) stretch their paper a little.
pub const UNFOLD_GAP_EPS: f64 = 1e-3;

/// A face whose Newell normal is shorter than this (times the squared model extent) has no area.
pub const FACE_AREA_EPS: f64 = 1e-14;

/// How far (times the sheet size, per axis) the vertices may move in all before the near pairs are found again.
/// Larger lists more pairs per step; smaller rebuilds more often (a rebuild costs about seven unlisted steps).
pub const CONTACT_SKIN: f64 = 0.01;

/// The near pairs' queries are rounded out to a grid of this fraction of the skin (stacked layers' corners then
/// share one query), and the rounded box is widened by this fraction of a grid step against rounding.
pub const CONTACT_QUERY_GRID: f64 = 0.25;
pub const CONTACT_QUERY_HAIR: f64 = 1e-6;

/// Paper with nothing near anything else (contact found nothing near) needs no contact until some vertex has
/// moved this far (times the sheet size, per axis) from where that was found: a quarter of the skin, so two vertices
/// and faces that close in on each other from both sides still leave half the skin between them.
pub const CONTACT_IDLE_REACH: f64 = 0.25 * CONTACT_SKIN;

/// Edges closer to parallel than this (sine of the angle between them) are left to the vertex tests: their common
/// normal swings with the slightest turn, so a side read along it at the start of a step means little at its end.
pub const EDGE_ANGLE_SINE: f64 = 0.1;

/// Segments whose directions make an angle with a sine below this are parallel: their lines have no common
/// perpendicular to tell sides along (a crossing of parallel edges shows up at the edges beside them).
pub const PARALLEL_SINE: f64 = 1e-6;

/// Plane normals of contact groups are grouped on a grid this fine (per component, unit normals).
pub const NORMAL_GRID: f64 = 1e-6;

/// Plane offsets of contact groups are grouped on this grid (times the stack tolerance).
pub const OFFSET_GRID: f64 = 1.0;

/// A 3D vertex whose |z| is at most this (times the model's extent) lies in the plane z = 0.
pub const FLAT_Z_EPS: f64 = 1e-9;

/// A corner of a paper polygon whose turn is below this (times its extent squared), going on forward, is straight
/// and is dropped from the outline.
pub const OUTLINE_STRAIGHT_EPS: f64 = 1e-14;

/// A paper polygon whose area is below this (times its extent squared) has none.
pub const OUTLINE_AREA_EPS: f64 = 1e-12;

/// A turn within this (in quarter turns) of a whole number of quarter turns is made exactly (sine and cosine 0 or
/// ±1), so folds by 90° and 180° land flat without rounding.
pub const QUARTER_TURN_EPS: f64 = 1e-12;

/// A face's 2x2 Gram determinant below this (times its squared trace) has no nearest rotation: the face has
/// collapsed.
pub const POLAR_SINGULAR_EPS: f64 = 1e-30;

/// Added to the denominator of the rotation extraction's update so a zero never divides.
pub const ROTATION_DENOM_EPS: f64 = 1e-12;

/// The rotation extraction stops when its update turns by less than this (radians).
pub const ROTATION_CONVERGED_RAD: f64 = 1e-12;

/// The flat-state kernel (`core::flat`): below this fraction of the squared shortest edge a cell of the
/// arrangement has no area.
pub const FLAT_AREA_FRACTION: f64 = 1.0e-6;

/// The flat-state checker: an overlap smaller than this fraction of the squared shortest edge is no overlap.
pub const FLAT_CHECK_AREA_FRACTION: f64 = 1.0e-7;

/// The arrangement's segment crossing: a cross product below this times the squared snapping distance means
/// parallel segments ...
pub const FLAT_PARALLEL_SNAP: f64 = 1e-3;

/// ... and so does one below this times the two segments' lengths.
pub const FLAT_PARALLEL_EPS: f64 = 1e-9;

/// Named folds: two directions whose unit vectors' dot product is within this of 1 (or angles this close, in
/// radians) are one direction.
pub const SAME_DIRECTION_EPS: f64 = 1e-6;

/// Named folds: a crossing this far (as a fraction of a segment's length) past either end of a segment still lies
/// on it (a line through an outline's vertex).
pub const SEGMENT_PARAMETER_SLACK: f64 = 1e-9;

/// Collapse: a vertex whose alternate sector angles differ by more than this (radians) breaks Kawasaki's theorem.
/// About the error of a pattern drawn to four or five digits.
pub const KAWASAKI_EPS_RAD: f64 = 1e-4;

/// Collapse: a state on the way whose faces are further than this (times the sheet size) from their sheet shape
/// after the closing solve is not rigid: the paper cannot go that far with every crease at its share of the way.
pub const COLLAPSE_RIGID: f64 = 1e-4;
/// Huzita–Justin axioms: points closer than this (times the sheet size) are one point, a point this close to a line
/// lies on it, and a fold line that brings each point this close to its target solves the axiom.
pub const AXIOM_EPS: f64 = 1e-9;

/// Huzita–Justin axioms: lines whose unit directions have a cross product below this are parallel.
pub const AXIOM_PARALLEL_SINE: f64 = 1e-9;

/// Real roots of a polynomial (axiom 6's cubic): a leading coefficient below this times the largest is zero, a value
/// below this times the sum of the terms' sizes at a turning point is a double root there, and roots closer than this
/// (relative) are one.
pub const POLY_ROOT_EPS: f64 = 1e-12;
/// OBJ import: two triangles that meet at less than this angle (radians, about 1°) lie in one plane and belong
/// to one face; a larger angle is a crease. Loose enough for Origami Simulator's slightly flexed facets.
pub const MESH_FLAT_ANGLE_RAD: f64 = 0.017_453_3;

/// OBJ import: a triangle folded flat onto its neighbour is a valley when it lies more than this (times the
/// mesh's size) on its neighbour's front side, a mountain on its back; within it the fold's direction is unknown.
pub const MESH_FOLD_SIDE_EPS: f64 = 1e-7;
/// The kinematic solve's conjugate gradients stop when the residual falls to this fraction of where it began.
pub const KINEMATIC_CG_TOLERANCE: f64 = 1e-10;

/// A kinematic step that moves no face point more than this (times the sheet size) counts as still.
pub const KINEMATIC_STILL: f64 = 1e-9;

/// A linkage whose joints are all closer than this (times the sheet size) is whole: its faces meet at their creases.
pub const KINEMATIC_CLOSED: f64 = 1e-8;

/// A pull whose joints gape more than this (times the sheet size) halfway through its budget bends crossing creases
/// at once (only first-order rigid): it chooses a branch.
pub const KINEMATIC_TORN: f64 = 1e-4;

/// A joint turned to within this of a half turn (radians) lies flat-folded: its sign comes from the layer order.
pub const FLAT_TURN_EPS: f64 = 1e-6;

/// A pinned pull: two faces of a crease whose normals' cosine is below this lie (nearly) folded onto each other
/// (past about 170°), so the pull goes by the solver with contact rather than the rigid solve, which has none.
pub const FOLDED_ONTO_COS: f64 = -0.985;
