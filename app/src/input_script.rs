//! Scripted input for the real window (`kamiori --input-script FILE`, for end-to-end tests): timed pointer
//! events through the app's own input pipeline (recognizer, tools, document), one per frame, plus a few test
//! actions. Positions are world points on the table, projected with the view as it is when the event is sent.
//!
//! The file: `{ "actions": [ ... ] }`, each action one of
//! `{ "pointer": "down"|"move"|"up"|"cancel", "kind": "mouse"|"pen"|"finger", "id": N, "at": [x, y] }`,
//! `{ "wait": FRAMES }`, `{ "write_script": PATH }` (the document's fold script, written atomically),
//! `{ "recover": "restore"|"discard" }` (answers the recovery question), `{ "quit": true }`.

use std::path::PathBuf;

use glam::DVec2;
use serde_json::Value;

use crate::input::{Phase, PointerKind};

/// The most actions a script may hold.
const MAX_ACTIONS: usize = 100_000;
/// The longest wait, in frames.
const MAX_WAIT_FRAMES: u64 = 100_000;

/// One scripted action.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    Pointer { id: u64, kind: PointerKind, phase: Phase, at: DVec2 },
    Wait { frames: u64 },
    WriteScript(PathBuf),
    Recover { restore: bool },
    Quit,
}

/// A script of actions, played a frame at a time.
#[derive(Clone, Debug, PartialEq)]
pub struct InputScript {
    actions: Vec<Action>,
    next: usize,
    waiting: u64,
}

impl InputScript {
    pub fn parse(text: &str) -> Result<Self, String> {
        let value: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        let list = value.get("actions").and_then(Value::as_array).ok_or("an input script has an \"actions\" list")?;
        if list.len() > MAX_ACTIONS {
            return Err(format!("more than {MAX_ACTIONS} actions"));
        }
        let actions = list
            .iter()
            .enumerate()
            .map(|(i, a)| action(a).map_err(|e| format!("action {}: {e}", i + 1)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { actions, next: 0, waiting: 0 })
    }

    /// Whether every action has been played.
    pub fn done(&self) -> bool {
        self.next >= self.actions.len() && self.waiting == 0
    }

    /// The actions of this frame: those up to and including the next pointer event, or none while waiting.
    pub fn frame(&mut self) -> Vec<Action> {
        if self.waiting > 0 {
            self.waiting -= 1;
            return Vec::new();
        }
        let mut out = Vec::new();
        while let Some(a) = self.actions.get(self.next).cloned() {
            self.next += 1;
            match a {
                Action::Wait { frames } => {
                    self.waiting = frames.saturating_sub(1);
                    break;
                }
                Action::Pointer { .. } => {
                    out.push(a);
                    break;
                }
                other => out.push(other),
            }
        }
        out
    }
}

fn action(a: &Value) -> Result<Action, String> {
    if let Some(phase) = a.get("pointer") {
        let phase = match phase.as_str() {
            Some("down") => Phase::Down,
            Some("move") => Phase::Move,
            Some("up") => Phase::Up,
            Some("cancel") => Phase::Cancel,
            _ => return Err("\"pointer\" is down, move, up or cancel".into()),
        };
        let kind = match a.get("kind").and_then(Value::as_str).unwrap_or("mouse") {
            "mouse" => PointerKind::Mouse,
            "pen" => PointerKind::Pen,
            "finger" => PointerKind::Finger,
            k => return Err(format!("\"kind\" {k:?} is mouse, pen or finger")),
        };
        let id = a.get("id").and_then(Value::as_u64).unwrap_or(1);
        let at = a
            .get("at")
            .and_then(Value::as_array)
            .and_then(|xy| Some(DVec2::new(xy.first()?.as_f64()?, xy.get(1)?.as_f64()?)))
            .filter(|p| p.is_finite())
            .ok_or("\"at\" is [x, y], two finite numbers")?;
        return Ok(Action::Pointer { id, kind, phase, at });
    }
    if let Some(frames) = a.get("wait") {
        let frames = frames.as_u64().filter(|&f| f <= MAX_WAIT_FRAMES).ok_or("\"wait\" is a count of frames")?;
        return Ok(Action::Wait { frames });
    }
    if let Some(path) = a.get("write_script") {
        return path.as_str().map(|p| Action::WriteScript(PathBuf::from(p))).ok_or_else(|| "a path".into());
    }
    if let Some(answer) = a.get("recover") {
        return match answer.as_str() {
            Some("restore") => Ok(Action::Recover { restore: true }),
            Some("discard") => Ok(Action::Recover { restore: false }),
            _ => Err("\"recover\" is restore or discard".into()),
        };
    }
    if a.get("quit").is_some() {
        return Ok(Action::Quit);
    }
    Err(format!("not an action: {a}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_play_one_pointer_event_a_frame_and_waits_take_frames() {
        let mut s = InputScript::parse(
            r#"{ "actions": [ { "wait": 2 }, { "write_script": "a.json" },
                { "pointer": "down", "kind": "pen", "at": [0.5, 0.0] }, { "pointer": "up", "at": [0.5, 1.0], "id": 3 },
                { "quit": true } ] }"#,
        )
        .expect("parses");
        assert_eq!(s.frame(), vec![]);
        assert_eq!(s.frame(), vec![]);
        let f = s.frame();
        assert_eq!(f.len(), 2, "{f:?}");
        assert_eq!(f[0], Action::WriteScript(PathBuf::from("a.json")));
        assert!(matches!(f[1], Action::Pointer { kind: PointerKind::Pen, phase: Phase::Down, id: 1, .. }));
        assert!(matches!(s.frame()[..], [Action::Pointer { phase: Phase::Up, id: 3, .. }]));
        assert!(!s.done());
        assert_eq!(s.frame(), vec![Action::Quit]);
        assert!(s.done());
    }

    #[test]
    fn bad_actions_are_refused_with_their_number() {
        let e = InputScript::parse(r#"{ "actions": [ { "wait": 1 }, { "pointer": "down", "at": [1] } ] }"#);
        assert!(e.as_ref().is_err_and(|e| e.starts_with("action 2:")), "{e:?}");
        assert!(InputScript::parse(r#"{ "actions": [ { "jump": 1 } ] }"#).is_err());
        assert!(InputScript::parse("[]").is_err());
    }
}
