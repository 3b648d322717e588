#!/usr/bin/env bash
# The dam break by both methods (scripts/plot_dam_break.py --check): each particle scheme at
# a/DL = 20 within 10% RMS of Martin & Moyce's front (T <= 3) and 3% of their column height over
# the collapse (tau <= 2), and against the interFoam dam break of the same scene at a/h = 23
# (2.5 mm cells) over the tables' whole time ranges: H within 0.03 RMS, Z within 5% RMS.
#   tests/dam_break_methods_test.sh SOURCE_DIR MPS_BINARY WORK_DIR
set -euo pipefail
src=$1 mps=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
scene=$src/scenes/dam_break.json
# the semi-implicit variant the validation tests run (tests/test_support.hpp, semi_implicit)
/usr/bin/python3 - "$scene" "$work/dam_break_semi_implicit.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["mps"].pop("equation_of_state", None)
j["mps"]["pressure"] = {"scheme": "semi_implicit"}
j["mps"]["free_surface_beta"] = 0.9
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY
"$mps" run "$scene" --out "$work/wc" --threads 1 > "$work/wc.log" 2>&1 || { tail "$work/wc.log"; exit 1; }
"$mps" run "$work/dam_break_semi_implicit.json" --out "$work/si" --threads 1 > "$work/si.log" 2>&1 || { tail "$work/si.log"; exit 1; }
"$src/scripts/foam_run" "$scene" --out "$work/vof" --cell-size 0.0025 --np 1 > "$work/vof.log" 2>&1 || { tail -n 30 "$work/vof.log"; exit 1; }
/usr/bin/python3 "$src/scripts/plot_dam_break.py" "$work/wc" "$work/si" "$work/vof" --reference "$src/scenes/reference" --out "$work" --check
test -s "$work/dam_break_vs_martin_moyce.png"
