#!/usr/bin/python3
"""The still tank's pressure probes against rho g (h - y), with h the fluid block's top and h the
level of the water the start lattice put there (run.json fluid_blocks[0].filled_top: the top face
of the filled rows, mps/lattice.hpp filled_faces), for a scheme, a spacing and a block top: the
measurement behind the still-water checks' level (docs/validation.md, "Still water").

    /usr/bin/python3 scripts/still_water.py OUT_DIR [--scheme wc|semi_implicit] [--resolution DL]
                                             [--block-top Y] [--sound-speed C0] [--from T]
                                             [--mps BUILD/bin/mps]

Runs `build/bin/mps run` on scenes/hydrostatic.json (one thread) with the changes asked (the
semi-implicit scheme as its checks run it: the pressure block and free_surface_beta 0.9,
tests/test_support.hpp), into OUT_DIR, and prints each probe's time mean from T (default 1.0 s,
0.4 s after the settling drag stops) and its deviation from both levels.
"""
import json
import os
import subprocess
import sys

from weirlab import files, readers
from weirlab.cli import Parser

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv):
    ap = Parser(__doc__)
    ap.add_argument("out", metavar="OUT_DIR")
    ap.add_argument("--scheme", choices=("wc", "semi_implicit"), default="wc")
    ap.add_argument("--resolution", type=float)
    ap.add_argument("--block-top", type=float)
    ap.add_argument("--sound-speed", type=float)
    ap.add_argument("--from", dest="t0", type=float, default=1.0)
    ap.add_argument("--mps", default=os.path.join(ROOT, "build", "bin", "mps"))
    a = ap.parse(argv[1:])
    if a.sound_speed and a.scheme == "semi_implicit":
        ap.fail("--sound-speed", "the semi-implicit scheme has no equation of state (use --scheme wc)")

    scene = json.load(open(os.path.join(ROOT, "scenes", "hydrostatic.json")))
    mps = scene["mps"]
    if a.scheme == "semi_implicit":
        mps.pop("equation_of_state", None)
        mps["pressure"] = {"scheme": "semi_implicit"}
        mps["free_surface_beta"] = 0.9
    elif a.sound_speed:
        mps["equation_of_state"]["sound_speed"] = a.sound_speed
    if a.resolution:
        mps["resolution"] = a.resolution
    if a.block_top:
        scene["geometry"]["fluid"][0]["max"][1] = a.block_top
    os.makedirs(a.out, exist_ok=True)
    scene_file = os.path.join(a.out, "scene.input.json")
    files.write_json(scene_file, scene, indent=1)
    run = subprocess.run([a.mps, "run", scene_file, "--out", os.path.join(a.out, "run"), "--threads", "1"],
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    if run.returncode != 0:
        print("error: %s: the run did not complete (exit %d); see %s/run/run.json" % (scene_file, run.returncode, a.out), file=sys.stderr)
        return run.returncode

    record = json.load(open(os.path.join(a.out, "run", "run.json")))
    block_top = scene["geometry"]["fluid"][0]["max"][1]
    fill_top = record["fluid_blocks"][0]["filled_top"]
    rho_g = scene["fluid"]["density"] * 9.81
    rows = [r for r in readers.csv_dicts(os.path.join(a.out, "run", "probes.csv")) if float(r["t"]) >= a.t0]
    if not rows:
        print("error: %s/run/probes.csv: no rows from t = %g s" % (a.out, a.t0), file=sys.stderr)
        return 1
    print("%s, DL %g m, block top %.5f m, filled rows' top face %.5f m; means over %d probe rows from %g s"
          % (record["pressure_scheme"], record["resolution"], block_top, fill_top, len(rows), a.t0))
    print("| y (m) | p (Pa) | vs block top | vs filled top |")
    print("|---|---|---|---|")
    for k, (_, y) in enumerate(scene["observers"]["pressure"]["points"]):
        p = sum(float(r["p%d" % k]) for r in rows) / len(rows)
        print("| %g | %.1f | %+.2f%% | %+.2f%% |" % (y, p, 100 * (p / (rho_g * (block_top - y)) - 1), 100 * (p / (rho_g * (fill_top - y)) - 1)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
