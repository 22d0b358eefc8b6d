//! The physical model: Sclaroff's Gaussian isoparametric element, virtual materials and Rayleigh damping (method.md §1-2, issue #3).
