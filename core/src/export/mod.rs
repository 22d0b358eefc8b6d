//! Exports: PNG frames, animated GIF, SVG (issue #7).
