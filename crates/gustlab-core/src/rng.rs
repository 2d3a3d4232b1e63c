//! Per-vehicle random streams. Each stream is derived from (study seed, run index, stream id) by
//! SplitMix64 mixing, so no two vehicles share state and nothing depends on a global RNG.

use rand_pcg::Pcg64Mcg;

/// SplitMix64 finaliser: a bijective 64-bit mix (Steele, Lea & Flood 2014).
#[inline]
pub fn splitmix64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// Identifiers of the independent random streams one vehicle uses.
#[derive(Clone, Copy, Debug)]
#[repr(u64)]
pub enum Stream {
    Wind = 1,
    Sensors = 2,
}

/// The generator for `stream` of vehicle `run_index` in a study seeded with `seed`.
pub fn vehicle_rng(seed: u64, run_index: u64, stream: Stream) -> Pcg64Mcg {
    let a = splitmix64(seed ^ splitmix64(run_index.wrapping_add(0x1234_5678)));
    let b = splitmix64(a ^ (stream as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93));
    let state = ((a as u128) << 64) | (b as u128) | 1;
    Pcg64Mcg::new(state)
}
