//! Floor 1: plane and space geometry over glam's f64 types, one module per algorithm, each taking its tolerance
//! explicitly. Knows nothing of meshes or paper.

pub mod arrangement;
pub mod axioms;
mod convex;
mod crossing;
mod face_map;
mod lines;
mod polygon;
pub mod roots;
pub mod segments3;
pub mod tolerance;
mod unfold;

pub use convex::convex_pieces;
pub use crossing::{closed_crossing, segments_touch};
pub use face_map::FaceMap;
pub use lines::{cross2, line_distance3, segment_distance};
pub use polygon::{bounds, bounds3, in_convex, newell, polygon_normal, signed_area, widest_triangle};
pub use unfold::{UnfoldError, fold_angles, unfold};
