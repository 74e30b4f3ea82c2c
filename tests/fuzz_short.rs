//! The fuzz targets' bodies (fuzz/bodies/) on their corpus and on mutations of it, for
//! a few seconds each: a short, stable-toolchain run in the test suite of what `cargo fuzz`
//! runs for hours (the README's "Fuzzing"). The C ABI target's is in capi's unit tests.

extern crate pvhpose as sdk;

mod decode {
    pub use pvhpose_cli::decode::image;
}

#[path = "../fuzz/mutate.rs"]
mod mutate;

#[path = "../fuzz/bodies/bvh.rs"]
mod bvh;
#[path = "../fuzz/bodies/calibration.rs"]
mod calibration;
#[path = "../fuzz/bodies/deepmimic.rs"]
mod deepmimic;
#[path = "../fuzz/bodies/image.rs"]
mod image;
#[path = "../fuzz/bodies/model.rs"]
mod model;

fn run(target: &str, iterations: usize, body: fn(&[u8])) {
    let dir = format!("{}/../fuzz/corpus/{target}", env!("CARGO_MANIFEST_DIR"));
    let n = mutate::run(&dir, 0x5EED, iterations, body);
    println!("{target}: {n} inputs");
}

#[test]
fn calibration_corpus_and_mutations() {
    run("calibration", 100_000, calibration::run);
}

#[test]
fn bvh_corpus_and_mutations() {
    run("bvh", 40_000, bvh::run);
}

#[test]
fn deepmimic_corpus_and_mutations() {
    run("deepmimic", 30_000, deepmimic::run);
}

#[test]
fn model_corpus_and_mutations() {
    run("model", 10_000, model::run);
}

#[test]
fn image_corpus_and_mutations() {
    run("image", 20_000, image::run);
}
