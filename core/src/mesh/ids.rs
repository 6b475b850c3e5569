//! Id newtypes for the mesh's vertices, edges and faces.
//!
//! Ids are dense indices that are never reused: creasing only appends vertices, edges and faces, so an id
//! taken before a cut still names the same (possibly smaller) element after it.

use std::marker::PhantomData;
use std::ops::{Index, IndexMut};

use serde::{Deserialize, Serialize};

/// An id type: a dense index behind a newtype.
pub trait Id: Copy {
    /// The dense index behind the id.
    fn index(self) -> usize;
    /// The id of the element stored at `index`.
    fn from_index(index: usize) -> Self;
}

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

        impl Id for $name {
            fn index(self) -> usize {
                self.0 as usize
            }
            fn from_index(index: usize) -> Self {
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

/// A vector whose elements are named by an id type, not a bare index: elements are only appended, so an id stays
/// valid.
#[derive(Clone, Debug, PartialEq)]
pub struct IdVec<I, T> {
    items: Vec<T>,
    id: PhantomData<fn(I) -> I>,
}

/// The vertices of a mesh (or anything kept per vertex).
pub type Vertices<T> = IdVec<VertexId, T>;
/// The edges of a mesh (or anything kept per edge).
pub type Edges<T> = IdVec<EdgeId, T>;
/// The faces of a mesh (or anything kept per face).
pub type Faces<T> = IdVec<FaceId, T>;

impl<I: Id, T> IdVec<I, T> {
    /// No elements.
    pub fn new() -> Self {
        Self { items: Vec::new(), id: PhantomData }
    }
    pub fn len(&self) -> usize {
        self.items.len()
    }
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
    /// Appends an element and returns its id.
    pub fn push(&mut self, item: T) -> I {
        self.items.push(item);
        I::from_index(self.items.len() - 1)
    }
    /// The element of an id, `None` for an id from elsewhere.
    pub fn get(&self, id: I) -> Option<&T> {
        self.items.get(id.index())
    }
    /// Every id with its element, in id order.
    pub fn iter(&self) -> impl Iterator<Item = (I, &T)> {
        self.items.iter().enumerate().map(|(i, t)| (I::from_index(i), t))
    }
    /// Every id, in order.
    pub fn ids(&self) -> impl Iterator<Item = I> + use<I, T> {
        (0..self.items.len()).map(I::from_index)
    }
    /// The elements, in id order.
    pub fn values(&self) -> std::slice::Iter<'_, T> {
        self.items.iter()
    }
    /// The elements, in id order, to change.
    pub fn values_mut(&mut self) -> std::slice::IterMut<'_, T> {
        self.items.iter_mut()
    }
}

impl<I: Id, T> Default for IdVec<I, T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<I: Id, T> FromIterator<T> for IdVec<I, T> {
    fn from_iter<It: IntoIterator<Item = T>>(items: It) -> Self {
        Self { items: items.into_iter().collect(), id: PhantomData }
    }
}

impl<I: Id, T> Index<I> for IdVec<I, T> {
    type Output = T;
    fn index(&self, id: I) -> &T {
        &self.items[id.index()]
    }
}

impl<I: Id, T> IndexMut<I> for IdVec<I, T> {
    fn index_mut(&mut self, id: I) -> &mut T {
        &mut self.items[id.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_id_vec_names_what_it_pushed_by_the_id_it_gave() {
        let mut faces: Faces<&str> = Faces::new();
        let (a, b) = (faces.push("a"), faces.push("b"));
        assert_eq!((a, b), (FaceId::from_index(0), FaceId::from_index(1)));
        faces[b] = "c";
        assert_eq!(faces.iter().collect::<Vec<_>>(), [(a, &"a"), (b, &"c")]);
        assert_eq!(faces.get(FaceId::from_index(2)), None);
        assert_eq!(faces.ids().collect::<Vec<_>>(), [a, b]);
    }
}
