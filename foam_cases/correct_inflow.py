#!/usr/bin/python3
"""Correct the inlet's flowRate for the water it does not deliver (stage 2 of foam_run).

    correct_inflow.py CASE_DIR OUT_DIR T0 T1

variableHeightFlowRateInletVelocity sets u_f = flowRate alpha_f / sum(alpha_f S), so the water
flux sum(alpha_f u_f S) = flowRate sum(alpha_f^2 S) / sum(alpha_f S) falls short where faces
are partly wet. From OUT_DIR/probes.csv (collect.py) the water discharge over the second half
of the stage [T0, T1] gives the ratio r = q_water / q; the flowRate of the latest time
directory (each processor's, in parallel) becomes flowRate / r. Appends the stage to
OUT_DIR/inflow_correction.json.
"""
import csv
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from weirlab import files  # noqa: E402
from weirlab.cli import Parser  # noqa: E402


def main(case, out, t0, t1):
    t0, t1 = float(t0), float(t1)
    first = t0 == 0  # the first stage of a run starts the record afresh
    rows = list(csv.DictReader(open(os.path.join(out, "probes.csv"))))
    q = json.load(open(os.path.join(case, "sampling.json")))["q"]
    t0 = 0.5 * (t0 + t1)
    window = [float(r["q_in"]) for r in rows if t0 <= float(r["t"]) <= t1 + 1e-9 and r.get("q_in") not in (None, "", "nan")]
    if not window:
        sys.exit("error: %s: q_in: water discharge samples in [%g, %g] s, got none" % (os.path.join(out, "probes.csv"), t0, t1))
    ratio = sum(window) / len(window) / q
    dirs = sorted(glob.glob(os.path.join(case, "processor*"))) or [case]
    changed = []
    for d in dirs:
        times = [(float(n), n) for n in os.listdir(d) if re.fullmatch(r"[0-9.eE+-]+", n) and os.path.isdir(os.path.join(d, n))]
        latest = os.path.join(d, max(times)[1], "U")
        old = subprocess.run(["foamDictionary", "-entry", "boundaryField/inlet/flowRate", "-value", latest],
                             capture_output=True, text=True, check=True).stdout.split()
        flow = float(old[-1])
        new = flow / ratio
        subprocess.run(["foamDictionary", "-entry", "boundaryField/inlet/flowRate", "-set", "constant %.10g" % new, latest],
                       capture_output=True, text=True, check=True)
        changed.append({"file": os.path.relpath(latest, case), "flowRate": flow, "corrected": new})
    rec = {"stage_end": t1, "window": [t0, t1], "q": q, "q_water": ratio * q, "ratio": ratio,
           "flowRate_factor": 1 / ratio, "files": changed}
    path = os.path.join(out, "inflow_correction.json")
    stages = json.load(open(path))["stages"] if os.path.exists(path) and not first else []
    stages = [st for st in stages if st["stage_end"] < t1 - 1e-9] + [rec]
    files.write_json(path, {"stages": stages})
    print(json.dumps(rec))


if __name__ == "__main__":
    ap = Parser(__doc__)
    ap.add_argument("case", metavar="CASE_DIR")
    ap.add_argument("out", metavar="OUT_DIR", help="its probes.csv (collect.py) and inflow_correction.json")
    ap.add_argument("t0", metavar="T0", type=float, help="the stage's start (s)")
    ap.add_argument("t1", metavar="T1", type=float, help="the stage's end (s)")
    a = ap.parse()
    main(a.case, a.out, a.t0, a.t1)
