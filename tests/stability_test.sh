#!/usr/bin/env bash
# Three rows of the shipped stability campaign (scenes/campaigns/stability.json), run through
# scripts/campaign as a user would: the weakly compressible time step forced ten times above its
# limit (stopped as diverged at its first step, with both numbers, and the campaign goes on), the
# semi-implicit still-water tank (completed; its fluid keeps its volume within 1% and its
# pressure within 5% of rho g h of hydrostatic), and the coarsest weir spacing the geometry
# admits (completed, particle count conserved). Then the report's table.md and campaign.csv.
#   stability_test.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
camp=$src/scripts/campaign
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

file=$src/scenes/campaigns/stability.json
out=$work/out
forced=hydrostatic-mps-wc_dt_forced-0.004 si=hydrostatic-mps-si-0.004 coarse=weir_free-mps-wc_coarse-0.019
"$camp" run "$file" --out "$out" --jobs 2 --only $forced --only $si --only $coarse > "$work/run.log" 2>&1
check "three rows: exit 0 (a diverged run is a result)" test $? -eq 0
"$camp" report "$out" > "$work/report.log" 2>&1
check "report: exit 0" test $? -eq 0
check "the rows" $py - "$out" $forced $si $coarse <<'PY'
import csv, json, sys
out, forced, si, coarse = sys.argv[1:]
rows = {r["id"]: r for r in csv.DictReader(open(out + "/campaign.csv"))}
ok = True
def expect(cond, what):
    global ok
    if not cond:
        print("FAILED:", what, file=sys.stderr)
        ok = False
f = rows[forced]
expect(f["status"] == "diverged" and "mps.time_step.fixed_dt = 0.0005 s exceeds the stability limit" in f["reason"], "forced dt: diverged with its reason")
expect(int(f["steps"]) == 1, "forced dt: stopped at its first step, got %s" % f["steps"])
s = rows[si]
expect(s["status"] == "completed" and s["scheme"] == "semi_implicit", "semi-implicit tank completed")
expect(abs(float(s["mass_error"])) < 0.01 and s["mass_error_kind"] == "mean n/n0 - 1", "semi-implicit volume within 1%%: %s" % s["mass_error"])
expect(float(s["pressure_noise"]) < 0.05 * 1000 * 9.81 * 0.1, "semi-implicit pressure noise below 5%% of rho g h: %s Pa" % s["pressure_noise"])
expect(float(s["dt_mean"]) > 10 * 0.2 * 0.004 / 15, "semi-implicit dt above ten times the acoustic one: %s s" % s["dt_mean"])
c = rows[coarse]
r = json.load(open(out + "/runs/%s/run.json" % coarse))
expect(c["status"] == "completed", "coarsest weir completed")
expect(r["particles_by_kind"]["fluid"] + r["particles_by_kind"]["stored"] == r["open_boundaries"]["total_particles"], "coarsest weir: count conserved")
table = open(out + "/table.md").read()
expect(all(("| %s |" % k) in table for k in (forced, si, coarse)), "table.md has the three rows")
expect("diverged at t = " in table, "table.md says when the forced run stopped")
sys.exit(0 if ok else 1)
PY

echo "stability: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
