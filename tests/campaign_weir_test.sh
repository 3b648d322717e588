#!/usr/bin/env bash
# The coarse weir campaign (scenes/campaigns/weir_coarse.json: both methods at two resolutions,
# 4 s each, the finer VOF as the truth): every run completes and is compared with the truth and
# with the paper's depths, the table and the error-against-time figure are written.
#   campaign_weir_test.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

"$src/scripts/campaign" run "$src/scenes/campaigns/weir_coarse.json" --out "$work" --jobs 2 > "$work/campaign.log" 2>&1
check "campaign exits 0" test $? -eq 0
"$src/scripts/campaign" report "$work" > /dev/null 2>&1
check "report exits 0" test $? -eq 0
check "error-against-time figure" test -s "$work/error_vs_time.png"
check "table: four runs, completed, measured against the truth and the reference" $py - "$work" <<'PY'
import csv, json, math, sys
d = sys.argv[1]
rows = {r["id"]: r for r in csv.DictReader(open(d + "/campaign.csv"))}
truth = "weir_free-foam-base-0.02"
ok = len(rows) == 4 and all(r["status"] == "completed" for r in rows.values())
for rid, r in rows.items():
    ok &= math.isfinite(float(r["surface_rmse_vs_reference"])) and float(r["wall_seconds"]) > 0
    if rid != truth:
        ok &= math.isfinite(float(r["surface_rmse_vs_truth"])) and math.isfinite(float(r["u_rmse_vs_truth"]))
        m = json.load(open("%s/runs/%s/compare/metrics.json" % (d, rid)))
        ok &= m["runs"]["truth"]["dir"].endswith(truth) and m["runs"]["truth"]["window_s"] == [2, 4]
    if not ok:
        print("bad row", rid, r)
        break
sys.exit(0 if ok else 1)
PY

echo "campaign weir: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
