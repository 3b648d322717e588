#!/usr/bin/python3
"""Surface RMSE against the truth run, split at a station x (upstream of it: the approach flow and
the crest; downstream: the nappe's impact and the reach below), from the averaged profiles that
the campaign's comparisons wrote (DIR/runs/ID/compare/surface.csv, columns eta_<method>, eta_truth).

    /usr/bin/python3 scripts/surface_by_reach.py CAMPAIGN_DIR [--split X]
"""
import math
import os
import sys

from weirlab import readers
from weirlab.cli import Parser


def rmse(rows, col):
    d = [(float(r[col]) - float(r["eta_truth"])) ** 2 for r in rows if r[col] and r["eta_truth"]]
    return math.sqrt(sum(d) / len(d)) if d else None


def main(argv):
    ap = Parser(__doc__)
    ap.add_argument("out", metavar="CAMPAIGN_DIR", help="a campaign output directory with a truth run")
    ap.add_argument("--split", type=float, default=0.2, metavar="X", help="the station that splits the reaches (m, default 0.2)")
    a = ap.parse(argv[1:])
    out, split = a.out, a.split
    runs = os.path.join(out, "runs")
    print("| run | stations x <= %g m | x > %g m | all |" % (split, split))
    print("|---|---|---|---|")
    for rid in sorted(os.listdir(runs)):
        p = os.path.join(runs, rid, "compare", "surface.csv")
        if not os.path.exists(p):
            continue
        rows = readers.csv_dicts(p)
        if not rows or "eta_truth" not in rows[0]:
            continue
        col = next(c for c in rows[0] if c.startswith("eta_") and not c.endswith("_std") and c != "eta_truth")
        up = [r for r in rows if float(r["x"]) <= split]
        down = [r for r in rows if float(r["x"]) > split]
        cells = [rmse(s, col) for s in (up, down, rows)]
        print("| %s | %s |" % (rid, " | ".join("-" if v is None else "%.2f mm" % (1000 * v) for v in cells)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
