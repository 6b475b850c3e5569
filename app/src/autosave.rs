//! Nothing lost: after every committed change the document's history (its fold script) is written to an
//! autosave file, and the next start offers to restore it. The autosave's format and the decision whether to
//! offer it live here; the files themselves are the platform's (`platform::autosave_path`, `write_atomic`).
//!
//! The file: `{ "format": "kamiori-autosave", "version": 1, "file": PATH or null, "viewing_step": N or null,
//! "script": { a fold script } }`.

use std::path::{Path, PathBuf};

use kamiori_core::{Document, Script};
use serde_json::{Value, json};

use crate::app_state::AppState;
use crate::platform;

/// The `format` of an autosave file.
pub const AUTOSAVE_FORMAT: &str = "kamiori-autosave";
/// The only version there is.
pub const AUTOSAVE_VERSION: u64 = 1;

/// What an autosave holds: the history, and what is needed to come back to where the user was.
#[derive(Clone, Debug, PartialEq)]
pub struct Autosave {
    /// The document's file, if it has one.
    pub file: Option<PathBuf>,
    /// The past step being shown (from 0), if one was.
    pub viewing_step: Option<usize>,
    /// The document's history.
    pub script: Script,
}

impl Autosave {
    /// The autosave of an app's document now.
    pub fn of(app: &AppState) -> Self {
        Self { file: app.file.clone(), viewing_step: app.viewing_step, script: app.doc().script().clone() }
    }

    pub fn to_json(&self) -> String {
        let script = serde_json::to_value(&self.script).unwrap_or(Value::Null);
        let value = json!({
            "format": AUTOSAVE_FORMAT,
            "version": AUTOSAVE_VERSION,
            "file": self.file.as_ref().map(|f| f.display().to_string()),
            "viewing_step": self.viewing_step,
            "script": script,
        });
        serde_json::to_string_pretty(&value).unwrap_or_default()
    }

    pub fn parse(text: &str) -> Result<Self, String> {
        let value: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        if value.get("format").and_then(Value::as_str) != Some(AUTOSAVE_FORMAT) {
            return Err(format!("not a {AUTOSAVE_FORMAT} file"));
        }
        let version = value.get("version").and_then(Value::as_u64);
        if version != Some(AUTOSAVE_VERSION) {
            return Err(format!("version {version:?} is not {AUTOSAVE_VERSION}"));
        }
        let file = value.get("file").and_then(Value::as_str).map(PathBuf::from);
        let viewing_step = value.get("viewing_step").and_then(Value::as_u64).and_then(|s| usize::try_from(s).ok());
        let script = Script::from_value(value.get("script").unwrap_or(&Value::Null)).map_err(|e| e.to_string())?;
        Ok(Self { file, viewing_step, script })
    }
}

/// Work found at the start that the document does not have: the user restores or discards it.
#[derive(Clone, Debug, PartialEq)]
pub struct Recovery {
    /// The autosave file.
    pub path: PathBuf,
    pub autosave: Autosave,
}

impl Recovery {
    /// The question, in words.
    pub fn question(&self) -> String {
        let steps = &self.autosave.script.steps;
        let whose = match &self.autosave.file {
            Some(f) => f.file_name().map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into_owned()),
            None => "an untitled sheet".into(),
        };
        let last = steps.last().map(|s| format!(", the last \"{}\"", s.title)).unwrap_or_default();
        let plural = if steps.len() == 1 { "" } else { "s" };
        format!("Kamiori kept work on {whose} that was not saved: {} step{plural}{last}.", steps.len())
    }
}

/// The autosave to offer for a document opened from `file` (or an untitled one): one that exists, is newer
/// than the file, and holds a different history. An autosave that cannot be read comes back as the error.
pub fn find_recovery(file: Option<&Path>, doc: &Document) -> Result<Option<Recovery>, String> {
    let Some(path) = platform::autosave_path(file) else { return Ok(None) };
    let Some(saved_at) = platform::modified(&path) else { return Ok(None) };
    if let Some(file) = file
        && platform::modified(file).is_some_and(|m| m >= saved_at)
    {
        return Ok(None);
    }
    let text = platform::read_text(&path)?;
    let autosave = Autosave::parse(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    if autosave.script.to_json() == doc.script().to_json() {
        return Ok(None);
    }
    Ok(Some(Recovery { path, autosave }))
}

/// Writes the autosave whenever the document has changed since the last write (one write per committed
/// change: a gesture in progress changes nothing). Waits while a recovery is being offered, so the offered work
/// is not overwritten before the user answers.
#[derive(Debug, Default)]
pub struct Autosaver {
    written: Option<u64>,
}

impl Autosaver {
    /// A saver that counts the document as it is now as written (the start writes nothing).
    pub fn new(app: &AppState) -> Self {
        Self { written: Some(app.doc_revision()) }
    }

    /// Writes the autosave if the document changed. Returns an error to tell the user (once per change).
    pub fn after_change(&mut self, app: &AppState) -> Result<(), String> {
        if app.recovery.is_some() || self.written == Some(app.doc_revision()) {
            return Ok(());
        }
        self.written = Some(app.doc_revision());
        let Some(path) = platform::autosave_path(app.file.as_deref()) else { return Ok(()) };
        platform::write_atomic(&path, Autosave::of(app).to_json().as_bytes())
            .map_err(|e| format!("The autosave could not be written: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::PaperSpec;

    fn folded() -> Script {
        Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" },
                "steps": [ { "title": "Valley fold", "ops": [
                    { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
                    { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#,
        )
        .expect("parses")
    }

    #[test]
    fn an_autosave_reads_back_as_it_was_written() {
        let a = Autosave { file: Some(PathBuf::from("/tmp/x/crane.json")), viewing_step: Some(0), script: folded() };
        assert_eq!(Autosave::parse(&a.to_json()), Ok(a.clone()));
        let untitled = Autosave { file: None, viewing_step: None, ..a };
        assert_eq!(Autosave::parse(&untitled.to_json()), Ok(untitled));
    }

    #[test]
    fn other_files_are_refused_in_one_line() {
        let script = folded().to_json();
        let e = Autosave::parse(&script).expect_err("a fold script is not an autosave");
        assert!(e.contains("kamiori-autosave") && !e.contains('\n'), "{e}");
        assert!(Autosave::parse("{").is_err());
        let future = r#"{ "format": "kamiori-autosave", "version": 9, "script": {} }"#;
        assert!(Autosave::parse(future).is_err());
    }

    #[test]
    fn the_question_names_the_file_and_the_steps() {
        let r = Recovery {
            path: PathBuf::from("/tmp/.crane.json.kamiori-autosave.json"),
            autosave: Autosave { file: Some(PathBuf::from("/tmp/crane.json")), viewing_step: None, script: folded() },
        };
        assert_eq!(
            r.question(),
            "Kamiori kept work on crane.json that was not saved: 1 step, the last \"Valley fold\"."
        );
    }

    #[test]
    fn the_tools_wait_for_the_answer_and_restore_brings_the_work_back() {
        use crate::ui::{UiCommand, apply};
        use kamiori_core::{Op, TurnAxis};
        let free = [glam::DVec2::ZERO, glam::DVec2::new(800.0, 600.0)];
        let mut app = AppState::new(Document::new(PaperSpec::default()).expect("sheet"), [800, 600], free);
        let work =
            Autosave { file: Some(PathBuf::from("/nowhere/crane.json")), viewing_step: Some(0), script: folded() };
        app.recovery =
            Some(Recovery { path: PathBuf::from("/nowhere/.crane.json.kamiori-autosave.json"), autosave: work });
        let before = app.doc().script().to_json();
        app.button_op(Op::TurnOver { axis: TurnAxis::Vertical }, "Turn over");
        assert_eq!(app.doc().script().to_json(), before, "nothing changes before the answer");
        assert!(app.message.as_ref().is_some_and(|m| m.text.contains("Restore")), "{:?}", app.message);
        let mut saver = Autosaver::new(&app);
        assert_eq!(saver.after_change(&app), Ok(()), "nothing to write yet");
        apply(&mut app, UiCommand::Recover(true));
        assert!(app.recovery.is_none());
        assert_eq!(app.doc().script().to_json(), folded().to_json(), "the autosaved steps are back");
        assert_eq!(app.viewing_step, Some(0), "at the step that was shown");
        assert_eq!(app.file, Some(PathBuf::from("/nowhere/crane.json")));
        assert!(!app.can_undo(), "the restored work is where undo starts");
    }

    #[test]
    fn an_autosave_beside_a_file_is_offered_only_when_newer_and_different() {
        let dir = std::env::temp_dir().join(format!("kamiori-autosave-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let file = dir.join("crane.json");
        let blank = Document::new(PaperSpec::default()).expect("sheet");
        std::fs::write(&file, blank.script().to_json()).expect("written");
        assert_eq!(find_recovery(Some(&file), &blank), Ok(None), "no autosave");
        let path = platform::autosave_path(Some(&file)).expect("a path");
        assert_eq!(path, dir.join(".crane.json.kamiori-autosave.json"));
        let same = Autosave { file: Some(file.clone()), viewing_step: None, script: blank.script().clone() };
        std::thread::sleep(std::time::Duration::from_millis(20));
        platform::write_atomic(&path, same.to_json().as_bytes()).expect("written");
        assert_eq!(find_recovery(Some(&file), &blank), Ok(None), "the same history");
        let work = Autosave { script: folded(), ..same };
        platform::write_atomic(&path, work.to_json().as_bytes()).expect("written");
        let found = find_recovery(Some(&file), &blank).expect("readable").expect("offered");
        assert_eq!(found.autosave, work);
        std::thread::sleep(std::time::Duration::from_millis(20));
        std::fs::write(&file, blank.script().to_json()).expect("saved again");
        assert_eq!(find_recovery(Some(&file), &blank), Ok(None), "the file was saved after the autosave");
        std::thread::sleep(std::time::Duration::from_millis(20));
        std::fs::write(&path, "{ broken").expect("written");
        assert!(find_recovery(Some(&file), &blank).is_err(), "a broken autosave is said");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
