//! # kamiori-core
//!
//! The paper of Kamiori: a mesh of convex faces that keeps every vertex's sheet point and world position,
//! creasing by strokes, folding about an automatically chosen axis (Furuta, Mitani & Fukui 2006), two solvers,
//! the history of operations with undo and redo, fold scripts and FOLD output. No graphics, no I/O, no clock.
//!
//! ```
//! use kamiori_core::{Document, Script, to_fold};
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
//! let fold = to_fold(&doc);
//! assert_eq!(fold["edges_assignment"].as_array().unwrap().iter().filter(|a| *a == "V").count(), 1);
//! ```
//!
//! ## Coordinates
//! Sheet space (u, v) is the unfolded paper; world space (x, y, z) is right-handed with z toward the viewer of
//! the default top view; the flat sheet lies in z = 0 with (x, y) = (u, v), front up. Angles are degrees in ops
//! and files, radians inside. A valley fold angle is positive, a mountain negative, relative to the front.
//!
//! ## Layout: floors, each importing only from the floors below
//! 1. [`limits`] (every input limit, named once) and [`geometry`]: plane and space geometry, one module per algorithm (lines, polygons, segment crossing in the
//!    plane and in space, convex splitting, the planar arrangement of segments, unfolding), and
//!    [`geometry::tolerance`], which names every tolerance of the core.
//! 2. [`mesh`]: the [`Mesh`] of convex faces, its ids and id-indexed collections ([`Faces`], [`Edges`],
//!    [`Vertices`]), [`Assignment`], invariants, picks ([`mesh::pick`]) and what every edge is now ([`edge_folds`]).
//! 3. Operations on the mesh, each on the ones before it: [`flat`] (flat-folded states: placement, the layer
//!    solver and its independent checker), [`layers`] (stack order, thickness offsets, `faceOrders`), [`crease`]
//!    ([`cut`]), [`fold`] ([`plan_fold`], [`rotate`]), [`contact`] (fold sweeps, the BVH projection), [`solver`]
//!    ([`settle`]: the `default` and `furuta2006` solvers), [`named`] (the named folds of script version 2 on a
//!    flat model).
//! 4. [`op`] (the only way to change a document) and [`model`] ([`Model::apply`], one function per op).
//! 5. [`paper`] (the sheet a document starts from), [`script`] (the history as a fold script) and [`document`]
//!    ([`Document::apply`]: history, undo, redo).
//! 6. [`io`]: file formats, text in and text out (core reads no files): opening any file ([`read_document`], told apart by [`sniff`]), FOLD out and in ([`io::fold`]), `.cp`,
//!    `.opx` and Origami Simulator `.svg`, crease patterns as 2D lines ([`CreasePattern`]), the paper in 3D
//!    ([`to_obj`], [`to_stl`], [`to_glb`]) and triangulated meshes in ([`import_obj`]).
//!
//! `core/tests/floors.rs` checks the order (run `cargo test -p kamiori-core --test floors`). Each error enum lives
//! beside the code that raises it; all are re-exported here.

// Floor 1: the input limits, geometry
pub mod geometry;
pub mod limits;
// Floor 2: the mesh
pub mod mesh;
// Floor 3: operations on the mesh, bottom to top: layers, crease, fold, contact, solver, named, collapse
pub mod collapse;
pub mod contact;
pub mod crease;
pub mod flat;
pub mod fold;
pub mod layers;
pub mod named;
pub mod solver;
// Floor 4, bottom to top: op, model
pub mod model;
pub mod op;
// Floor 5, bottom to top: paper, script, document
pub mod document;
pub mod paper;
pub mod script;
// Floor 6: files
pub mod io;

pub use collapse::{CollapseError, Collapsed, collapse, flat_state_count};
pub use contact::{Contact, crosses};
pub use crease::{CreaseError, CutReport, Layers, cut};
pub use document::Document;
pub use fold::{FoldError, FoldPlan, Rotation, plan_fold, rotate};
pub use geometry::UnfoldError;
pub use geometry::axioms::{AxiomError, FoldLine, axiom_fold, axiom_folds};
pub use io::{
    CreaseLine, CreasePattern, CreasePatternError, FOLDED_FORM_STEP, FoldFormatError, Format, Frames, ImportError,
    Imported, MeshCrease, ObjFiles, ObjImport, Origin, SCRIPT_KEY, SheetBounds, Surface, import_cp, import_fold,
    import_obj, import_opx, import_svg, is_kamiori_json, read_document, read_document_at_frame,
    read_document_with_notes, sniff, to_fold, to_glb, to_obj, to_stl,
};
pub use layers::{Stacking, face_orders, stacking};
pub use limits::TooLarge;
pub use mesh::pick::{Hit, pick_top};
pub use mesh::{
    Assignment, Edge, EdgeFold, EdgeId, EdgeKind, Edges, Face, FaceId, Faces, IdVec, Mesh, MeshError, Vertex, VertexId,
    Vertices, edge_folds, positions_in,
};
pub use model::{Model, OpContext, OpError, OpReport, PULL_STEPS, Pin};
pub use named::{FlapLayers, NamedFoldError, NamedLayers, ReverseKind, SinkKind};
pub use op::{Op, TurnAxis};
pub use paper::{Color, PaperError, PaperShape, PaperSize, PaperSpec, PlannedCrease, PlannedFold};
pub use script::{Note, Script, ScriptError, ScriptStep, StepView};
pub use solver::{DragTarget, SolverError, SolverMode, SolverParams, settle};

// Paths from before core was laid out in floors, kept so code written against them still compiles. New code
// imports from the crate root (or the new module paths); code inside core must not use these (core/tests/floors.rs
// checks it).
#[doc(hidden)]
pub mod geom {
    pub use crate::geometry::{FaceMap, cross2, in_convex, line_distance3, segment_distance, signed_area};
}
#[doc(hidden)]
pub mod tolerance {
    pub use crate::geometry::tolerance::*;
}
#[doc(hidden)]
pub mod ids {
    pub use crate::mesh::ids::*;
}
#[doc(hidden)]
pub mod pick {
    pub use crate::mesh::pick::*;
}
#[doc(hidden)]
pub mod error {
    pub use crate::{
        CreaseError, FoldError, FoldFormatError, ImportError, MeshError, OpError, Origin, PaperError, ScriptError,
        SolverError,
    };
}
#[doc(hidden)]
pub mod fold_file {
    pub use crate::io::{
        SCRIPT_KEY, is_kamiori_json, read_document, read_document_at_frame, read_document_with_notes, to_fold,
    };
    pub use crate::mesh::{EdgeFold, edge_folds, pattern_folds, positions_in, stacks_in};
}
#[doc(hidden)]
pub mod crease_pattern {
    pub use crate::geometry::UnfoldError;
    pub use crate::io::{CreaseLine, CreasePattern, CreasePatternError, SheetBounds};
    pub use crate::mesh::Assignment;
}
#[doc(hidden)]
pub mod import {
    pub use crate::geometry::arrangement as planar;
    pub use crate::io::{
        Format, Imported, RawLine, import_cp, import_fold, import_fold_frame, import_opx, import_svg, sniff,
    };
}
