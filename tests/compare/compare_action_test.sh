#!/usr/bin/env bash
# Runs the composite action's compare step (.github/actions/compare/compare.sh) as GitHub would,
# with a fake $GITHUB_STEP_SUMMARY and $GITHUB_OUTPUT, over two small folders made of the
# committed goldens: one that passes, one with a changed, a missing and a new image, and one
# baseline that is no folder. Checks the exit code, the job summary, the outputs and the report.
#   compare_action_test.sh APFIELD SNAPSHOTS_DIR WORK_DIR
set -euo pipefail

apfield="$1"
snapshots="$2"
work="$3"
script="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/.github/actions/compare/compare.sh"

rm -rf "$work"
mkdir -p "$work/pass/baseline/sub" "$work/pass/results/sub" "$work/fail/baseline" "$work/fail/results"
cp "$snapshots/fig05_unicycle_trajectory.png" "$work/pass/baseline/sub/a.png"
cp "$snapshots/fig05_unicycle_trajectory.png" "$work/pass/results/sub/a.png"
cp "$snapshots/fig05_unicycle_trajectory.png" "$work/fail/baseline/changed.png"
cp "$snapshots/fig04_unicycle_initial_pose.png" "$work/fail/results/changed.png"
cp "$snapshots/fig05_unicycle_trajectory.png" "$work/fail/baseline/gone.png"
cp "$snapshots/fig05_unicycle_trajectory.png" "$work/fail/results/new.png"

fail() {
  echo "compare_action_test: $*" >&2
  exit 1
}

# run CASE BASELINE RESULTS: runs the step, leaving its exit code in $status.
run() {
  status=0
  GITHUB_STEP_SUMMARY="$work/step-summary.md" GITHUB_OUTPUT="$work/$1.output" \
    INPUT_APFIELD="$apfield" INPUT_BASELINE="$2" INPUT_RESULTS="$3" INPUT_TOLERANCE=0.5 \
    INPUT_THRESHOLD=0.1 INPUT_MAX_DIFF_PIXELS=0 REPORT_DIR="$work/$1-report" \
    bash "$script" > "$work/$1.log" 2>&1 || status=$?
}

run pass "$work/pass/baseline" "$work/pass/results"
[ "$status" -eq 0 ] || fail "passing folders: exit $status, not 0: $(cat "$work/pass.log")"
grep -qx 'passed=true' "$work/pass.output" || fail "passing folders: no passed=true output"
grep -qx "report=$work/pass-report" "$work/pass.output" || fail "passing folders: no report output"
grep -q '^### apfield compare: passed$' "$work/step-summary.md" ||
  fail "passing folders: the job summary does not say passed"
[ -f "$work/pass-report/index.html" ] || fail "passing folders: no index.html"
grep -q 'tests="1" failures="0"' "$work/pass-report/junit.xml" || fail "passing folders: junit.xml"

run fail "$work/fail/baseline" "$work/fail/results"
[ "$status" -eq 1 ] || fail "failing folders: exit $status, not 1: $(cat "$work/fail.log")"
grep -qx 'passed=false' "$work/fail.output" || fail "failing folders: no passed=false output"
grep -qx 'exit-code=1' "$work/fail.output" || fail "failing folders: no exit-code=1 output"
grep -q '^### apfield compare: passed$' "$work/step-summary.md" ||
  fail "failing folders: the job summary lost the earlier step's section"
grep -q '^### apfield compare: failed$' "$work/step-summary.md" ||
  fail "failing folders: the job summary does not say failed"
grep -q '^| changed.png | fail | ' "$work/step-summary.md" || fail "failing folders: no changed row"
grep -q '^| gone.png | missing | ' "$work/step-summary.md" || fail "failing folders: no missing row"
grep -q '^| new.png | new | ' "$work/step-summary.md" || fail "failing folders: no new row"
[ -f "$work/fail-report/images/changed.png/diff.png" ] || fail "failing folders: no diff image"
grep -q 'tests="3" failures="3"' "$work/fail-report/junit.xml" || fail "failing folders: junit.xml"
grep -q 'changed.png: FAIL rms=' "$work/fail.log" || fail "failing folders: no comparison line"

run error "$work/absent" "$work/fail/results"
[ "$status" -eq 2 ] || fail "absent baseline: exit $status, not 2"
grep -qx 'passed=false' "$work/error.output" || fail "absent baseline: no passed=false output"
grep -q 'stopped with exit code 2 before writing a report' "$work/step-summary.md" ||
  fail "absent baseline: the job summary does not say why"
echo "compare_action_test: the action's step passes, fails and stops as it should"
