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

check "what the runs wrote, read with h5py" $py "$src/tests/paraview_truth.py" "$work/mps" "$work/foam" "$work/truth.json"
check "ParaView's readers load what the runs wrote" xvfb-run -a pvpython "$src/tests/paraview_check.py" "$work/mps" "$work/foam" "$work/truth.json"

echo "paraview_test: $pass passed, $fail failed"
[ $fail -eq 0 ]
