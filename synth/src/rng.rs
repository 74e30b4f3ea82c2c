//! Seeded randomness. Every random choice of the data engine comes from a generator
//! derived from (seed, stream ids), so a sample depends only on the seed and its own
//! index, whatever order or thread it is made on: the same seed gives byte-identical
//! shards.

use rand::SeedableRng;

/// The generator: PCG-64 (MCG variant), small and fast, with a stable output stream.
pub type Rng = rand_pcg::Pcg64Mcg;

/// SplitMix64 finaliser: mixes the seed and stream ids into one well-spread value.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A generator for `seed` and a path of stream ids (split, sample index, camera...).
pub fn rng_for(seed: u64, streams: &[u64]) -> Rng {
    let mut h = mix(seed);
    for s in streams {
        h = mix(h ^ mix(*s));
    }
    Rng::seed_from_u64(h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: u64 = rng_for(7, &[1, 2]).random();
        let b: u64 = rng_for(7, &[1, 2]).random();
        let c: u64 = rng_for(7, &[2, 1]).random();
        let d: u64 = rng_for(8, &[1, 2]).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }
}
