//! Property: random sequences of named folds on random bases keep the flat state valid or refuse cleanly. Each
//! case starts from a plain square, a square folded in half, the preliminary base or the waterbomb base, and makes
//! up to four named folds (rabbit ears too) along random lines with random flaps. After every fold that is made, the model lies flat,
//! every face keeps its sheet shape, Maekawa and Kawasaki hold at every folded vertex and the layer order (the
//! faces' stack ranks) passes the flat-state checker; after every fold that is refused, the document is exactly
//! as it was.

mod common;

use std::sync::OnceLock;

use common::{check_flat_foldability, isometry_error, replay};
use kamiori_core::named::{FlapLayers, NamedLayers, ReverseKind, SinkKind};
use kamiori_core::{Document, Op, fold_file};
use proptest::prelude::*;

/// The bases a case starts from, replayed once.
fn bases() -> &'static [Document] {
    static BASES: OnceLock<Vec<Document>> = OnceLock::new();
    BASES.get_or_init(|| {
        let sample = |name: &str| {
            let path = format!("{}/../assets/scripts/{name}.json", env!("CARGO_MANIFEST_DIR"));
            replay(&std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}")))
        };
        let square = r#"{ "format": "kamiori-script", "version": 2, "paper": { "shape": "square" }, "steps": [] }"#;
        let half = r#"{ "format": "kamiori-script", "version": 2, "paper": { "shape": "square" }, "steps": [
            { "title": "Fold in half", "ops": [
                { "op": "valley", "from": [0, 0], "to": [1, 1], "at": [0.2, 0.8], "layers": "all" } ] } ] }"#;
        vec![replay(square), replay(half), sample("preliminary-base"), sample("waterbomb-base")]
    })
}

/// A fold drawn at random: its kind, a line (a point and an angle), `at`, the layers and a width.
#[derive(Clone, Debug)]
struct RandomFold {
    kind: u8,
    point: (f64, f64),
    angle: f64,
    at: (f64, f64),
    layers: u8,
    width: f64,
}

fn random_fold() -> impl Strategy<Value = RandomFold> {
    (0u8..10, (0.0..1.0f64, 0.0..1.0f64), 0.0..std::f64::consts::PI, (0.0..1.0f64, 0.0..1.0f64), 0u8..5, 0.02..0.3f64)
        .prop_map(|(kind, point, angle, at, layers, width)| RandomFold { kind, point, angle, at, layers, width })
}

/// The op of a random fold, its points placed in the model's top-view bounding box.
fn op_of(fold: &RandomFold, doc: &Document) -> Op {
    let (lo, hi) = doc.model().mesh.vertices().fold(([f64::MAX; 2], [f64::MIN; 2]), |(lo, hi), (_, v)| {
        ([lo[0].min(v.world.x), lo[1].min(v.world.y)], [hi[0].max(v.world.x), hi[1].max(v.world.y)])
    });
    let place = |(u, v): (f64, f64)| [lo[0] + u * (hi[0] - lo[0]), lo[1] + v * (hi[1] - lo[1])];
    let p = place(fold.point);
    let (from, to) = (p, [p[0] + fold.angle.cos(), p[1] + fold.angle.sin()]);
    let at = place(fold.at);
    let layers = match fold.layers {
        0 | 1 => FlapLayers::Named(NamedLayers::Flap),
        2 => FlapLayers::Named(NamedLayers::All),
        n => FlapLayers::Count(u32::from(n) - 2),
    };
    let width = fold.width * (hi[0] - lo[0]).max(hi[1] - lo[1]);
    match fold.kind {
        0 => Op::Valley { from, to, at, layers },
        1 => Op::Mountain { from, to, at, layers },
        2 => Op::Reverse { from, to, at, kind: ReverseKind::Inside },
        3 => Op::Reverse { from, to, at, kind: ReverseKind::Outside },
        4 => Op::Sink { from, to, at, kind: SinkKind::Open },
        5 => Op::Sink { from, to, at, kind: SinkKind::Closed },
        6 => Op::Pleat { from, to, at, width },
        7 => Op::Crimp { from, to, at, width, kind: ReverseKind::Inside },
        8 => Op::RabbitEar { at, corner: from, toward: to },
        _ => Op::Valley { from, to, at, layers: FlapLayers::Named(NamedLayers::All) },
    }
}

/// Flat, rigid, flat-foldable at every vertex, and a layer order the checker accepts.
fn assert_valid_flat_state(doc: &Document, op: &Op) {
    let mesh = &doc.model().mesh;
    assert!(mesh.vertices().all(|(_, v)| v.world.z.abs() < 1e-9), "{op:?}: the model lies flat");
    assert!(isometry_error(mesh) < 1e-9, "{op:?}: isometry error {}", isometry_error(mesh));
    mesh.validate().unwrap_or_else(|e| panic!("{op:?}: {e}"));
    check_flat_foldability(doc);
    let input = kamiori_core::named::flat_input(mesh);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let order = kamiori_core::flat::LayerOrder::from_pairs(
        kamiori_core::flat::overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, stacks[f] > stacks[g])),
    );
    kamiori_core::flat::check(&input, &order).unwrap_or_else(|e| panic!("{op:?}: the layer order: {e}"));
}

/// Applies `op`: made, the flat state is valid; refused, the reason is one line and the document as it was.
fn made_or_refused_cleanly(doc: &mut Document, op: Op) -> Result<(), TestCaseError> {
    let before = fold_file::to_fold(doc).to_string();
    match doc.apply(op.clone()) {
        Ok(_) => assert_valid_flat_state(doc, &op),
        Err(e) => {
            prop_assert!(!e.to_string().contains('\n'), "one line: {e}");
            prop_assert_eq!(fold_file::to_fold(doc).to_string(), before, "{:?} refused but changed the document", op);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x6e61_6d65),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_named_folds_keep_the_flat_state_valid_or_refuse_cleanly(
        base in 0usize..4,
        folds in prop::collection::vec(random_fold(), 1..5),
    ) {
        let mut doc = bases()[base].clone();
        for fold in &folds {
            let op = op_of(fold, &doc);
            made_or_refused_cleanly(&mut doc, op)?;
        }
    }
}

/// The squashed preliminary base (the frog base's first half) and the preliminary base, replayed once.
fn petal_bases() -> &'static [Document] {
    static BASES: OnceLock<Vec<Document>> = OnceLock::new();
    BASES.get_or_init(|| {
        ["squashed-preliminary-base", "preliminary-base"]
            .map(|name| {
                let path = format!("{}/../assets/scripts/{name}.json", env!("CARGO_MANIFEST_DIR"));
                replay(&std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}")))
            })
            .to_vec()
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 32,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7065_7461),
        ..ProptestConfig::default()
    })]

    /// Petal folds on the kites of the squashed preliminary base (flaps folded in half, lines across the whole kite
    /// or one half) and on the preliminary base's flaps, their lines' ends anywhere along the flap's upper edges (now
    /// and then just where the petal is flat-foldable), `at` anywhere near the lower point: each is made with a valid
    /// flat state or refused, one line, the document unchanged.
    #[test]
    fn random_petal_folds_keep_the_flat_state_valid_or_refuse_cleanly(
        base in 0usize..2,
        ends in (0.1..1.0f64, 0.1..1.0f64),
        exact in (any::<bool>(), any::<bool>()),
        half in any::<bool>(),
        at in (0.02..0.3f64, -0.15..0.15f64),
    ) {
        let mut doc = petal_bases()[base].clone();
        let world = |p: [f64; 2]| common::world_at(&doc, p).truncate();
        // The closed point, the lower point, and the two upper edges' far ends (the squash creases' ends, or the
        // preliminary base's side corners).
        let (centre, point) = (world([0.5, 0.5]), world([0.0, 0.0]));
        let (left, right) = if base == 0 { (world([0.7071067811865476, 0.0]), world([0.2928932188134524, 1.0])) }
            else { (world([0.5, 0.0]), world([0.0, 0.5])) };
        let flat = if base == 0 { std::f64::consts::FRAC_1_SQRT_2 } else { 2.0 - std::f64::consts::SQRT_2 };
        let along = |t: f64, exact: bool, end: glam::DVec2| centre + (end - centre) * if exact { flat } else { t };
        let from = along(ends.0, exact.0, left);
        let to = if half { (centre + point) * 0.5 } else { along(ends.1, exact.1, right) };
        let axis = (point - centre).normalize();
        let at = point - axis * (at.0 * (point - centre).length()) + axis.perp() * at.1 * 0.2;
        let op = Op::Petal { at: at.to_array(), from: from.to_array(), to: to.to_array() };
        made_or_refused_cleanly(&mut doc, op)?;
    }
}
