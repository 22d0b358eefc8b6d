#!/usr/bin/env python3
"""Measures the colour pick (issue #21, method.md §10) on two real photographs against masks
made by hand.

Usage: pick_photos.py PHYSMORPH [--write-photos]

The photographs are scikit-image's `chelsea` (Stefan van der Walt, CC0) and `coffee` (Rachel
Michetti, CC0), halved to 225 × 150 and 300 × 200 px (Lanczos, JPEG quality 88) and committed
as tests/fixtures/photos/; `--write-photos` writes them again from scikit-image (install it
with `pip install scikit-image pillow` in a virtual environment first). The masks are polygons
placed by eye on 4-8× enlargements with a pixel grid: the coffee's surface inside the cup, and
the cat against the wall behind it (its outline along the image border included). Their
boundaries are uncertain by about 1 px (coffee) and 2-3 px (the cat's blurred cheek).

For each photograph, seed, blur and tolerance, it runs `PHYSMORPH contour PHOTO --pick X,Y
--tolerance T --blur B` (60 nodes) and prints the share of the outline's length within 3 px of
the hand mask's boundary, and the share of that boundary within 3 px of the outline (the
issue's target: 95 %).
"""
import json
import math
import subprocess
import sys
from pathlib import Path

PHOTOS = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "photos"

COFFEE = [(145, 49), (165, 50), (180, 55), (186.9, 60), (190, 65), (190.6, 70), (190.6, 75),
          (188.75, 80), (185, 85), (176.25, 90), (165, 93.75), (157.5, 95), (145, 95.5),
          (132.5, 95), (126, 93.75), (115, 90), (107.5, 85), (103.75, 80), (102.25, 75),
          (101.9, 70), (103.1, 65), (105.6, 60), (111, 55), (127.5, 50)]
CAT = [(12, 0), (197, 0), (190, 15), (182, 30), (180, 40), (179, 50), (180, 60), (180, 70),
       (178, 80), (176, 90), (173, 100), (170, 110), (166, 120), (163, 130), (160, 140),
       (158, 150), (0, 150), (0, 52), (3, 48), (8, 35), (10, 20), (15, 0)]
CASES = [("coffee.jpg", COFFEE, "146,72"), ("chelsea.jpg", CAT, "120,30")]


def write_photos():
    import skimage.data
    from PIL import Image
    for name, size in [("chelsea", (225, 150)), ("coffee", (300, 200))]:
        image = Image.fromarray(getattr(skimage.data, name)()).resize(size, Image.LANCZOS)
        image.save(PHOTOS / f"{name}.jpg", quality=88)


def distance(p, poly):
    best = math.inf
    for i, a in enumerate(poly):
        b = poly[(i + 1) % len(poly)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        length2 = ex * ex + ey * ey
        t = 0.0 if length2 == 0 else ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / length2
        t = max(0.0, min(1.0, t))
        best = min(best, math.hypot(a[0] + t * ex - p[0], a[1] + t * ey - p[1]))
    return best


def share_within(a, b, within=3.0):
    """The share of closed polygon a's length within `within` px of closed polygon b."""
    near = total = 0.0
    for i, u in enumerate(a):
        v = a[(i + 1) % len(a)]
        length = math.hypot(v[0] - u[0], v[1] - u[1])
        steps = max(1, math.ceil(length / 0.5))
        for k in range(steps):
            t = (k + 0.5) / steps
            q = (u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1]))
            total += length / steps
            if distance(q, b) <= within:
                near += length / steps
    return near / total


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if "--write-photos" in sys.argv[2:]:
        write_photos()
    for name, mask, seed in CASES:
        for blur in ["0", "1.5"]:
            for tolerance in [10, 15, 20, 25, 30, 40]:
                args = [sys.argv[1], "contour", str(PHOTOS / name), "--pick", seed,
                        "--tolerance", str(tolerance), "--blur", blur, "-q"]
                run = subprocess.run(args, capture_output=True, text=True)
                what = f"{name} seed {seed} blur {blur} tolerance {tolerance}:"
                if run.returncode != 0:
                    print(what, run.stderr.strip())
                    continue
                nodes = [tuple(p) for p in json.loads(run.stdout)["nodes"]]
                print(what, f"outline within 3 px of the mask {share_within(nodes, mask):.3f},",
                      f"mask within 3 px of the outline {share_within(mask, nodes):.3f}")


if __name__ == "__main__":
    main()
