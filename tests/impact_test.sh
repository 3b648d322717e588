#!/usr/bin/env bash
# The dam break onto a wall (scenes/dam_break_impact.json, Lobovsky et al. 2014) by both methods
# at coarse resolution: each records its four wall gauges at the scene's probe interval through
# the run, reading the atmosphere before the front can reach the wall and the impact after it
# (scripts/plot_impact.py --check), and the comparison with the experiment is written.
#   tests/impact_test.sh SOURCE_DIR MPS_BINARY WORK_DIR
set -euo pipefail
src=$1 mps=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
scene=$src/scenes/dam_break_impact.json
"$mps" run "$scene" --out "$work/wc" --resolution 0.01 --threads 1 > "$work/wc.log" 2>&1 || { tail "$work/wc.log"; exit 1; }
"$src/scripts/foam_run" "$scene" --out "$work/vof" --cell-size 0.02 --np 1 > "$work/vof.log" 2>&1 || { tail -n 30 "$work/vof.log"; exit 1; }
/usr/bin/python3 "$src/scripts/plot_impact.py" "$work/wc" "$work/vof" --reference "$src/scenes/reference" --out "$work" --check
test -s "$work/impact_pressure.png"
/usr/bin/python3 - "$work/metrics.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))
assert len(m["runs"]) == 2 and all(len(r["sensors"]) == 4 for r in m["runs"]), "both runs, four sensors each"
for r in m["runs"]:
    for n, s in r["sensors"].items():
        for k in ("noise", "peak_1ms", "impulse_Pa_s", "arrival_t_star"):
            assert math.isfinite(s[k]), "%s sensor %s: %s = %r" % (r["label"], n, k, s[k])
assert m["pairs"] and len(m["pairs"][0]["sensors"]) == 4, "the methods against each other at every sensor"
print("impact: metrics of both methods at the four sensors")
PY
