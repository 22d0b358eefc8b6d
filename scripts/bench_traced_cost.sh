#!/bin/bash
# Times two builds side by side, round by round (the machine's load drifts, so only figures of
# one run compare): the contour stage of `physmorph bench`, and the CLI's image morph of a
# photograph into the photo-like fixture with its warped GIF (the README's photo morph).
# Usage: scripts/bench_traced_cost.sh OLD_PHYSMORPH NEW_PHYSMORPH   (from the repository root)
set -euo pipefail
OLD=$1 NEW=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in 1 2 3; do
  for b in OLD NEW; do
    bin=${!b}
    echo "## round $r, $b: physmorph bench --stages contour --repeats 7 -q"
    "$bin" bench --stages contour --repeats 7 -q | grep "^contour"
    s=$(date +%s.%N)
    for _ in 1 2 3; do
      "$bin" morph tests/fixtures/photos/coffee.jpg tests/fixtures/photo_like.jpg --pick 146,72 \
        --pick 100,70 --tolerance 25 --blur 1.5 --warp-gif "$out/w.gif" -o "$out/r.json" -q
    done
    e=$(date +%s.%N)
    n=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['steps']))" "$out/r.json")
    ms=$(python3 -c "import sys; print(f'{(float(sys.argv[2]) - float(sys.argv[1])) / 3 * 1000:.0f}')" "$s" "$e")
    echo "## round $r, $b: physmorph morph coffee.jpg photo_like.jpg --pick 146,72 --pick 100,70 --tolerance 25 --blur 1.5 --warp-gif F (3 runs, $n steps): $ms ms a run"
  done
done
