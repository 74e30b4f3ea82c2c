//! The ONNX protobuf messages (onnx.proto3 as prost generates them), read with prost alone so
//! that this executor, and a pvhpose built without the tract backend, need none of tract.
//!
//! `pb/onnx.rs` is tract-onnx 0.23.10's generated file (`src/prost/onnx.rs`, MIT OR
//! Apache-2.0, <https://github.com/sonos/tract>), unchanged; the messages are ONNX's own
//! (Apache-2.0, <https://github.com/onnx/onnx>). Regenerate it with prost-build from
//! onnx.proto3 when a newer ONNX field is needed.
#![allow(clippy::all, missing_docs, rustdoc::all)]

include!("pb/onnx.rs");
