# expect: Parse Error
name: YAML that does not parse
on: [push, pull_request
jobs:
  test:
    runs-on: ubuntu-latest
    steps:
      - run: echo never runs
