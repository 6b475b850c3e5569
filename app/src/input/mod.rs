//! Input: pointer events from the window ([`pointer`]) and the recognizer that makes gestures of them
//! ([`gesture`]). The first arrows of the pipeline `PointerEvent -> GestureRecognizer -> Tool -> Op`.

pub mod gesture;
pub mod pointer;

pub use gesture::{CameraGesture, CameraMove, Gesture, GestureRecognizer, PinGesture, ToolGesture, ToolPhase};
pub use pointer::{Button, CanvasInput, Phase, PointerEvent, PointerId, PointerKind, PointerTranslator};
