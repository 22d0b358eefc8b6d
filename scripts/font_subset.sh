#!/bin/sh
# Writes core/assets/DejaVuSans-labels.ttf, the typeface of the labels in raster pictures
# (core/src/render/text.rs): Debian's DejaVu Sans (fonts-dejavu-core) cut to printable ASCII
# and the symbols our labels and units use, without hinting or layout tables (fontdue reads
# neither), 23 kB. Needs fonttools (`pip install fonttools` in a virtual environment).
# Usage: scripts/font_subset.sh [PATH/TO/DejaVuSans.ttf]
set -eu
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
out=$(dirname "$0")/../core/assets/DejaVuSans-labels.ttf
# ASCII; § ° ± ² ³ µ · ¼ ½ ×; Δ Σ Φ Ω α β δ λ ν ξ σ φ ω; ᵀ; – — ‖ …; ⁰ ₁ ₂; → − ∞ ≈ ≠ ≤ ≥.
unicodes="U+0020-007E,U+00A7,U+00B0,U+00B1,U+00B2,U+00B3,U+00B5,U+00B7,U+00BC,U+00BD,U+00D7"
unicodes="$unicodes,U+0394,U+03A3,U+03A6,U+03A9,U+03B1,U+03B2,U+03B4,U+03BB,U+03BD,U+03BE"
unicodes="$unicodes,U+03C3,U+03C6,U+03C9,U+1D40,U+2013,U+2014,U+2016,U+2026,U+2070,U+2081"
unicodes="$unicodes,U+2082,U+2192,U+2212,U+221E,U+2248,U+2260,U+2264,U+2265"
# Every name record is kept: the license asks that its copyright notices go with the font.
pyftsubset "$src" --unicodes="$unicodes" --no-hinting --layout-features='' \
  --drop-tables+=GSUB,GPOS,GDEF,kern,FFTM --name-IDs='*' --output-file="$out"
