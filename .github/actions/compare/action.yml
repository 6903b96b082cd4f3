# Compares a folder of PNG images with its baseline using `apfield compare BASELINE RESULTS`,
# writes the report's Markdown summary to the job summary, uploads the report as an artifact, and
# fails when an image changed, is missing or is new. See docs/snapshots-and-ci.md.
name: apfield compare
description: >-
  Compare every PNG of a results folder with its baseline by relative path (matplotlib's RMS,
  pixelmatch's pixel count), summarise in the job summary and upload an HTML report.
inputs:
  baseline:
    description: Folder of the accepted (golden) images, searched recursively for *.png.
    required: true
  results:
    description: Folder of the images to check, with the same relative paths.
    required: true
  tolerance:
    description: Largest RMS difference allowed per image, 0-255 per channel.
    required: false
    default: "0"
  threshold:
    description: Colour distance at which a pixel counts as different, 0-1.
    required: false
    default: "0.1"
  max-diff-pixels:
    description: Largest number of differing pixels allowed per image.
    required: false
    default: "0"
  report-name:
    description: Name of the uploaded report artifact (and of its folder under the runner's temp).
    required: false
    default: apfield-compare
  apfield:
    description: >-
      Path of an apfield executable. Empty: build one from this action's own checkout (a Debian
      12 or Ubuntu runner, as root or with sudo, for apt-get; a few minutes).
    required: false
    default: ""
outputs:
  passed:
    description: "'true' when every image passed, 'false' otherwise."
    value: ${{ steps.compare.outputs.passed }}
  report:
    description: Path of the report folder (index.html, summary.json, summary.md, junit.xml).
    value: ${{ steps.compare.outputs.report }}
runs:
  using: composite
  steps:
    - name: Build apfield
      id: build
      if: inputs.apfield == ''
      shell: bash
      run: bash "$GITHUB_ACTION_PATH/build.sh"
    - name: Compare the images
      id: compare
      shell: bash
      env:
        INPUT_BASELINE: ${{ inputs.baseline }}
        INPUT_RESULTS: ${{ inputs.results }}
        INPUT_TOLERANCE: ${{ inputs.tolerance }}
        INPUT_THRESHOLD: ${{ inputs.threshold }}
        INPUT_MAX_DIFF_PIXELS: ${{ inputs.max-diff-pixels }}
        INPUT_APFIELD: ${{ inputs.apfield || steps.build.outputs.apfield }}
        REPORT_DIR: ${{ runner.temp }}/${{ inputs.report-name }}
      # The step itself goes on, so that the report is uploaded; the last step fails the job.
      run: bash "$GITHUB_ACTION_PATH/compare.sh" || true
    - name: Upload the report
      if: always()
      uses: actions/upload-artifact@v4
      with:
        name: ${{ inputs.report-name }}
        path: ${{ runner.temp }}/${{ inputs.report-name }}
        if-no-files-found: warn
    - name: Fail when an image failed
      if: steps.compare.outputs.passed != 'true'
      shell: bash
      env:
        EXIT_CODE: ${{ steps.compare.outputs.exit-code }}
        REPORT_NAME: ${{ inputs.report-name }}
      run: |
        echo "apfield compare failed (exit ${EXIT_CODE:-unknown}): see the job summary and the artifact $REPORT_NAME" >&2
        exit "${EXIT_CODE:-1}"
