#!/usr/bin/env python3
"""Traces drawings as a user's drawing program would make them, and morphs their images.

Usage: traced_drawings.py PHYSMORPH [PHYSMORPH ...]   (needs numpy and pillow, as pick_photos.py)

Eight white shapes on black, 512 x 512, drawn by Pillow at 4 x 4 samples a pixel (an
anti-aliased edge): a five-pointed star, a cross, an arrow, a T, a heart, a crescent, a circle
and a smooth blob. For each build given, and each shape:
- `physmorph contour SHAPE.png --nodes 60`: the largest and the mean distance from the drawn
  edge (sampled every ½ px) to the polygon of the 60 nodes, and the nodes' spacing ratio;
- for ten pairs, `physmorph morph A.png B.png --nodes 60 --warp --frames DIR`: the grey pixels
  (levels 64-191) of the middle warped frame as a share of the objects' mean area (the issue #21
  target: 2 %; `grey_a` is image A's own anti-aliased edge), and the mean level difference of the
  first and last frames from A and B.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

SIDE = 512


def star(n=5, outer=0.38, inner=0.16, c=(0.5, 0.52)):
    return [(c[0] + (outer if k % 2 == 0 else inner) * math.sin(math.pi * k / n),
             c[1] - (outer if k % 2 == 0 else inner) * math.cos(math.pi * k / n))
            for k in range(2 * n)]


def polar(r, c=(0.5, 0.5), n=720):
    return [(c[0] + r(t) * math.cos(t), c[1] + r(t) * math.sin(t))
            for t in (2 * math.pi * k / n for k in range(n))]


def heart(n=720):
    out = []
    for k in range(n):
        t = 2 * math.pi * k / n
        x = 16 * math.sin(t) ** 3
        y = 13 * math.cos(t) - 5 * math.cos(2 * t) - 2 * math.cos(3 * t) - math.cos(4 * t)
        out.append((0.5 + x * 0.021, 0.48 - y * 0.021))
    return out


def crescent(n=720):
    # The outer circle's arc outside the inner circle, then the inner circle's arc inside it.
    big, small, shift, cx, cy = 0.36, 0.30, 0.16, 0.5, 0.5
    x = (big * big - small * small + shift * shift) / (2 * shift)
    a_out, a_in = math.acos(x / big), math.acos((x - shift) / small)
    out = []
    for k in range(n):
        t = a_out + (2 * math.pi - 2 * a_out) * k / (n - 1)
        out.append((cx + big * math.cos(t), cy + big * math.sin(t)))
    for k in range(n):
        t = 2 * math.pi - a_in - (2 * math.pi - 2 * a_in) * k / (n - 1)
        out.append((cx + shift + small * math.cos(t), cy + small * math.sin(t)))
    return out


SHAPES = {
    "star": star(),
    "cross": [(0.38, 0.15), (0.62, 0.15), (0.62, 0.38), (0.85, 0.38), (0.85, 0.62), (0.62, 0.62),
              (0.62, 0.85), (0.38, 0.85), (0.38, 0.62), (0.15, 0.62), (0.15, 0.38), (0.38, 0.38)],
    "arrow": [(0.15, 0.42), (0.55, 0.42), (0.55, 0.25), (0.85, 0.5), (0.55, 0.75), (0.55, 0.58),
              (0.15, 0.58)],
    "tee": [(0.15, 0.18), (0.85, 0.18), (0.85, 0.38), (0.6, 0.38), (0.6, 0.85), (0.4, 0.85),
            (0.4, 0.38), (0.15, 0.38)],
    "heart": heart(),
    "crescent": crescent(),
    "circle": polar(lambda t: 0.33),
    "blob": polar(lambda t: 0.3 * (1 + 0.15 * math.sin(3 * t) + 0.07 * math.cos(5 * t))),
}
PAIRS = ["arrow-tee", "tee-heart", "star-crescent", "crescent-arrow", "star-cross", "cross-heart",
         "heart-star", "circle-star", "blob-tee", "cross-arrow"]


def draw(name, path):
    from PIL import Image, ImageDraw
    big = Image.new("L", (SIDE * 4, SIDE * 4), 0)
    ImageDraw.Draw(big).polygon([(x * SIDE * 4, y * SIDE * 4) for x, y in SHAPES[name]], fill=255)
    big.resize((SIDE, SIDE), Image.BOX).save(path)
    return [(x * SIDE, y * SIDE) for x, y in SHAPES[name]]


def fit(np, binary, folder):
    def to_segments(p, a, b):
        ab = b - a
        t = np.clip(((p - a) @ ab) / max(ab @ ab, 1e-12), 0, 1)
        return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)

    for name in SHAPES:
        png = os.path.join(folder, f"{name}.png")
        edge = np.array(draw(name, png))
        out = os.path.join(folder, "c.json")
        run = subprocess.run([binary, "contour", png, "--nodes", "60", "-q", "-o", out],
                             capture_output=True, text=True)
        if run.returncode:
            print(f"  {name:9s} refused: {run.stderr.strip()}")
            continue
        nodes = np.array(json.load(open(out))["nodes"])
        samples = []
        for i in range(len(edge)):
            a, b = edge[i], edge[(i + 1) % len(edge)]
            k = max(1, int(np.linalg.norm(b - a) / 0.5))
            samples += [a + (b - a) * j / k for j in range(k)]
        samples = np.array(samples)
        d = np.full(len(samples), np.inf)
        for i in range(len(nodes)):
            d = np.minimum(d, to_segments(samples, nodes[i], nodes[(i + 1) % len(nodes)]))
        chords = np.linalg.norm(np.roll(nodes, -1, 0) - nodes, axis=1)
        print(f"  {name:9s} drawn edge to the 60 nodes' polygon: max {d.max():6.2f} px, "
              f"mean {d.mean():5.2f} px; chords max/min {chords.max() / chords.min():.2f}")


def morphs(np, binary, folder):
    from PIL import Image
    within = 0
    for pair in PAIRS:
        a, b = pair.split("-")
        pa, pb = os.path.join(folder, f"{a}.png"), os.path.join(folder, f"{b}.png")
        draw(a, pa)
        draw(b, pb)
        frames = tempfile.mkdtemp(dir=folder)
        run = subprocess.run([binary, "morph", pa, pb, "--nodes", "60", "--warp", "--frames",
                              frames, "-q", "-o", os.path.join(frames, "r.json")],
                             capture_output=True, text=True)
        if run.returncode:
            print(f"  {pair:16s} refused: {run.stderr.strip()}")
            continue
        warped = sorted(f for f in os.listdir(frames) if f.startswith("warp_"))
        level = lambda f: np.asarray(Image.open(os.path.join(frames, f)).convert("L")).astype(int)
        ia, ib = np.asarray(Image.open(pa)).astype(int), np.asarray(Image.open(pb)).astype(int)
        area = 0.5 * ((ia > 127).sum() + (ib > 127).sum())
        grey = lambda img: 100 * ((img >= 64) & (img <= 191)).sum() / area
        middle = grey(level(warped[len(warped) // 2]))
        first = abs(level(warped[0]) - ia).mean()
        last = abs(level(warped[-1]) - ib).mean()
        within += middle <= 2.0
        print(f"  {pair:16s} {len(warped):3d} steps, grey_a {grey(ia):4.2f} %, middle frame grey "
              f"{middle:5.2f} %; first {first:.2f}, last {last:.2f} levels from A and B")
    print(f"  {within} of {len(PAIRS)} pairs within 2 % grey")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    import numpy as np
    with tempfile.TemporaryDirectory() as folder:
        for binary in sys.argv[1:]:
            version = subprocess.run([binary, "--version"], capture_output=True, text=True)
            print(f"{binary} ({version.stdout.strip()})")
            fit(np, binary, folder)
            morphs(np, binary, folder)


if __name__ == "__main__":
    main()
