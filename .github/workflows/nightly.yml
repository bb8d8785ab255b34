# The nightly tier at scale: the property groups and the mutation catalogue split over a matrix of
# shards (--shard I/N, one seed for the whole night: SAMS_NIGHTLY_SEED = the run id), ClusterFuzzLite
# batch fuzzing of each target of fuzz/targets.txt with the project's .clusterfuzzlite/ (its corpus
# kept between nights: the storage repo when the repository variable CFLITE_STORAGE_REPO names one,
# else ClusterFuzzLite's corpus artifacts), fuzz/nightly's own summaries over the same shards, and
# the MC/DC measurement of core/ (scripts/mcdc.sh), and a last job that merges the shards and
# builds the evidence bundle of the night (artifact "evidence"). A shard's failure replays alone: its log prints the command (shard, seed, block).
name: Nightly
on:
  schedule:
    - cron: '23 1 * * *'
  workflow_dispatch:
    inputs:
      fuzz-seconds:
        description: 'ClusterFuzzLite batch fuzzing seconds per target'
        required: false
        default: '3600'
        type: string
      fuzz-minutes:
        description: 'fuzz/nightly minutes in all, spread over the shards'
        required: false
        default: '60'
        type: string
permissions:
  contents: read
env:
  SHARDS: 4  # the matrices below list 1..SHARDS
  SAMS_NIGHTLY_SEED: ${{ github.run_id }}
jobs:
  properties:
    name: properties shard ${{ matrix.shard }}
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 350
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    env:
      SAMS_SHARD: ${{ matrix.shard }}/4
    steps:
      - name: git (the tools record the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Dependencies and build
        run: bash scripts/deps.sh && bash scripts/build.sh
      - name: Property groups, shard ${{ matrix.shard }}/4 of 100,000 cases each
        run: ctest --test-dir build --output-on-failure -j"$(nproc)" -L nightly -R '^nightly_properties_'
      - name: Shard summaries
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: properties-shard-${{ matrix.shard }}
          path: build/nightly/properties/*.json
          if-no-files-found: error
  mutants:
    name: mutants shard ${{ matrix.shard }}
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 350
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - name: git (the tools record the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Dependencies and build
        run: |
          bash scripts/deps.sh
          apt-get install -y -qq --no-install-recommends ninja-build
          bash scripts/build.sh
      - name: Mutation catalogue, shard ${{ matrix.shard }}/4
        run: >-
          python3 reports/mutation/mutate.py run --shard ${{ matrix.shard }}/4 --jobs 2
          --workdir /tmp/sams-mutants --time-budget 18000
      - name: Shard result store
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: mutants-shard-${{ matrix.shard }}
          path: /tmp/sams-mutants/shard-${{ matrix.shard }}-of-4/
          if-no-files-found: error
  fuzz-nightly:
    name: fuzz/nightly shard ${{ matrix.shard }}
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 240
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - name: git (the tools record the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Dependencies
        run: bash scripts/deps.sh
      - name: Fuzz shard ${{ matrix.shard }}/4
        # Exit 1 means "found something": the summary says what, the evidence job reports it.
        run: >-
          python3 fuzz/nightly --shard ${{ matrix.shard }}/4 --minutes ${{ inputs.fuzz-minutes || '60' }}
          --jobs 2 || test $? -eq 1
      - name: Shard summary and findings
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: fuzz-shard-${{ matrix.shard }}
          path: |
            reports/fuzz/shards/
            corpus/open/
          if-no-files-found: error
  mcdc:
    name: MC/DC of core/ (clang 19)
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 120
    steps:
      - name: git (the tools record the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Dependencies
        run: bash scripts/deps.sh
      - name: MC/DC of the fast tier's core tests
        # Exit 1 while a condition is unexplained or a justification is stale (scripts/mcdc.sh);
        # the summary is written either way and the evidence job reports it.
        run: bash scripts/mcdc.sh || test $? -eq 1
      - name: MC/DC summary
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: mcdc
          path: build-mcdc/mcdc.json
          if-no-files-found: error
  clusterfuzzlite-batch:
    name: ClusterFuzzLite batch ${{ matrix.target }}
    runs-on: ubuntu-latest
    timeout-minutes: 120
    permissions:
      contents: read
      actions: read
      security-events: write
    strategy:
      fail-fast: false
      matrix:
        target: [braking, hull, zone_diff, sampling, config_json, zone_diff_mpfr]  # fuzz/targets.txt
    steps:
      - uses: actions/checkout@v4
      - name: Build only ${{ matrix.target }} (.clusterfuzzlite/build.sh reads this file)
        run: echo "${{ matrix.target }}" > .clusterfuzzlite/only-targets
      - name: Build Fuzzers (${{ matrix.target }})
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: c++
          sanitizer: address
          project-src-path: ${{ github.workspace }}
          github-token: ${{ secrets.GITHUB_TOKEN }}
      - name: Run Fuzzers (${{ matrix.target }})
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: ${{ inputs.fuzz-seconds || '3600' }}
          mode: 'batch'
          sanitizer: address
          output-sarif: true
          storage-repo: ${{ vars.CFLITE_STORAGE_REPO && format('https://{0}@github.com/{1}.git', secrets.PERSONAL_ACCESS_TOKEN, vars.CFLITE_STORAGE_REPO) || '' }}
          storage-repo-branch: main
          storage-repo-branch-coverage: gh-pages
  evidence:
    name: merge the shards, evidence bundle
    needs: [properties, mutants, fuzz-nightly, mcdc]
    if: ${{ !cancelled() }}
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 240
    steps:
      - name: git (the tools record the commit)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Dependencies and build
        run: bash scripts/deps.sh && bash scripts/build.sh
      - name: The night's shard artifacts
        uses: actions/download-artifact@v4
        with:
          path: night
      # Each merge exits 2 when its shards are not one whole run (a shard missing or of another
      # night): the job then fails, and the bundle is still built from what did merge.
      - name: Merge the property shards
        if: ${{ !cancelled() }}
        run: python3 properties/merge_shards.py night --out night/merged/properties || test $? -eq 1
      - name: Merge the mutant shards
        if: ${{ !cancelled() }}
        run: python3 reports/mutation/mutate.py report --merge night/mutants-shard-* --out night/merged/mutation
      - name: Merge the fuzz shards
        if: ${{ !cancelled() }}
        run: |
          mkdir -p night/merged/fuzz
          python3 fuzz/nightly --merge night --report night/merged/fuzz/latest.json || test $? -eq 1
      - name: The night's MC/DC summary where the bundle reads it
        if: ${{ !cancelled() }}
        run: mkdir -p build-mcdc && cp night/mcdc/mcdc.json build-mcdc/ || echo "no MC/DC summary tonight"
      - name: Evidence bundle from the merged shards
        if: ${{ !cancelled() }}
        # Exit 1 while a requirement fails (README): the bundle is written either way.
        run: build/bin/sams evidence --tier nightly --from night/merged --out bundle || test $? -eq 1
      - name: Upload the bundle
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: evidence
          path: |
            bundle/
            night/merged/
