#![no_main]
//! `cargo fuzz run fold`: see fuzz/src/bodies.rs.

libfuzzer_sys::fuzz_target!(|data: &[u8]| kamiori_fuzz::fold(data));
