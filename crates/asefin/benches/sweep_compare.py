#!/usr/bin/env python3
"""asefin's 10 000-point stability sweep against numpy doing the same eigenvalue work, in one run.

The study is fixtures/studies/dynamic-pressure-10000.toml (the reference fin at sea level,
q = 1000 + 30 i Pa): per point the eigenvalues of the aeroelastic state matrix (34 states) and
of the AEM1 and AEM2 closed loops (37 states each), 30 000 eigenvalue problems in all.

1. `asefin sweep` (release binary, the whole process: modes, GAF, RFA, PD design, 10 000 points,
   CSV on stdout), median of RUNS runs;
2. the same 30 000 state matrices, written once by
   `ASEFIN_DUMP_STATE_MATRICES=DIR cargo bench -p asefin --bench stability_point`, given to
   `numpy.linalg.eigvals` as three stacked arrays (LAPACK's dgeev without vectors: balancing,
   Hessenberg reduction, double-shift QR, the same algorithm), median of RUNS runs; only the
   eigenvalue calls are timed, not the reading of the files.

Both print their largest real part at the first point so the two can be seen to agree.

Run from the repository root, after `cargo build --release -p asefin`:
    python3 crates/asefin/benches/sweep_compare.py [RUNS]
numpy comes from the user's environment (it is not a dependency of asefin).
"""

import os
import statistics
import subprocess
import sys
import time

import numpy as np

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5
STUDY = "fixtures/studies/dynamic-pressure-10000.toml"
BINARY = "target/release/asefin"
DUMP = os.environ.get("ASEFIN_DUMP_STATE_MATRICES", "target/stability-matrices")


def dump_matrices():
    if os.path.exists(os.path.join(DUMP, "shapes.txt")):
        return
    env = dict(os.environ, ASEFIN_DUMP_STATE_MATRICES=os.path.abspath(DUMP))
    subprocess.run(
        ["cargo", "bench", "-q", "-p", "asefin", "--bench", "stability_point"],
        env=env,
        check=True,
    )


def time_asefin():
    times = []
    first = None
    for _ in range(RUNS):
        t = time.perf_counter()
        out = subprocess.run(
            [BINARY, "sweep", STUDY], capture_output=True, text=True, check=True
        ).stdout
        times.append(time.perf_counter() - t)
        first = out.splitlines()[1].split(",")[1:4]
    return times, first


def time_numpy():
    stacks = []
    with open(os.path.join(DUMP, "shapes.txt")) as f:
        for line in f:
            name, count, order = line.split()
            count, order = int(count), int(order)
            a = np.fromfile(os.path.join(DUMP, name + ".f64"), dtype="<f8")
            stacks.append(a.reshape(count, order, order))
    times = []
    first = None
    for _ in range(RUNS):
        t = time.perf_counter()
        values = [np.linalg.eigvals(a) for a in stacks]
        times.append(time.perf_counter() - t)
        first = [v[0].real.max() for v in values]
    return times, first


def main():
    dump_matrices()
    asefin_times, asefin_first = time_asefin()
    numpy_times, numpy_first = time_numpy()
    a = statistics.median(asefin_times)
    n = statistics.median(numpy_times)
    print(f"10 000 stability points (30 000 eigenvalue problems), median of {RUNS} runs:")
    print(f"  asefin sweep (whole process, {os.cpu_count()} cores): {a:.3f} s  runs {[round(t, 3) for t in asefin_times]}")
    print(f"  numpy.linalg.eigvals {np.__version__} (eigenvalues only): {n:.3f} s  runs {[round(t, 3) for t in numpy_times]}")
    print(f"  numpy / asefin: {n / a:.2f}x")
    print(f"  max Re at q = 1000 Pa: asefin {asefin_first}, numpy {[f'{v:.10g}' for v in numpy_first]}")


if __name__ == "__main__":
    main()
