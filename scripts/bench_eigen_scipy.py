#!/usr/bin/env python3
"""Times scipy.linalg.eigh(K, M) on matrices written by `core/examples/bench_eigen.rs`.

Usage: bench_eigen_scipy.py DIR REPEATS THREADS ORDER...
       bench_eigen_scipy.py DIR serve THREADS ORDER...

DIR holds, per order n, `mass_n.f64`, `stiffness_n.f64` (n*n little-endian f64, symmetric,
so row- and column-major agree) and `eigenvalues_n.f64` (ours, to compare). THREADS is the
BLAS thread count (0 = the library's default). Prints one JSON object:
{"numpy": ..., "scipy": ..., "blas": ..., "threads": ..., "runs": [{"order", "median_s",
"min_s", "max_s", "repeats", "max_rel_eigenvalue_diff"}, ...]}.

With `serve` in place of REPEATS it loads the matrices, solves each order once to warm up,
prints one JSON line {"numpy", "scipy", "blas", "threads"}, and then times one solve for each
line ORDER read from standard input, printing its seconds on a line of its own: so that the
caller can interleave these solves with its own runs, each pair timed under the same load.

numpy and scipy are imported from the running interpreter; when missing, the script creates a
virtual environment under target/bench-venv, installs them there and re-runs itself.
"""
import json
import os
import subprocess
import sys
import time
from pathlib import Path


def ensure_scipy():
    try:
        import numpy  # noqa: F401
        import scipy  # noqa: F401
        return
    except ImportError:
        pass
    venv = Path(__file__).resolve().parent.parent / "target" / "bench-venv"
    python = venv / "bin" / "python"
    if os.environ.get("PHYSMORPH_BENCH_VENV") == "1":
        sys.exit("numpy/scipy still missing inside the bench venv")
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "numpy", "scipy"], check=True)
    env = dict(os.environ, PHYSMORPH_BENCH_VENV="1")
    sys.exit(subprocess.run([str(python), __file__, *sys.argv[1:]], env=env).returncode)


def main():
    directory, threads = Path(sys.argv[1]), int(sys.argv[3])
    serve = sys.argv[2] == "serve"
    repeats = 0 if serve else int(sys.argv[2])
    orders = [int(a) for a in sys.argv[4:]]
    if threads > 0:
        # Must be set before numpy loads its BLAS.
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ[var] = str(threads)
    ensure_scipy()
    import numpy as np
    import scipy
    import scipy.linalg

    blas = "unknown"
    try:
        info = np.show_config(mode="dicts")
        blas = info["Build Dependencies"]["blas"]["name"]
    except Exception:  # older numpy: no dict mode
        pass

    def load(name, n):
        return np.fromfile(directory / f"{name}_{n}.f64", dtype="<f8")

    if serve:
        matrices = {}
        for n in orders:
            matrices[n] = (load("stiffness", n).reshape(n, n), load("mass", n).reshape(n, n))
            scipy.linalg.eigh(*matrices[n])
        versions = {"numpy": np.__version__, "scipy": scipy.__version__, "blas": blas,
                    "threads": threads}
        print(json.dumps(versions), flush=True)
        for line in sys.stdin:
            stiffness, mass = matrices[int(line)]
            t0 = time.perf_counter()
            scipy.linalg.eigh(stiffness, mass)
            print(time.perf_counter() - t0, flush=True)
        return

    runs = []
    for n in orders:
        mass = load("mass", n).reshape(n, n)
        stiffness = load("stiffness", n).reshape(n, n)
        ours = load("eigenvalues", n)
        times = []
        values = None
        for _ in range(repeats):
            t0 = time.perf_counter()
            values, _vectors = scipy.linalg.eigh(stiffness, mass)
            times.append(time.perf_counter() - t0)
        times.sort()
        top = float(np.max(np.abs(values)))
        runs.append({
            "order": n,
            "median_s": times[len(times) // 2],
            "min_s": times[0],
            "max_s": times[-1],
            "repeats": repeats,
            "max_rel_eigenvalue_diff": float(np.max(np.abs(values - ours)) / top),
        })
    print(json.dumps({
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "blas": blas,
        "threads": threads,
        "runs": runs,
    }))


if __name__ == "__main__":
    main()
