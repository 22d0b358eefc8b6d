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

Where the photograph shows the edge, the masks follow it as measured, not as placed by eye
(corrected on 2026-12-25: the placement by eye had put the cat's left ear 5-11 px into the wall,
and the coffee's edge on the far half of the cup up to 14 px into the cup's wall):
- coffee: along the ray from (146, 72) through each vertex, each sample is given the nearest
  (CIE76) of four reference colours, each the mean L*a*b* of a region: the cup's shadowed
  inner wall above the coffee (x 140-152, y 36-44), the coffee's dark edge (y 50-54), the
  crema (y 70-80) and the white rim (y 98-100). Where more than 3 px of the wall's colour lie
  between the coffee's colours and the white rim's (or the ray's end), the vertex is where the
  coffee's give way to the wall's, the two distances equal: 11 vertices of the far half of the
  cup, 0.4-14.3 px from where they were placed, for the placement by eye had taken in the band
  of wall between the coffee and the white rim on the right, up to 14 px wide (its colour, the
  mean of x 184-189, y 62-68, is printed beside the wall's: the same). Elsewhere the crema
  meets the white rim directly, across 1-2.75 px of the wall's colour (the blur of that edge),
  and the crema's yellow (CIE b*, about 40-60) falls to the white's (under 10): where that fall
  is sharp (its steepest step at least 8 b* a px, and within 1 px of where b* crosses halfway),
  the vertex sits halfway between the steepest step and the halfway crossing (each of the 13
  others; up to 3.5 px from where they were placed).
- cat, the left ear: on each third row from 3 to 60, the wall (grey level 150-190) falls to the
  fur (85-110) across 3-4 px; the vertex is where the row crosses halfway between the two
  (the steepest step on rows 9 and 12, where the wall itself darkens towards the ear, and on
  the top row that of rows 6 and 9, 18.5: above row 6 the tip of the ear is as dark as the
  wall). The ear meets the image's left border at row 63 (52 as placed by eye).
`--audit` prints those measurements from the photographs (it needs numpy and pillow).

For each photograph, seed, blur and tolerance, it runs `PHYSMORPH contour PHOTO --pick X,Y
--tolerance T --blur B` (60 nodes) and prints the share of the outline's length within 3 px of
the hand mask's boundary, and the share of that boundary within 3 px of the outline (the
issue's target: 95 %): for the 60 nodes' polygon, and for the traced outline before the
smoothing (the shape file's `outline`, which the image morph follows between the nodes).
"""
import json
import math
import subprocess
import sys
from pathlib import Path

PHOTOS = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "photos"

COFFEE = [(144.9, 47.1), (163.6, 51.6), (173.5, 58.3), (176.7, 63.0), (179.2, 66.7), (180.3, 70.5),
          (184.7, 74.6), (186.2, 79.5), (182.7, 84.2), (175.4, 89.5), (165.1, 93.9), (157.9, 95.8),
          (145.0, 96.3), (132.9, 94.4), (127.0, 92.7), (117.8, 88.4), (110.8, 83.9), (105.8, 79.6),
          (103.0, 74.9), (99.5, 69.9), (103.8, 65.1), (107.0, 60.4), (111.4, 55.2), (126.4, 48.7)]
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

    def lab(rgb):
        c = rgb / 255.0
        lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
        m = np.array([[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750],
                      [0.0193339, 0.1191920, 0.9503041]])
        xyz = lin @ m.T / np.array([0.95047, 1.0, 1.08883])
        f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
        return 116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])

    def bilinear(img, x, y):
        x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
        fx, fy = x - x0, y - y0
        return (img[y0, x0] * (1 - fx) * (1 - fy) + img[y0, x0 + 1] * fx * (1 - fy)
                + img[y0 + 1, x0] * (1 - fx) * fy + img[y0 + 1, x0 + 1] * fx * fy)

    el, ea, eb = lab(np.asarray(Image.open(PHOTOS / "coffee.jpg").convert("RGB"), dtype=float))

    def mean_lab(xs, ys):
        pts = [(x, y) for x in xs for y in ys]
        return [np.mean([c[y, x] for x, y in pts]) for c in (el, ea, eb)]

    print("coffee: L* a* b* of the cup's shadowed wall above the coffee (x 140-152, y 36-44), of"
          " the band between the coffee and the white rim on the right (x 184-189, y 62-68), of"
          " the coffee's dark edge (x 140-152, y 50-54) and of the crema (x 140-152, y 70-80):")
    regions = [("wall", range(140, 153), range(36, 45)),
               ("band", range(184, 190), range(62, 69)),
               ("dark edge", range(140, 153), range(50, 55)),
               ("crema", range(140, 153), range(70, 81)),
               ("white", range(140, 153), range(98, 101))]
    refs = {k: np.array(mean_lab(xs, ys)) for k, xs, ys in regions}
    for what, _, _ in regions:
        print(f"  {what:9s} L* {{:5.1f}}  a* {{:5.1f}}  b* {{:5.1f}}".format(*refs[what]))
    # The band is printed to be compared with the wall; the samples are classed by the others.
    classes = ["wall", "dark edge", "crema", "white"]
    print("coffee: along the ray from (146, 72) through each vertex, offsets outward in px")
    for x, y in COFFEE:
        r = math.hypot(x - 146, y - 72)
        ux, uy = (x - 146) / r, (y - 72) / r
        offs = np.arange(-16, 10.01, 0.25)
        px, py = x + offs * ux, y + offs * uy
        lv, av, v = bilinear(el, px, py), bilinear(ea, px, py), bilinear(eb, px, py)
        # Each sample's class: the nearest (CIE76) of the four reference colours. The edge is
        # the outermost place where the coffee's (dark edge or crema) gives way to the wall's or
        # the white rim's, where the two distances are equal.
        samples = np.stack([lv, av, v], 1)
        near = {k: np.linalg.norm(samples - refs[k], axis=1) for k in classes}
        inside = np.minimum(near["dark edge"], near["crema"])
        outside = np.minimum(near["wall"], near["white"])
        margin = outside - inside
        edges = [i for i in range(len(offs) - 1) if margin[i] > 0 >= margin[i + 1]]
        i = edges[-1] if edges else None
        cross = None if i is None else offs[i] + 0.25 * margin[i] / (margin[i] - margin[i + 1])
        # How far the wall's colour reaches beyond, out to the white rim's or the ray's end.
        wall = 0
        while i is not None and i + 1 + wall < len(offs) and (
                near["wall"][i + 1 + wall] < near["white"][i + 1 + wall]):
            wall += 1
        if wall * 0.25 >= 3:
            print(f"  ({x:5.1f}, {y:4.1f}): the coffee's colours out to {cross:+.2f}, then the"
                  f" wall's over {wall * 0.25:.2f} px: edge {cross:+.2f}")
            continue
        # The steepest fall of b* from 10 px inside the vertex on.
        first = int(np.searchsorted(offs, -10))
        steps = np.diff(v[first:])
        k = int(np.argmin(steps)) + first
        steepest = offs[k] + 0.125
        half = (v[(offs >= -10) & (offs <= -6)].mean() + v[(offs >= 0) & (offs <= 10)].min()) / 2
        cross = next((offs[i] + 0.25 * (v[i] - half) / (v[i] - v[i + 1])
                      for i in range(len(offs) - 1) if offs[i] >= -8 and v[i] >= half > v[i + 1]),
                     None)
        sharp = -steps[k - first] * 4 >= 8 and cross is not None and abs(cross - steepest) <= 1
        where = f"{(cross + steepest) / 2:+.2f}" if sharp else "no sharp edge: placed by eye"
        print(f"  ({x:5.1f}, {y:4.1f}): the wall's colour over {wall * 0.25:.2f} px only;"
              f" steepest {-steps[k - first] * 4:4.1f} b*/px at {steepest:+5.2f},"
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
                shape = json.loads(run.stdout)
                nodes = [tuple(p) for p in shape["nodes"]]
                traced = [tuple(p) for p in shape["outline"]]
                print(what, f"outline within 3 px of the mask {share_within(nodes, mask):.3f},",
                      f"mask within 3 px of the outline {share_within(mask, nodes):.3f};",
                      f"traced outline {share_within(traced, mask):.3f},",
                      f"mask within 3 px of it {share_within(mask, traced):.3f}")


if __name__ == "__main__":
    main()
