//! Property tests: invariants that any sequence of creases and folds must keep.

mod common;

use common::*;
use kamiori_core::{Document, Layers, Op, PaperSpec};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn point() -> impl Strategy<Value = [f64; 2]> {
    (-0.2f64..1.2, -0.2f64..1.2).prop_map(|(x, y)| [x, y])
}

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![Just(180.0), Just(-180.0), Just(90.0), Just(-90.0), -179.0f64..179.0]
}

fn layers() -> impl Strategy<Value = Layers> {
    prop_oneof![Just(Layers::All), Just(Layers::Top)]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        3 => (point(), point(), layers()).prop_map(|(from, to, layers)| Op::crease(from, to, layers)),
        3 => (point(), angle(), layers()).prop_map(|(at, angle, layers)| Op::Fold { at, angle, axis: None, layers, unfold: false }),
        1 => Just(Op::TurnOver { axis: kamiori_core::TurnAxis::Vertical }),
        1 => (-180.0f64..180.0).prop_map(|degrees| Op::RotateModel { degrees }),
    ]
}

/// 64 cases from a fixed seed keep CI repeatable; `PROPTEST_CASES=5000 PROPTEST_RNG_SEED=<n>` explores further.
fn config() -> ProptestConfig {
    let env = |key: &str| std::env::var(key).ok().and_then(|v| v.parse::<u64>().ok());
    ProptestConfig {
        cases: env("PROPTEST_CASES").map_or(64, |c| c as u32),
        rng_seed: RngSeed::Fixed(env("PROPTEST_RNG_SEED").unwrap_or(0x6b61_6d69)),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn cuts_keep_the_mesh_valid_and_the_area_whole(strokes in prop::collection::vec((point(), point()), 1..12)) {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for (from, to) in strokes {
            let faces = doc.model().mesh.face_count();
            if doc.apply(crease(from, to)).is_ok() {
                prop_assert!(doc.model().mesh.face_count() >= faces);
            }
            doc.model().mesh.validate().map_err(|e| TestCaseError::fail(e.to_string()))?;
        }
    }

    #[test]
    fn any_op_sequence_keeps_faces_rigid_planar_and_finite(ops in prop::collection::vec(op(), 1..14)) {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for op in ops {
            let before = doc.model().mesh.world_positions();
            let script_before = doc.script().clone();
            match doc.apply(op) {
                Ok(_) => {
                    let mesh = &doc.model().mesh;
                    mesh.validate().map_err(|e| TestCaseError::fail(e.to_string()))?;
                    prop_assert!(isometry_error(mesh) < 1e-6 * mesh.size(), "isometry {}", isometry_error(mesh));
                    prop_assert!(planarity_error(mesh) < 1e-9, "planarity {}", planarity_error(mesh));
                    prop_assert!(mesh.world_positions().iter().all(|p| p.is_finite()));
                    // Apply then undo is the identity.
                    let mut undone = doc.clone();
                    prop_assert!(undone.undo());
                    prop_assert_eq!(undone.model().mesh.world_positions(), before);
                    prop_assert_eq!(undone.script().steps.iter().map(|s| s.ops.len()).sum::<usize>(),
                                    script_before.steps.iter().map(|s| s.ops.len()).sum::<usize>());
                }
                Err(_) => {
                    prop_assert_eq!(doc.model().mesh.world_positions(), before);
                    prop_assert_eq!(doc.script(), &script_before);
                }
            }
        }
        // Replaying the history reproduces the state exactly.
        let replayed = Document::from_script(doc.script()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(replayed.model().mesh.world_positions(), doc.model().mesh.world_positions());
    }

    #[test]
    fn drags_keep_faces_rigid(at in point(), to in (-0.5f64..1.5, -0.5f64..1.5, -1.0f64..1.0), pin in point()) {
        let mut doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), crease([0.5, 0.0], [0.5, 1.0])]);
        let _ = doc.apply(Op::Pin { at: pin });
        if doc.apply(Op::Drag { at, to: [to.0, to.1, to.2] }).is_ok() {
            let mesh = &doc.model().mesh;
            prop_assert!(isometry_error(mesh) < 1e-6, "isometry {}", isometry_error(mesh));
            prop_assert!(mesh.world_positions().iter().all(|p| p.is_finite()));
        }
    }
}
