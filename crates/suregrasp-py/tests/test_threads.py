"""The interpreter is released while the core computes: other Python threads run meanwhile, and a
thread pool over parts gives exactly the results of a loop (and, on more than one core, sooner:
the timing is printed and written to ``$SUREGRASP_TIMING_OUT`` if set; the speed-up is asserted
only when the machine has a core to spare, since it is shared: a loaded machine cannot show it)."""

from __future__ import annotations

import json
import math
import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

import suregrasp
from _support import FIGURE3, PART_FILES, load


def _ngon(n: int, seed: int) -> suregrasp.Part:
    """A random convex n-gon (points on an ellipse at random angles)."""
    import random

    rng = random.Random(seed)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    pts = [(20 * math.cos(a), 11 * math.sin(a)) for a in angles]
    return suregrasp.Part(pts, (0.7, -0.4), mu=0.3, name=f"ngon{n}-{seed}")


def test_other_threads_run_while_a_plan_is_computed():
    part = _ngon(2000, 1)
    a = part.analyse()
    window = {}

    def work():
        window["start"] = time.perf_counter()
        a.plan()
        window["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    start, end = window["start"], window["end"]
    span = end - start
    assert span > 0.02, f"the plan took only {span:.4f} s: too short to tell"
    # Ticks of this thread in the middle half of the call: none if the call held the GIL.
    middle = [x for x in ticks if start + 0.25 * span < x < end - 0.25 * span]
    assert len(middle) > 100, f"{len(middle)} ticks during a {span:.3f} s plan"


def _requests():
    parts = [load(p)[0] for p in PART_FILES] + [_ngon(n, s) for n, s in ((60, 2), (120, 3), (200, 4), (300, 5))]
    return [(p, spec) for p in parts for spec in ({}, FIGURE3)]


def _job(request):
    part, spec = request
    plan = part.analyse(**spec).plan()
    return plan.to_json(), [d.to_json() for d in plan.diagrams()[4:5]]


def test_a_thread_pool_gives_the_loops_results():
    requests = _requests()
    loop = [_job(r) for r in requests]
    with ThreadPoolExecutor(max_workers=4) as pool:
        pooled = list(pool.map(_job, requests))
    assert pooled == loop


def _best_of(k, f):
    best = math.inf
    for _ in range(k):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def test_thread_pool_timing_is_reported():
    # Eight plans of random 400-gons (about 40 ms each unloaded) and the shipped parts'.
    requests = [(_ngon(400, s), {}) for s in range(8)] + _requests()[:10]
    analyses = [(p.analyse(**s)) for p, s in requests]
    plan = lambda a: a.plan()  # noqa: E731
    sequential = _best_of(3, lambda: [plan(a) for a in analyses])
    with ThreadPoolExecutor(max_workers=2) as pool:
        pooled = _best_of(3, lambda: list(pool.map(plan, analyses)))
    cores = os.cpu_count() or 1
    load1 = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    result = {
        "plans": len(analyses),
        "cores": cores,
        "load_1min": load1,
        "loop_s": sequential,
        "pool2_s": pooled,
        "speedup": sequential / pooled,
    }
    print("\nthread pool:", json.dumps(result))
    out = os.environ.get("SUREGRASP_TIMING_OUT")
    if out:
        with open(out, "a") as f:
            f.write(json.dumps({"thread_pool": result}) + "\n")
    if cores < 2:
        pytest.skip("one core: no speed-up to expect")
    # Two threads can run at once only if no other work holds the second core.
    if not load1 <= cores - 1.5:
        pytest.skip(f"load average {load1:.2f} on {cores} cores: no idle core to show the speed-up ({result})")
    # Two threads on two idle cores: well under the loop's time (1.0 would be a serialised pool).
    assert sequential / pooled > 1.3, result
