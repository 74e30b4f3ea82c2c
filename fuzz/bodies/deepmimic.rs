//! The `deepmimic` fuzz target's body (see fuzz_targets/deepmimic.rs).

use std::sync::OnceLock;

use pvhpose_synth::retarget::{self, DeepMimicCharacter, DeepMimicMotion};

fn character() -> &'static DeepMimicCharacter {
    static C: OnceLock<DeepMimicCharacter> = OnceLock::new();
    C.get_or_init(|| {
        DeepMimicCharacter::parse_named(
            include_str!("../../tests/data/mocap/deepmimic_humanoid3d_character.txt"),
            "humanoid3d",
        )
        .expect("the shipped character parses")
    })
}

/// One input.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(m) = DeepMimicMotion::parse_named(text, "fuzz") {
        let _ = retarget::retarget_deepmimic(character(), &m);
    }
    if let Ok(c) = DeepMimicCharacter::parse_named(text, "fuzz") {
        let mut out = Vec::new();
        let frame = vec![0.0; c.frame_len()];
        let _ = c.fk_into(&frame, &mut out);
    }
}
