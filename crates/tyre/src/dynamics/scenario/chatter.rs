//! The contact-chatter warning of a run (D5.25).

use crate::steady::ValidityWarning;

/// Touchdowns per node passage, beyond the patch's growth, above which a run is said to
/// chatter.
const CHATTER_LIMIT: f64 = 1.5;

/// Node passages below which a run is too short (or too slow) to judge.
const CHATTER_MIN_PASSAGES: f64 = 10.0;

/// The contact-chatter warning of a run with `touchdowns` over `passages` node passages, at
/// most `stuck_max` nodes stuck at once, at time step `dt` (s) against the free ring's limit
/// `dt_max` (s). Rolling lands one node per passage, plus at most one per node the patch grows
/// by: the quantity is `(touchdowns − stuck_max − 2)/passages`. Chatter (nodes that peel off
/// at the trailing edge landing and leaving again, several times per passage) was seen at
/// large N near the free ring's stability limit: N = 4096 at 0.8 dt_max lands 5–7 nodes per
/// passage, and its means are wrong; at 0.5 dt_max, one (D5.25). A patch that breathes under repeated loading at low
/// speed lands more nodes too, so the message names both; runs of fewer than 10 passages are
/// not judged.
pub fn chatter_warning(
    touchdowns: usize,
    passages: f64,
    stuck_max: usize,
    dt: f64,
    dt_max: f64,
) -> Option<ValidityWarning> {
    if passages.is_nan() || passages < CHATTER_MIN_PASSAGES {
        return None;
    }
    let per_passage = (touchdowns as f64 - stuck_max as f64 - 2.0) / passages;
    (per_passage > CHATTER_LIMIT).then(|| ValidityWarning {
        quantity: "touchdowns per node passage beyond the patch's growth".into(),
        value: per_passage,
        limit: CHATTER_LIMIT,
        message: format!(
            "the contact chatters (nodes land and leave several times per node passage) or \
             the patch breathes under repeated loading; with steady inputs it is chatter, and \
             the means are not to be trusted: reduce the time step (dt = {dt:.3e} s is {:.2} \
             of the stability limit {dt_max:.3e} s; 0.5 of it removed the chatter at N = 4096 \
             and 8192, D5.25)",
            dt / dt_max
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chatter_warning_allows_one_landing_per_passage_and_the_patch_growth() {
        let dt_max = 1e-5;
        // Steady rolling: one landing per passage.
        assert!(chatter_warning(1000, 1000.0, 8, 0.8e-5, dt_max).is_none());
        // A patch that grows from nothing to 40 nodes over 10 passages.
        assert!(chatter_warning(52, 10.0, 40, 0.8e-5, dt_max).is_none());
        // Too few passages to judge (a wheel at rest, or nearly).
        assert!(chatter_warning(50, 0.0, 10, 0.8e-5, dt_max).is_none());
        assert!(chatter_warning(50, 9.9, 10, 0.8e-5, dt_max).is_none());
        // Six landings per passage beyond the growth.
        let w = chatter_warning(612, 100.0, 10, 0.8e-5, dt_max).expect("a warning");
        assert!((w.value - 6.0).abs() < 1e-12 && w.limit == 1.5);
        assert!(
            w.message.contains("0.80 of the stability limit"),
            "{}",
            w.message
        );
        // Either side of the limit: 1.5 per passage beyond the allowance of 10 + 2.
        assert!(chatter_warning(1500 + 10 + 2 + 1, 1000.0, 10, 1e-6, dt_max).is_some());
        assert!(chatter_warning(1500 + 10 + 2 - 1, 1000.0, 10, 1e-6, dt_max).is_none());
    }
}
