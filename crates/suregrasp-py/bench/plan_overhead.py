"""What calling ``plan()`` from Python costs beyond the Rust call.

For each request it times, in this process and interleaved round by round: the Rust loop
``Analysis::plan()`` (``NativeAnalysis._time_plans``, no Python between calls), the extension's
method called from Python (``analysis._native.plan()``), and the public ``analysis.plan()``;
the best round's mean of each, and the differences. All three run on this thread and are timed
by its CPU clock (``time.thread_time``), so other processes on a shared machine do not count.
Compare the first column with a separate Rust process (wall clock):
``cargo run --release -p suregrasp-py --example plan_time --features timing-example``.

    python crates/suregrasp-py/bench/plan_overhead.py [--json FILE]
"""

from __future__ import annotations

import json
import math
import os
import sys
import time

import suregrasp

FIGURE3 = dict(mu=(0.15, 0.35), phi=5, ori=50, delta=5)


def ellipse_gon(n: int) -> suregrasp.Part:
    pts = [(20 * math.cos(2 * math.pi * k / n), 11 * math.sin(2 * math.pi * k / n)) for k in range(n)]
    return suregrasp.Part(pts, (0.7, -0.4), mu=0.3, name=f"ellipse{n}")


def per_call(f, n: int) -> float:
    t = time.thread_time()
    for _ in range(n):
        f()
    return (time.thread_time() - t) / n


def rust_per_call(a, n: int) -> float:
    t = time.thread_time()
    a._native._time_plans(n)
    return (time.thread_time() - t) / n


def main() -> None:
    triangle = suregrasp.Part([[0, 0], [10, 0], [3, 2.5]], (2.6, 1.0), mu=0.25, name="triangle")
    requests = [
        ("triangle avoiding e1", triangle, {"avoid_edges": [1]}),
        ("triangle nominal", triangle, {}),
        ("triangle figure3", triangle, FIGURE3),
        ("ellipse10 figure3", ellipse_gon(10), FIGURE3),
        ("ellipse100 figure3", ellipse_gon(100), FIGURE3),
    ]
    rows = []
    for name, part, spec in requests:
        a = part.analyse(**spec)
        once = a._native._time_plans(3) / 3
        n = max(1, min(100_000, int(0.1 / once)))
        rust, native, public = math.inf, math.inf, math.inf
        for _ in range(15):
            rust = min(rust, rust_per_call(a, n))
            native = min(native, per_call(a._native.plan, n))
            public = min(public, per_call(a.plan, n))
        rows.append(
            dict(
                request=name,
                calls_per_round=n,
                rust_us=rust * 1e6,
                extension_us=native * 1e6,
                python_us=public * 1e6,
                overhead_us=(public - rust) * 1e6,
            )
        )
        print(
            f"{name:20s} rust {rust * 1e6:9.2f} us   extension {native * 1e6:9.2f} us   "
            f"suregrasp.plan() {public * 1e6:9.2f} us   overhead {(public - rust) * 1e6:6.2f} us"
        )
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"({os.cpu_count()} cores, load average {load:.2f})")
    if "--json" in sys.argv:
        with open(sys.argv[sys.argv.index("--json") + 1], "w") as f:
            json.dump({"cores": os.cpu_count(), "load_1min": load, "rows": rows}, f, indent=2)


if __name__ == "__main__":
    main()
