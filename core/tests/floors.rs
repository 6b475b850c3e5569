//! The module floors of kamiori-core: each top-level module of `core/src` imports only from the floors below it
//! (lib.rs lists them), and no two modules import each other in a circle. Run: `cargo test -p kamiori-core --test
//! floors`.
//!
//! The check reads the sources as text: every `crate::…` path outside comments, string literals and
//! `#[cfg(test)]` items counts as an import of its first module (a name the crate root re-exports counts as an
//! import of the module it comes from). Unit tests may use any floor: they are not part of the library.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The floors, bottom first, each with its modules bottom first. A module may import from the modules before it
/// (on lower floors, or earlier on its own floor), never from the ones after it. A new top-level module must be
/// added here, at the lowest place its imports allow.
const FLOORS: &[(&str, &[&str])] = &[
    ("the input limits; geometry: points, lines, polygons, arrangements, every tolerance", &["limits", "geometry"]),
    ("the mesh: ids, assignments, invariants, picks", &["mesh"]),
    ("operations on the mesh", &["flat", "layers", "crease", "fold", "contact", "solver", "named", "collapse"]),
    ("one op and the model that applies it", &["op", "model"]),
    ("the sheet, the history as a script, the document", &["paper", "script", "document"]),
    ("files", &["io"]),
];

fn src_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The text of Rust source with comments removed and the contents of string and char literals blanked, so that
/// paths and braces can be found by plain scanning.
fn code_only(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c == 'r' && (next == Some('"') || next == Some('#')) && !prev_is_ident(&b, i) {
            // A raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                match b.get(j) {
                    None => break,
                    Some('"') if (0..hashes).all(|k| b.get(j + 1 + k) == Some(&'#')) => {
                        j += 1 + hashes;
                        break;
                    }
                    _ => j += 1,
                }
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                i += if b[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{1f}') or a lifetime ('a).
            if next == Some('\\') {
                i += 2;
                while i < b.len() && b[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push_str("' '");
            } else if b.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push_str("' '");
            } else {
                out.push(c);
                i += 1;
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn prev_is_ident(b: &[char], i: usize) -> bool {
    i > 0 && (b[i - 1].is_alphanumeric() || b[i - 1] == '_')
}

/// Removes every item marked `#[cfg(test)]` (a `mod x;` line, or an item up to its matching closing brace) and
/// returns the rest, with the names of `#[cfg(test)] mod x;` files it declared.
fn without_test_items(code: &str) -> (String, Vec<String>) {
    let mut out = String::new();
    let mut test_files = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let item = &rest[at + "#[cfg(test)]".len()..];
        let brace = item.find('{');
        let semi = item.find(';');
        match (brace, semi) {
            (_, Some(s)) if brace.is_none_or(|b| s < b) => {
                let decl = item[..s].trim();
                if let Some(name) = decl.strip_prefix("mod ").or_else(|| decl.strip_prefix("pub mod ")) {
                    test_files.push(name.trim().to_string());
                }
                rest = &item[s + 1..];
            }
            (Some(b), _) => {
                let mut depth = 0usize;
                let mut end = item.len();
                for (k, ch) in item[b..].char_indices() {
                    match ch {
                        '{' => depth += 1,
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                end = b + k + 1;
                                break;
                            }
                        }
                        _ => {}
                    }
                }
                rest = &item[end..];
            }
            _ => rest = "",
        }
    }
    out.push_str(rest);
    (out, test_files)
}

/// The identifiers of a `use` tree's top level: `{a::b, C, d}` gives a, C, d; `a::b` gives a.
fn tree_heads(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(inner) = tree.strip_prefix('{') else {
        return vec![ident_prefix(tree)];
    };
    let mut heads = Vec::new();
    let (mut depth, mut start) = (0usize, 0usize);
    let inner = &inner[..matching_brace(inner).unwrap_or(inner.len())];
    for (k, ch) in inner.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                heads.push(ident_prefix(&inner[start..k]));
                start = k + 1;
            }
            _ => {}
        }
    }
    heads.push(ident_prefix(&inner[start..]));
    heads.retain(|h| !h.is_empty());
    heads
}

/// Where the brace that closes an opened `{` is, in text that starts just after it.
fn matching_brace(text: &str) -> Option<usize> {
    let mut depth = 1usize;
    for (k, ch) in text.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

fn ident_prefix(text: &str) -> String {
    text.trim().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect()
}

/// Every name right after `crate::` in the code (for `crate::{…}`, every top-level name of the group).
fn crate_paths(code: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate") {
        let before = &code[..code.len() - rest.len() + at];
        let after = rest[at + "crate".len()..].trim_start();
        rest = &rest[at + "crate".len()..];
        if before.chars().last().is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$') {
            continue;
        }
        let Some(path) = after.strip_prefix("::") else { continue };
        names.extend(tree_heads(path.trim_start()));
    }
    names
}

/// The top-level modules of src (a `name.rs` or a `name/` folder), except lib.rs.
fn top_level_modules() -> BTreeSet<String> {
    let mut modules = BTreeSet::new();
    for entry in fs::read_dir(src_dir()).expect("core/src reads") {
        let path = entry.expect("entry").path();
        let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
        if path.is_dir() || (path.extension().is_some_and(|e| e == "rs") && name != "lib") {
            modules.insert(name);
        }
    }
    modules
}

/// What the crate root re-exports: each name of a top-level `pub use module::…;` of lib.rs, with its module; and
/// the old paths lib.rs keeps as `#[doc(hidden)] pub mod name { … }` aliases.
fn root_names() -> (BTreeMap<String, String>, BTreeSet<String>) {
    let lib = code_only(&fs::read_to_string(src_dir().join("lib.rs")).expect("lib.rs reads"));
    let mut names = BTreeMap::new();
    let mut legacy = BTreeSet::new();
    let mut rest = lib.as_str();
    while let Some(at) = rest.find("pub use ") {
        let at_line_start = at == 0 || rest[..at].ends_with('\n');
        let stmt = &rest[at + "pub use ".len()..];
        let end = stmt.find(';').unwrap_or(stmt.len());
        if at_line_start {
            let stmt = &stmt[..end];
            let module = ident_prefix(stmt);
            for leaf in leaves(stmt) {
                names.insert(leaf, module.clone());
            }
        }
        rest = &stmt[end..];
    }
    let mut hidden = lib.as_str();
    while let Some(at) = hidden.find("#[doc(hidden)]") {
        let item = hidden[at + "#[doc(hidden)]".len()..].trim_start();
        if let Some(name) = item.strip_prefix("pub mod ") {
            legacy.insert(ident_prefix(name));
        }
        hidden = &hidden[at + 1..];
    }
    (names, legacy)
}

/// The names a `use` tree brings in: the last segment of every path (or its `as` name).
fn leaves(tree: &str) -> Vec<String> {
    tree.split(['{', '}', ','])
        .map(str::trim)
        .filter(|p| !p.is_empty() && !p.ends_with("::"))
        .map(|p| match p.split_once(" as ") {
            Some((_, alias)) => alias.trim().to_string(),
            None => p.rsplit("::").next().unwrap_or(p).trim().to_string(),
        })
        .filter(|n| n != "self" && n != "*")
        .collect()
}

/// Every library `.rs` file of src (lib.rs and the files of `#[cfg(test)] mod x;` left out), with the top-level
/// module it belongs to and its code.
fn library_files() -> Vec<(String, PathBuf, String)> {
    fn walk(dir: &Path, top: Option<&str>, out: &mut Vec<(String, PathBuf, String)>, tests: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> =
            fs::read_dir(dir).expect("dir reads").map(|e| e.expect("entry").path()).collect();
        entries.sort();
        for path in entries {
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
            if path.is_dir() {
                walk(&path, Some(top.unwrap_or(&stem)), out, tests);
            } else if path.extension().is_some_and(|e| e == "rs") && !(top.is_none() && stem == "lib") {
                let (code, test_mods) = without_test_items(&code_only(&fs::read_to_string(&path).expect("reads")));
                let own_dir = if stem == "mod" { dir.to_path_buf() } else { dir.join(&stem) };
                tests.extend(test_mods.iter().flat_map(|t| [own_dir.join(format!("{t}.rs")), own_dir.join(t)]));
                out.push((top.unwrap_or(&stem).to_string(), path, code));
            }
        }
    }
    let (mut files, mut tests) = (Vec::new(), Vec::new());
    walk(&src_dir(), None, &mut files, &mut tests);
    // A top-level `x.rs` declaring `#[cfg(test)] mod tests;` has its tests in x/tests.rs; lib.rs's are at src/.
    files.retain(|(_, path, _)| !tests.iter().any(|t| path.starts_with(t)));
    files
}

/// Imports between top-level modules: (from, to) with the files and paths that make them.
fn module_imports() -> BTreeMap<(String, String), Vec<String>> {
    let modules = top_level_modules();
    let (root, legacy) = root_names();
    let files = library_files();
    let mut imports: BTreeMap<(String, String), Vec<String>> = BTreeMap::new();
    for (module, path, code) in &files {
        let shown = path.strip_prefix(src_dir()).unwrap_or(path).display().to_string();
        for name in crate_paths(code) {
            let target = if modules.contains(&name) {
                name.clone()
            } else if legacy.contains(&name) {
                format!("<old path `crate::{name}`>")
            } else if let Some(m) = root.get(&name) {
                m.clone()
            } else {
                continue;
            };
            if target != *module {
                let via = if target == name { String::new() } else { format!(" (as `crate::{name}`)") };
                imports.entry((module.clone(), target)).or_default().push(format!("{shown}{via}"));
            }
        }
    }
    imports
}

/// The module's place in the order of FLOORS (bottom first), if it has one.
fn rank_of(module: &str) -> Option<usize> {
    FLOORS.iter().flat_map(|(_, modules)| modules.iter()).position(|m| *m == module)
}

/// "floor N (what it holds)" for a module in FLOORS.
fn floor_name(module: &str) -> String {
    let floor = FLOORS.iter().position(|(_, modules)| modules.contains(&module)).unwrap_or(0);
    format!("floor {} ({})", floor + 1, FLOORS[floor].0)
}

#[test]
fn every_module_has_a_floor() {
    let modules = top_level_modules();
    let undeclared: Vec<&String> = modules.iter().filter(|m| rank_of(m).is_none()).collect();
    assert!(
        undeclared.is_empty(),
        "add these top-level modules of core/src to FLOORS in core/tests/floors.rs (on the lowest floor their \
         imports allow): {undeclared:?}"
    );
    let missing: Vec<&&str> = FLOORS.iter().flat_map(|(_, f)| f.iter()).filter(|m| !modules.contains(**m)).collect();
    assert!(missing.is_empty(), "FLOORS names modules core/src does not have: {missing:?}");
}

#[test]
fn modules_import_only_from_floors_below() {
    let mut wrong = Vec::new();
    for ((from, to), sites) in module_imports() {
        let (Some(a), b) = (rank_of(&from), rank_of(&to)) else { continue };
        match b {
            None => wrong.push(format!("{from} uses {to}: write the new path (see lib.rs), in {sites:?}")),
            Some(b) if b >= a => wrong.push(format!(
                "{from}, on {}, imports from {to}, on {}, which is not below it, in {sites:?}",
                floor_name(&from),
                floor_name(&to)
            )),
            Some(_) => {}
        }
    }
    assert!(wrong.is_empty(), "imports that break the floors of core:\n{}", wrong.join("\n"));
}

#[test]
fn no_two_modules_import_each_other_in_a_circle() {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (from, to) in module_imports().into_keys() {
        graph.entry(from).or_default().insert(to);
    }
    // Depth-first search; a node met again while still on the path closes a circle.
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == node) {
            let mut circle = path[at..].to_vec();
            circle.push(node.to_string());
            return Some(circle);
        }
        if !done.insert(node.to_string()) {
            return None;
        }
        path.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(circle) = visit(next, graph, path, done) {
                return Some(circle);
            }
        }
        path.pop();
        None
    }
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        let mut path = Vec::new();
        if let Some(circle) = visit(node, &graph, &mut path, &mut done) {
            panic!("core's modules import each other in a circle: {}", circle.join(" -> "));
        }
    }
}

#[test]
fn the_scanner_sees_paths_and_not_comments_strings_or_tests() {
    let code = code_only(
        "use crate::mesh::Mesh; // crate::io\nlet s = \"crate::io\"; let c = '{';\n\
         use crate::{Document, geometry::{a, b}};\n#[cfg(test)]\nmod tests { use crate::io::x; }\nfn f() {}",
    );
    let (code, _) = without_test_items(&code);
    assert_eq!(crate_paths(&code), ["mesh", "Document", "geometry"]);
}

/// Every tolerance of core is named in geometry/tolerance.rs: no library code elsewhere writes a small literal
/// like `1e-9` (the solver's tunables, with their defaults in `SolverParams`, are the one exception).
#[test]
fn tolerances_are_named_in_one_place() {
    let allowed = [Path::new("geometry/tolerance.rs"), Path::new("solver/mod.rs")];
    let mut bare = Vec::new();
    for (_, path, code) in library_files() {
        let shown = path.strip_prefix(src_dir()).unwrap_or(&path).to_path_buf();
        if allowed.contains(&shown.as_path()) {
            continue;
        }
        let chars: Vec<char> = code.chars().collect();
        for i in 1..chars.len().saturating_sub(2) {
            if !(chars[i] == 'e'
                && chars[i + 1] == '-'
                && chars[i + 2].is_ascii_digit()
                && chars[i - 1].is_ascii_digit())
            {
                continue;
            }
            let start = (0..i).rev().take_while(|&j| chars[j].is_ascii_digit() || chars[j] == '.').last().unwrap_or(i);
            if start == 0 || !(chars[start - 1].is_alphanumeric() || chars[start - 1] == '_') {
                let line = chars[..i].iter().filter(|c| **c == '\n').count() + 1;
                bare.push(format!("{}:{line}", shown.display()));
            }
        }
    }
    assert!(bare.is_empty(), "name these tolerances in geometry/tolerance.rs: {bare:?}");
}
