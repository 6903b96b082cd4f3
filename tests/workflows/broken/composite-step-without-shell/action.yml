# expect: "path": "/runs/steps/0/shell"
name: broken
description: A composite action whose run step does not say which shell runs it
runs:
  using: composite
  steps:
    - run: echo never runs
