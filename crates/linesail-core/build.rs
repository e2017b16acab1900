//! Names the builds whose step has packed passes (`src/sim/simulation/simd.rs`), so that
//! the code says `#[cfg(packed)]` once for the condition: AVX2 is there to detect on x86_64,
//! and the wasm32 build has SIMD128 when it is enabled (the web build enables it).

fn main() {
    cfg_aliases::cfg_aliases! {
        packed: { any(target_arch = "x86_64", all(target_arch = "wasm32", target_feature = "simd128")) },
    }
}
