"""Compile time of every numba kernel a sweep uses, from an empty cache.

It points numba's cache at a fresh temporary folder (unless ``--cached``, which uses the
project's own cache, to show what a later run pays), runs the two halves of
``experiments.launching.warmup`` one after the other in this process (the world's kernels, then the
controllers'), and prints, per compiled function, the time numba spent compiling it alone
(its callees' compiles subtracted), then the total and the wall and CPU time of it all. ``make
install`` runs the two halves in two processes at once instead (``python -m
experiments.launching.warmup``, which prints its own wall time; ``NUMBA_CACHE_DIR=$(mktemp -d)``
makes it start cold). Run: ``python -m benchmarks.compile_times``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from collections import defaultdict


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cached", action="store_true", help="use the project's numba cache")
    parser.add_argument("--top", type=int, default=25, help="how many kernels to list")
    args = parser.parse_args()
    if not args.cached:
        os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="numba-cold-")
    start, cpu = time.perf_counter(), time.process_time()
    from numba.core import event  # after NUMBA_CACHE_DIR is set

    with event.install_recorder("numba:compile") as recorder:
        from experiments.launching import warmup

        warmup.warm_world()
        warmup.warm_controllers()
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    alone: dict[str, float] = defaultdict(float)
    stack: list[list] = []  # [name, start, time spent in nested compiles]
    for stamp, ev in recorder.buffer:
        func = ev.data["dispatcher"].py_func
        name = f"{func.__module__}.{func.__qualname__}"
        if ev.is_start:
            stack.append([name, stamp, 0.0])
            continue
        name, began, nested = stack.pop()
        spent = stamp - began
        alone[name] += spent - nested
        if stack:
            stack[-1][2] += spent
    print(f"{'compile s':>9}  kernel (numba's own helpers included)")
    for name, seconds in sorted(alone.items(), key=lambda kv: -kv[1])[: args.top]:
        print(f"{seconds:>9.2f}  {name}")
    print(f"{sum(alone.values()):>9.2f}  total compile, {len(alone)} functions")
    print(f"{wall:>9.2f}  wall time of the warm-up, imports included ({cpu:.2f} s of CPU)")


if __name__ == "__main__":
    main()
