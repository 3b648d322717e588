#!/usr/bin/python3
"""Two `mps` binaries side by side on one bench: interleaved repeats, medians compared.

usage: scripts/bench_compare.py BASELINE NEW [--repeats R] [--particles N] [--threads T]

The machine's speed wanders (by up to 40% for seconds at a time), so the two binaries run one
after the other, R times each, alternating, and their median ns per particle-step (each run's
own median block) are compared. Build a baseline beside the working tree with
`git worktree add build/baseline bench-baseline`, then configure and build it in build/baseline/build (docs/performance.md).
"""
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from weirlab.cli import Parser  # noqa: E402


def mps_bench(binary, particles, threads, span=None):
    """The JSON line of `BINARY bench --particles N --threads T [--span S]`."""
    extra = ["--span", repr(span)] if span else []
    out = subprocess.run([binary, "bench", "--particles", str(particles), "--threads", str(threads)] + extra,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    ap = Parser(__doc__)
    ap.add_argument("baseline", help="the baseline's mps binary")
    ap.add_argument("new", help="the mps binary to measure against it")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--particles", type=int, default=40000)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse()
    for b in (args.baseline, args.new):
        if not os.access(b, os.X_OK):
            ap.fail(b, "an mps binary (executable)")
    times = {"baseline": [], "new": []}
    for _ in range(args.repeats):
        times["baseline"].append(mps_bench(args.baseline, args.particles, args.threads)["ns_per_particle_step"])
        times["new"].append(mps_bench(args.new, args.particles, args.threads)["ns_per_particle_step"])
    med = {k: statistics.median(v) for k, v in times.items()}
    print(json.dumps({"particles": args.particles, "threads": args.threads, "repeats": args.repeats,
                      "baseline_ns": [round(v) for v in times["baseline"]], "new_ns": [round(v) for v in times["new"]],
                      "baseline_median_ns": round(med["baseline"]), "new_median_ns": round(med["new"]),
                      "speedup": round(med["baseline"] / med["new"], 3)}))


if __name__ == "__main__":
    main()
