#!/usr/bin/env python3
"""Whether B's modes only up to the matching band pay (issue #23): LAPACK's solves by index
range against its full solves, on the element's own M and K.

    python3 scripts/bench_partial_solve.py target/release/physmorph

For m = 200 and 1000 nodes, an ellipse (the B of bench_eigen's morph) is modelled by
`physmorph modes --dump-matrices`; then, on one OpenBLAS thread (as the morph's solves run),
the least and median of several solves of K Phi = M Phi Omega: all 2m modes by divide and
conquer (dsygvd, scipy.linalg.eigh's default, the algorithm of our solve) against the lowest
3 + m/2 (the matching's band at the defaults: the rigid three skipped and a quarter of the 2m
modes) by index range (dsygvx); and of the standard problem after the Cholesky reduction, all
by dsyevd against the band by dsyevr (MRRR). Run it with numpy and scipy installed and
OPENBLAS_NUM_THREADS unset: it sets one thread itself.
"""
import json, math, os, subprocess, sys, tempfile, time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"
import numpy as np  # noqa: E402  (after the thread count is set)
import scipy  # noqa: E402
import scipy.linalg as sl  # noqa: E402

physmorph = sys.argv[1] if len(sys.argv) > 1 else "target/release/physmorph"


def ellipse(m):
    # The B of bench_eigen's morph: centre (210, 190), semi-axes 120 and 80, turned by 0.3.
    c, s = math.cos(0.3), math.sin(0.3)
    out = []
    for i in range(m):
        t = 2 * math.pi * i / m
        x, y = 120 * math.cos(t), 80 * math.sin(t)
        out.append([210 + c * x - s * y, 190 + s * x + c * y])
    return out


def timed(f, rounds):
    ts = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    ts.sort()
    return ts[0], ts[len(ts) // 2]


print(f"scipy {scipy.__version__} numpy {np.__version__}, one OpenBLAS thread")
print(f"{'nodes':>5} {'order':>5} {'band':>4} {'dsygvd_ms':>10} {'dsygvx_ms':>10} {'ratio':>6} "
      f"{'dsyevd_ms':>10} {'dsyevr_ms':>10} {'ratio':>6} {'max_rel_dλ':>10}")
with tempfile.TemporaryDirectory() as tmp:
    for m in (200, 1000):
        shape = os.path.join(tmp, f"b{m}.json")
        modes = os.path.join(tmp, f"modes{m}.json")
        with open(shape, "w") as f:
            json.dump({"format": "physmorph-shape/1", "nodes": ellipse(m)}, f)
        subprocess.run([physmorph, "modes", shape, "--dump-matrices", "-q", "-o", modes], check=True)
        with open(modes) as f:
            d = json.load(f)
        mass, stiff = np.array(d["mass"]), np.array(d["stiffness"])
        n = mass.shape[0]
        band = 3 + n // 4
        rounds = 15 if n <= 400 else 3
        full = timed(lambda: sl.eigh(stiff, mass, driver="gvd"), rounds)
        part = timed(lambda: sl.eigh(stiff, mass, subset_by_index=[0, band - 1], driver="gvx"), rounds)
        l = np.linalg.cholesky(mass)
        c = sl.solve_triangular(l, sl.solve_triangular(l, stiff, lower=True).T, lower=True)
        c = (c + c.T) / 2
        sfull = timed(lambda: sl.eigh(c, driver="evd"), rounds)
        spart = timed(lambda: sl.eigh(c, subset_by_index=[0, band - 1], driver="evr"), rounds)
        w_full = sl.eigh(stiff, mass, eigvals_only=True, driver="gvd")[:band]
        w_part = sl.eigh(stiff, mass, eigvals_only=True, subset_by_index=[0, band - 1], driver="gvx")
        scale = max(abs(w_full).max(), 1e-300)
        diff = abs(w_full - w_part).max() / scale
        print(f"{m:>5} {n:>5} {band:>4} {full[1]*1e3:>10.1f} {part[1]*1e3:>10.1f} {part[1]/full[1]:>5.2f}x "
              f"{sfull[1]*1e3:>10.1f} {spart[1]*1e3:>10.1f} {spart[1]/sfull[1]:>5.2f}x {diff:>10.1e}")
        print(f"{'':>5} {'least':>5} {'':>4} {full[0]*1e3:>10.1f} {part[0]*1e3:>10.1f} {part[0]/full[0]:>5.2f}x "
              f"{sfull[0]*1e3:>10.1f} {spart[0]*1e3:>10.1f} {spart[0]/sfull[0]:>5.2f}x")
