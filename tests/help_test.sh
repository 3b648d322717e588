#!/usr/bin/env bash
# Every Python tool parses its command line with argparse (scripts/weirlab/cli.py) and answers
# --help with its usage and exit code 0; so does scripts/foam_run. A tool is a file of scripts/ or
# foam_cases/ with a __main__ block or a parser; a malformed command line exits 1 with the
# toolkit's error line.
#   help_test.sh SOURCE_DIR
set -u
src=$1
py=/usr/bin/python3
# shellcheck source=tests/test_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"

tools=$(cd "$src" && grep -l -e '__name__ == "__main__"' -e 'Parser(' scripts/*.py scripts/campaign foam_cases/*.py)
check "tools found" test -n "$tools"
for t in $tools; do
  check "$t parses with weirlab.cli.Parser" grep -q 'Parser(' "$src/$t"
  out=$($py "$src/$t" --help 2>&1); rc=$?
  check "$t --help exits 0 (got $rc)" test "$rc" -eq 0
  check "$t --help prints its usage" grep -q "^usage: " <<<"$out"
  expect_error "$t: a malformed command line is an error line" "^error: \(command line\): " $py "$src/$t" --no-such-option
done
for c in run plan submit status report check baseline; do
  check "scripts/campaign $c --help exits 0" $py "$src/scripts/campaign" "$c" --help > /dev/null
done
out=$(PYTHONPATH="$src/scripts" $py -m weirlab.foam --help 2>&1); rc=$?
check "python3 -m weirlab.foam --help exits 0 (got $rc)" test "$rc" -eq 0
check "python3 -m weirlab.foam --help names its commands" grep -q "restart-clock" <<<"$out"
out=$("$src/scripts/foam_run" --help 2>&1); rc=$?
check "scripts/foam_run --help exits 0 (got $rc)" test "$rc" -eq 0
check "scripts/foam_run --help prints its usage" grep -q "scripts/foam_run SCENE --out DIR" <<<"$out"
echo "help: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
