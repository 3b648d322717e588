"""The Python steps of scripts/foam_run, one subcommand each:

    /usr/bin/python3 -m weirlab.foam COMMAND ...     (PYTHONPATH=scripts; foam_run sets it)

  has FILE KEY               exit 0 when the JSON object in FILE has KEY (a foam block, an inflow)
  get FILE KEY...            print the value at FILE's KEY... (time end)
  restart-clock PRIOR LAST START0 NOW
                             a continued run's wall time: print the earlier attempts' seconds
                             (PRIOR, and the last attempt's from START0 to its last log line at
                             LAST) and the start of this attempt's clock, NOW less them
  stages END                 the inflow-correction stages of a run to END: 1/5, 2/5, ... of it, each at least 2 s
  stage END SNAPSHOT K N T0  the end of stage K of N and its write interval: the largest that
                             divides the stage from T0 and is at most SNAPSHOT (so it writes its end)
  corrections FILE           the stages inflow_correction.json holds (0 when there is none)
  steady OUT                 "stop: WHY" when the run in OUT stops here, else "continue: WHY": it
                             stops when its scene sets time.stop_when_steady, the upstream depth
                             of OUT/probes.csv meets the steady criterion at its last time and the
                             water delivered over the last window (OUT/hydraulics.json q_in) is
                             within 0.5% of q
"""
import json
import math
import os
import sys

from weirlab import readers
from weirlab.cli import Parser

# The delivered water a steady VOF run needs: within 0.5% of q. By the weir equation (h ~ q^(2/3))
# the head changes by 2/3 of that, 0.3 mm on the weir's 0.094 m: less than the criterion's drift.
DELIVERED_TOLERANCE = 0.005


def json_get(path, keys):
    v = json.load(open(path))
    for k in keys:
        v = v[k]
    return v


def restart_clock(prior, last, start0, now):
    """(the earlier attempts' wall seconds, this attempt's clock start)."""
    prior = prior + max(0.0, last - start0)
    return prior, now - prior


def stage_count(end):
    return max(1, min(5, int(end // 2)))


def stage(end, snapshot, k, n, t0):
    """(the end of stage k of n, its write interval); a stage run before a restart (t <= t0) keeps
    the snapshot interval (unused)."""
    t = end * k / n
    w = (t - t0) / max(1, math.ceil((t - t0) / snapshot - 1e-9)) if t > t0 else snapshot
    return t, w


def corrections(path):
    try:
        return len(json.load(open(path))["stages"])
    except OSError:
        return 0


def steady_at(series, t, window, drift):
    """The steady criterion (docs/method.md, "Samples and steadiness") at time t of series
    [(t, upstream depth)]: two windows into the series, the mean over (t - window, t] differs
    from the mean over the window before by less than drift."""
    if not series or t < series[0][0] + 2 * window:
        return False
    a = [d for s, d in series if t - window < s <= t]
    b = [d for s, d in series if t - 2 * window < s <= t - window]
    return bool(a and b) and abs(sum(a) / len(a) - sum(b) / len(b)) < drift


def steady_at_end(series, window, drift):
    """The steady criterion at the last time of series."""
    return bool(series) and steady_at(series, series[-1][0], window, drift)


def steady_stop(out):
    """(stop, why) for the VOF run in out at the end of an inflow-correction stage."""
    scene_file = os.path.join(out, "scene.json")
    scene = readers.read_json(scene_file)
    if not scene.get("time", {}).get("stop_when_steady"):
        return False, "the scene does not set time.stop_when_steady"
    window, drift = readers.steady_window(scene, scene_file)
    probes = os.path.join(out, "probes.csv")
    series = [(float(r["t"]), float(r["upstream_depth"])) for r in readers.csv_dicts(probes)
              if r.get("upstream_depth") not in (None, "", "nan") and not math.isnan(float(r["upstream_depth"]))]
    if not steady_at_end(series, window, drift):
        return False, "the upstream depth is not steady at t = %g s" % (series[-1][0] if series else 0)
    dev = readers.read_json(os.path.join(out, "hydraulics.json")).get("q_in_deviation")
    if dev is None or abs(dev) >= DELIVERED_TOLERANCE:
        return False, "the water delivered over the last %g s is %s of q (needs within %g%%)" % (
            window, "unknown" if dev is None else "%+.2f%%" % (100 * dev), 100 * DELIVERED_TOLERANCE)
    return True, "stopped at steady state (t = %g s; delivered water %+.2f%% of q)" % (series[-1][0], 100 * dev)


def main(argv):
    ap = Parser(__doc__, prog="python3 -m weirlab.foam")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    p = sub.add_parser("has", help="exit 0 when FILE's JSON object has KEY")
    p.add_argument("file")
    p.add_argument("key")
    p = sub.add_parser("get", help="print FILE's value at KEY...")
    p.add_argument("file")
    p.add_argument("keys", nargs="+", metavar="KEY")
    p = sub.add_parser("restart-clock", help="a continued run's earlier wall seconds and its clock start")
    for name in ("prior", "last", "start0", "now"):
        p.add_argument(name, type=float)
    p = sub.add_parser("stages", help="the number of inflow-correction stages")
    p.add_argument("end", type=float)
    p = sub.add_parser("stage", help="the end of stage K of N and its write interval")
    p.add_argument("end", type=float)
    p.add_argument("snapshot", type=float)
    p.add_argument("k", type=int)
    p.add_argument("n", type=int)
    p.add_argument("t0", type=float)
    p = sub.add_parser("corrections", help="the stages inflow_correction.json holds")
    p.add_argument("file")
    p = sub.add_parser("steady", help="whether the run in OUT stops at this stage's end (steady)")
    p.add_argument("out")
    a = ap.parse(argv)
    if a.command == "has":
        return 0 if a.key in json.load(open(a.file)) else 1
    if a.command == "get":
        print(json_get(a.file, a.keys))
    elif a.command == "restart-clock":
        print(*restart_clock(a.prior, a.last, a.start0, a.now))
    elif a.command == "stages":
        print(stage_count(a.end))
    elif a.command == "stage":
        print("%.10g %.10g" % stage(a.end, a.snapshot, a.k, a.n, a.t0))
    elif a.command == "corrections":
        print(corrections(a.file))
    elif a.command == "steady":
        stop, why = steady_stop(a.out)
        print(("stop: " if stop else "continue: ") + why)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
