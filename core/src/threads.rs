//! Two independent pieces of work side by side (issue #23).
//!
//! A morph's two shapes are modelled and solved independently (method.md §2-3), and the dense
//! eigensolve of each is most of a large morph's time. With the crate feature `threads` (on in
//! the command line's build) they run on two of rayon's threads, each solve itself on one
//! thread; without it (wasm32 has no threads) one after the other. The matching uses the same
//! two threads: each shape's contexts and halves of their χ² beside eq. 9, and halves of the
//! offset search's offsets and of the alignment's starts, each half combined so that the
//! serial order's result comes back.
//! The results are the same either way: nothing is shared between the two.

/// Runs `a` and `b`, on two threads with the feature `threads`, and returns both results.
pub fn join<A: Send, B: Send>(
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(feature = "threads")]
    {
        rayon::join(a, b)
    }
    #[cfg(not(feature = "threads"))]
    {
        (a(), b())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_results_come_back_in_order() {
        let (x, y) = join(|| (0..1000u64).sum::<u64>(), || "b".repeat(3));
        assert_eq!((x, y.as_str()), (499500, "bbb"));
    }
}
