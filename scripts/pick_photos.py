#!/usr/bin/env python3
"""Measures the colour pick (issue #21, method.md §10) on two real photographs against masks
made by hand.

Usage: pick_photos.py PHYSMORPH [--write-photos] [--audit]

The photographs are scikit-image's `chelsea` (Stefan van der Walt, CC0) and `coffee` (Rachel
Michetti, CC0), halved to 225 × 150 and 300 × 200 px (Lanczos, JPEG quality 88) and committed
as tests/fixtures/photos/; `--write-photos` writes them again from scikit-image (install it
with `pip install scikit-image pillow` in a virtual environment first). The masks are polygons
placed by eye on 4-8× enlargements with a pixel grid: the coffee's surface inside the cup, and
the cat against the wall behind it (its outline along the image border included). Their
boundaries are uncertain by about 1 px (coffee) and 2-3 px (the cat's blurred cheek).

Where the photograph shows one sharp edge, the masks follow it as measured, not as placed by
eye (corrected on 2026-12-25; the placement by eye had put the cat's left ear 5-11 px into the
wall):
- coffee: along the ray from (146, 72) through each vertex, the crema's yellow (CIE b*, about
  40-60) falls to the white cup's (under 10). Where that fall is sharp (its steepest step at
  least 8 b* a px, and within 1 px of where b* crosses halfway), the vertex sits halfway
  between the steepest step and the halfway crossing: 13 of the 24 vertices moved, by 0.4-3.5
  px. Elsewhere (the top and the upper left, where the cup's shadowed wall is as yellow as the
  crema) the vertices stay where they were placed; there the edge in L* is within 2 px of them.
- cat, the left ear: on each third row from 3 to 60, the wall (grey level 150-190) falls to the
  fur (85-110) across 3-4 px; the vertex is where the row crosses halfway between the two
  (the steepest step on rows 9 and 12, where the wall itself darkens towards the ear, and on
  the top row that of rows 6 and 9, 18.5: above row 6 the tip of the ear is as dark as the
  wall). The ear meets the image's left border at row 63 (52 as placed by eye).
`--audit` prints those measurements from the photographs (it needs numpy and pillow).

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

COFFEE = [(145, 49), (165, 50), (180, 55), (186.9, 60), (193.4, 64.5), (191.5, 70), (190.6, 75),
          (186.2, 79.5), (182.7, 84.2), (175.4, 89.5), (165.1, 93.9), (157.9, 95.8), (145, 96.3),
          (132.9, 94.4), (127, 92.7), (117.8, 88.4), (110.8, 83.9), (105.8, 79.6), (103, 74.9),
          (99.5, 69.9), (103.1, 65), (105.6, 60), (111, 55), (127.5, 50)]
CAT = [(18.5, 0), (197, 0), (190, 15), (182, 30), (180, 40), (179, 50), (180, 60), (180, 70),
       (178, 80), (176, 90), (173, 100), (170, 110), (166, 120), (163, 130), (160, 140),
       (158, 150), (0, 150), (0, 63), (3.8, 60), (6.4, 57), (9.7, 54), (12.1, 51), (13.7, 48),
       (13.5, 42), (13.3, 39), (14.2, 33), (15, 27), (15, 21), (15.8, 15), (16.5, 12), (18, 6)]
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


def audit():
    """Prints the profiles the masks' measured vertices come from (see the docstring)."""
    import numpy as np
    from PIL import Image

    def lab_b(rgb):
        c = rgb / 255.0
        lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
        m = np.array([[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750],
                      [0.0193339, 0.1191920, 0.9503041]])
        xyz = lin @ m.T / np.array([0.95047, 1.0, 1.08883])
        f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
        return 200 * (f[..., 1] - f[..., 2])

    def bilinear(img, x, y):
        x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
        fx, fy = x - x0, y - y0
        return (img[y0, x0] * (1 - fx) * (1 - fy) + img[y0, x0 + 1] * fx * (1 - fy)
                + img[y0 + 1, x0] * (1 - fx) * fy + img[y0 + 1, x0 + 1] * fx * fy)

    b = lab_b(np.asarray(Image.open(PHOTOS / "coffee.jpg").convert("RGB"), dtype=float))
    print("coffee: b* along the ray from (146, 72) through each vertex, offsets outward in px")
    for x, y in COFFEE:
        r = math.hypot(x - 146, y - 72)
        ux, uy = (x - 146) / r, (y - 72) / r
        offs = np.arange(-10, 10.01, 0.25)
        v = bilinear(b, x + offs * ux, y + offs * uy)
        steps = np.diff(v)
        k = int(np.argmin(steps))
        steepest = offs[k] + 0.125
        half = (v[offs <= -6].mean() + v[offs >= 0].min()) / 2
        cross = next((offs[i] + 0.25 * (v[i] - half) / (v[i] - v[i + 1])
                      for i in range(len(offs) - 1) if offs[i] >= -8 and v[i] >= half > v[i + 1]),
                     None)
        sharp = -steps[k] * 4 >= 8 and cross is not None and abs(cross - steepest) <= 1
        where = f"{(cross + steepest) / 2:+.2f}" if sharp else "no sharp edge: placed by eye"
        print(f"  ({x:5.1f}, {y:4.1f}): steepest {-steps[k] * 4:4.1f} b*/px at {steepest:+5.2f},"
              f" halfway at {'-' if cross is None else f'{cross:+.2f}'}: edge {where}")
    grey = np.asarray(Image.open(PHOTOS / "chelsea.jpg").convert("RGB"), dtype=float).mean(2)
    print("cat's left ear: each row's wall (x 0-4) and fur levels, and where it crosses halfway")
    for y in range(3, 61, 3):
        row = grey[y]
        wall = row[0:5].mean()
        for x in range(1, 30):
            fur = np.median(row[x + 2:x + 8])
            half = (wall + fur) / 2
            if wall - fur > 30 and row[x - 1] >= half > row[x]:
                at = x - 1 + (row[x - 1] - half) / (row[x - 1] - row[x])
                s = int(np.argmin(np.diff(row[:30])))
                print(f"  row {y:2d}: wall {wall:3.0f}, fur {fur:3.0f}, halfway at x = {at:4.1f}, "
                      f"steepest step at x = {s + 0.5:4.1f}")
                break


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if "--write-photos" in sys.argv[2:]:
        write_photos()
    if "--audit" in sys.argv[2:]:
        audit()
        return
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
