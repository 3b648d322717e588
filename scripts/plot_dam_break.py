#!/usr/bin/python3
"""Dam break against Martin & Moyce (1952), and the two methods against each other.

usage: plot_dam_break.py RUN_DIR [RUN_DIR ...] --reference REFERENCE_DIR [--out DIR] [--check]

Each RUN_DIR is an `mps run` or a `scripts/foam_run` of scenes/dam_break.json (or a variant).
Both methods write the surge front and the column height as the 0.5 crossings of the fluid
fraction on a line 1 mm above the bed and 1 mm from the back wall (probes.csv: front_x,
column_height). In Martin & Moyce's variables, with a the column's width:
    Z = z/a against T = t sqrt(2g/a) (Table 2),   H = h/(2a) against tau = t sqrt(g/a) (Table 6).
Per run, the relative deviation from the tables: the front over T <= 3, the column height over
the collapse (tau <= 2) and over the whole of Table 6. Where a VOF run is among the runs, every
particle run is also measured against it on the VOF's probe times: the RMS difference of H over
Table 6's time range and the RMS of (Z - Z_VOF) / Z_VOF over Table 2's.

Writes OUT/metrics.json and OUT/dam_break_vs_martin_moyce.png (every run and the experiment on
one figure); OUT defaults to the first RUN_DIR. --check exits 1 unless every bound below holds
(BOUNDS: the targets the toolkit states for the particle runs; the VOF run is the reference of
the methods' comparison and is reported against the tables without a bound).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from weirlab import files, readers  # noqa: E402
from weirlab.cli import Parser  # noqa: E402

FRONT_TABLE = "martin_moyce_1952_n2_2_a2.25in_front_table2.csv"
HEIGHT_TABLE = "martin_moyce_1952_n2_2_a2.25in_height_table6.csv"
FRONT_T_MAX = 3.0      # Table 2 to T = 3: the front before the tank's far wall matters
COLLAPSE_TAU_MAX = 2.0  # the collapse; after it the residual layer of a 2D model drains more slowly
# What --check requires: (measure, bound). Relative deviations from the tables, and the methods
# against each other over the tables' whole time ranges.
BOUNDS = {"surge_front_rms": 0.10, "collapse_height_rms": 0.03,
          "height_difference_rms_vs_vof": 0.03, "front_relative_difference_rms_vs_vof": 0.05}


def interp(xs, ys, x):
    for k in range(1, len(xs)):
        if xs[k - 1] <= x <= xs[k]:
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return float("nan")


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def deviation(t_sim, y_sim, t_ref, y_ref, t_max):
    """RMS and largest relative deviation of the simulated series from a table's rows with t <= t_max."""
    errs = [(interp(t_sim, y_sim, t) - y) / y for t, y in zip(t_ref, y_ref) if t <= t_max]
    errs = [e for e in errs if not math.isnan(e)]
    return {"rms_relative": rms(errs), "max_abs_relative": max(abs(e) for e in errs), "points": len(errs),
            "deviations": [round(e, 4) for e in errs]}


def load_run(run_dir):
    run = json.load(open(os.path.join(run_dir, "run.json")))
    scene = readers.run_scene(run_dir, "--method", run["method"])
    block = scene["fluid_blocks"][0]
    a = block["max"][0] - block["min"][0]
    g = math.hypot(*scene["gravity"])
    p = readers.csv_columns(os.path.join(run_dir, "probes.csv"))
    name = {"mps": {"weakly_compressible": "WC-MPS", "semi_implicit": "semi-implicit MPS"}.get(run.get("pressure_scheme")),
            "foam": "interFoam VOF"}[run["method"]]
    return {"dir": run_dir, "method": run["method"], "name": name, "a": a, "resolution": run["resolution"],
            "a_over_h": a / run["resolution"], "size": run.get("particles", run.get("cells")),
            "wall_seconds": run["wall_seconds"], "status": run["status"],
            "T": [t * math.sqrt(2 * g / a) for t in p["t"]], "Z": [z / a for z in p["front_x"]],
            "tau": [t * math.sqrt(g / a) for t in p["t"]], "H": [h / (2 * a) for h in p["column_height"]]}


def against_tables(r, front, height):
    return {"surge_front": dict(deviation(r["T"], r["Z"], front["T"], front["Z"], FRONT_T_MAX), window="T <= 3"),
            "collapse_height": dict(deviation(r["tau"], r["H"], height["tau"], height["H"], COLLAPSE_TAU_MAX), window="tau <= 2"),
            "column_height": dict(deviation(r["tau"], r["H"], height["tau"], height["H"], math.inf), window="Table 6")}


def against_vof(r, vof, front, height):
    """r's H and Z against the VOF run's on the VOF's probe times within the tables' ranges."""
    lo, hi = height["tau"][0], height["tau"][-1]
    dH = [interp(r["tau"], r["H"], t) - h for t, h in zip(vof["tau"], vof["H"]) if lo <= t <= hi]
    lo, hi = front["T"][0], front["T"][-1]
    dZ = [(interp(r["T"], r["Z"], t) - z) / z for t, z in zip(vof["T"], vof["Z"]) if lo <= t <= hi]
    dH, dZ = [d for d in dH if not math.isnan(d)], [d for d in dZ if not math.isnan(d)]
    return {"height_difference": {"rms": rms(dH), "max_abs": max(map(abs, dH)), "points": len(dH),
                                  "window": "tau %.2f-%.2f (Table 6)" % (height["tau"][0], height["tau"][-1])},
            "front_relative_difference": {"rms": rms(dZ), "max_abs": max(map(abs, dZ)), "points": len(dZ),
                                          "window": "T %.2f-%.2f (Table 2)" % (front["T"][0], front["T"][-1])}}


def label(r):
    return "%s (a/%s = %.0f)" % (r["name"], "DL" if r["method"] == "mps" else "h", r["a_over_h"])


def plot(runs, front, height, png):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for r in runs:
        ax1.plot(r["T"], r["Z"], "-", label=label(r))
        ax2.plot(r["tau"], r["H"], "-", label=label(r))
    ax1.plot(front["T"], front["Z"], "ko", mfc="none", label="Martin & Moyce (1952), Table 2")
    ax2.plot(height["tau"], height["H"], "ko", mfc="none", label="Martin & Moyce (1952), Table 6")
    ax2.axvline(COLLAPSE_TAU_MAX, color="0.5", lw=0.8, ls=":")
    ax1.set(xlabel=r"$T = t\sqrt{2g/a}$", ylabel=r"$Z = z/a$", xlim=(0, 3.5), ylim=(1, 4.5), title="surge front")
    ax2.set(xlabel=r"$\tau = t\sqrt{g/a}$", ylabel=r"$H = h/(2a)$", xlim=(0, 8), ylim=(0, 1.05),
            title=r"column height (dotted: end of the collapse, $\tau$ = 2)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    files.save_figure(fig, png, dpi=100)


def main(argv):
    ap = Parser(__doc__)
    ap.add_argument("runs", nargs="+", metavar="RUN_DIR")
    ap.add_argument("--reference", required=True, metavar="REFERENCE_DIR", help="the directory of Martin & Moyce's tables")
    ap.add_argument("--out", metavar="DIR", help="where metrics.json and the figure go (default: the first RUN_DIR)")
    ap.add_argument("--check", action="store_true", help="exit 1 unless every bound holds")
    args = ap.parse(argv)
    front = readers.csv_columns(os.path.join(args.reference, FRONT_TABLE))
    height = readers.csv_columns(os.path.join(args.reference, HEIGHT_TABLE))
    runs = [load_run(d) for d in args.runs]
    vofs = [r for r in runs if r["method"] == "foam"]
    if len(vofs) > 1:
        sys.exit("error: (command line): RUN_DIR: at most one VOF run, got %d" % len(vofs))
    out = args.out or args.runs[0]
    os.makedirs(out, exist_ok=True)
    metrics = {"reference": "Martin & Moyce (1952), Tables 2 and 6, n^2 = 2, a = 2.25 in", "runs": []}
    checks = []
    for r in runs:
        m = {k: r[k] for k in ("dir", "method", "name", "resolution", "a_over_h", "size", "wall_seconds", "status")}
        m.update(against_tables(r, front, height))
        checks += [(label(r), "surge_front_rms", m["surge_front"]["rms_relative"], r["method"] == "mps"),
                   (label(r), "collapse_height_rms", m["collapse_height"]["rms_relative"], r["method"] == "mps")]
        if vofs and r["method"] == "mps":
            m["against_vof"] = against_vof(r, vofs[0], front, height)
            checks += [(label(r), "height_difference_rms_vs_vof", m["against_vof"]["height_difference"]["rms"], True),
                       (label(r), "front_relative_difference_rms_vs_vof", m["against_vof"]["front_relative_difference"]["rms"], True)]
        metrics["runs"].append(m)
    files.write_json(os.path.join(out, "metrics.json"), metrics)
    png = os.path.join(out, "dam_break_vs_martin_moyce.png")
    plot(runs, front, height, png)

    print("%-34s %-38s %9s %7s  %s" % ("run", "measure", "value", "bound", "verdict"))
    failed = 0
    for run_label, measure, value, bounded in checks:
        if not bounded:
            print("%-34s %-38s %9.4f %7s" % (run_label, measure, value, "-"))
            continue
        ok = value <= BOUNDS[measure]
        failed += not ok
        print("%-34s %-38s %9.4f %7.3f  %s" % (run_label, measure, value, BOUNDS[measure], "pass" if ok else "FAIL"))
    for r, m in zip(runs, metrics["runs"]):
        print("%-34s %-38s %9.4f %7s  (the late residual layer: a known limit of 2D models, docs/validation.md)"
              % (label(r), "column_height_rms (all of Table 6)", m["column_height"]["rms_relative"], "-"))
    print("metrics: %s\nplot: %s" % (os.path.join(out, "metrics.json"), png))
    return 1 if args.check and failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except readers.InputError as e:
        sys.exit(str(e))
