//! The `bvh` fuzz target's body (see fuzz_targets/bvh.rs).

use pvhpose_synth::bvh::Bvh;
use pvhpose_synth::retarget;

/// One input.
pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let Ok(bvh) = Bvh::parse(&text) else {
        return;
    };
    let _ = bvh.all_positions(&pvhpose_synth::bvh::FkOptions::raw());
    let Ok(units) = retarget::guess_units(&bvh) else {
        return;
    };
    if let Ok(motion) = retarget::retarget_bvh(&bvh, units) {
        let poses = &motion.frames[..motion.len().min(4)];
        let _ = sdk::bvh::to_string(poses, motion.fps().max(1.0), sdk::Axis::PosZ);
    }
}
