# expect: Additional property 'step' is not allowed
name: a job whose steps key is misspelled
on: push
jobs:
  test:
    runs-on: ubuntu-latest
    step:
      - run: echo never runs
