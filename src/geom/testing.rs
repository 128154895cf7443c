//! Test helpers: a deterministic random source shared by the unit tests.

/// Pseudo-random integers below the argument, for the tests (an LCG: the same every run).
pub(crate) fn lcg(mut seed: u64) -> impl FnMut(u64) -> u64 {
    move |n| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) % n
    }
}
