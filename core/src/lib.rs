//! # kamiori-core
//!
//! The paper of Kamiori: a mesh of convex faces that keeps every vertex's sheet point and world position,
//! creasing by strokes, folding about an automatically chosen axis (Furuta, Mitani & Fukui 2006), two solvers,
//! the history of operations with undo and redo, fold scripts and FOLD output. No graphics, no I/O, no clock.
//!
//! ```
//! use kamiori_core::{Document, Script, fold_file};
//!
//! let script = Script::parse(r#"{ "format": "kamiori-script", "version": 1,
//!     "paper": { "shape": "square" },
//!     "steps": [ { "title": "Valley fold in half", "ops": [
//!         { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
//!         { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#).unwrap();
//! let doc = Document::from_script(&script).unwrap();
//! // The top edge now lies on the bottom edge.
//! let top_left = doc.model().mesh.vertices().find(|(_, v)| v.sheet == glam::DVec2::new(0.0, 1.0)).unwrap().1;
//! assert!((top_left.world - glam::DVec3::ZERO).length() < 1e-12);
//! let fold = fold_file::to_fold(&doc);
//! assert_eq!(fold["edges_assignment"].as_array().unwrap().iter().filter(|a| *a == "V").count(), 1);
//! ```
//!
//! ## Coordinates
//! Sheet space (u, v) is the unfolded paper; world space (x, y, z) is right-handed with z toward the viewer of
//! the default top view; the flat sheet lies in z = 0 with (x, y) = (u, v), front up. Angles are degrees in ops
//! and files, radians inside. A valley fold angle is positive, a mountain negative, relative to the front.
//!
//! ## The pipeline, module by module
//! [`op::Op`] (the only way to change a document) -> [`document::Document::apply`] (on a copy; history, undo, redo,
//! the fold script) -> [`model::Model::apply`] (one function per op) -> [`crease::cut`] / [`fold::plan_fold`] and
//! [`fold::rotate`] / [`solver::settle`] (the `default` and `furuta2006` solvers) -> [`layers`] (stack order,
//! thickness offsets, `faceOrders`) and [`contact`] (fold sweeps, the BVH projection) -> [`fold_file`] (FOLD out,
//! our FOLD in, and opening any file) with [`import`] (.cp, .opx and foreign FOLD crease patterns as pre-creased
//! sheets) and [`crease_pattern`] (2D lines from a mesh or any FOLD). [`mesh::Mesh`] holds the geometry,
//! [`pick`] answers "what is under this point", [`tolerance`] names every tolerance.

pub mod contact;
pub mod crease;
pub mod crease_pattern;
pub mod document;
pub mod error;
pub mod flat;
pub mod fold;
pub mod fold_file;
pub mod geom;
pub mod ids;
pub mod import;
pub mod layers;
pub mod mesh;
pub mod model;
pub mod named;
pub mod op;
pub mod paper;
pub mod pick;
pub mod script;
pub mod solver;
pub mod tolerance;
mod validate;

pub use crease::{CutReport, Layers};
pub use document::Document;
pub use error::{
    CreaseError, FoldError, FoldFormatError, ImportError, MeshError, OpError, PaperError, ScriptError, SolverError,
};
pub use ids::{EdgeId, FaceId, VertexId};
pub use mesh::{Edge, EdgeKind, Face, Mesh, Vertex};
pub use model::{Model, OpReport, Pin};
pub use named::{FlapLayers, NamedFoldError, NamedLayers, ReverseKind, SinkKind};
pub use op::{Op, TurnAxis};
pub use paper::{Color, PaperShape, PaperSize, PaperSpec, PlannedCrease, PlannedFold};
pub use script::{Script, ScriptStep};
pub use solver::{SolverMode, SolverParams};
