//! The generalised eigenproblem K Φ = M Φ Ω (method.md §3, issue #3).
