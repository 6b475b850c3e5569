//! The monkey test: random pointer gestures (pen strokes, finger drags and taps, two fingers pinning or moving
//! the camera, mouse drags with any button, cancels midway, the wheel) through the app's real input pipeline
//! (recognizer, tools, document), headless, with the mesh invariants (`Mesh::validate`) checked after every
//! gesture, on the document's model and on the one the frame would draw.
//!
//! `KAMIORI_MONKEY_GESTURES` sets the count (default 1,500, seconds in a debug build; 10,000 is the full run, see
//! README.md). The gestures come from a fixed seed (`KAMIORI_MONKEY_SEED` picks another), so a failure replays.

use glam::{DVec2, DVec3};
use kamiori_core::{Document, PaperSpec};

use crate::app_state::AppState;
use crate::input::{Button, CanvasInput, Phase, PointerEvent, PointerId, PointerKind};
use crate::view::ScreenView;

const VIEWPORT: [u32; 2] = [1000, 800];
/// A fresh sheet after this many gestures, so the model stays the size a person makes in one sitting.
const GESTURES_PER_SHEET: usize = 60;

/// xorshift64*: deterministic, no crate.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    /// A world point on or near the sheet (the unit square), sometimes well off it.
    fn point(&mut self) -> DVec2 {
        let spread = if self.below(8) == 0 { 3.0 } else { 1.4 };
        DVec2::new(self.unit(), self.unit()) * spread - DVec2::splat((spread - 1.0) / 2.0)
    }
}

/// Plays gestures into one app, keeping the clock and the contacts' ids.
struct Monkey {
    app: AppState,
    rng: Rng,
    time_s: f64,
}

impl Monkey {
    fn px(&self, w: DVec2) -> DVec2 {
        self.app.view.project(DVec3::new(w.x, w.y, 0.0))
    }

    fn send(&mut self, id: u64, kind: PointerKind, button: Button, phase: Phase, at: DVec2) {
        self.time_s += if self.rng.below(20) == 0 { 0.6 } else { 0.016 };
        let pos_px = self.px(at);
        let pressure = self.rng.unit();
        let e = PointerEvent { id: PointerId(id), kind, phase, button, pos_px, pressure, time_s: self.time_s };
        self.app.handle(CanvasInput::Pointer(e));
    }

    /// One contact from `from` to `to` in a few moves; lifted, or cancelled midway one time in ten.
    fn stroke(&mut self, id: u64, kind: PointerKind, button: Button, from: DVec2, to: DVec2) {
        self.send(id, kind, button, Phase::Down, from);
        let moves = 1 + self.rng.below(10);
        let cancel_at = (self.rng.below(10) == 0).then(|| self.rng.below(moves));
        for i in 1..=moves {
            if cancel_at == Some(i) {
                self.send(id, kind, button, Phase::Cancel, from);
                return;
            }
            self.send(id, kind, button, Phase::Move, from.lerp(to, i as f64 / moves as f64));
        }
        self.send(id, kind, button, Phase::Up, to);
    }

    /// Two contacts down together: the second held (a pin on paper, a pinch on the table) or moving too.
    fn two_fingers(&mut self, kind2: PointerKind) {
        let (a, b, a_to, b_to) = (self.rng.point(), self.rng.point(), self.rng.point(), self.rng.point());
        let both_move = self.rng.below(2) == 0;
        self.send(1, PointerKind::Finger, Button::Primary, Phase::Down, a);
        self.send(2, kind2, Button::Primary, Phase::Down, b);
        let moves = 1 + self.rng.below(8);
        for i in 1..=moves {
            let f = i as f64 / moves as f64;
            self.send(1, PointerKind::Finger, Button::Primary, Phase::Move, a.lerp(a_to, f));
            if both_move {
                self.send(2, kind2, Button::Primary, Phase::Move, b.lerp(b_to, f));
            }
        }
        let b_end = if both_move { b_to } else { b };
        let cancel = self.rng.below(10) == 0;
        let (end1, end2) = if cancel { (Phase::Cancel, Phase::Cancel) } else { (Phase::Up, Phase::Up) };
        if self.rng.below(2) == 0 {
            self.send(1, PointerKind::Finger, Button::Primary, end1, a_to);
            self.send(2, kind2, Button::Primary, end2, b_end);
        } else {
            self.send(2, kind2, Button::Primary, end2, b_end);
            self.send(1, PointerKind::Finger, Button::Primary, end1, a_to);
        }
    }

    fn gesture(&mut self) -> &'static str {
        let (from, to) = (self.rng.point(), self.rng.point());
        match self.rng.below(9) {
            0 | 1 => {
                self.stroke(1, PointerKind::Pen, Button::Primary, from, to);
                "pen stroke"
            }
            2 | 3 => {
                self.stroke(1, PointerKind::Finger, Button::Primary, from, to);
                "finger drag"
            }
            4 => {
                self.send(1, PointerKind::Finger, Button::Primary, Phase::Down, from);
                self.send(1, PointerKind::Finger, Button::Primary, Phase::Up, from);
                "tap"
            }
            5 => {
                self.two_fingers(PointerKind::Finger);
                "two fingers"
            }
            6 => {
                self.two_fingers(PointerKind::Pen);
                "finger and pen"
            }
            7 => {
                let button = [Button::Primary, Button::Secondary, Button::Middle][self.rng.below(3) as usize];
                self.stroke(u64::MAX - 8, PointerKind::Mouse, button, from, to);
                "mouse drag"
            }
            _ => {
                let pos_px = self.px(from);
                let lines = self.rng.unit() * 6.0 - 3.0;
                self.app.handle(CanvasInput::Wheel { pos_px, lines });
                "wheel"
            }
        }
    }
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn fresh_sheet() -> AppState {
    let doc = Document::new(PaperSpec::default()).expect("a square sheet");
    AppState::new(doc, VIEWPORT, [DVec2::new(200.0, 0.0), DVec2::new(1000.0, 800.0)])
}

#[test]
fn random_gestures_keep_the_mesh_valid() {
    let count = env_number("KAMIORI_MONKEY_GESTURES", 1_500) as usize;
    let seed = env_number("KAMIORI_MONKEY_SEED", 0x6d6f_6e6b_6579) | 1;
    let mut monkey = Monkey { app: fresh_sheet(), rng: Rng(seed), time_s: 0.0 };
    let mut committed = 0usize;
    for n in 1..=count {
        if n % GESTURES_PER_SHEET == 0 {
            monkey.app = fresh_sheet();
        }
        let revision = monkey.app.doc_revision();
        let what = monkey.gesture();
        committed += usize::from(monkey.app.doc_revision() != revision);
        let checks = [
            ("document", monkey.app.doc().model().mesh.validate()),
            ("drawn", { monkey.app.display_model().mesh.validate() }),
        ];
        for (which, result) in checks {
            if let Err(e) = result {
                panic!("gesture {n} ({what}, seed {seed}): the {which} mesh broke: {e}");
            }
        }
        assert!(!monkey.app.busy(), "gesture {n} ({what}, seed {seed}): a contact is still down after every lift");
    }
    eprintln!("monkey: {count} gestures (seed {seed}), {committed} changed the document, the mesh valid after each");
    // The gestures reached the document (a monkey that never folds checks nothing).
    assert!(committed > count / 20, "only {committed} of {count} gestures changed the document");
}
