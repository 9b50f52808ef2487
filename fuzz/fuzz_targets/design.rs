//! cargo-fuzz target: arbitrary bytes as a design file through the whole pipeline
//! (`cargo +nightly fuzz run design fuzz/corpus/design -- -max_total_time=600`).
#![no_main]

use libfuzzer_sys::fuzz_target;

include!("../pipeline.rs");

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        pipeline(text);
    }
});
