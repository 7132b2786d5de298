//! Parametrised scenes of the speed-against-accuracy chart (`glemu-chart`, `crate::chart`),
//! named by their settings:
//! - `chart_aa:<pattern>:<passes>` — grid | r2 | halton | random, 1…66 passes;
//! - `chart_env:<map>:<size>:<filter>:<slices>` — cube | cubeseam | sphere | parab, a power
//!   of two, nearest | linear | mipmap, the sphere's slices (stacks = slices / 2).
//!
//! They need an accumulation buffer only for `chart_aa` with more than one pass.

use super::Runner;
use crate::chart::{aa, env, jitter::Pattern};

/// The chart scene called `name`, or `None`.
pub fn scene(name: &str) -> Option<Runner> {
    let parts: Vec<&str> = name.split(':').collect();
    match parts.as_slice() {
        ["chart_aa", pattern, n] => aa::scene(Pattern::parse(pattern)?, n.parse().ok()?),
        ["chart_env", map, size, filter, slices] => env::scene(
            env::MapKind::parse(map)?,
            size.parse().ok()?,
            env::Filter::parse(filter)?,
            slices.parse().ok()?,
        ),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::scene;

    #[test]
    fn names_parse_and_bad_names_do_not() {
        assert!(scene("chart_aa:r2:16").is_some());
        assert!(scene("chart_aa:grid:16").is_some());
        assert!(scene("chart_aa:grid:8").is_none(), "the rotated grid has square sizes only");
        assert!(scene("chart_aa:r2:67").is_none());
        assert!(scene("chart_env:cube:16:linear:8").is_some());
        assert!(scene("chart_env:cube:17:linear:8").is_none());
        assert!(scene("chart_env:torus:16:linear:8").is_none());
        assert!(scene("chart_env:cube:16:linear").is_none());
        assert!(scene("lit_flat").is_none());
    }
}
