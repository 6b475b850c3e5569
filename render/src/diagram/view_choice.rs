//! The side a diagram step is seen from: the step's own `view` when it sets one, else the side from which the paper
//! the step moves is seen. The side the step before was seen from is kept while it shows enough of that paper (a
//! reader follows a sequence seen from one side best); a step seen from another side than the one before it, with
//! no turn over of its own between them, gets the turn-over symbol on the step before.
//!
//! What moves is found on the sheet, not by mesh ids (a step's creases split the faces): points spread over every
//! face of the model after the step, each mapped to the world before and after it; a point that moved is paper the
//! step moves. It is seen from a side when the nearest face over it, from that side, is paper that moves too.

use glam::DVec2;
use kamiori_core::geom::in_convex;
use kamiori_core::{FaceId, Mesh, Model};

use super::View;
use super::scene::draw_order;

/// A point of the sheet that moved less than this (times the sheet size) stayed.
const STAYED: f64 = 1e-6;
/// The sample points of a face: its centre and the points this far from it toward each corner.
const TOWARD_CORNER: f64 = 0.7;
/// The side the step before was seen from is kept while at least this fraction of what moves is seen from it.
const KEEP_SEEN: f64 = 0.25;

/// The side to see a step from that sets no view: `before` and `after` are the models round the step, `previous`
/// the side the step before was seen from. `None` when the step moves no paper (the previous side is kept).
pub fn chosen_view(before: &Model, after: &Model, thickness: f64, previous: View) -> Option<View> {
    let samples = moved_samples(&before.mesh, &after.mesh);
    if samples.is_empty() {
        return None;
    }
    let other = match previous {
        View::Top => View::Bottom,
        View::Bottom => View::Top,
    };
    let kept = seen_fraction(before, thickness, &samples, previous);
    if kept >= KEEP_SEEN {
        return Some(previous);
    }
    Some(if seen_fraction(before, thickness, &samples, other) > kept { other } else { previous })
}

/// The sheet points, spread over the faces of `after`, that the step from `before` to `after` moved.
fn moved_samples(before: &Mesh, after: &Mesh) -> Vec<DVec2> {
    let size = after.size().max(f64::MIN_POSITIVE);
    let maps: Vec<_> = before.face_ids().map(|f| (before.face_sheet(f), before.face_map(f))).collect();
    let mut moved = Vec::new();
    for f in after.face_ids() {
        let Some(map_after) = after.face_map(f) else { continue };
        for p in face_samples(&after.face_sheet(f)) {
            let Some(map_before) = maps.iter().find(|(sheet, _)| in_convex(sheet, p, 1e-9 * size)).and_then(|m| m.1)
            else {
                continue;
            };
            if (map_after.world_of(p) - map_before.world_of(p)).length() > STAYED * size {
                moved.push(p);
            }
        }
    }
    moved
}

/// A face's centre (the mean of its corners) and the points [`TOWARD_CORNER`] of the way from it to each corner.
fn face_samples(corners: &[DVec2]) -> Vec<DVec2> {
    if corners.is_empty() {
        return Vec::new();
    }
    let centre = corners.iter().copied().sum::<DVec2>() / corners.len() as f64;
    std::iter::once(centre).chain(corners.iter().map(|&c| centre + (c - centre) * TOWARD_CORNER)).collect()
}

/// The fraction of the sheet points `samples` (paper the step moves) that `model`, seen from `view`, shows: the
/// nearest face over a point's place is a face holding paper that moves.
fn seen_fraction(model: &Model, thickness: f64, samples: &[DVec2], view: View) -> f64 {
    let mesh = &model.mesh;
    let eps = 1e-9 * mesh.size();
    let sheets: Vec<Vec<DVec2>> = mesh.face_ids().map(|f| mesh.face_sheet(f)).collect();
    let worlds: Vec<Vec<DVec2>> =
        mesh.face_ids().map(|f| mesh.face_world(f).iter().map(|w| w.truncate()).collect()).collect();
    let face_of = |p: DVec2| sheets.iter().position(|s| in_convex(s, p, eps));
    // Each face's place from far to near, and whether it holds paper that moves.
    let mut nearness = vec![0usize; sheets.len()];
    for (rank, i) in draw_order(model, thickness, view).into_iter().enumerate() {
        nearness[i] = rank;
    }
    let mut moving = vec![false; sheets.len()];
    let places: Vec<Option<DVec2>> = samples
        .iter()
        .map(|&p| {
            let f = face_of(p)?;
            moving[f] = true;
            Some(mesh.face_map(FaceId::from_index(f))?.world_of(p).truncate())
        })
        .collect();
    let seen = places
        .iter()
        .flatten()
        .filter(|&&place| {
            // Strictly inside (a neighbour sharing the edge a point lies near does not cover it).
            let nearest =
                (0..worlds.len()).filter(|&i| in_convex(&worlds[i], place, -eps)).max_by_key(|&i| nearness[i]);
            nearest.is_some_and(|i| moving[i])
        })
        .count();
    seen as f64 / samples.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::{Document, Script};

    const HALF: &str =
        r#"{"title": "half", "ops": [{"op": "valley", "from": [0, 0.5], "to": [1, 0.5], "at": [0.5, 0.9]}]}"#;
    const TURN: &str = r#"{"title": "turn", "ops": [{"op": "turn_over"}]}"#;
    /// One layer's lower right corner folded in (over the layer under it).
    const CORNER: &str = r#"{"title": "corner", "ops": [{"op": "valley", "from": [0.6, 0], "to": [1, 0.4], "at": [0.9, 0.1], "layers": 1}]}"#;

    /// The model the steps leave.
    fn model(steps: &[&str]) -> Model {
        let text = format!(
            r#"{{"format": "kamiori-script", "version": 2, "paper": {{"shape": "square"}}, "steps": [{}]}}"#,
            steps.join(", ")
        );
        Document::from_script(&Script::parse(&text).expect("parses")).expect("folds").model().clone()
    }

    #[test]
    fn a_fold_of_the_front_layer_is_seen_from_the_top() {
        let (before, after) = (model(&[HALF]), model(&[HALF, CORNER]));
        assert!(!moved_samples(&before.mesh, &after.mesh).is_empty());
        assert_eq!(chosen_view(&before, &after, 0.0, View::Top), Some(View::Top));
    }

    #[test]
    fn a_fold_of_the_back_layer_is_seen_from_the_bottom_and_kept_from_there() {
        // Turned over, the corner folded, turned back: the back layer's corner folded under the front one.
        let (before, after) = (model(&[HALF]), model(&[HALF, TURN, CORNER, TURN]));
        let moved = moved_samples(&before.mesh, &after.mesh);
        assert!(!moved.is_empty());
        assert_eq!(seen_fraction(&before, 0.0, &moved, View::Top), 0.0, "the front layer hides it");
        assert_eq!(seen_fraction(&before, 0.0, &moved, View::Bottom), 1.0);
        assert_eq!(chosen_view(&before, &after, 0.0, View::Top), Some(View::Bottom));
        assert_eq!(chosen_view(&before, &after, 0.0, View::Bottom), Some(View::Bottom));
    }

    #[test]
    fn a_step_that_moves_nothing_keeps_the_side() {
        let crease = r#"{"title": "crease", "ops": [{"op": "crease", "from": [0, 0.5], "to": [1, 0.5]}]}"#;
        assert_eq!(chosen_view(&model(&[]), &model(&[crease]), 0.0, View::Top), None);
    }

    #[test]
    fn a_single_layer_is_seen_from_the_side_it_was_seen_from() {
        let mountain =
            r#"{"title": "m", "ops": [{"op": "mountain", "from": [0, 0.5], "to": [1, 0.5], "at": [0.5, 0.9]}]}"#;
        let (before, after) = (model(&[]), model(&[mountain]));
        assert_eq!(chosen_view(&before, &after, 0.0, View::Top), Some(View::Top));
        assert_eq!(chosen_view(&before, &after, 0.0, View::Bottom), Some(View::Bottom));
    }
}
