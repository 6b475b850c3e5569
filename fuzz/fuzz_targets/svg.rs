#![no_main]
//! `cargo fuzz run svg`: see fuzz/src/bodies.rs.

libfuzzer_sys::fuzz_target!(|data: &[u8]| kamiori_fuzz::svg(data));
