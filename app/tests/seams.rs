//! The platform seam depends on no other module of the app (`window` and `web` build on it, never the other way):
//! checked on the source, so a new import that turns the arrow round fails here.

use std::path::Path;

#[test]
fn the_platform_seam_imports_from_no_other_module_of_the_app() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    for file in ["platform.rs", "platform/browser.rs"] {
        let text = std::fs::read_to_string(src.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or_default();
            assert!(!code.contains("crate::"), "{file}:{}: the seam reaches into the app: {line}", n + 1);
            assert!(!code.contains("super::"), "{file}:{}: {line}", n + 1);
        }
    }
}
