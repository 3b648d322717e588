#!/usr/bin/env python3
"""A run killed with SIGKILL after a periodic checkpoint continues from it and ends bit for bit
as the uninterrupted run: probes.csv, surface.csv, sections.csv byte for byte, every snapshot's
arrays, the step count. A closed tank (the dam break) and an open channel (the free weir,
coarse), each killed at 10 moments drawn from a fixed seed after its first checkpoint.

  kill_restart_test.py MPS SOURCE_DIR WORK_DIR [--kills N] [--seed S]
"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

mps, src, work = sys.argv[1:4]
kills = int(sys.argv[sys.argv.index("--kills") + 1]) if "--kills" in sys.argv else 10
seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 25
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(name, ok, detail=""):
    print(("ok    " if ok else "FAIL  ") + name + ("" if ok else ": " + detail), flush=True)
    if not ok:
        failures.append(name)


def scene(base, path, **changes):
    """The scene with a 0.2 s wall-clock checkpoint and the given "block.key" values."""
    s = json.load(open(os.path.join(src, base)))
    s["mps"]["checkpoint_interval"] = 0.2
    for k, v in changes.items():
        block, key = k.split(".")
        s[block][key] = v
    json.dump(s, open(path, "w"), indent=1)
    return path


def snapshots(d):
    with h5py.File(os.path.join(d, "particles.h5part"), "r") as f:
        out = []
        for k in range(int(f.attrs["NumSteps"])):
            g = f["Step#%d" % k]
            out.append((g.attrs["TimeValue"], {name: np.array(g[name]) for name in g}))
        return out


def same_run(ref, d):
    """'' if d ended bit for bit as ref, else what differs."""
    for name in ("probes.csv", "surface.csv", "sections.csv"):
        a, b = os.path.join(ref, name), os.path.join(d, name)
        if os.path.exists(a) != os.path.exists(b) or (os.path.exists(a) and open(a).read() != open(b).read()):
            return name + " differs"
    ra, rb = json.load(open(os.path.join(ref, "run.json"))), json.load(open(os.path.join(d, "run.json")))
    for k in ("status", "steps", "time_reached"):
        if ra[k] != rb[k]:
            return "run.json %s: %s, uninterrupted %s" % (k, rb[k], ra[k])
    sa, sb = snapshots(ref), snapshots(d)
    if len(sa) != len(sb):
        return "%d snapshots, uninterrupted %d" % (len(sb), len(sa))
    for k, ((ta, a), (tb, b)) in enumerate(zip(sa, sb)):
        if ta != tb or a.keys() != b.keys() or any(not np.array_equal(a[n], b[n]) for n in a):
            return "snapshot %d differs" % k
    left = sorted(os.listdir(os.path.join(d, "particles")))
    if left != sorted(os.listdir(os.path.join(ref, "particles"))):
        return "particles/ holds other files than the uninterrupted run's"
    tmp = [os.path.join(r, f) for r, _, fs in os.walk(d) for f in fs if f.endswith(".tmp")]
    if tmp:
        return "temporary files left: " + ", ".join(tmp)
    return ""


def case(name, scene_file, args):
    ref = os.path.join(work, name + "_ref")
    t0 = time.monotonic()
    r = subprocess.run([mps, "run", scene_file, "--out", ref] + args, capture_output=True, text=True)
    wall = time.monotonic() - t0
    check(name + ": uninterrupted run completes", r.returncode == 0, r.stderr)
    if r.returncode != 0:
        return
    rng = random.Random(seed)
    done = 0
    for attempt in range(5 * kills):
        if done == kills:
            break
        d = os.path.join(work, "%s_%d" % (name, done))
        shutil.rmtree(d, ignore_errors=True)
        p = subprocess.Popen([mps, "run", scene_file, "--out", d] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ckpt = os.path.join(d, "checkpoint.h5")
        while p.poll() is None and not os.path.exists(ckpt):
            time.sleep(0.005)
        delay = rng.uniform(0, 0.5 * wall)  # after the first checkpoint, before the end (mostly)
        time.sleep(delay)
        if p.poll() is not None:  # finished before the kill: not a kill, draw again
            continue
        p.send_signal(signal.SIGKILL)
        p.wait()
        done += 1
        r = subprocess.run([mps, "run", "--restart", d], capture_output=True, text=True)
        why = r.stderr.strip() if r.returncode != 0 else same_run(ref, d)
        check("%s: killed %.2f s after the first checkpoint, continued: as the uninterrupted run" % (name, delay), why == "", why)
    check(name + ": %d kills" % kills, done == kills, "only %d runs were still running at their kill" % done)


# closed tank: the dam break, coarse, a snapshot every 0.05 s and probes every 2 ms
case("dam_break", scene(os.path.join("scenes", "dam_break.json"), os.path.join(work, "dam_break.json"),
                        **{"time.snapshot_interval": 0.05}),
     ["--resolution", "0.00381", "--end-time", "0.15"])
# open channel: the free weir, coarse (inflow, outflow, pool; surface and section files)
case("weir_free", scene(os.path.join("scenes", "weir_free.json"), os.path.join(work, "weir_free.json"),
                        **{"time.snapshot_interval": 0.5, "time.stop_when_steady": False}),
     ["--resolution", "0.019", "--end-time", "0.6"])

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
