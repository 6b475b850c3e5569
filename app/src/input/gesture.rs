//! The gesture recognizer: a small state machine from pointer events to tool drags, pins and camera moves.
//!
//! The conventions of DESIGN.md section 7: one contact drives the active tool (a tap is a short drag that did
//! not move); a second finger that lands on paper while the first is down pins the paper there until it lifts;
//! a second finger on empty table turns the gesture into a two-finger camera move (pan, pinch zoom, twist to
//! orbit); the mouse's right button orbits, the middle one pans, the wheel zooms. While a pen draws, fingers are
//! ignored (the hand resting on the tablet).

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec2;

use super::pointer::{Button, Phase, PointerEvent, PointerId, PointerKind};

/// A contact that moves less than this many pixels from where it landed has not moved (a tap, or a still press).
pub const TAP_SLOP_PX: f64 = 10.0;
/// A contact that lifts within this many seconds without moving is a tap.
pub const TAP_MAX_S: f64 = 0.35;

/// What a tool drag is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToolPhase {
    Begin,
    Move,
    /// The contact lifted; `tap` when it neither moved nor stayed long.
    End {
        tap: bool,
    },
    /// The contact was taken away (or turned into a camera move): the tool must leave no trace.
    Cancel,
}

/// A tool drag by one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolGesture {
    pub phase: ToolPhase,
    pub pointer: PointerId,
    pub kind: PointerKind,
    pub pos_px: DVec2,
    pub pressure: f64,
    pub time_s: f64,
}

/// A finger holding the paper while another contact works.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PinGesture {
    Down { pointer: PointerId, pos_px: DVec2 },
    Up { pointer: PointerId },
    Cancel { pointer: PointerId },
}

/// One increment of a camera move, in screen pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CameraMove {
    /// Turn the view: x about the vertical, y tilts (pixels of drag).
    pub orbit_px: DVec2,
    /// Slide the view along with the contacts.
    pub pan_px: DVec2,
    /// Scale factor (> 1 zooms in) about `about_px`.
    pub zoom: f64,
    pub about_px: DVec2,
    /// Two-finger twist, radians, counter-clockwise on screen.
    pub twist_rad: f64,
}

/// A camera gesture. Between `Begin` and `End` or `Cancel` the moves belong together (a cancel restores the view).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraGesture {
    Begin,
    Move(CameraMove),
    End,
    Cancel,
}

/// What the recognizer makes of the pointer events.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gesture {
    Tool(ToolGesture),
    Pin(PinGesture),
    Camera(CameraGesture),
}

/// The contact that drives the tool.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Primary {
    id: PointerId,
    kind: PointerKind,
    start_px: DVec2,
    /// Where the contact is now (a second finger's camera move starts from here).
    last_px: DVec2,
    start_s: f64,
    moved: bool,
    started_on_paper: bool,
}

/// The recognizer's state: what the contacts down now are doing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Idle,
    Tool(Primary),
    TwoFinger { a: (PointerId, DVec2), b: (PointerId, DVec2) },
    MouseCamera { id: PointerId, button: Button, last_px: DVec2 },
}

/// Pointer events in, gestures out. Pins and ignored contacts live beside the state: a pin outlasts the drag it
/// began in, and an ignored contact stays ignored until it lifts.
#[derive(Debug)]
pub struct GestureRecognizer {
    state: State,
    pins: BTreeMap<PointerId, DVec2>,
    ignored: BTreeSet<PointerId>,
}

impl Default for GestureRecognizer {
    fn default() -> Self {
        Self { state: State::Idle, pins: BTreeMap::new(), ignored: BTreeSet::new() }
    }
}

impl GestureRecognizer {
    /// Whether nothing is down.
    pub fn is_idle(&self) -> bool {
        self.state == State::Idle && self.pins.is_empty() && self.ignored.is_empty()
    }

    /// Feeds one event; `on_paper` says whether a screen point lies over the paper.
    pub fn handle(&mut self, e: &PointerEvent, on_paper: &dyn Fn(DVec2) -> bool) -> Vec<Gesture> {
        if self.ignored.contains(&e.id) {
            if matches!(e.phase, Phase::Up | Phase::Cancel) {
                self.ignored.remove(&e.id);
            }
            return Vec::new();
        }
        if self.pins.contains_key(&e.id) {
            return self.pin_event(e);
        }
        let (next, out) = match (self.state, e.phase) {
            (State::Idle, Phase::Down) => self.start(e, on_paper),
            (State::Idle, _) => (State::Idle, Vec::new()),
            (State::Tool(p), _) if p.id == e.id => primary_event(p, e),
            (State::Tool(p), Phase::Down) => self.second_contact(p, e, on_paper),
            (State::TwoFinger { a, b }, _) if a.0 == e.id || b.0 == e.id => self.two_finger_event(a, b, e),
            (State::MouseCamera { id, button, last_px }, _) if id == e.id => mouse_camera_event(button, last_px, e),
            (state, Phase::Down) => {
                self.ignored.insert(e.id);
                (state, Vec::new())
            }
            (state, _) => (state, Vec::new()),
        };
        self.state = next;
        out
    }

    /// A wheel turn: a zoom about the cursor (`lines` > 0 zooms in).
    pub fn wheel(&mut self, pos_px: DVec2, lines: f64) -> Vec<Gesture> {
        let zoom = WHEEL_ZOOM_PER_LINE.powf(lines);
        vec![Gesture::Camera(CameraGesture::Move(CameraMove { zoom, about_px: pos_px, ..CameraMove::default() }))]
    }

    fn start(&mut self, e: &PointerEvent, on_paper: &dyn Fn(DVec2) -> bool) -> (State, Vec<Gesture>) {
        if e.kind == PointerKind::Mouse && e.button != Button::Primary {
            let state = State::MouseCamera { id: e.id, button: e.button, last_px: e.pos_px };
            return (state, vec![Gesture::Camera(CameraGesture::Begin)]);
        }
        let p = Primary {
            id: e.id,
            kind: e.kind,
            start_px: e.pos_px,
            last_px: e.pos_px,
            start_s: e.time_s,
            moved: false,
            started_on_paper: on_paper(e.pos_px),
        };
        (State::Tool(p), vec![tool(p, ToolPhase::Begin, e)])
    }

    /// Another contact lands while one drives the tool: a pin, a camera move, or nothing (palm, mouse).
    fn second_contact(
        &mut self,
        p: Primary,
        e: &PointerEvent,
        on_paper: &dyn Fn(DVec2) -> bool,
    ) -> (State, Vec<Gesture>) {
        let fingers = p.kind == PointerKind::Finger && e.kind == PointerKind::Finger;
        if !fingers {
            self.ignored.insert(e.id);
            return (State::Tool(p), Vec::new());
        }
        if on_paper(e.pos_px) {
            self.pins.insert(e.id, e.pos_px);
            return (State::Tool(p), vec![Gesture::Pin(PinGesture::Down { pointer: e.id, pos_px: e.pos_px })]);
        }
        if !p.started_on_paper || !p.moved {
            let cancel = Gesture::Tool(ToolGesture {
                phase: ToolPhase::Cancel,
                pointer: p.id,
                kind: p.kind,
                pos_px: e.pos_px,
                pressure: e.pressure,
                time_s: e.time_s,
            });
            // The camera moves from where both fingers are now: the first may have slid on the table before
            // the second landed (from its start, the first move would jump by that slide).
            let state = State::TwoFinger { a: (p.id, p.last_px), b: (e.id, e.pos_px) };
            return (state, vec![cancel, Gesture::Camera(CameraGesture::Begin)]);
        }
        self.ignored.insert(e.id);
        (State::Tool(p), Vec::new())
    }

    fn pin_event(&mut self, e: &PointerEvent) -> Vec<Gesture> {
        let gesture = match e.phase {
            Phase::Up => PinGesture::Up { pointer: e.id },
            Phase::Cancel => PinGesture::Cancel { pointer: e.id },
            Phase::Down | Phase::Move => return Vec::new(),
        };
        self.pins.remove(&e.id);
        vec![Gesture::Pin(gesture)]
    }

    fn two_finger_event(
        &mut self,
        a: (PointerId, DVec2),
        b: (PointerId, DVec2),
        e: &PointerEvent,
    ) -> (State, Vec<Gesture>) {
        let other = if a.0 == e.id { b.0 } else { a.0 };
        match e.phase {
            Phase::Move | Phase::Down => {
                let (na, nb) = if a.0 == e.id { ((a.0, e.pos_px), b) } else { (a, (b.0, e.pos_px)) };
                let mv = two_finger_move([a.1, b.1], [na.1, nb.1]);
                (State::TwoFinger { a: na, b: nb }, vec![Gesture::Camera(CameraGesture::Move(mv))])
            }
            Phase::Up => {
                self.ignored.insert(other);
                (State::Idle, vec![Gesture::Camera(CameraGesture::End)])
            }
            Phase::Cancel => {
                self.ignored.insert(other);
                (State::Idle, vec![Gesture::Camera(CameraGesture::Cancel)])
            }
        }
    }
}

/// Wheel zoom factor per line.
const WHEEL_ZOOM_PER_LINE: f64 = 1.1;

fn tool(p: Primary, phase: ToolPhase, e: &PointerEvent) -> Gesture {
    Gesture::Tool(ToolGesture {
        phase,
        pointer: p.id,
        kind: p.kind,
        pos_px: e.pos_px,
        pressure: e.pressure,
        time_s: e.time_s,
    })
}

fn primary_event(mut p: Primary, e: &PointerEvent) -> (State, Vec<Gesture>) {
    match e.phase {
        Phase::Down => (State::Tool(p), Vec::new()),
        Phase::Move => {
            p.moved |= (e.pos_px - p.start_px).length() > TAP_SLOP_PX;
            p.last_px = e.pos_px;
            (State::Tool(p), vec![tool(p, ToolPhase::Move, e)])
        }
        Phase::Up => {
            let tap = !p.moved && e.time_s - p.start_s <= TAP_MAX_S;
            (State::Idle, vec![tool(p, ToolPhase::End { tap }, e)])
        }
        Phase::Cancel => (State::Idle, vec![tool(p, ToolPhase::Cancel, e)]),
    }
}

fn mouse_camera_event(button: Button, last_px: DVec2, e: &PointerEvent) -> (State, Vec<Gesture>) {
    match e.phase {
        Phase::Down => (State::MouseCamera { id: e.id, button, last_px }, Vec::new()),
        Phase::Move => {
            let delta = e.pos_px - last_px;
            let mv = match button {
                Button::Middle => CameraMove { pan_px: delta, zoom: 1.0, ..CameraMove::default() },
                _ => CameraMove { orbit_px: delta, zoom: 1.0, ..CameraMove::default() },
            };
            let state = State::MouseCamera { id: e.id, button, last_px: e.pos_px };
            (state, vec![Gesture::Camera(CameraGesture::Move(mv))])
        }
        Phase::Up => (State::Idle, vec![Gesture::Camera(CameraGesture::End)]),
        Phase::Cancel => (State::Idle, vec![Gesture::Camera(CameraGesture::Cancel)]),
    }
}

/// Two contacts moved from `old` to `new`: the centroid pans, the spread zooms, the turn of the line between them
/// twists.
fn two_finger_move(old: [DVec2; 2], new: [DVec2; 2]) -> CameraMove {
    let (c0, c1) = ((old[0] + old[1]) / 2.0, (new[0] + new[1]) / 2.0);
    let (d0, d1) = (old[1] - old[0], new[1] - new[0]);
    let zoom = if d0.length() > 1.0 && d1.length() > 1.0 { d1.length() / d0.length() } else { 1.0 };
    // Screen y points down, so a counter-clockwise turn on screen is a negative angle in these coordinates.
    let twist_rad = if zoom != 1.0 || d0.length() > 1.0 { -d0.angle_to(d1) } else { 0.0 };
    CameraMove { orbit_px: DVec2::ZERO, pan_px: c1 - c0, zoom, about_px: c1, twist_rad }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(id: u64, kind: PointerKind, phase: Phase, x: f64, y: f64, t: f64) -> PointerEvent {
        PointerEvent {
            id: PointerId(id),
            kind,
            phase,
            button: Button::Primary,
            pos_px: DVec2::new(x, y),
            pressure: 1.0,
            time_s: t,
        }
    }
    fn finger(id: u64, phase: Phase, x: f64, y: f64, t: f64) -> PointerEvent {
        ev(id, PointerKind::Finger, phase, x, y, t)
    }
    /// Paper covers x < 500.
    fn paper(p: DVec2) -> bool {
        p.x < 500.0
    }

    #[test]
    fn a_short_still_contact_is_a_tap_and_a_moving_one_is_not() {
        let mut g = GestureRecognizer::default();
        g.handle(&finger(1, Phase::Down, 10.0, 10.0, 0.0), &paper);
        let up = g.handle(&finger(1, Phase::Up, 12.0, 10.0, 0.1), &paper);
        assert!(matches!(up[0], Gesture::Tool(ToolGesture { phase: ToolPhase::End { tap: true }, .. })));
        g.handle(&finger(2, Phase::Down, 10.0, 10.0, 1.0), &paper);
        g.handle(&finger(2, Phase::Move, 60.0, 10.0, 1.05), &paper);
        let up = g.handle(&finger(2, Phase::Up, 12.0, 10.0, 1.1), &paper);
        assert!(matches!(up[0], Gesture::Tool(ToolGesture { phase: ToolPhase::End { tap: false }, .. })));
        assert!(g.is_idle());
    }

    #[test]
    fn a_second_finger_on_paper_pins_until_it_lifts() {
        let mut g = GestureRecognizer::default();
        g.handle(&finger(1, Phase::Down, 10.0, 10.0, 0.0), &paper);
        let pin = g.handle(&finger(2, Phase::Down, 100.0, 10.0, 0.1), &paper);
        assert!(matches!(pin[0], Gesture::Pin(PinGesture::Down { .. })));
        assert!(g.handle(&finger(2, Phase::Move, 120.0, 10.0, 0.2), &paper).is_empty());
        g.handle(&finger(1, Phase::Up, 10.0, 10.0, 0.3), &paper);
        let up = g.handle(&finger(2, Phase::Up, 120.0, 10.0, 0.4), &paper);
        assert!(matches!(up[0], Gesture::Pin(PinGesture::Up { .. })));
        assert!(g.is_idle());
    }

    #[test]
    fn two_fingers_on_the_table_cancel_the_tool_and_move_the_camera() {
        let mut g = GestureRecognizer::default();
        g.handle(&finger(1, Phase::Down, 600.0, 100.0, 0.0), &paper);
        let out = g.handle(&finger(2, Phase::Down, 700.0, 100.0, 0.05), &paper);
        assert!(matches!(out[0], Gesture::Tool(ToolGesture { phase: ToolPhase::Cancel, .. })));
        assert_eq!(out[1], Gesture::Camera(CameraGesture::Begin));
        let out = g.handle(&finger(2, Phase::Move, 800.0, 100.0, 0.1), &paper);
        let [Gesture::Camera(CameraGesture::Move(mv))] = out.as_slice() else { panic!("{out:?}") };
        assert!((mv.zoom - 2.0).abs() < 1e-12, "spread doubled: {mv:?}");
        assert!((mv.pan_px - DVec2::new(50.0, 0.0)).length() < 1e-12);
        let out = g.handle(&finger(1, Phase::Up, 600.0, 100.0, 0.2), &paper);
        assert_eq!(out, vec![Gesture::Camera(CameraGesture::End)]);
        assert!(g.handle(&finger(2, Phase::Move, 900.0, 100.0, 0.3), &paper).is_empty(), "the rest is ignored");
        g.handle(&finger(2, Phase::Up, 900.0, 100.0, 0.4), &paper);
        assert!(g.is_idle());
    }

    #[test]
    fn a_pinch_after_the_first_finger_slid_on_the_table_starts_where_the_fingers_are() {
        let mut g = GestureRecognizer::default();
        g.handle(&finger(1, Phase::Down, 600.0, 100.0, 0.0), &paper);
        g.handle(&finger(1, Phase::Move, 640.0, 100.0, 0.05), &paper);
        let out = g.handle(&finger(2, Phase::Down, 840.0, 100.0, 0.1), &paper);
        assert_eq!(out[1], Gesture::Camera(CameraGesture::Begin));
        // The second finger moves out: the spread goes from 200 to 300 px, and nothing pans sideways but that.
        let out = g.handle(&finger(2, Phase::Move, 940.0, 100.0, 0.15), &paper);
        let [Gesture::Camera(CameraGesture::Move(mv))] = out.as_slice() else { panic!("{out:?}") };
        assert!((mv.zoom - 1.5).abs() < 1e-12, "spread 200 -> 300 px: {mv:?}");
        assert!((mv.pan_px - DVec2::new(50.0, 0.0)).length() < 1e-12, "{mv:?}");
    }

    #[test]
    fn a_twist_at_a_constant_spread_turns_without_zooming() {
        let mut g = GestureRecognizer::default();
        g.handle(&finger(1, Phase::Down, 600.0, 100.0, 0.0), &paper);
        g.handle(&finger(2, Phase::Down, 800.0, 100.0, 0.05), &paper);
        // The second finger swings a quarter turn about the first: counter-clockwise on screen (y down).
        let out = g.handle(&finger(2, Phase::Move, 600.0, -100.0, 0.1), &paper);
        let [Gesture::Camera(CameraGesture::Move(mv))] = out.as_slice() else { panic!("{out:?}") };
        assert!((mv.zoom - 1.0).abs() < 1e-12, "{mv:?}");
        assert!((mv.twist_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{mv:?}");
    }

    #[test]
    fn fingers_are_ignored_while_the_pen_draws() {
        let mut g = GestureRecognizer::default();
        g.handle(&ev(1, PointerKind::Pen, Phase::Down, 10.0, 10.0, 0.0), &paper);
        assert!(g.handle(&finger(2, Phase::Down, 100.0, 10.0, 0.1), &paper).is_empty());
        assert!(g.handle(&finger(2, Phase::Up, 100.0, 10.0, 0.2), &paper).is_empty());
        let out = g.handle(&ev(1, PointerKind::Pen, Phase::Move, 50.0, 10.0, 0.3), &paper);
        assert!(matches!(out[0], Gesture::Tool(ToolGesture { phase: ToolPhase::Move, kind: PointerKind::Pen, .. })));
    }

    #[test]
    fn the_right_mouse_button_orbits() {
        let mut g = GestureRecognizer::default();
        let mut down = ev(9, PointerKind::Mouse, Phase::Down, 10.0, 10.0, 0.0);
        down.button = Button::Secondary;
        assert_eq!(g.handle(&down, &paper), vec![Gesture::Camera(CameraGesture::Begin)]);
        let mut mv = down;
        mv.phase = Phase::Move;
        mv.pos_px = DVec2::new(30.0, 15.0);
        let out = g.handle(&mv, &paper);
        let [Gesture::Camera(CameraGesture::Move(m))] = out.as_slice() else { panic!("{out:?}") };
        assert_eq!(m.orbit_px, DVec2::new(20.0, 5.0));
    }
}
