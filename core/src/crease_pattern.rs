//! Crease patterns as plain 2D data, from a Kamiori mesh or from any FOLD crease pattern.
