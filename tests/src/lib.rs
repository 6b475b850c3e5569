//! Shared helpers of the end-to-end tests.

use std::path::{Path, PathBuf};
use std::process::Command;

/// An outside checker run by node (a folder of tests/ with its npm package installed), or why it cannot run.
pub fn node_checker(folder: &str, package: &str, script: &str) -> Result<PathBuf, String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(folder);
    let node = Command::new("node").arg("--version").output().is_ok_and(|o| o.status.success());
    if !node {
        return Err("node is not on PATH".into());
    }
    if !dir.join("node_modules").join(package).join("package.json").exists() {
        return Err(format!("{package} is not installed (run `npm ci` in tests/{folder})"));
    }
    Ok(dir.join(script))
}

/// Runs a checker over `files`: its `RESULT {json}` lines, one per file (asserted), and whether it exited 0.
pub fn run_checker(checker: &Path, files: &[PathBuf]) -> (Vec<serde_json::Value>, bool) {
    let output = Command::new("node").arg(checker).args(files).output().expect("node runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let results: Vec<serde_json::Value> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("RESULT "))
        .map(|l| serde_json::from_str(l).expect("result json"))
        .collect();
    assert_eq!(results.len(), files.len(), "one result per file; stderr: {}", String::from_utf8_lossy(&output.stderr));
    (results, output.status.success())
}
