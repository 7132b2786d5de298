//! The Pareto front of (time, error) points: a point is on it when no other point is at least
//! as fast and at least as accurate, and strictly better in one of the two.

/// Indices of the points on the front of `pts` = (time, error), sorted by time.
pub fn front(pts: &[(f64, f64)]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..pts.len()).filter(|&i| pts[i].0.is_finite() && pts[i].1.is_finite()).collect();
    idx.sort_by(|&a, &b| pts[a].0.total_cmp(&pts[b].0).then(pts[a].1.total_cmp(&pts[b].1)));
    let mut out = Vec::new();
    let mut best = f64::INFINITY;
    for i in idx {
        if pts[i].1 < best {
            best = pts[i].1;
            out.push(i);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::front;

    /// The definition, checked pairwise.
    fn dominated(pts: &[(f64, f64)], i: usize) -> bool {
        pts.iter().enumerate().any(|(j, q)| {
            j != i && q.0 <= pts[i].0 && q.1 <= pts[i].1 && (q.0 < pts[i].0 || q.1 < pts[i].1)
        })
    }

    #[test]
    fn front_is_exactly_the_undominated_points() {
        let mut s: u64 = 12345;
        for _ in 0..200 {
            let pts: Vec<(f64, f64)> = (0..12)
                .map(|_| {
                    s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    (((s >> 33) % 10) as f64, ((s >> 45) % 10) as f64)
                })
                .collect();
            let f = front(&pts);
            for i in 0..pts.len() {
                if dominated(&pts, i) {
                    assert!(!f.contains(&i), "{pts:?}: dominated {i} on the front");
                } else {
                    // Exact duplicates: the front keeps one of them.
                    assert!(f.iter().any(|&k| pts[k] == pts[i]), "{pts:?}: {i} missing");
                }
            }
            for (a, &i) in f.iter().enumerate() {
                assert!(f[a + 1..].iter().all(|&k| pts[k] != pts[i]), "{pts:?}: duplicate kept twice");
            }
        }
        assert_eq!(front(&[(1.0, 5.0), (2.0, 1.0), (3.0, 3.0), (0.5, 9.0)]), vec![3, 0, 1]);
    }
}
