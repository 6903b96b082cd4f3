#!/usr/bin/env bash
# The compare step of action.yml, kept here so that a test can run it (tests/compare/
# compare_action_test.sh). Runs `apfield compare INPUT_BASELINE INPUT_RESULTS` with the
# tolerance inputs, writing the report to REPORT_DIR and JUnit XML to REPORT_DIR/junit.xml;
# appends the report's summary.md to $GITHUB_STEP_SUMMARY whatever the outcome; writes the
# outputs passed, report and exit-code to $GITHUB_OUTPUT; exits with apfield's exit code
# (0 every image passed, 1 one failed, is missing or is new, 2 a folder or an option is wrong).
set -uo pipefail

apfield="${INPUT_APFIELD:?INPUT_APFIELD: the apfield executable}"
report="${REPORT_DIR:?REPORT_DIR: where the report goes}"
summary="${GITHUB_STEP_SUMMARY:-/dev/null}"

"$apfield" compare "${INPUT_BASELINE:?INPUT_BASELINE: the baseline folder}" \
  "${INPUT_RESULTS:?INPUT_RESULTS: the results folder}" \
  --tolerance "${INPUT_TOLERANCE:-0}" --threshold "${INPUT_THRESHOLD:-0.1}" \
  --max-diff-pixels "${INPUT_MAX_DIFF_PIXELS:-0}" \
  --report "$report" --junit "$report/junit.xml"
status=$?

if [ "$status" -le 1 ] && [ -f "$report/summary.md" ]; then
  cat "$report/summary.md" >> "$summary"
else
  # apfield wrote no report (an unreadable folder or a wrong option): say so where people look.
  # shellcheck disable=SC2016 # the backquotes are Markdown's
  printf '### apfield compare: error\n\n`apfield compare` stopped with exit code %s before writing a report: see the step log.\n' \
    "$status" >> "$summary"
fi

passed=false
if [ "$status" -eq 0 ]; then passed=true; fi
if [ -n "${GITHUB_OUTPUT:-}" ]; then
  {
    echo "passed=$passed"
    echo "report=$report"
    echo "exit-code=$status"
  } >> "$GITHUB_OUTPUT"
fi
exit "$status"
