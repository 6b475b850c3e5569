//! Id newtypes for the mesh's vertices, edges and faces.
//!
//! Ids are dense indices that are never reused: creasing only appends vertices, edges and faces, so an id
//! taken before a cut still names the same (possibly smaller) element after it.

use serde::{Deserialize, Serialize};

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        pub struct $name(u32);

        impl $name {
            /// The dense index behind the id.
            pub fn index(self) -> usize {
                self.0 as usize
            }
            /// The integer behind the id, for packed arrays inside the core (outside it, ids are opaque).
            pub(crate) fn raw(self) -> u32 {
                self.0
            }
            /// The id of the element stored at `index`.
            pub fn from_index(index: usize) -> Self {
                Self(index as u32)
            }
        }
    };
}

id_type!(
    /// A mesh vertex: a sheet point with a world position.
    VertexId
);
id_type!(
    /// A mesh edge between two vertices: border, crease or facet.
    EdgeId
);
id_type!(
    /// A convex face, counter-clockwise in sheet space.
    FaceId
);
