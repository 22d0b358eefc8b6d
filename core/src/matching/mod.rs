//! Node correspondence by modal matching (eq. 6-9, method.md §3, issue #4).
