"""Timing and reporting helpers shared by the comparison scripts (compare.py and the
compare_*.py scripts it imports).

Times are medians over rounds in the same process. Each round calls the function enough
times to last `min_time`; the CPU time of the process (all its threads) per call is the main
figure — it does not count the time the process waits for a core on a loaded machine — and
the wall time per call is kept beside it.
"""

from __future__ import annotations

import os
import platform
import statistics
import time

#: single-threaded numeric libraries and graspar_rs batch calls: the issue's targets are per core
SINGLE_THREAD_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "RAYON_NUM_THREADS")


def one_core():
    """Ask numeric libraries for one thread (call before numpy is imported)."""
    for v in SINGLE_THREAD_ENV:
        os.environ.setdefault(v, "1")


def measure(fn, repeats=5, min_time=0.02, max_calls=100_000):
    """Median CPU and wall time per call of `fn()` over `repeats` rounds, and the last result.

    A first call (also the warm-up) sizes the rounds: at least one call each, as many as
    last about `min_time`. With `min_time=0` every round is a single call."""
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    first = max(time.perf_counter() - w0, time.process_time() - c0, 1e-9)
    calls = int(min(max_calls, max(1, min_time / first)))
    cpu, wall = [], []
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        for _ in range(calls):
            out = fn()
        cpu.append((time.process_time() - c0) / calls)
        wall.append((time.perf_counter() - w0) / calls)
    return {"cpu_s": statistics.median(cpu), "wall_s": statistics.median(wall), "calls": calls * repeats + 1}, out


def row(stage, case, peer, ours_t, peer_t, metric=None, ours_acc=None, peer_acc=None, target=10.0, note=None, **extra):
    """One line of the comparison table: graspar_rs against one peer on one input."""
    r = {
        "stage": stage,
        "case": case,
        "peer": peer,
        "ours_ms": ours_t["cpu_s"] * 1e3,
        "peer_ms": peer_t["cpu_s"] * 1e3 if peer_t else None,
        "ratio": peer_t["cpu_s"] / ours_t["cpu_s"] if peer_t else None,
        "ratio_wall": peer_t["wall_s"] / ours_t["wall_s"] if peer_t else None,
        "ours_wall_ms": ours_t["wall_s"] * 1e3,
        "metric": metric,
        "ours_acc": ours_acc,
        "peer_acc": peer_acc,
        "target": target,
    }
    if note:
        r["note"] = note
    r.update(extra)
    return r


def machine():
    """Machine description for the JSON and the README table."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        load = os.getloadavg()
    except OSError:
        load = None
    return {
        "cpu": cpu,
        "nproc": os.cpu_count(),
        "loadavg": load,
        "python": platform.python_version(),
        "platform": platform.platform(),
    }


def fmt_acc(v):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.2g}"


def print_table(rows, file=None):
    """Plain-text table of comparison rows."""
    head = f"{'stage':14} {'case':28} {'peer':44} {'ours ms':>9} {'peer ms':>10} {'ratio':>8}  {'accuracy (ours / peer)':30}"
    print(head, file=file)
    print("-" * len(head), file=file)
    for r in rows:
        ratio = f"{r['ratio']:.1f}x" if r["ratio"] is not None else "-"
        peer_ms = f"{r['peer_ms']:.3f}" if r["peer_ms"] is not None else "-"
        acc = f"{fmt_acc(r['ours_acc'])} / {fmt_acc(r['peer_acc'])}" + (f" ({r['metric']})" if r["metric"] else "")
        print(f"{r['stage']:14} {r['case'][:28]:28} {r['peer'][:44]:44} {r['ours_ms']:9.3f} {peer_ms:>10} {ratio:>8}  {acc}", file=file)
