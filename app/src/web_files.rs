//! Files in the browser (wasm32): the file picker and drag-and-drop bring a file's text in, downloads take
//! saved files out (through `platform::browser::download`). What comes in lands in the [`Inbox`] the window reads each frame.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::platform::browser::{document, js_error};

/// A file the user opened, waiting for the window.
#[derive(Clone, Debug)]
pub struct Opened {
    pub name: String,
    pub text: String,
}

/// Files opened since the last frame, and a way to wake the window when one arrives.
#[derive(Default)]
pub struct Inbox {
    pub opened: Vec<Result<Opened, String>>,
    pub wake: Option<Box<dyn Fn()>>,
}

/// The kinds of file the picker offers.
const ACCEPT: &str = ".json,.fold,.kamiori,.cp,.opx,.svg,application/json,image/svg+xml";

/// Reads a picked or dropped file's text into the inbox, then wakes the window.
fn read_into(inbox: Rc<RefCell<Inbox>>, file: web_sys::File) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.name();
        let text = wasm_bindgen_futures::JsFuture::from(file.text()).await;
        let result = match text {
            Ok(t) => Ok(Opened { name: name.clone(), text: t.as_string().unwrap_or_default() }),
            Err(e) => Err(format!("{name}: cannot be read: {}", js_error(e))),
        };
        let mut inbox = inbox.borrow_mut();
        inbox.opened.push(result);
        if let Some(wake) = &inbox.wake {
            wake();
        }
    });
}

/// Opens the browser's file picker; the chosen file goes to the inbox.
pub fn pick_file(inbox: &Rc<RefCell<Inbox>>) -> Result<(), String> {
    let input: web_sys::HtmlInputElement =
        document()?.create_element("input").map_err(js_error)?.dyn_into().map_err(|_| "no <input>".to_string())?;
    input.set_type("file");
    input.set_accept(ACCEPT);
    let inbox = inbox.clone();
    let picked = input.clone();
    let on_change = Closure::once_into_js(move || {
        if let Some(file) = picked.files().and_then(|f| f.get(0)) {
            read_into(inbox, file);
        }
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
    Ok(())
}

/// Lets files be dropped anywhere on the page.
pub fn listen_for_drops(inbox: &Rc<RefCell<Inbox>>) -> Result<(), String> {
    let doc = document()?;
    let over = Closure::<dyn Fn(web_sys::DragEvent)>::new(|e: web_sys::DragEvent| e.prevent_default());
    doc.add_event_listener_with_callback("dragover", over.as_ref().unchecked_ref()).map_err(js_error)?;
    over.forget();
    let inbox = inbox.clone();
    let drop = Closure::<dyn Fn(web_sys::DragEvent)>::new(move |e: web_sys::DragEvent| {
        e.prevent_default();
        if let Some(file) = e.data_transfer().and_then(|d| d.files()).and_then(|f| f.get(0)) {
            read_into(inbox.clone(), file);
        }
    });
    doc.add_event_listener_with_callback("drop", drop.as_ref().unchecked_ref()).map_err(js_error)?;
    drop.forget();
    Ok(())
}

/// Fetches a URL's text (`?demo=`, `?open=`).
pub async fn fetch_text(url: &str) -> Result<String, String> {
    let window = web_sys::window().ok_or("no window")?;
    let response = wasm_bindgen_futures::JsFuture::from(window.fetch_with_str(url))
        .await
        .map_err(|e| format!("{url}: {}", js_error(e)))?;
    let response: web_sys::Response = response.dyn_into().map_err(|_| format!("{url}: not a response"))?;
    if !response.ok() {
        return Err(format!("{url}: HTTP {}", response.status()));
    }
    let text = response.text().map_err(js_error)?;
    let text = wasm_bindgen_futures::JsFuture::from(text).await.map_err(js_error)?;
    Ok(text.as_string().unwrap_or_default())
}
