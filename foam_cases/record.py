#!/usr/bin/python3
"""run.json of a VOF run (docs/design.md, "run.json").

    record.py OUT STATUS REASON RANKS START_WALL


Read from the case and the logs foam_run keeps: cells (checkMesh), steps and CPU seconds
(interFoam's log: the last ExecutionTime is one rank's CPU time), simulated time reached (the
latest time directory, or the log's last `Time =`)."""
import glob
import json
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from weirlab import files  # noqa: E402
from weirlab.cli import Parser  # noqa: E402


def latest_time(case, log):
    t = None
    if os.path.exists(log):
        for line in open(log, errors="replace"):
            m = re.match(r"^Time = ([0-9.eE+-]+)", line)
            if m:
                t = float(m.group(1))
    return t if t is not None else 0.0


def solver_seconds_after(logs, t_steady):
    """interFoam's clock time spent on simulated time past t_steady, over the staged logs
    (each log's ClockTime counts from its own start)."""
    after = 0.0
    for log in glob.glob(os.path.join(logs, "interFoam_*.log")):
        clock_at_steady, clock, t = 0.0, 0.0, 0.0
        for line in open(log, errors="replace"):
            m = re.match(r"^Time = ([0-9.eE+-]+)", line)
            if m:
                t = float(m.group(1))
                continue
            m = re.search(r"ClockTime = ([0-9.eE+-]+) s", line)
            if m:
                clock = float(m.group(1))
                if t <= t_steady:
                    clock_at_steady = clock
        after += clock - clock_at_steady
    return after


def wall_seconds_to_steady(logs, hydraulics, wall_seconds):
    """The wall time the run took to reach its steady state: its wall time less the solver's clock
    time on simulated time past hydraulics' steady_at (None when it never became steady). The
    particle runs stop there (mps run), so the two methods' costs compare at the same point."""
    if not hydraulics or not hydraulics.get("steady") or hydraulics.get("steady_at") is None:
        return None
    return round(wall_seconds - solver_seconds_after(logs, hydraulics["steady_at"]), 3)


def main(out, status, reason, ranks, start_wall):
    scene = json.load(open(os.path.join(out, "scene.json")))
    case = os.path.join(out, "case")
    logs = os.path.join(out, "logs")
    cells = None
    cm = os.path.join(logs, "checkMesh.log")
    if os.path.exists(cm):
        m = re.search(r"^\s*cells:\s+(\d+)", open(cm, errors="replace").read(), re.M)
        cells = int(m.group(1)) if m else None
    flog = os.path.join(logs, "interFoam_1.log")
    steps, cpu = 0, 0.0
    for log in sorted(glob.glob(os.path.join(logs, "interFoam_*.log")), key=lambda p: int(re.findall(r"_(\d+)\.log$", p)[0])):
        if os.path.exists(log):
            text = open(log, errors="replace").read()
            steps += len(re.findall(r"^Time = ", text, re.M))
            ex = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)
            cpu += float(ex[-1]) * int(ranks) if ex else 0.0
            flog = log
    rec = {
        "scene": scene["name"], "scene_file": scene["file"], "scene_hash": scene["hash"], "flow_hash": scene.get("flow_hash"),
        "method": "foam", "solver": "interFoam (OpenFOAM v1912, VOF)",
        "resolution": scene["foam"]["cell_size"], "resolution_kind": "base cell size (m)",
        "refinement_cell_sizes": [r["cell_size"] for r in scene["foam"].get("refinement", [])],
        "cells": cells, "ranks": int(ranks), "turbulence": scene["foam"]["turbulence"],
        "wall_seconds": round(time.time() - float(start_wall), 3), "cpu_seconds": round(cpu, 3),
        "steps": steps, "time_end": scene["time"]["end"], "time_reached": latest_time(case, flog),
        "status": status,
    }
    if reason:
        rec["reason"] = reason
    for key, name in (("hydraulics", "hydraulics.json"), ("inflow_correction", "inflow_correction.json")):
        extra = os.path.join(out, name)
        if os.path.exists(extra):
            rec[key] = json.load(open(extra))
    to_steady = wall_seconds_to_steady(logs, rec.get("hydraulics"), rec["wall_seconds"])
    if to_steady is not None:
        rec["wall_seconds_to_steady"] = to_steady
    files.write_json(os.path.join(out, "run.json"), rec, newline=True)
    print(json.dumps(rec))


if __name__ == "__main__":
    ap = Parser(__doc__)
    ap.add_argument("out", metavar="OUT", help="the run directory foam_run writes (its scene.json, case/, logs/)")
    ap.add_argument("status", metavar="STATUS", help="completed, diverged, stopped or failed")
    ap.add_argument("reason", metavar="REASON", help="why it stopped (empty when it completed)")
    ap.add_argument("ranks", metavar="RANKS", type=int, help="the MPI ranks it ran on")
    ap.add_argument("start_wall", metavar="START_WALL", type=float, help="the wall clock at its start (s since the epoch)")
    a = ap.parse()
    main(a.out, a.status, a.reason, a.ranks, a.start_wall)
