#!/usr/bin/python3
"""WC-MPS against DualSPHysics v5.4 CPU on its own 2D dam break, side by side.

usage: scripts/bench_dualsphysics.py DSPH_SRC GENCASE [--threads T] [--repeats R]

The same fluid count (39,762 particles: `mps bench --particles 40000`), R runs of each,
alternating, one after the other; the medians of fluid particle-steps/s are compared
(docs/performance.md). Both time the same stretch of the collapse from rest: DualSPHysics runs
0.1 s of its column (a = 1 m wide, 2a high), weirlab `mps bench --span` the same dimensionless
time t sqrt(g/a) = 0.313 of its own (scenes/dam_break.json, a = 0.05715 m, 2a high): 0.0239 s. The DualSPHysics side is the comparator bench/dualsphysics_dambreak.sh
of the shared folder beside the repository, which builds DualSPHysics on its first call (about
30 minutes on two cores); DSPH_SRC and GENCASE are as its header describes.
"""
import json
import os
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from weirlab.cli import Parser  # noqa: E402
from weirlab.files import write_text  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COMPARATOR = os.path.join(ROOT, "..", "shared", "bench", "dualsphysics_dambreak.sh")
DSPH_CASE = os.path.join("examples", "main", "01_DamBreak", "CaseDambreakVal2D_Def.xml")
DSPH_TIME = 0.1  # s: the comparator's TimeMax


def column_width_dsph(src):
    """The width of DualSPHysics's water column: the drawbox after <setmkfluid> in its case."""
    path = os.path.join(src, DSPH_CASE)
    fluid = False
    for e in ET.parse(path).getroot().iter():
        if e.tag == "setmkfluid":
            fluid = True
        elif fluid and e.tag == "drawbox":
            return float(e.find("size").get("x"))
    raise SystemExit(f"error: {path}: casedef/geometry/commands: a <drawbox> after <setmkfluid> (the water column)")


def column_width_mps():
    """a of scenes/dam_break.json: the width of its one fluid block."""
    with open(os.path.join(ROOT, "scenes", "dam_break.json")) as f:
        block = json.load(f)["geometry"]["fluid"][0]
    return block["max"][0] - block["min"][0]


def last_json(out):
    return json.loads([l for l in out.splitlines() if l.strip().startswith("{")][-1])


def mps_bench(binary, particles, threads, span):
    """The JSON line of `mps bench --particles N --threads T --span S`: the collapse from rest."""
    cmd = [binary, "bench", "--particles", str(particles), "--threads", str(threads), "--span", "%.6g" % span]
    return last_json(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    ap = Parser(__doc__)
    ap.add_argument("src", help="the DualSPHysics source directory")
    ap.add_argument("gencase", help="the GenCase binary")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse()
    if not os.path.isfile(COMPARATOR):
        ap.fail(COMPARATOR, "the shared DualSPHysics comparator (a file)")
    mps = os.path.join(ROOT, "build", "bin", "mps")
    # the same t sqrt(g/a) for both columns (the same aspect ratio, 2): t_mps = t_dsph sqrt(a_mps/a_dsph)
    span = DSPH_TIME * (column_width_mps() / column_width_dsph(args.src)) ** 0.5
    rows = []
    for _ in range(args.repeats):
        d = last_json(subprocess.run(["bash", COMPARATOR, args.src, args.gencase, str(args.threads)],
                                     check=True, capture_output=True, text=True).stdout)
        m = mps_bench(mps, 40000, args.threads, span)
        rows += [d, m]
        print(json.dumps(d), json.dumps({k: m[k] for k in ("particles", "threads", "span", "steps", "steps_per_list_build",
                                                              "particle_steps_per_s")}), flush=True)
    dsph = [r["fluid_particle_steps_per_s"] for r in rows if "code" in r]
    ours = [r["particle_steps_per_s"] for r in rows if "code" not in r]
    summary = {"threads": args.threads, "repeats": args.repeats, "dsph_time_s": DSPH_TIME, "weirlab_span_s": round(span, 5),
               "dualsphysics_M": [round(v / 1e6, 3) for v in dsph], "weirlab_M": [round(v / 1e6, 3) for v in ours],
               "median_dualsphysics_M": round(statistics.median(dsph) / 1e6, 3),
               "median_weirlab_M": round(statistics.median(ours) / 1e6, 3),
               "ratio": round(statistics.median(ours) / statistics.median(dsph), 3)}
    os.makedirs(os.path.join(ROOT, "build", "bench"), exist_ok=True)
    write_text(os.path.join(ROOT, "build", "bench", "dualsphysics.json"), json.dumps(summary) + "\n")
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
