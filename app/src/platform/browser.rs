//! The page's side of the platform seam (wasm32 only): the canvas the window draws into, downloads for saved
//! files. `web` and `web_files` build on this; this module imports from neither (nor from `window`).

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// The id of the page's canvas.
pub const CANVAS_ID: &str = "kamiori-canvas";

/// A JavaScript error as text.
pub fn js_error(e: JsValue) -> String {
    e.as_string().or_else(|| js_sys::JSON::stringify(&e).ok().and_then(|s| s.as_string())).unwrap_or_default()
}

/// A parameter of the page's address (`?name=value`).
pub fn query(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    web_sys::UrlSearchParams::new_with_str(&search).ok()?.get(name)
}

/// The page's document.
pub fn document() -> Result<web_sys::Document, String> {
    web_sys::window().and_then(|w| w.document()).ok_or_else(|| "no document".to_string())
}

/// The page's canvas, if it has one (else winit makes its own).
pub fn canvas() -> Option<web_sys::HtmlCanvasElement> {
    web_sys::window()?.document()?.get_element_by_id(CANVAS_ID)?.dyn_into().ok()
}

/// Starts a download of `bytes` named `name`.
pub fn download(name: &str, bytes: &[u8]) -> Result<(), String> {
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime(name));
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(js_error)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_error)?;
    let a: web_sys::HtmlAnchorElement =
        document()?.create_element("a").map_err(js_error)?.dyn_into().map_err(|_| "no <a>".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    // The click has taken the URL; revoking at once can cancel the download in some browsers.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}

fn mime(name: &str) -> &'static str {
    let lower = name.to_ascii_lowercase();
    if lower.ends_with(".png") {
        "image/png"
    } else if lower.ends_with(".apng") {
        "image/apng"
    } else if lower.ends_with(".gif") {
        "image/gif"
    } else if lower.ends_with(".pdf") {
        "application/pdf"
    } else if lower.ends_with(".glb") {
        "model/gltf-binary"
    } else if lower.ends_with(".svg") {
        "image/svg+xml"
    } else {
        "application/json"
    }
}
