"""The Python side of the overhead measurement: the 100 flutter analyses of
crates/asefin/examples/flutter_loop.rs (reference fin, shaft.torsional_stiffness = 150 + 2 i N·m/rad, default
velocity grid) through the package. Prints the median and total wall time of one call, the
last line as `python median_ms=… total_s=…`.

    python bench/flutter_loop.py [REPEATS]
"""

from __future__ import annotations

import pathlib
import statistics
import sys
import time

import asefin

CALLS = 100


def main() -> None:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    path = pathlib.Path(__file__).resolve().parents[3] / "fixtures" / "reference-fin.toml"
    base = asefin.Model.from_toml(path)
    # The doublet-lattice factors shared by the family are built by the first with_values;
    # the Rust loop builds them before its timer too.
    base.with_values({})
    times = []
    speeds = 0.0
    started = time.perf_counter()
    for _ in range(repeats):
        for i in range(CALLS):
            t = time.perf_counter()
            model = base.with_values({"shaft.torsional_stiffness": 150.0 + 2.0 * i})
            result = model.flutter()
            speeds += result.flutter_speed or 0.0
            times.append(time.perf_counter() - t)
    total = (time.perf_counter() - started) / repeats
    print(f"sum of flutter speeds {speeds:.6f} m/s")
    print(f"python median_ms={1e3 * statistics.median(times):.3f} total_s={total:.3f}")


if __name__ == "__main__":
    main()
