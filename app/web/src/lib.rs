//! Kamiori in the browser: the wasm32 module's entry point. The app is the `kamiori_app` library, the same as
//! the desktop binary's; its browser side is `kamiori_app::web`. `app/web/build.sh` builds the page around it.

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    kamiori_app::web::start();
}
