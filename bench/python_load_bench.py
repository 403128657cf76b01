#!/usr/bin/env python3
"""Bulk loading from Python: every shared AMC (with its ASF) through
motiongen.load_many on 1 and 2 threads, and the per-file cost of calling
motiongen.load from a Python loop against one load_many call (the Python
overhead per file, as a share of the parse time).

usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_load_bench.py [DATA_DIR] [--repeats N]
Prints one JSON object; run on an idle machine (the 2-thread figure needs two free cores).
"""
import json
import os
import pathlib
import statistics
import sys
import time

import motiongen


def best_of(n, f):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times), statistics.median(times)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    repeats = int(sys.argv[sys.argv.index("--repeats") + 1]) if "--repeats" in sys.argv else 5
    data = pathlib.Path(args[0] if args else os.environ.get("MOTIONGEN_DATA_DIR", "../shared/mocap"))
    rows = [line.rstrip("\n").split("\t") for line in open(data / "MANIFEST.tsv")]
    head = rows[0]
    paths = [str(data / r[head.index("path")]) for r in rows[1:] if r[head.index("path")].endswith(".amc")]
    size = sum(os.path.getsize(p) for p in paths)
    motiongen.load_many(paths[:4])  # warm the page cache and the allocator

    one, one_med = best_of(repeats, lambda: motiongen.load_many(paths, threads=1))
    two, two_med = best_of(repeats, lambda: motiongen.load_many(paths, threads=2))
    loop, loop_med = best_of(repeats, lambda: [motiongen.load(p) for p in paths])
    print(json.dumps({
        "files": len(paths),
        "megabytes": round(size / 1e6, 1),
        "load_many_1_thread_s": round(one, 4),
        "load_many_2_threads_s": round(two, 4),
        "speedup_2_threads": round(one / two, 3),
        "megabytes_per_s_1_thread": round(size / 1e6 / one, 1),
        "python_loop_s": round(loop, 4),
        # the same loads one Python call each: the extra time per file over one load_many call is
        # the Python call's overhead (near zero or negative: within the noise)
        "python_overhead_per_file_us": round((loop - one) / len(paths) * 1e6, 1),
        "python_overhead_share": round((loop - one) / one, 4),
        "medians_s": {"load_many_1": round(one_med, 4), "load_many_2": round(two_med, 4), "loop": round(loop_med, 4)},
        "repeats": repeats,
    }))


if __name__ == "__main__":
    main()
