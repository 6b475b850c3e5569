//! Contact between faces that are not neighbours: a BVH over the faces' boxes, the projection that keeps each
//! vertex on its side of the faces it meets and each edge on its side of the edges it meets (whichever of the two
//! moved is put back), with the faces near each vertex and edge kept between steps and grouped by plane, and the
//! check of a fold's sweep.
//!
//! Contact works on the mesh's exact (zero-thickness) positions. Layers of one stack lie in one plane there, each
//! on the side of the others that the order says ([`crate::layers`]); their thickness apart is the derived offset.
//! Paper that comes at a face from elsewhere stops one thickness short of it.

mod bvh;
mod edges;
mod faces;
mod groups;
mod near;
mod project;
mod sides;
mod sweep;

pub use crate::geometry::tolerance::{CONTACT_IDLE_REACH, CONTACT_SKIN};
pub use bvh::{Aabb, Bvh};
pub use project::Contact;
pub use sweep::{check_sweep, crosses};
