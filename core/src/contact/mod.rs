//! Contact between faces that are not neighbours: a BVH over the faces' boxes, the projection that keeps the
//! vertices of a moving paper on their side of the faces they meet (with the faces near each vertex kept between
//! steps), the edge pass that keeps a dragged paper's edges from cutting across faces, and the check of a fold's
//! sweep.
//!
//! Contact works on the mesh's exact (zero-thickness) positions. Layers of one stack lie in one plane there, each
//! on the side of the others that the order says ([`crate::layers`]); their thickness apart is the derived offset.
//! Paper that comes at a face from elsewhere stops one thickness short of it.

mod bvh;
mod edges;
mod near;
mod project;
mod sweep;

pub use bvh::{Aabb, Bvh};
pub use project::{CONTACT_SKIN, Contact};
pub use sweep::{check_sweep, crosses};
