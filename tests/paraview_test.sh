#!/usr/bin/env bash
# The outputs in ParaView itself (Debian's paraview, pvpython under xvfb-run): a short coarse weir
# run by both methods, opened with ParaView's default readers and each XDMF reader, held against
# what the runs wrote (tests/paraview_truth.py, h5py); then scripts/paraview_weir.py draws them.
#   paraview_test.sh MPS_BINARY SOURCE_DIR WORK_DIR
set -u
mps=$1 src=$2 work=$3
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

for tool in pvpython:python3-paraview xvfb-run:xvfb xauth:xauth; do
  command -v "${tool%%:*}" > /dev/null ||
    { echo "error: paraview_test: ${tool%%:*}: not installed (Debian package ${tool##*:}; scripts/setup installs it): the test cannot run" >&2; exit 1; }
done

# the weir with a snapshot every 0.05 s and the optional free_surface field; inflow and outflow
# change the particle count from step to step
$py - "$src/scenes/weir_free.json" "$work/weir.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["time"]["snapshot_interval"] = 0.05
s.setdefault("output", {})["extra_fields"] = ["free_surface"]
json.dump(s, open(sys.argv[2], "w"))
PY
"$mps" run "$work/weir.json" --out "$work/mps" --resolution 0.019 --end-time 0.3 --threads 1 > "$work/mps.log" 2>&1
check "particle run exits 0" test $? -eq 0
"$src/scripts/foam_run" "$work/weir.json" --out "$work/foam" --cell-size 0.02 --end-time 0.3 > "$work/foam.log" 2>&1
check "VOF run exits 0" test $? -eq 0

# -noreset: see scripts/paraview_weir.py
pv() { xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython "$@"; }
check "what the runs wrote, read with h5py" $py "$src/tests/paraview_truth.py" "$work/mps" "$work/foam" "$work/truth.json"
check "ParaView's readers load what the runs wrote" pv "$src/tests/paraview_check.py" "$work/mps" "$work/foam" "$work/truth.json"

# the shipped script: the latest common time, the particles drawn above, the water below
pv "$src/scripts/paraview_weir.py" "$work" --out "$work/weir.png" --size 1200 600 > "$work/paraview_weir.log" 2>&1
check "paraview_weir.py exits 0" test $? -eq 0
check "paraview_weir.py: the common time, both halves drawn" $py - "$work" <<'PY'
import json, re, sys
import matplotlib.image
import numpy as np
d = sys.argv[1]
t = json.load(open(d + "/truth.json"))
m = re.search(r"particles t = ([0-9.]+) s, VOF t = ([0-9.]+) s", open(d + "/paraview_weir.log").read())
tp, tf = t["particles"]["times"][-1], max(t["foam"]["times"])  # the last snapshot of each is 0.3 s, give or take a step
ok = bool(m) and abs(float(m.group(1)) - tp) < 1e-4 and abs(float(m.group(2)) - tf) < 1e-4
print("times drawn", m.groups() if m else None, "latest written", tp, tf)
img = matplotlib.image.imread(d + "/weir.png")[..., :3]
print("image", img.shape)
ok &= img.shape[:2] == (600, 1200)
r, g, b = img[..., 0], img[..., 1], img[..., 2]
coloured = (img.max(axis=2) - img.min(axis=2)) > 0.25  # neither white, grey nor black
water = (b > 0.6) & (r < 0.3) & (g < 0.5)  # alpha.water = 1
top, bottom = slice(0, 300), slice(300, 600)
print("coloured pixels: top %d, bottom %d; water pixels: top %d, bottom %d"
      % (coloured[top].sum(), coloured[bottom].sum(), water[top].sum(), water[bottom].sum()))
# the particles above (coloured by speed, no VOF field there), the VOF's water below
ok &= coloured[top].sum() > 2000 and water[bottom].sum() > max(0.05 * water[bottom].size, 5 * water[top].sum())
sys.exit(0 if ok else 1)
PY

echo "paraview_test: $pass passed, $fail failed"
[ $fail -eq 0 ]
