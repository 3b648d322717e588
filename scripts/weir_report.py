#!/usr/bin/python3
"""The hydraulics of weir runs, particle or VOF, from the files both methods write.

    weir_report.py RUN_DIR... [--reference REF.json] [--json]

One definition for both methods: every figure is a time average over the averaging window, the
last window of the steady-state criterion (the resolved scene's steady_state.window, 5 s), from
RUN_DIR/probes.csv and surface.csv (docs/outputs.md; mps run and foam_cases/collect.py write them).
  upstream depth      mean (and range) of probes.csv upstream_depth, the depth at the scene's
                      upstream station (0.5 crossing of the fluid fraction, minus the bed);
  q_in, q_out         water delivered at the inflow and leaving at the outflow per unit breadth:
                      MPS, the slope of the cumulative volume_in / volume_out over the window;
                      VOF, the mean of the sampled q_in / q_out;
  downstream depth    mean surface elevation at the last station minus its bed: the achieved
                      tailwater, or, for a free outfall, the run's prediction;
  reach mean          mean surface elevation minus the bed over the last 0.2 m of stations
                      (REACH, about one wavelength of the standing waves downstream of a
                      submerged weir): the tailwater level the waves stand about, where the
                      last station may sit on a crest or in a trough;
  y/h                 submergence, y tailwater head and h upstream head over the crest.
Prints a Markdown table (or JSON lines with --json); the reference adds the paper's depths.
"""
import json
import math
import os
import sys

from weirlab import readers
from weirlab.cli import Parser

REACH = 0.2  # m, the downstream reach mean's length


def bed(ch, x):
    return ch["weir_height"] if "weir_height" in ch and 0 <= x <= ch["crest_length"] else 0.0


def slope(ts, vs):
    """Least-squares slope of v(t)."""
    n = len(ts)
    if n < 2:
        return float("nan")
    tm, vm = sum(ts) / n, sum(vs) / n
    den = sum((t - tm) ** 2 for t in ts)
    return sum((t - tm) * (v - vm) for t, v in zip(ts, vs)) / den if den > 0 else float("nan")


def mean_std(vals):
    vals = [v for v in vals if not math.isnan(v)]
    if not vals:
        return float("nan"), float("nan")
    m = sum(vals) / len(vals)
    return m, math.sqrt(sum((v - m) ** 2 for v in vals) / len(vals))


def hydraulics(run_dir):
    scene = readers.run_scene(run_dir)
    window = readers.steady_window(scene, os.path.join(run_dir, "scene.json"))[0]
    run = json.load(open(os.path.join(run_dir, "run.json")))
    ch = scene["channel"]
    probes = readers.csv_rows(os.path.join(run_dir, "probes.csv"))
    t_end = probes[-1]["t"]
    t0 = max(0.0, t_end - window)
    win = [p for p in probes if p["t"] >= t0 - 1e-9]
    h, h_std = mean_std([p["upstream_depth"] for p in win])
    q = scene["inflow"]["discharge"] / ch["breadth"]
    if "volume_in" in win[0]:  # particles: cumulative volumes
        ts = [p["t"] for p in win]
        q_in, q_out = slope(ts, [p["volume_in"] for p in win]), slope(ts, [p["volume_out"] for p in win])
    else:
        q_in, q_out = mean_std([p["q_in"] for p in win])[0], mean_std([p["q_out"] for p in win])[0]
    surface = readers.csv_rows(os.path.join(run_dir, "surface.csv"))
    x_last = max(r["x"] for r in surface)
    tail = [r["eta"] for r in surface if r["x"] == x_last and r["t"] >= t0 - 1e-9]
    eta_d, eta_d_std = mean_std(tail)
    reach = mean_std([r["eta"] - bed(ch, r["x"]) for r in surface if r["x"] >= x_last - REACH - 1e-9 and r["t"] >= t0 - 1e-9])[0]
    out = scene["outflow"]
    P = ch.get("weir_height", 0.0)
    r = {
        "run": run_dir, "scene": scene["name"], "method": run["method"], "status": run.get("status"),
        "resolution": run["resolution"], "size": run.get("cells") or run.get("particles"),
        "size_kind": "cells" if "cells" in run else "particles",
        "wall_seconds": run["wall_seconds"], "time_reached": run["time_reached"],
        "threads_or_ranks": run.get("threads") or run.get("ranks"),
        "steady_at": run.get("steady_at", (run.get("hydraulics") or {}).get("steady_at")),
        "window_s": [t0, t_end],
        "upstream_depth": h, "upstream_depth_std": h_std,
        "upstream_depth_range": [min(p["upstream_depth"] for p in win), max(p["upstream_depth"] for p in win)],
        "q_target": q, "q_in": q_in, "q_out": q_out, "q_in_deviation": q_in / q - 1, "q_out_deviation": q_out / q - 1,
        "downstream_station_x": x_last, "downstream_depth": eta_d - bed(ch, x_last), "downstream_depth_std": eta_d_std,
        "downstream_reach_mean": reach, "downstream_reach_m": [x_last - REACH, x_last],
        "outflow": out["type"], "tailwater_target": out.get("depth") if out["type"] == "tailwater" else None,
    }
    if out["type"] == "tailwater":
        r["tailwater_error"] = r["downstream_depth"] - out["depth"]
        r["tailwater_reach_error"] = reach - out["depth"]
        if P > 0 and h > P:
            r["submergence_y_over_h"] = (r["downstream_depth"] - P) / (h - P)
    if os.path.exists(os.path.join(run_dir, "hydraulics.json")) and r["steady_at"] is None:
        r["steady_at"] = json.load(open(os.path.join(run_dir, "hydraulics.json"))).get("steady_at")
    return r


def reference_depth(ref, r):
    if not ref:
        return None
    c = ref["conditions"]
    if r["outflow"] == "free":
        return c["free"]
    for key in ("modular_limit", "submerged"):  # a tailwater the paper ran; any other has only its target
        if abs(r["tailwater_target"] - c[key]["tailwater_depth_m"]) < 1e-6:
            return c[key]
    return None


def main(argv):
    ap = Parser(__doc__)
    ap.add_argument("dirs", nargs="+", metavar="RUN_DIR", help="particle (mps run) or VOF (scripts/foam_run) run directories")
    ap.add_argument("--reference", metavar="REF.json", help="the paper's depths (scenes/reference/weir_xiao_jin_2016.json)")
    ap.add_argument("--json", action="store_true", help="JSON lines instead of the table")
    a = ap.parse(argv)
    ref, as_json, dirs = readers.read_json(a.reference) if a.reference else None, a.json, a.dirs
    if not as_json:
        print("| scene | method | DL or cell (m) | size | threads/ranks | wall s per sim s | upstream depth (m) (paper) | std, range (m) | steady from | q_in - q | q_out - q | downstream depth (m) (paper/target) | reach mean (m) | y/h |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for d in dirs:
        try:
            r = hydraulics(d)
        except (readers.InputError, OSError, KeyError, ValueError, IndexError) as e:
            print("| %s | (incomplete: %s) |" % (d, e))
            continue
        c = reference_depth(ref, r)
        if as_json:
            print(json.dumps(r))
            continue
        h_ref = " (%.4f)" % c["upstream_depth_m"] if c and "upstream_depth_m" in c else ""
        d_ref = " (%.4f)" % c["tailwater_depth_m"] if c else (" (target %.4f)" % r["tailwater_target"] if r["tailwater_target"] else "")
        print("| %s | %s | %g | %d %s | %s | %.0f | %.4f%s | %.4f, %.4f-%.4f | %s | %+.2f%% | %+.2f%% | %.4f%s | %.4f | %s |" % (
            r["scene"], r["method"], r["resolution"], r["size"], r["size_kind"], r["threads_or_ranks"],
            r["wall_seconds"] / max(r["time_reached"], 1e-9), r["upstream_depth"], h_ref, r["upstream_depth_std"],
            r["upstream_depth_range"][0], r["upstream_depth_range"][1],
            "%.1f s" % r["steady_at"] if r["steady_at"] is not None else "not steady by %.1f s" % r["time_reached"],
            100 * r["q_in_deviation"], 100 * r["q_out_deviation"], r["downstream_depth"], d_ref, r["downstream_reach_mean"],
            "%.2f" % r["submergence_y_over_h"] if "submergence_y_over_h" in r else "-"))


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except readers.InputError as e:
        sys.exit(str(e))
