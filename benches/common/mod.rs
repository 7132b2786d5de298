//! What every bench file shares: criterion's settings (20 samples over 2 s after a 0.5 s
//! warm-up, so `cargo bench -p glemu` finishes in a few minutes on 2 cores).

use criterion::Criterion;
use std::time::Duration;

pub fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}
