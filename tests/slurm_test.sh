#!/usr/bin/env bash
# A campaign on a real SLURM (tests/slurm_cluster.sh: one node on this machine):
#   - `submit --dry-run` writes the batch scripts (an array per method, the cores and memory of
#     its runs) and submits nothing;
#   - the coarse weir campaign (scenes/campaigns/weir_coarse.json, both methods) submitted: every
#     run completes and the report is written by the job that depends on the arrays;
#   - a particle run cancelled mid-way by scancel shows as CANCELLED and stopped, and a second
#     `submit` submits it alone and it finishes from its checkpoint.
#   slurm_test.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
py=/usr/bin/python3
campaign=$src/scripts/campaign
rm -rf "$work" && mkdir -p "$work"
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

cluster=$work/cluster
start=$(bash "$src/tests/slurm_cluster.sh" start "$cluster") || { echo "FAILED: the SLURM cluster did not start" >&2; exit 1; }
eval "$start"
trap 'bash "$src/tests/slurm_cluster.sh" stop "$cluster"' EXIT

# wait_job ID SECONDS: until the scheduler has finished with the job (or the time is up)
wait_job() {
  local id=$1 t=0
  while [ $t -lt "$2" ]; do
    state=$(scontrol -o show job "$id" 2>/dev/null | tr ' ' '\n' | sed -n 's/^JobState=//p' | sort -u | tr '\n' ' ')
    case "$state" in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|"") ;; *) return 0 ;; esac
    sleep 5; t=$((t + 5))
  done
  echo "job $id still ${state:-unknown} after $2 s" >&2
  squeue >&2
  return 1
}
job_of() { $py -c "import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1/slurm/jobs.json" "$2"; }

# ---- dry run ---------------------------------------------------------------------------------------
dry=$work/dry
"$campaign" submit "$src/scenes/campaigns/weir_coarse.json" --out "$dry" --dry-run --partition debug --time 00:20:00 > "$work/dry.log" 2>&1
check "dry run exits 0" test $? -eq 0
check "dry run prints the sbatch lines" grep -q "sbatch --parsable $dry/slurm/mps.sbatch" "$work/dry.log"
check "dry run submits nothing" test -z "$(squeue -h)"
check "an array per method with its runs, cores, memory, partition and time" $py - "$dry" <<'PY'
import re, sys
d = sys.argv[1]
ok = True
for method, n, cores in (("mps", 2, "--cpus-per-task=1"), ("foam", 2, "--ntasks=1")):
    s = open("%s/slurm/%s.sbatch" % (d, method)).read()
    ok &= "#SBATCH --array=0-%d" % (n - 1) in s and "#SBATCH " + cores in s
    ok &= "#SBATCH --partition=debug" in s and "#SBATCH --time=00:20:00" in s
    ok &= re.search(r"#SBATCH --mem=\d+00M", s) is not None and "--only" in s
    ok &= len(re.search(r"ids=\((.*)\)", s).group(1).split()) == n
ok &= "campaign report" in open(d + "/slurm/report.sbatch").read()
sys.exit(0 if ok else 1)
PY
expect_error "a bad time limit is refused" "time: a SLURM time limit" \
  "$campaign" submit "$src/scenes/campaigns/weir_coarse.json" --out "$dry" --time soon

# ---- the coarse weir campaign ----------------------------------------------------------------------
c=$work/weir
"$campaign" submit "$src/scenes/campaigns/weir_coarse.json" --out "$c" --time 00:30:00 > "$work/submit.log" 2>&1
check "submit exits 0" test $? -eq 0
check "submit: four runs submitted" grep -q "submit: 4 runs submitted" "$work/submit.log"
"$campaign" status "$c" > "$work/status_during.log" 2>&1
check "status during the run names a task for every run" test "$(grep -cE '^weir_free-.* [0-9]+_[0-9]+ ' "$work/status_during.log")" -eq 4
report=$(job_of "$c" report)
wait_job "$report" 1200
check "every run completed" $py - "$c" <<'PY'
import json, glob, sys
runs = glob.glob(sys.argv[1] + "/runs/*/run.json")
sys.exit(0 if len(runs) == 4 and all(json.load(open(r))["status"] == "completed" for r in runs) else 1)
PY
check "the report was written by the dependent job" test -s "$c/campaign.csv" -a -s "$c/error_vs_time.png"
check "the report job's log says so" grep -q "report: $c/campaign.csv (4 runs)" "$c/slurm/logs/weirlab-report-$report.out"
"$campaign" status "$c" > "$work/status_after.log" 2>&1
check "status after: every run completed in its record and in the scheduler" \
  test "$(grep -cE '^weir_free-.* completed .* COMPLETED' "$work/status_after.log")" -eq 4

# ---- cancelled mid-way, resumed by submit ---------------------------------------------------------
k=$work/cancel
cat > "$work/cancel.json" <<EOF
{"name": "cancel", "runs": [{"scene": "$src/scenes/dam_break.json", "method": "mps", "resolutions": [0.0028575],
  "variants": {"base": {"time.end": 0.6}}}]}
EOF
"$campaign" submit "$work/cancel.json" --out "$k" > "$work/cancel_submit.log" 2>&1
task=$(job_of "$k" dam_break-mps-base-0.0028575)
rec=$k/runs/dam_break-mps-base-0.0028575/run.json
for _ in $(seq 240); do  # until the run has gone some way
  t=$($py -c "import json, sys; print(json.load(open(sys.argv[1])).get('time_reached', 0))" "$rec" 2>/dev/null || echo 0)
  $py -c "import sys; sys.exit(0 if float(sys.argv[1]) > 0.02 else 1)" "$t" && break
  sleep 1
done
scancel "$task"
wait_job "$task" 120
check "cancelled: the run stopped with a checkpoint" $py - "$rec" <<'PY'
import json, os, sys
r = json.load(open(sys.argv[1]))
sys.exit(0 if r["status"] == "stopped" and 0 < r["time_reached"] < 0.6 and os.path.exists(os.path.dirname(sys.argv[1]) + "/checkpoint.h5") else 1)
PY
"$campaign" status "$k" > "$work/status_cancelled.log" 2>&1
check "status shows the cancelled task" grep -qE "^dam_break-mps-base-0.0028575 .* stopped .* CANCELLED" "$work/status_cancelled.log"
"$campaign" submit "$work/cancel.json" --out "$k" > "$work/cancel_resubmit.log" 2>&1
check "the second submit submits the stopped run" grep -q "submit: 1 runs submitted" "$work/cancel_resubmit.log"
wait_job "$(job_of "$k" report)" 600
check "resumed from its checkpoint to its end" $py - "$rec" "$k/logs/dam_break-mps-base-0.0028575.log" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
sys.exit(0 if r["status"] == "completed" and abs(r["time_reached"] - 0.6) < 1e-3 and "run --restart" in open(sys.argv[2]).read() else 1)
PY
"$campaign" submit "$work/cancel.json" --out "$k" > "$work/cancel_third.log" 2>&1
check "a finished campaign submits no run" grep -q "submit: 0 runs submitted, 1 done before" "$work/cancel_third.log"

echo "slurm: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
