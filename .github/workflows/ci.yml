# Builds and tests apfield on Debian 12, as .ci/run does anywhere (the release suite, then the
# sanitize build's suite and fuzzers), compares the figure set with the goldens through the
# repository's own compare action (the one other projects use for their images), and publishes
# artifacts/: the summary, the figure set with its gallery and manifest, the snapshot report, the
# JUnit XML of every suite, and any input a fuzzer failed on.
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Build, test, render the figure set
        run: bash .ci/run
      # .ci/run leaves the figure set's PNG of every figure that has a golden, named as its golden,
      # in build/release/figure-set-png; the tolerance is the snapshot tests'.
      - name: Compare the figure set with the goldens
        if: always() && hashFiles('build/release/figure-set-png/*.png') != ''
        uses: ./.github/actions/compare
        with:
          baseline: tests/snapshots
          results: build/release/figure-set-png
          tolerance: 0.5
          threshold: 0.1
          max-diff-pixels: 0
          report-name: apfield-snapshot-report
          apfield: build/release/src/apfield
      - name: Publish artifacts
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: apfield-artifacts
          path: artifacts/
          if-no-files-found: error
