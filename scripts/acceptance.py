"""Acceptance criteria of a campaign (scripts/campaign check, baseline).

A campaign entry may carry `"accept": {METRIC: CRITERION, ...}`, applied to every run of the
entry. METRIC is a measure of the campaign's report (METRICS: a column of campaign.csv). A
CRITERION is one of
    "completed"                  (status only) the value itself
    {"max": v}  {"min": v}  {"within": [lo, hi]}
    {"max_increase": r}          at most the baseline's value + r abs(baseline)  (an error that may not grow)
    {"max_change": r}            within r abs(baseline) of the baseline's value
The relative criteria read the campaign's baseline (scripts/campaign baseline DIR --write FILE):
the metrics of a finished campaign with each run's scene hash; a run whose scene hash differs
from its baseline's is not compared, and says so.
"""
import datetime
import json
import math
import os
import platform
import subprocess
import xml.etree.ElementTree as ET

# The measures a criterion may name, with what each is (the report's columns, campaign.csv).
METRICS = {
    "status": "completed, diverged, stopped, ... (the run's run.json)",
    "steps": "time steps", "time_reached": "simulated time reached (s)", "wall_seconds": "wall time (s)",
    "wall_seconds_to_steady": "wall time to the steady state (s)", "size": "particles or cells",
    "dt_mean": "mean time step (s)", "dt_min": "smallest time step (s)", "max_speed": "largest water speed (m/s)",
    "max_speed_at_rest": "largest speed after the settling (m/s)", "mass_error": "mass error (stability.py)",
    "pressure_noise": "pressure noise about hydrostatic (Pa)", "peak_pressure": "largest probe pressure (Pa)",
    "peak_pressure_10ms": "largest 10 ms mean probe pressure (Pa)", "steady_at": "time the run became steady (s)",
    "upstream_depth": "steady upstream depth (m)",
    "surface_rmse_vs_reference": "surface RMSE against the reference depths (m)",
    "surface_rmse_vs_truth": "surface RMSE against the truth run (m)", "u_rmse_vs_truth": "u RMSE against the truth run (m/s)",
    "surge_front_rms": "dam break: front against Martin & Moyce Table 2, T <= 3 (relative RMS)",
    "collapse_height_rms": "dam break: column height against Table 6, tau <= 2 (relative RMS)",
    "column_height_rms": "dam break: column height against all of Table 6 (relative RMS)",
}
BOUNDS = ("max", "min", "within", "max_increase", "max_change")
RELATIVE = ("max_increase", "max_change")


def validate(accept, where, fail):
    """Checks an entry's `accept` block; fail(key, expected) raises the campaign's error."""
    if not isinstance(accept, dict) or not accept:
        fail(where, "an object of metric name -> criterion")
    for name, c in accept.items():
        key = "%s.%s" % (where, name)
        if name not in METRICS:
            fail(key, "a metric of the report: one of " + ", ".join(sorted(METRICS)))
        if isinstance(c, str):
            if name != "status":
                fail(key, 'a criterion object ({"max": v}, {"min": v}, {"within": [lo, hi]}, {"max_increase": r}, {"max_change": r})')
            continue
        if not isinstance(c, dict) or len(c) != 1 or next(iter(c)) not in BOUNDS:
            fail(key, "one of " + ", ".join('{"%s": ...}' % b for b in BOUNDS) + (' or a status such as "completed"' if name == "status" else ""))
        (kind, v), = c.items()
        number = lambda x: isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)  # noqa: E731
        if kind == "within" and not (isinstance(v, list) and len(v) == 2 and all(map(number, v)) and v[0] <= v[1]):
            fail(key + ".within", "[lo, hi], two numbers with lo <= hi")
        if kind != "within" and not number(v):
            fail(key + "." + kind, "a number")
        if kind in RELATIVE and v < 0:
            fail(key + "." + kind, "a number >= 0 (a fraction of the baseline's value)")
        if name == "status":
            fail(key, 'a status such as "completed"')


def describe(c):
    if isinstance(c, str):
        return "= %s" % c
    (kind, v), = c.items()
    if kind == "max":
        return "<= %g" % v
    if kind == "min":
        return ">= %g" % v
    if kind == "within":
        return "in [%g, %g]" % tuple(v)
    if kind == "max_increase":
        return "<= baseline + %g abs(baseline)" % v
    return "within %g abs(baseline) of the baseline" % v


def evaluate(row, name, c, baseline_run, scene_hash):
    """(verdict, value, bound text, message): verdict pass, fail or not compared."""
    value = row.get(name)
    bound = describe(c)
    if isinstance(c, str):
        ok = value == c
        why = "" if ok else "%s, expected %s%s" % (value, c, (": " + row["reason"]) if row.get("reason") else "")
        return ("pass" if ok else "fail"), value, bound, why
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "fail", None, bound, "no value: the run is %s%s" % (row.get("status"), (" (" + row["reason"] + ")") if row.get("reason") else "")
    (kind, v), = c.items()
    if kind in RELATIVE:
        if baseline_run is None:
            return "not compared", value, bound, "the baseline has no run %s" % row["id"]
        if baseline_run.get("scene_hash") != scene_hash:
            return "not compared", value, bound, "the baseline is of another scene (scene hash %s, this run's %s)" % (
                baseline_run.get("scene_hash"), scene_hash)
        b = baseline_run["metrics"].get(name)
        if b is None:
            return "not compared", value, bound, "the baseline has no %s for this run" % name
        bound = "%s = %.6g" % (bound, b + v * abs(b) if kind == "max_increase" else b)
        ok = value <= b + v * abs(b) if kind == "max_increase" else abs(value - b) <= v * abs(b)
    else:
        ok = {"max": lambda: value <= v, "min": lambda: value >= v, "within": lambda: v[0] <= value <= v[1]}[kind]()
    return ("pass" if ok else "fail"), value, bound, "" if ok else "%.6g, expected %s" % (value, describe(c))


def check(campaign_name, criteria, rows, baseline, scene_hashes):
    """Every criterion of every run: a list of (run id, metric, verdict, value, bound, message)."""
    results = []
    by_id = {r["id"]: r for r in rows}
    for rid, accept in criteria:
        row = by_id.get(rid, {"id": rid, "status": "not run"})
        base = (baseline or {}).get("runs", {}).get(rid)
        for name, c in accept.items():
            results.append((rid, name) + evaluate(row, name, c, base, scene_hashes.get(rid)))
    return results


def text_value(v):
    return "-" if v is None else ("%.6g" % v if isinstance(v, float) else str(v))


def markdown(campaign_name, results):
    lines = ["# Check: %s" % campaign_name, "",
             "%d criteria: %d pass, %d fail, %d not compared." % (
                 len(results), sum(r[2] == "pass" for r in results), sum(r[2] == "fail" for r in results),
                 sum(r[2] == "not compared" for r in results)), "",
             "| run | criterion | value | bound | verdict |", "|---|---|---|---|---|"]
    for rid, name, verdict, value, bound, why in results:
        lines.append("| %s | %s | %s | %s | %s |" % (rid, name, text_value(value), bound,
                                                    "pass" if verdict == "pass" else verdict.upper() + ": " + why))
    return "\n".join(lines) + "\n"


def junit(campaign_name, results):
    """JUnit XML (as GitLab, GitHub Actions and Jenkins read it): a test case per run and criterion."""
    fails = sum(r[2] == "fail" for r in results)
    skipped = sum(r[2] == "not compared" for r in results)
    suites = ET.Element("testsuites", name="weirlab check", tests=str(len(results)), failures=str(fails + skipped))
    suite = ET.SubElement(suites, "testsuite", name=campaign_name, tests=str(len(results)), failures=str(fails + skipped),
                          errors="0", skipped="0")
    for rid, name, verdict, value, bound, why in results:
        case = ET.SubElement(suite, "testcase", classname="%s.%s" % (campaign_name, rid), name="%s %s" % (name, bound))
        if verdict != "pass":
            f = ET.SubElement(case, "failure", message=why or verdict, type=verdict.replace(" ", "_"))
            f.text = "run %s: %s = %s, bound %s: %s" % (rid, name, text_value(value), bound, why)
    ET.indent(suites)
    return ET.tostring(suites, encoding="unicode", xml_declaration=True) + "\n"


def build_id(root):
    p = subprocess.run(["git", "-C", root, "describe", "--always", "--dirty"], capture_output=True, text=True)
    return p.stdout.strip() if p.returncode == 0 else None


def baseline(campaign_name, rows, scene_hashes, root):
    """The metrics of a finished campaign as a JSON a repository can commit."""
    return {"campaign": campaign_name, "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "build": build_id(root), "machine": {"node": platform.node(), "cpus": os.cpu_count(), "system": platform.platform()},
            "runs": {r["id"]: {"scene_hash": scene_hashes.get(r["id"]),
                               "metrics": {k: r.get(k) for k in METRICS if r.get(k) is not None}} for r in rows}}
