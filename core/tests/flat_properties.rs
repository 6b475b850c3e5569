//! Property: random flat folds give layer orders the checker accepts. A square is folded through all layers along
//! random lines (valley from the top or mountain from the bottom), which always gives a flat-foldable crease
//! pattern with M/V from the folding; `fold_flat` places it again, `solve` must find a state, and `check` must
//! accept it, as well as the state reached by preferring the other value for every pair. The folding itself gives a
//! third state, independent of the solver: the physical stack (a fold reverses the moving layers and lays them on
//! top, or beneath for a mountain); the checker must accept it and the solver must accept it pinned.
//!
//! The random search runs a fixed seed in CI; `PROPTEST_CASES=100000 cargo test --release --test flat_properties`
//! searches deeper. Cases it once found (near-parallel creases whose ends snap together) are kept as tests.

use glam::{DMat2, DVec2};
use kamiori_core::flat::{FlatInput, LayerOrder, SolveOptions, check, fold_flat, overlapping_pairs, solve};
use proptest::prelude::*;

/// A face while folding: its sheet polygon (counter-clockwise) and placement folded = m·sheet + t.
#[derive(Clone)]
struct Piece {
    sheet: Vec<DVec2>,
    m: DMat2,
    t: DVec2,
    flipped: bool,
    /// Height in the physical stack (higher is above), and whether it moves in the fold being made.
    rank: i64,
    moving: bool,
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

fn area(poly: &[DVec2]) -> f64 {
    (0..poly.len()).map(|i| cross(poly[i], poly[(i + 1) % poly.len()])).sum::<f64>() / 2.0
}

/// The parts of a convex polygon on the left and right of the line through p along d.
fn split(poly: &[DVec2], p: DVec2, d: DVec2) -> (Vec<DVec2>, Vec<DVec2>) {
    let (mut left, mut right) = (Vec::new(), Vec::new());
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sa, sb) = (cross(d, a - p), cross(d, b - p));
        if sa >= 0.0 {
            left.push(a);
        }
        if sa <= 0.0 {
            right.push(a);
        }
        if (sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0) {
            let x = a + (b - a) * (sa / (sa - sb));
            left.push(x);
            right.push(x);
        }
    }
    (left, right)
}

fn reflection(u: DVec2) -> DMat2 {
    DMat2::from_cols(
        DVec2::new(2.0 * u.x * u.x - 1.0, 2.0 * u.x * u.y),
        DVec2::new(2.0 * u.x * u.y, 2.0 * u.y * u.y - 1.0),
    )
}

/// A crease pattern from folding a unit square along each (point in the folded paper's box, angle, move left?,
/// valley?) in turn, or `None`
/// when a line misses the paper or passes too near a vertex (degenerate).
type Pattern = (Vec<DVec2>, Vec<Vec<usize>>, Vec<([usize; 2], char)>);

/// Also the height of every face in the stack the folding made.
fn fold_square(folds: &[(DVec2, f64, bool, bool)]) -> Option<(Pattern, Vec<i64>)> {
    let square = vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)];
    let mut pieces =
        vec![Piece { sheet: square, m: DMat2::IDENTITY, t: DVec2::ZERO, flipped: false, rank: 0, moving: false }];
    // Crease segments in sheet space with their assignment.
    let mut creases: Vec<(DVec2, DVec2, char)> = Vec::new();
    for &(at, angle, move_left, valley) in folds {
        // The line passes through `at` taken inside the folded paper's bounding box.
        let folded: Vec<DVec2> = pieces.iter().flat_map(|pc| pc.sheet.iter().map(|s| pc.m * *s + pc.t)).collect();
        let (lo, hi) =
            folded.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), q| (lo.min(*q), hi.max(*q)));
        let p = lo + (hi - lo) * at;
        let d = DVec2::new(angle.cos(), angle.sin());
        let near = folded.iter().any(|q| cross(d, *q - p).abs() < 0.005);
        if near {
            return None;
        }
        let r = reflection(d);
        let mut next = Vec::new();
        let mut crossed = false;
        for pc in &pieces {
            let inv = pc.m.inverse();
            let (ps, ds) = (inv * (p - pc.t), inv * d);
            let (mut l, mut rt) = split(&pc.sheet, ps, ds);
            // In sheet space the sides swap when the face is flipped.
            if pc.flipped {
                std::mem::swap(&mut l, &mut rt);
            }
            let (moving, staying) = if move_left { (l, rt) } else { (rt, l) };
            let moved = |sheet: Vec<DVec2>| Piece {
                sheet,
                m: r * pc.m,
                t: r * (pc.t - p) + p,
                flipped: !pc.flipped,
                rank: pc.rank,
                moving: true,
            };
            let keep = |sheet: Vec<DVec2>| Piece { sheet, moving: false, ..pc.clone() };
            // No vertex lies near the line, so a face is crossed iff it has corners on both sides.
            match (moving.len() >= 3, staying.len() >= 3) {
                (true, true) => {
                    crossed = true;
                    let on: Vec<DVec2> =
                        moving.iter().copied().filter(|q| staying.iter().any(|s| s.distance(*q) < 1e-12)).collect();
                    if on.len() != 2 {
                        return None;
                    }
                    // Valley from the top: a front-up layer's crease is a valley, a back-up one's a mountain.
                    let letter = if valley != pc.flipped { 'V' } else { 'M' };
                    creases.push((on[0], on[1], letter));
                    next.push(moved(moving));
                    next.push(keep(staying));
                }
                (true, false) => next.push(moved(pc.sheet.clone())),
                _ => next.push(keep(pc.sheet.clone())),
            }
        }
        if !crossed {
            return None;
        }
        // The moving layers turn over as a block: their order reverses, above the rest (valley) or below.
        let mut by_height: Vec<usize> = (0..next.len()).collect();
        by_height.sort_by_key(|&i| {
            let pc = &next[i];
            (pc.moving == valley, if pc.moving { -pc.rank } else { pc.rank })
        });
        for (height, &i) in by_height.iter().enumerate() {
            next[i].rank = height as i64;
        }
        pieces = next;
    }
    // `fold_flat` keeps face 0 where it lies on the sheet: seen from there, a turned-over stack is upside down.
    let sign = if pieces[0].flipped { -1 } else { 1 };
    let heights = pieces.iter().map(|pc| sign * pc.rank).collect();
    Some((pattern(&pieces, &creases), heights))
}

/// Shared vertices, faces and edges (M/V from the creases they lie on, B on the border).
fn pattern(pieces: &[Piece], creases: &[(DVec2, DVec2, char)]) -> Pattern {
    let mut vertices: Vec<DVec2> = Vec::new();
    let index = |p: DVec2, vertices: &mut Vec<DVec2>| {
        vertices.iter().position(|q| q.distance(p) < 1e-9).unwrap_or_else(|| {
            vertices.push(p);
            vertices.len() - 1
        })
    };
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for pc in pieces {
        let mut face: Vec<usize> = Vec::new();
        for &p in &pc.sheet {
            let v = index(p, &mut vertices);
            if face.last() != Some(&v) && face.first() != Some(&v) {
                face.push(v);
            }
        }
        if area(&face.iter().map(|&v| vertices[v]).collect::<Vec<_>>()) < 0.0 {
            face.reverse();
        }
        faces.push(face);
    }
    // A vertex of one face lying on a side of another (a T-junction) joins that side too.
    for f in 0..faces.len() {
        let mut i = 0;
        while i < faces[f].len() {
            let (a, b) = (faces[f][i], faces[f][(i + 1) % faces[f].len()]);
            let (pa, pb) = (vertices[a], vertices[b]);
            let inside = (0..vertices.len()).find(|&v| {
                v != a && v != b && {
                    let q = vertices[v];
                    let t = (q - pa).dot(pb - pa) / (pb - pa).length_squared();
                    t > 1e-9 && t < 1.0 - 1e-9 && cross(pb - pa, q - pa).abs() / (pb - pa).length() < 1e-9
                }
            });
            match inside {
                Some(v) => faces[f].insert(i + 1, v),
                None => i += 1,
            }
        }
    }
    let mut edges: Vec<([usize; 2], char)> = Vec::new();
    let mut count: std::collections::HashMap<(usize, usize), usize> = Default::default();
    for face in &faces {
        for i in 0..face.len() {
            let (a, b) = (face[i], face[(i + 1) % face.len()]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut keys: Vec<_> = count.into_iter().collect();
    keys.sort_unstable();
    for ((a, b), n) in keys {
        let mid = (vertices[a] + vertices[b]) / 2.0;
        let letter = if n == 1 {
            'B'
        } else {
            creases
                .iter()
                .find(|(p, q, _)| {
                    let t = (mid - *p).dot(*q - *p) / (*q - *p).length_squared();
                    (0.0..=1.0).contains(&t) && cross(*q - *p, mid - *p).abs() / (*q - *p).length() < 1e-7
                })
                .map_or('F', |c| c.2)
        };
        edges.push(([a, b], letter));
    }
    (vertices, faces, edges)
}

fn fold_step() -> impl Strategy<Value = (DVec2, f64, bool, bool)> {
    ((0.05f64..0.95, 0.05f64..0.95), 0.0f64..std::f64::consts::PI, any::<bool>(), any::<bool>())
        .prop_map(|((x, y), a, l, v)| (DVec2::new(x, y), a, l, v))
}

proptest! {
    // A fixed seed: CI checks the same 128 cases every run (a random seed once found an order with a pair left
    // unordered on a degenerate random pattern; see the README's flat-state section).
    #![proptest_config(ProptestConfig {
        cases: 128,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x666c_6174),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_flat_folds_solve_to_orders_the_checker_accepts(folds in prop::collection::vec(fold_step(), 1..7)) {
        folds_solve_and_check(&folds).map_err(TestCaseError::fail)?;
    }
}

/// Folds, solves and checks one sequence (see the module's doc); the first thing that fails, said.
fn folds_solve_and_check(folds: &[(DVec2, f64, bool, bool)]) -> Result<(), String> {
    let Some(((sheet, faces, edges), heights)) = fold_square(folds) else { return Ok(()) };
    let (folded, flipped) = fold_flat(&sheet, &faces, &edges, 0).map_err(|e| format!("does not fold flat: {e:?}"))?;
    let input = FlatInput::from_crease_pattern(folded, faces, flipped, &edges).map_err(|e| format!("input: {e:?}"))?;
    let physical =
        LayerOrder::from_pairs(overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, heights[f] > heights[g])));
    check(&input, &physical).map_err(|e| format!("the physical stack refused: {e}"))?;
    let pinned: Vec<(usize, usize, bool)> = physical.pairs().collect();
    solve(&input, &SolveOptions { fixed: &pinned, ..SolveOptions::default() })
        .map_err(|e| format!("the physical stack pinned does not solve: {e}"))?;
    let solution = solve(&input, &SolveOptions { max_states: 10_000, ..SolveOptions::default() })
        .map_err(|e| format!("a physically folded model has no layer order: {e}"))?;
    check(&input, &solution.order).map_err(|e| format!("first state refused: {e}"))?;
    let contrary = |f: usize, g: usize| solution.order.above(f, g).map(|a| !a);
    let other = solve(&input, &SolveOptions { prefer: &contrary, max_states: 1, ..SolveOptions::default() })
        .map_err(|e| format!("no contrary state: {e}"))?;
    check(&input, &other.order).map_err(|e| format!("contrary state refused: {e}"))?;
    let pinned: Vec<(usize, usize, bool)> = other.order.pairs().collect();
    let again = solve(&input, &SolveOptions { fixed: &pinned, ..SolveOptions::default() })
        .map_err(|e| format!("the contrary state pinned does not solve: {e}"))?;
    if again.states != 1 || again.order != other.order {
        return Err(format!("pinned to one state, the solver found {} or another", again.states));
    }
    Ok(())
}

/// Sequences a longer random search found before the arrangement and the checker were mended: a crossing near
/// the ends of two segments was dropped (a face lost its cells), a segment snapped short between the two sides of
/// a thin wedge made two creases at an angle look like one line (a false tortilla-tortilla), a transitivity triple
/// was pruned for a taco-tortilla that was itself dropped, and the checker asked slivers for an order.
#[test]
fn sequences_the_random_search_found_fold_solve_and_check() {
    let v = DVec2::new;
    let cases: [&[(DVec2, f64, bool, bool)]; 12] = [
        &[
            (v(0.35765239896449647, 0.9184700739632999), 0.0482310989704311, false, false),
            (v(0.4920229864761115, 0.2903709837729414), 1.1587479423455502, true, false),
            (v(0.4498373424300777, 0.2744808236356698), 2.833744264717082, false, false),
            (v(0.8293441201786234, 0.4888496676986169), 1.6947969580382607, false, false),
            (v(0.0942722917362758, 0.9054179497255318), 2.626960660916582, false, false),
        ],
        &[
            (v(0.14197642489832227, 0.7581390581368742), 2.588765475454474, true, true),
            (v(0.15858205793085003, 0.5101281959102604), 2.9463147470528632, false, true),
            (v(0.34125904097744647, 0.5200145269591891), 1.8182369370457456, false, false),
            (v(0.5972235592228458, 0.71946179174035), 2.9311062503753846, true, false),
        ],
        &[
            (v(0.66517938990943, 0.4802305126131919), 3.05769748468991, true, false),
            (v(0.4419224475184912, 0.05629019707797348), 2.9962659964463434, true, true),
            (v(0.09219721584545677, 0.5283902717314811), 0.18960914511726487, true, false),
            (v(0.11881583068780394, 0.7442619894088852), 3.0895254140163733, false, true),
            (v(0.6943952978962384, 0.5534946208889271), 2.1180854346922757, true, true),
        ],
        &[
            (v(0.22936242026131953, 0.3512654379932395), 1.6611388224532988, true, false),
            (v(0.871105934352252, 0.4422113355567021), 0.18106285042341408, true, true),
            (v(0.37357020584373074, 0.7586104190624671), 2.6003430911134595, false, false),
            (v(0.3319892828635592, 0.7400180671948519), 2.5957124292159106, false, false),
        ],
        &[
            (v(0.2996187477507873, 0.44874001065983093), 2.5568232010222016, true, false),
            (v(0.06535203535925359, 0.7533448828827326), 1.6653415441872936, false, true),
            (v(0.7173360833023137, 0.2687622391500636), 2.6783458010662464, true, false),
            (v(0.2009322198972855, 0.3112650597596925), 0.561983544215856, false, true),
        ],
        &[
            (v(0.08087825379829383, 0.3139443157222488), 3.0245505963916983, false, false),
            (v(0.7478512207843641, 0.6828380169414747), 0.17453685134181993, true, false),
            (v(0.09291861952663119, 0.11050270286930525), 0.36690243991877847, true, false),
            (v(0.7993199149901853, 0.17163595196059217), 2.8763478242692933, true, true),
        ],
        &[
            (v(0.37206975660771263, 0.32499068348890264), 2.2131394351903544, false, false),
            (v(0.5804224070140079, 0.5182582200162155), 1.5380772654118369, false, false),
            (v(0.45391109207887365, 0.3968958987457919), 3.104788561486495, true, true),
            (v(0.3172234457634328, 0.8061888975060545), 1.5339427208431553, true, true),
            (v(0.3915287568813489, 0.4679596868680889), 2.2325163277971853, false, false),
        ],
        &[
            (v(0.3863583418104039, 0.5483059610572187), 2.232521302233234, false, false),
            (v(0.08922850243890137, 0.8752435782742967), 0.41925640791401886, true, false),
            (v(0.14882051676302177, 0.9411610387079341), 2.260406461827098, true, true),
            (v(0.8803146852438948, 0.35396082837652615), 1.1346061956484739, true, true),
            (v(0.19602608459082516, 0.5924364546769867), 2.8227465903724367, false, false),
        ],
        &[
            (v(0.4925885804052409, 0.34714188193294615), 0.5974064184386287, false, true),
            (v(0.11180359540632695, 0.1797816891205966), 0.5022662367903243, false, false),
            (v(0.8372073364296222, 0.6602938386086266), 0.2231488875348091, false, true),
            (v(0.5438658406563538, 0.44209037799994827), 0.7603615670445028, false, false),
            (v(0.7816869907283661, 0.7324272263263443), 1.3336493180504034, false, false),
        ],
        &[
            (v(0.920015320817581, 0.9100692340503341), 1.8636556394774204, false, true),
            (v(0.6444952595500134, 0.2818613232548808), 2.924782868437038, true, false),
            (v(0.31011821336107337, 0.5661576453353411), 1.971330967786359, false, false),
            (v(0.4701390446141006, 0.3655408792525669), 2.9287636482183568, false, true),
        ],
        &[
            (v(0.6572001139740358, 0.25392249476251877), 2.930406981043518, false, false),
            (v(0.602290211839095, 0.37290778831048293), 0.4651764789910649, false, false),
            (v(0.8984702354113826, 0.7723597749698915), 0.0019920468436142517, false, false),
        ],
        &[
            (v(0.2874048198474341, 0.8576432298294155), 0.06813296028828701, false, true),
            (v(0.7481571080648896, 0.769950860646964), 1.4625405530201674, false, false),
            (v(0.5681021197387709, 0.4842128543272985), 1.084024632198564, false, false),
            (v(0.616643393049778, 0.5062252135735782), 1.6502045597779098, true, true),
            (v(0.06316624130505187, 0.6652761191343449), 1.4231303454411939, false, false),
        ],
    ];
    for (i, folds) in cases.iter().enumerate() {
        assert!(fold_square(folds).is_some(), "case {i} folds");
        if let Err(e) = folds_solve_and_check(folds) {
            panic!("case {i}: {e}");
        }
    }
}
