//! The axiom tool (a pen tool): tap the points and then the edges a Huzita–Justin axiom needs (points snap to
//! vertices, midpoints and edges; an edge tap takes the nearest edge or crease on the screen), see every line the
//! axiom gives across the paper, and tap one to crease along it (`Op::Crease` with `axiom`).

use glam::{DVec2, DVec3};
use kamiori_core::geometry::axioms::axiom_inputs;
use kamiori_core::{FoldLine, Op};

use super::crease_tool::{CREASE_STEP_TITLE, planned_creases};
use super::snap::{SNAP_RADIUS_PX, snap_start};
use super::{CommitKind, Preview, Tool, ToolCommand, ToolContext, screen_distance_to_segment, xy};
use crate::input::{ToolGesture, ToolPhase};
use crate::view::cast;

/// The axiom tool's state: what has been tapped for which axiom, and the lines on offer once all is tapped.
#[derive(Clone, Debug, PartialEq)]
pub struct AxiomTool {
    /// 1 to 7.
    pub axiom: u8,
    /// World (x, y) of the points tapped so far.
    pub points: Vec<[f64; 2]>,
    /// The edges tapped so far, by their world (x, y) ends.
    pub lines: Vec<[[f64; 2]; 2]>,
    /// Every line the axiom gives, once its points and lines are all tapped, with the stroke across the paper.
    pub solutions: Vec<(FoldLine, [DVec2; 2])>,
}

impl Default for AxiomTool {
    fn default() -> Self {
        Self::new(1)
    }
}

impl AxiomTool {
    pub fn new(axiom: u8) -> Self {
        Self { axiom, points: Vec::new(), lines: Vec::new(), solutions: Vec::new() }
    }

    /// This tool, starting over if it was collecting for another axiom.
    pub fn for_axiom(self, axiom: u8) -> Self {
        if self.axiom == axiom { self } else { Self::new(axiom) }
    }

    /// What the next tap should pick, in words.
    pub fn prompt(&self) -> String {
        let (points, lines) = axiom_inputs(self.axiom).unwrap_or_default();
        if !self.solutions.is_empty() {
            return format!("Axiom {}: tap one of the {} lines shown to crease it.", self.axiom, self.solutions.len());
        }
        if self.points.len() < points {
            format!("Axiom {}: tap point {} of {points}.", self.axiom, self.points.len() + 1)
        } else {
            format!("Axiom {}: tap edge {} of {lines}.", self.axiom, self.lines.len() + 1)
        }
    }

    /// One gesture event in (it acts on taps), the next state and the commands out.
    fn step(mut self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        let ToolPhase::End { tap: true } = g.phase else { return (self, Vec::new()) };
        if !self.solutions.is_empty() {
            return self.take_solution(g.pos_px, cx);
        }
        let (points, lines) = axiom_inputs(self.axiom).unwrap_or_default();
        let mesh = &cx.model.mesh;
        if self.points.len() < points {
            let Some(hit) = cast(mesh, cx.view, g.pos_px) else {
                return (self, vec![ToolCommand::Message("Tap on or near the paper to pick a point.".into())]);
            };
            self.points.push(xy(snap_start(mesh, cx.view, g.pos_px, hit.world).world));
        } else {
            let nearest = mesh
                .edges()
                .map(|(_, e)| e.ends.map(|v| mesh.vertex(v).world))
                .map(|[a, b]| ([a, b], screen_distance_to_segment(cx.view, a, b, g.pos_px)))
                .filter(|(_, d)| *d <= SNAP_RADIUS_PX)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some(([a, b], _)) = nearest else {
                return (self, vec![ToolCommand::Message("Tap an edge or a crease of the paper.".into())]);
            };
            self.lines.push([xy(a), xy(b)]);
        }
        if self.points.len() < points || self.lines.len() < lines {
            let (prompt, preview) = (self.prompt(), self.preview(cx));
            return (self, vec![ToolCommand::Preview(Box::new(preview)), ToolCommand::Message(prompt)]);
        }
        let found = cx.model.axiom_lines(
            u64::from(self.axiom),
            &self.points.iter().map(|&p| DVec2::from(p)).collect::<Vec<_>>(),
            &self.lines.iter().map(|&[a, b]| [DVec2::from(a), DVec2::from(b)]).collect::<Vec<_>>(),
        );
        match found {
            Ok(lines) => {
                self.solutions = lines.into_iter().map(|l| (l, cx.model.across_paper(&l))).collect();
                let prompt = self.prompt();
                let preview = self.preview(cx);
                (self, vec![ToolCommand::Preview(Box::new(preview)), ToolCommand::Message(prompt)])
            }
            Err(e) => {
                let axiom = self.axiom;
                let message = format!("{e}; tap again to start over.");
                (Self::new(axiom), vec![ToolCommand::Preview(Box::default()), ToolCommand::Message(message)])
            }
        }
    }

    /// A tap while the lines are shown: the nearest within reach is creased; elsewhere starts over.
    fn take_solution(self, pos_px: DVec2, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        let at = |p: DVec2| DVec3::new(p.x, p.y, 0.0);
        let nearest = self
            .solutions
            .iter()
            .enumerate()
            .map(|(i, (_, [a, b]))| (i, screen_distance_to_segment(cx.view, at(*a), at(*b), pos_px)))
            .filter(|(_, d)| *d <= SNAP_RADIUS_PX)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let fresh = Self::new(self.axiom);
        let mut out = vec![ToolCommand::Preview(Box::default())];
        let Some((solution, _)) = nearest else {
            out.push(ToolCommand::Message(format!("No line there: axiom {} starts over.", self.axiom)));
            return (fresh, out);
        };
        let op = Op::axiom_crease(u64::from(self.axiom), self.points, self.lines, solution, cx.layers);
        out.push(ToolCommand::Commit { ops: vec![op], title: CREASE_STEP_TITLE.into(), kind: CommitKind::Crease });
        (fresh, out)
    }

    /// Markers on the tapped points and edge ends, and every solution's creases.
    pub fn preview(&self, cx: &ToolContext) -> Preview {
        let at = |p: [f64; 2]| DVec3::new(p[0], p[1], 0.0);
        let mut snap_markers: Vec<DVec3> = self.points.iter().map(|&p| at(p)).collect();
        snap_markers.extend(self.lines.iter().flat_map(|l| l.map(at)));
        let cut_preview = self
            .solutions
            .iter()
            .flat_map(|(_, [a, b])| planned_creases(cx.model, at(a.to_array()), at(b.to_array()), cx.layers))
            .collect();
        Preview { cut_preview, snap_markers, ..Preview::default() }
    }
}

impl Tool for AxiomTool {
    /// Works the axiom the app has chosen (a new choice starts over), one gesture event at a time.
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        self.for_axiom(cx.axiom).step(g, cx)
    }
}
