#!/usr/bin/env bash
# scripts/campaign check as another group's CI would run it:
#   - the shipped coarse check (scenes/campaigns/ci_check.json) passes: exit 0, junit.xml with a
#     test case per run and criterion and no failure, check.md;
#   - its broken variant (tests/scenes/ci_check_broken.json: the weir 1 cm taller) fails: exit 1,
#     junit.xml names the failed criteria with the measured value and the bound;
#   - a baseline of the passing campaign (scripts/campaign baseline) holds against itself, a
#     relative criterion the run does not meet fails, and a baseline of another scene hash is
#     not compared and says so;
#   - a run that diverges fails its criteria with its reason;
#   - criteria with an unknown metric or a bad bound are refused, naming the metrics.
#   check_test.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
py=/usr/bin/python3
camp=$src/scripts/campaign
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

# junit FILE TESTS FAILURES [NAME_THAT_MUST_FAIL ...]: the JUnit file parses and says so
junit() {
  $py - "$@" <<'PY'
import sys, xml.etree.ElementTree as ET
path, tests, failures, must_fail = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
root = ET.parse(path).getroot()
cases = root.findall("./testsuite/testcase")
failed = [c for c in cases if c.find("failure") is not None]
ok = len(cases) == tests and len(failed) == failures and root.get("failures") == str(failures)
for name in must_fail:
    ok &= any(c.get("name").startswith(name) and c.find("failure").get("message") for c in failed)
if not ok:
    print("junit:", [(c.get("classname"), c.get("name"), c.find("failure") is not None) for c in cases])
sys.exit(0 if ok else 1)
PY
}

good=$work/good
"$camp" check "$src/scenes/campaigns/ci_check.json" --out "$good" --jobs 2 > "$work/good.log" 2>&1
check "the shipped check passes" test $? -eq 0
check "its table: 8 of 8 criteria hold" grep -q "check: 8 of 8 criteria hold" "$work/good.log"
check "its junit.xml: 8 test cases, no failure" junit "$good/junit.xml" 8 0
check "its check.md" grep -q "| dam_break-mps-base-0.0028575 | collapse_height_rms | " "$good/check.md"

bad=$work/broken
"$camp" check "$src/tests/scenes/ci_check_broken.json" --out "$bad" > "$work/broken.log" 2>&1
check "the broken variant fails" test $? -eq 1
check "its junit.xml names the upstream depth and the surface" junit "$bad/junit.xml" 3 2 "upstream_depth in [0.165, 0.177]" "surface_rmse_vs_reference <= 0.008"
check "its table gives the measured value and the bound" grep -qE "upstream_depth +0\.1[89][0-9]* +in \[0.165, 0.177\] +FAIL" "$work/broken.log"

# ---- baselines: the passing campaign's own runs (done, so nothing runs again) ----------------------
"$camp" baseline "$good" --write "$work/baseline.json" > "$work/baseline.log" 2>&1
check "baseline written" $py -c "
import json, sys
b = json.load(open(sys.argv[1]))
r = b['runs']['weir_free-mps-coarse-0.019']
sys.exit(0 if b['campaign'] == 'ci_check' and len(b['runs']) == 3 and r['scene_hash'] and r['metrics']['upstream_depth'] > 0 and b['machine']['cpus'] else 1)" "$work/baseline.json"
relative() {  # relative FILE CRITERION: ci_check.json with the particle weir's criteria replaced
  $py - "$src/scenes/campaigns/ci_check.json" "$1" "$2" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["runs"][0]["accept"] = json.loads(sys.argv[3])
c["runs"] = c["runs"][:1]
json.dump(c, open(sys.argv[2], "w"), indent=1)
PY
}
relative "$work/same.json" '{"surface_rmse_vs_reference": {"max_increase": 0.1}, "upstream_depth": {"max_change": 0.001}}'
"$camp" check "$work/same.json" --out "$good" --baseline "$work/baseline.json" > "$work/same.log" 2>&1
check "the campaign against its own baseline passes" test $? -eq 0
relative "$work/tighter.json" '{"surface_rmse_vs_reference": {"max_increase": 0.1}}'
$py - "$work/baseline.json" "$work/worse.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
b["runs"]["weir_free-mps-coarse-0.019"]["metrics"]["surface_rmse_vs_reference"] *= 0.5  # a better past
json.dump(b, open(sys.argv[2], "w"))
PY
"$camp" check "$work/tighter.json" --out "$good" --baseline "$work/worse.json" > "$work/worse.log" 2>&1
check "an error grown past its baseline fails" test $? -eq 1
check "and says by how much" grep -qE "surface_rmse_vs_reference .*FAIL" "$work/worse.log"
$py - "$work/baseline.json" "$work/other.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
b["runs"]["weir_free-mps-coarse-0.019"]["scene_hash"] = "0000000000000000"
json.dump(b, open(sys.argv[2], "w"))
PY
"$camp" check "$work/same.json" --out "$good" --baseline "$work/other.json" > "$work/other.log" 2>&1
check "a baseline of another scene is not compared" test $? -eq 1
check "and says so" grep -q "NOT COMPARED: the baseline is of another scene (scene hash 0000000000000000" "$work/other.log"

# ---- a diverged run fails its criteria with its reason ----------------------------------------------
cat > "$work/soft.json" <<EOF
{"name": "soft", "runs": [{"scene": "$src/scenes/dam_break.json", "method": "mps", "resolutions": [0.005715],
  "variants": {"soft": {"mps.equation_of_state.sound_speed": 0.5, "mps.equation_of_state.allow_low_sound_speed": true}},
  "accept": {"status": "completed", "collapse_height_rms": {"max": 0.03}}}]}
EOF
"$camp" check "$work/soft.json" --out "$work/soft" > "$work/soft.log" 2>&1
check "a diverged run fails the check" test $? -eq 1
check "its junit.xml names both criteria" junit "$work/soft/junit.xml" 2 2 "status = completed" "collapse_height_rms <= 0.03"
check "with the run's reason" grep -qE "status .*FAIL: diverged, expected completed: .+" "$work/soft.log"

# ---- bad criteria -------------------------------------------------------------------------------------
relative "$work/unknown.json" '{"surface_rmse": {"max": 0.01}}'
expect_error "an unknown metric lists the metrics" "runs\[0\].accept.surface_rmse: a metric of the report: one of .*surface_rmse_vs_reference" \
  "$camp" check "$work/unknown.json" --out "$work/none"
relative "$work/badbound.json" '{"upstream_depth": {"within": [0.18, 0.16]}}'
expect_error "a bound the wrong way round" "runs\[0\].accept.upstream_depth.within: \[lo, hi\], two numbers with lo <= hi" \
  "$camp" check "$work/badbound.json" --out "$work/none"
check "nothing written for bad criteria" test ! -e "$work/none"

echo "check: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
