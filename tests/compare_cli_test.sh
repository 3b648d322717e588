#!/usr/bin/env bash
# The compare command line on a coarse particle run of the weir (0.5 s, averaged over the scene's
# window): usage errors, mismatched inputs, the outputs of the contract and the report.
#   compare_cli_test.sh MPS COMPARE SOURCE_DIR WORK_DIR
set -u
mps=$1 cmp=$2 src=$3 work=$4
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"
ref=$src/scenes/reference/weir_xiao_jin_2016.json

# ---- usage errors: nothing written -----------------------------------------------------------------
expect_error "unknown option" "^error: \(command line\): --mpss: one of --scene" "$cmp" --mpss x
expect_error "no scene" "^error: \(command line\): --scene: the scene file" "$cmp" --mps x --out "$work/none"
expect_error "no run" "^error: \(command line\): --mps, --foam: at least one run directory" "$cmp" --scene "$src/scenes/weir_free.json" --out "$work/none"
expect_error "a scene without sampling" "^error: .*hydrostatic.json: sampling: a sampling block" "$cmp" --scene "$src/scenes/hydrostatic.json" --mps x --out "$work/none"
expect_error "a missing run" "^error: $work/nowhere/run.json: \(file\): the run record" "$cmp" --scene "$src/scenes/weir_free.json" --mps "$work/nowhere" --out "$work/none"
check "nothing written on error" test ! -e "$work/none"

# ---- a coarse weir run, averaged over 0.2-0.5 s ----------------------------------------------------
$py - "$src/scenes/weir_free.json" "$work/weir.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["sampling"]["averaging_window"] = [0.2, 0.5]
s["time"].update({"snapshot_interval": 0.1, "probe_interval": 0.05, "stop_when_steady": False})
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
"$mps" run "$work/weir.json" --out "$work/mps" --resolution 0.0095 --end-time 0.5 > /dev/null 2>&1
check "coarse run exits 0" test $? -eq 0

expect_error "a run of another scene" "^error: .*/mps/run.json: scene: a run of scene \"weir_modular\"" "$cmp" --scene "$src/scenes/weir_modular.json" --mps "$work/mps" --out "$work/none"
expect_error "a particle run given as VOF" "^error: $work/mps/run.json: method: \"foam\" \(given with --foam\), got \"mps\"" "$cmp" --scene "$work/weir.json" --foam "$work/mps" --out "$work/none"
# a changed scene under the same name (another weir height, twice the discharge) is not this run's
$py - "$work/weir.json" "$work/changed.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["channel"]["weir"]["height"] = 0.1; s["inflow"]["discharge"] *= 2
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
expect_error "a run of a changed scene of the same name" "^error: $work/mps/run.json: flow_hash: a run of the flow .*changed.json describes .* the names match, the scenes do not" \
  "$cmp" --scene "$work/changed.json" --mps "$work/mps" --out "$work/none"
# malformed inputs name the file and the key (not a raw exception)
cp -r "$work/mps" "$work/typo"
$py -c 'import json, sys; p = sys.argv[1] + "/run.json"; j = json.load(open(p)); j["method"] = 1; json.dump(j, open(p, "w"))' "$work/typo"
expect_error "run.json with a key of the wrong type" "^error: $work/typo/run.json: method: a string, got 1" "$cmp" --scene "$work/weir.json" --mps "$work/typo" --out "$work/none"
echo '{"conditions": {"free": {"upstream_depth_m": "deep"}}}' > "$work/bad_ref.json"
expect_error "reference with a depth that is not a number" "^error: $work/bad_ref.json: conditions.free.upstream_depth_m: a depth in m, got \"deep\"" \
  "$cmp" --scene "$work/weir.json" --mps "$work/mps" --reference "$work/bad_ref.json" --out "$work/none"
echo '[1, 2]' > "$work/list_ref.json"
expect_error "reference that is not an object" "^error: $work/list_ref.json: conditions.free: the condition" \
  "$cmp" --scene "$work/weir.json" --mps "$work/mps" --reference "$work/list_ref.json" --out "$work/none"
check "nothing written on error" test ! -e "$work/none"
touch "$work/a_file"
expect_error "an --out that cannot be created" "^error: $work/a_file/cmp: --out: a directory that can be created" \
  "$cmp" --scene "$work/weir.json" --mps "$work/mps" --out "$work/a_file/cmp"

"$cmp" --scene "$work/weir.json" --mps "$work/mps" --reference "$ref" --out "$work/cmp" > "$work/cmp.log" 2>&1
check "compare exits 0" test $? -eq 0
for f in metrics.json surface.csv sections.csv profiles.h5 snapshot.h5; do check "compare writes $f" test -s "$work/cmp/$f"; done
check "no temporary files left" test -z "$(find "$work/cmp" -name '*.tmp')"
check "metrics of the contract" $py - "$work/cmp" "$work/weir.json" <<'PY'
import csv, json, math, sys
d, scene = sys.argv[1], json.load(open(sys.argv[2]))
m = json.load(open(d + "/metrics.json"))
ok = m["runs"]["mps"]["window_s"] == [0.2, 0.5] and m["runs"]["mps"]["window_from"] == "scene"
pairs = {(e["quantity"], e["pair"]) for e in m["metrics"]}
ok &= ("surface", "mps vs reference") in pairs
ok &= all(("p at x = %g m" % x, "mps vs hydrostatic") in pairs for x in scene["sampling"]["sections"])
# a section still dry 0.5 s after the start has no points and no numbers (null), the others both
ok &= all(e["units"] and (e["rmse"] is None if e["points"] == 0 else math.isfinite(e["rmse"]) and e["max_abs_error"] >= e["rmse"] - 1e-12)
          for e in m["metrics"])
ok &= all(e["points"] > 0 for e in m["metrics"] if e["quantity"] in ("surface", "p at x = -0.1 m"))
# the snapshot: a particle step inside the window (no VOF run: no VOF time)
s = m["snapshot"]
ok &= s is not None and 0.2 <= s["t"] <= 0.5 and s["foam_time"] is None
st = scene["sampling"]["stations"]
ok &= len(list(csv.DictReader(open(d + "/surface.csv")))) == int(round((st["to"] - st["from"]) / st["spacing"])) + 1
sys.exit(0 if ok else 1)
PY
$py "$src/scripts/plot_compare.py" "$work/cmp" > /dev/null 2>&1
check "report written" test -s "$work/cmp/report.md"
check "pictures written" test -s "$work/cmp/surface.png" -a -s "$work/cmp/sections.png"

echo "compare cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
