# Builds and tests apfield on Debian 12, as .ci/run does anywhere (the release suite, then the
# sanitize build's suite and fuzzers), and publishes artifacts/: the figure set with its gallery
# and manifest, the snapshot report, the JUnit XML of both suites, and any input a fuzzer failed on.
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
      - name: Publish artifacts
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: apfield-artifacts
          path: artifacts/
          if-no-files-found: error
