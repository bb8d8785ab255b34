# ClusterFuzzLite code-change fuzzing of pull requests
# (https://google.github.io/clusterfuzzlite/running-clusterfuzzlite/github-actions/): the
# project's .clusterfuzzlite/ builds every target of fuzz/targets.txt, and the run starts from the
# corpus that nightly.yml's batch fuzzing keeps (the storage repo when the repository variable
# CFLITE_STORAGE_REPO names one, else ClusterFuzzLite's corpus artifacts).
name: ClusterFuzzLite PR fuzzing
on:
  pull_request:
    paths:
      - 'core/**'
      - 'fuzz/**'
      - 'reference/**'
      - 'judge/**'
      - 'cli/**'
      - 'corpus/**'
      - '.clusterfuzzlite/**'
permissions: read-all
jobs:
  PR:
    runs-on: ubuntu-latest
    concurrency:
      group: ${{ github.workflow }}-${{ matrix.sanitizer }}-${{ github.ref }}
      cancel-in-progress: true
    strategy:
      fail-fast: false
      matrix:
        sanitizer:
          - address
          - undefined
    steps:
      - name: Build Fuzzers (${{ matrix.sanitizer }})
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: c++
          github-token: ${{ secrets.GITHUB_TOKEN }}
          sanitizer: ${{ matrix.sanitizer }}
          storage-repo: ${{ vars.CFLITE_STORAGE_REPO && format('https://{0}@github.com/{1}.git', secrets.PERSONAL_ACCESS_TOKEN, vars.CFLITE_STORAGE_REPO) || '' }}
          storage-repo-branch: main
          storage-repo-branch-coverage: gh-pages
      - name: Run Fuzzers (${{ matrix.sanitizer }})
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: 600
          mode: 'code-change'
          sanitizer: ${{ matrix.sanitizer }}
          output-sarif: true
          storage-repo: ${{ vars.CFLITE_STORAGE_REPO && format('https://{0}@github.com/{1}.git', secrets.PERSONAL_ACCESS_TOKEN, vars.CFLITE_STORAGE_REPO) || '' }}
          storage-repo-branch: main
          storage-repo-branch-coverage: gh-pages
