//! Pointer events: fingers, pens and the mouse as one stream, and their translation from winit's events.
//!
//! Screen space: physical pixels of the window, origin at the top left, y down (`pos_px`).

use std::collections::BTreeMap;

use glam::DVec2;
use winit::event::{ElementState, Force, MouseButton, MouseScrollDelta, TouchPhase, WindowEvent};

/// Which kind of contact made a pointer event.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointerKind {
    Finger,
    Pen,
    Mouse,
}

/// Where a pointer is in its life: down, moving, up, or taken away by the system (a cancel changes nothing).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Down,
    Move,
    Up,
    Cancel,
}

/// A mouse button, or `Primary` for every finger and pen contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Button {
    Primary,
    Secondary,
    Middle,
}

/// One contact: a finger, the pen, or a mouse button held down. Ids are unique among contacts down at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct PointerId(pub u64);

/// The mouse's contacts get ids above every touch id winit hands out in practice.
const MOUSE_ID_BASE: u64 = u64::MAX - 8;

/// One event of one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointerEvent {
    pub id: PointerId,
    pub kind: PointerKind,
    pub phase: Phase,
    pub button: Button,
    /// Position in physical window pixels, y down.
    pub pos_px: DVec2,
    /// Normalised force in [0, 1]; 1 for the mouse and for touch screens that report none.
    pub pressure: f64,
    /// Seconds since the app started (from the platform clock).
    pub time_s: f64,
}

/// What the canvas gets from the window: pointer events and wheel turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CanvasInput {
    Pointer(PointerEvent),
    /// A wheel turn at `pos_px`: positive `lines` zooms in.
    Wheel {
        pos_px: DVec2,
        lines: f64,
    },
}

/// Wheel pixels (touchpads) per line of zoom.
const PIXELS_PER_WHEEL_LINE: f64 = 40.0;

/// Turns winit's window events into [`CanvasInput`]. Keeps the mouse position and its held buttons.
#[derive(Debug, Default)]
pub struct PointerTranslator {
    mouse_pos_px: DVec2,
    mouse_down: BTreeMap<u64, Button>,
    /// When set, the mouse's left button reports itself as a pen (for pen tablets that winit reports as a mouse).
    pub mouse_is_pen: bool,
}

impl PointerTranslator {
    /// The events a window event makes for the canvas (none for events that are not pointer input).
    pub fn translate(&mut self, event: &WindowEvent, time_s: f64) -> Vec<CanvasInput> {
        match event {
            WindowEvent::Touch(t) => {
                let pos_px = DVec2::new(t.location.x, t.location.y);
                vec![CanvasInput::Pointer(touch_event(t.id, t.phase, pos_px, t.force, time_s))]
            }
            WindowEvent::CursorMoved { position, .. } => {
                self.mouse_pos_px = DVec2::new(position.x, position.y);
                self.mouse_events(Phase::Move, None, time_s)
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let Some(button) = mouse_button(*button) else { return Vec::new() };
                let phase = if *state == ElementState::Pressed { Phase::Down } else { Phase::Up };
                self.mouse_events(phase, Some(button), time_s)
            }
            WindowEvent::CursorLeft { .. } => {
                // A button still held when the cursor leaves may never report its release: give up on it.
                self.mouse_events(Phase::Cancel, None, time_s)
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => f64::from(*y),
                    MouseScrollDelta::PixelDelta(p) => p.y / PIXELS_PER_WHEEL_LINE,
                };
                vec![CanvasInput::Wheel { pos_px: self.mouse_pos_px, lines }]
            }
            _ => Vec::new(),
        }
    }

    /// Where the mouse is.
    pub fn mouse_pos_px(&self) -> DVec2 {
        self.mouse_pos_px
    }

    fn mouse_events(&mut self, phase: Phase, button: Option<Button>, time_s: f64) -> Vec<CanvasInput> {
        let make = |this: &Self, id: u64, button: Button, phase: Phase| {
            let kind =
                if this.mouse_is_pen && button == Button::Primary { PointerKind::Pen } else { PointerKind::Mouse };
            CanvasInput::Pointer(PointerEvent {
                id: PointerId(id),
                kind,
                phase,
                button,
                pos_px: this.mouse_pos_px,
                pressure: 1.0,
                time_s,
            })
        };
        match (phase, button) {
            (Phase::Down, Some(b)) => {
                let id = MOUSE_ID_BASE + button_index(b);
                if self.mouse_down.insert(id, b).is_some() {
                    return Vec::new(); // a repeated press without release: already down
                }
                vec![make(self, id, b, Phase::Down)]
            }
            (Phase::Up, Some(b)) => {
                let id = MOUSE_ID_BASE + button_index(b);
                match self.mouse_down.remove(&id) {
                    Some(_) => vec![make(self, id, b, Phase::Up)],
                    None => Vec::new(),
                }
            }
            (Phase::Move, _) => self.mouse_down.iter().map(|(&id, &b)| make(self, id, b, Phase::Move)).collect(),
            (Phase::Cancel, _) => {
                let held = std::mem::take(&mut self.mouse_down);
                held.into_iter().map(|(id, b)| make(self, id, b, Phase::Cancel)).collect()
            }
            _ => Vec::new(),
        }
    }
}

/// A touch event. A touch with an altitude angle is a stylus (iOS reports pens this way); others are fingers.
pub fn touch_event(id: u64, phase: TouchPhase, pos_px: DVec2, force: Option<Force>, time_s: f64) -> PointerEvent {
    let kind = match force {
        Some(Force::Calibrated { altitude_angle: Some(_), .. }) => PointerKind::Pen,
        _ => PointerKind::Finger,
    };
    let phase = match phase {
        TouchPhase::Started => Phase::Down,
        TouchPhase::Moved => Phase::Move,
        TouchPhase::Ended => Phase::Up,
        TouchPhase::Cancelled => Phase::Cancel,
    };
    let pressure = force.map(|f| f.normalized().clamp(0.0, 1.0)).unwrap_or(1.0);
    PointerEvent { id: PointerId(id), kind, phase, button: Button::Primary, pos_px, pressure, time_s }
}

fn mouse_button(b: MouseButton) -> Option<Button> {
    match b {
        MouseButton::Left => Some(Button::Primary),
        MouseButton::Right => Some(Button::Secondary),
        MouseButton::Middle => Some(Button::Middle),
        _ => None,
    }
}

fn button_index(b: Button) -> u64 {
    match b {
        Button::Primary => 0,
        Button::Secondary => 1,
        Button::Middle => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use winit::dpi::PhysicalPosition;
    use winit::event::{DeviceId, Touch};

    fn touch(id: u64, phase: TouchPhase, x: f64, force: Option<Force>) -> WindowEvent {
        WindowEvent::Touch(Touch {
            device_id: DeviceId::dummy(),
            phase,
            location: PhysicalPosition::new(x, 10.0),
            force,
            id,
        })
    }

    #[test]
    fn touches_become_finger_events_with_their_force() {
        let mut t = PointerTranslator::default();
        let out = t.translate(&touch(3, TouchPhase::Started, 5.0, Some(Force::Normalized(0.5))), 1.0);
        let [CanvasInput::Pointer(e)] = out.as_slice() else { panic!("one pointer event: {out:?}") };
        assert_eq!((e.id, e.kind, e.phase), (PointerId(3), PointerKind::Finger, Phase::Down));
        assert_eq!(e.pressure, 0.5);
        assert_eq!(e.pos_px, DVec2::new(5.0, 10.0));
    }

    #[test]
    fn a_touch_with_an_altitude_is_a_pen() {
        let force = Force::Calibrated { force: 1.0, max_possible_force: 2.0, altitude_angle: Some(1.0) };
        let e = touch_event(1, TouchPhase::Moved, DVec2::ZERO, Some(force), 0.0);
        assert_eq!(e.kind, PointerKind::Pen);
        assert_eq!(e.phase, Phase::Move);
    }

    #[test]
    fn mouse_moves_report_only_held_buttons_and_leaving_cancels_them() {
        let mut t = PointerTranslator::default();
        let moved =
            WindowEvent::CursorMoved { device_id: DeviceId::dummy(), position: PhysicalPosition::new(20.0, 30.0) };
        assert!(t.translate(&moved, 0.0).is_empty());
        let press = WindowEvent::MouseInput {
            device_id: DeviceId::dummy(),
            state: ElementState::Pressed,
            button: MouseButton::Right,
        };
        let down = t.translate(&press, 0.1);
        assert!(matches!(
            down.as_slice(),
            [CanvasInput::Pointer(PointerEvent { button: Button::Secondary, phase: Phase::Down, .. })]
        ));
        assert_eq!(t.translate(&moved, 0.2).len(), 1);
        let left = t.translate(&WindowEvent::CursorLeft { device_id: DeviceId::dummy() }, 0.3);
        assert!(matches!(left.as_slice(), [CanvasInput::Pointer(PointerEvent { phase: Phase::Cancel, .. })]));
        assert!(t.translate(&moved, 0.4).is_empty());
    }
}
