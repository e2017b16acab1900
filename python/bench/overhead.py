"""The Python package's overhead on one run: `linesail.run(case)` from Python (the job's
thread and the GIL-free wait), and the same with its summary read (parsed from the JSON),
against the same run timed in Rust in the same process (`_native.time_runs`, as the
command line calls the core), the three interleaved so that they see the same machine.
Prints medians; asserts nothing (docs/performance/speed.md, "Python").

    python python/bench/overhead.py [CASE] [ROUNDS]
"""

from __future__ import annotations

import statistics
import sys
import time

import linesail
from linesail import _native


def main() -> None:
    name = sys.argv[1] if len(sys.argv) > 1 else "f111"
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    case = linesail.case(name)
    for _ in range(5):  # warm both paths
        linesail.run(case).summary
        _native.time_runs(case._data, 1)
    run, read, rust = [], [], []
    for _ in range(rounds):
        t = time.perf_counter()
        r = linesail.run(case)
        run.append(time.perf_counter() - t)
        del r
        t = time.perf_counter()
        r = linesail.run(case)
        r.summary
        read.append(time.perf_counter() - t)
        # Dropped outside the clock, as the Rust baseline drops its outcome.
        del r
        rust.extend(_native.time_runs(case._data, 1))
    base = statistics.median(rust)
    print(f"{name}: {rounds} rounds, interleaved")
    print(f"  core run in-process (Rust)     median {base * 1e3:8.3f} ms")
    for label, xs in (("linesail.run(case)", run), ("linesail.run(case).summary", read)):
        m = statistics.median(xs)
        print(f"  {label:<30} median {m * 1e3:8.3f} ms  {100 * (m - base) / base:+6.2f} %")

if __name__ == "__main__":
    main()
