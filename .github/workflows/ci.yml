# The README's test command (scripts/test.sh: dependencies, build, ctest fast tier) on Debian 12,
# the platform the project is specified for, on every push and pull request.
name: CI
on:
  push:
  pull_request:
permissions:
  contents: read
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 120
    env:
      CI: "true"  # the workflow linter test fails instead of skipping when action-validator is missing
    steps:
      - name: git, so that the checkout is a repository (the tests read the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: bash scripts/test.sh
        run: bash scripts/test.sh
      - name: Test logs
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: ctest-log
          path: build/Testing/Temporary/LastTest.log
          if-no-files-found: ignore
