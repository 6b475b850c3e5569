//! The fuzz targets' bodies (fuzz/src/bodies.rs, the same functions `cargo fuzz` runs) over their seed corpus and
//! deterministic mutations of it, on stable, in CI. `KAMIORI_FUZZ_MUTATIONS` sets the mutations per target
//! (default 600). A panic names the target and writes the input to the system temp folder for
//! `cargo fuzz run TARGET FILE` (or this test) to replay.

#[allow(dead_code, clippy::unwrap_used)]
#[path = "../../fuzz/src/bodies.rs"]
mod bodies;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Text a parser finds interesting: numbers at the edges, brackets, separators, keys.
const TOKENS: &[&[u8]] = &[
    b"1e300",
    b"-1e300",
    b"1e9",
    b"-0",
    b"NaN",
    b"999999999999",
    b"0.5",
    b"[",
    b"]",
    b"{",
    b"}",
    b",",
    b"\"",
    b":",
    b"null",
    b"\n",
    b" ",
    b"<",
    b">",
    b"/>",
    b"\"angle\": 1e300",
    b"\"steps\": 4000000000",
    b"1 0 0 1 1\n",
    b"\"frame_inherit\": true",
    b"<object class=\"oripa.OriLineProxy\">",
];

fn mutate(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut data = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(data.len() + 1);
        match rng.below(7) {
            0 if !data.is_empty() => {
                let i = at.min(data.len() - 1);
                data[i] ^= 1 << rng.below(8);
            }
            1 => {
                let token = TOKENS[rng.below(TOKENS.len())];
                data.splice(at..at, token.iter().copied());
            }
            2 => {
                let end = (at + rng.below(64)).min(data.len());
                data.drain(at..end);
            }
            3 => {
                let end = (at + rng.below(256)).min(data.len());
                let copy = data[at..end].to_vec();
                data.splice(end..end, copy);
            }
            4 => data.truncate(at),
            5 if !data.is_empty() => {
                // A digit somewhere made much larger.
                if let Some(i) = (at..data.len()).find(|&i| data[i].is_ascii_digit()) {
                    data.splice(i..i, b"9999".iter().copied());
                }
            }
            _ => data.insert(at, rng.next() as u8),
        }
    }
    data
}

fn seeds(target: &bodies::Target) -> Vec<Vec<u8>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = Vec::new();
    for (dir, ext) in target.seeds {
        let Ok(entries) = std::fs::read_dir(root.join(dir)) else { continue };
        let mut paths: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        paths.sort();
        for p in paths.iter().filter(|p| p.extension().is_some_and(|e| e == *ext)) {
            out.extend(std::fs::read(p).ok());
        }
    }
    if out.is_empty() {
        // Ops (and a target whose corpus is missing): bytes from the generator.
        let mut rng = Rng(0x5eed);
        out.extend((0..8).map(|_| (0..60).map(|_| rng.next() as u8).collect::<Vec<u8>>()));
    }
    out
}

fn run(target: &bodies::Target, input: &[u8]) {
    if catch_unwind(AssertUnwindSafe(|| (target.body)(input))).is_err() {
        let path = std::env::temp_dir().join(format!("kamiori-fuzz-{}-crash", target.name));
        let _ = std::fs::write(&path, input);
        panic!("fuzz target `{}` panicked; its input is in {}", target.name, path.display());
    }
}

#[test]
fn every_fuzz_target_survives_its_seeds_and_their_mutations() {
    let mutations: usize = std::env::var("KAMIORI_FUZZ_MUTATIONS").ok().and_then(|n| n.parse().ok()).unwrap_or(600);
    for target in bodies::TARGETS {
        let seeds = seeds(target);
        seeds.iter().for_each(|s| run(target, s));
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ target.name.len() as u64);
        for _ in 0..mutations {
            let seed = &seeds[rng.below(seeds.len())];
            run(target, &mutate(seed, &mut rng));
        }
    }
}

#[test]
fn the_smoke_run_covers_every_target_the_fuzz_crate_builds() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/fuzz_targets");
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .expect("fuzz/fuzz_targets")
        .flatten()
        .filter_map(|e| e.path().file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    files.sort();
    let mut names: Vec<String> = bodies::TARGETS.iter().map(|t| t.name.to_string()).collect();
    names.sort();
    assert_eq!(files, names);
}
