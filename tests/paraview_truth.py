"""What a particle run and a VOF run wrote, read without ParaView (h5py, the case's own files), for
tests/paraview_check.py to hold ParaView's readers against.
  /usr/bin/python3 tests/paraview_truth.py MPS_DIR FOAM_DIR OUT_JSON
"""
import json
import os
import re
import sys

import h5py
import numpy as np


def particles(d):
    with h5py.File(os.path.join(d, "particles.h5part"), "r") as f:
        n = int(f.attrs["NumSteps"])
        steps = [f["Step#%d" % k] for k in range(n)]
        last = steps[-1]
        return {
            "times": [float(g.attrs["TimeValue"]) for g in steps],
            "points_last": int(last["x"].shape[0]),
            "arrays": sorted(last.keys()),
            "range_last": {a: [float(np.min(last[a])), float(np.max(last[a]))] for a in ("x", "y", "p")},
        }


def foam_field(path):
    """(class, values of a nonuniform internalField or None) of an OpenFOAM ascii field file."""
    text = open(path).read()
    cls = re.search(r"^\s*class\s+(\w+);", text, re.M).group(1)
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\n?\s*(\d+)\s*\(", text)
    if not m:
        return cls, None
    start = m.end()
    return cls, np.array(text[start:text.index(")", start)].split(), dtype=float)


def foam(d):
    case = os.path.join(d, "case")
    times = sorted((float(e), e) for e in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", e) and os.path.isdir(os.path.join(case, e)))
    last = os.path.join(case, times[-1][1])
    fields, alpha = [], None
    for name in sorted(os.listdir(last)):
        if not os.path.isfile(os.path.join(last, name)):
            continue
        cls, values = foam_field(os.path.join(last, name))
        if cls.startswith("vol"):
            fields.append(name)
        if name == "alpha.water":
            alpha = values
    return {
        "times": [t for t, _ in times],
        "cells": json.load(open(os.path.join(d, "run.json")))["cells"],
        "cell_arrays": fields,
        "alpha_range_last": [float(alpha.min()), float(alpha.max())],
    }


if __name__ == "__main__":
    mps_dir, foam_dir, out = sys.argv[1:4]
    json.dump({"particles": particles(mps_dir), "foam": foam(foam_dir)}, open(out, "w"), indent=1)
