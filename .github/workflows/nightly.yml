name: nightly

on:
  schedule:
    - cron: "17 2 * * *"
  workflow_dispatch:

permissions:
  contents: read

jobs:
  plan:
    name: The build matrix, from the .core files
    runs-on: ubuntu-24.04
    outputs:
      open: ${{ steps.matrix.outputs.open }}
      vendor: ${{ steps.matrix.outputs.vendor }}
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - name: Plan the jobs (past 256 builds, each job takes whole cores)
        id: matrix
        env:
          # Tools with a self-hosted runner labelled after them, e.g. "vivado quartus" (a repository variable).
          VENDOR_RUNNERS: ${{ vars.VENDOR_RUNNERS }}
        run: |
          python3 -m venv .venv && .venv/bin/pip install -e .
          .venv/bin/robobench plan >> "$GITHUB_OUTPUT"

  open:
    name: ${{ matrix.name }}
    needs: plan
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    strategy:
      fail-fast: false
      matrix:
        include: ${{ fromJSON(needs.plan.outputs.open) }}
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - name: Cache the YoWASP tools' compiled WebAssembly
        uses: actions/cache@1bd1e32a3bdc45362d1e726936510720a7c30a57 # v4.2.0
        with:
          path: ~/.cache/YoWASP
          key: yowasp-${{ hashFiles('pyproject.toml') }}
      - name: Build
        env:
          CORES: ${{ join(matrix.cores, ' ') }}
          TARGETS: ${{ join(matrix.targets, ' ') }}
        run: |
          python3 -m venv .venv && .venv/bin/pip install -e .
          filters=()
          for core in $CORES; do filters+=(--core "$core"); done
          for target in $TARGETS; do filters+=(--target "$target"); done
          .venv/bin/robobench run "${filters[@]}" --reports out --store out/store.csv --results-only
      - uses: actions/upload-artifact@65c4c4a1ddee5b72f698fdd19549f0f0fb45cf08 # v4.6.0
        with:
          name: results-${{ matrix.id }}
          path: out/results.csv

  vendor:
    name: ${{ matrix.name }}
    needs: plan
    if: needs.plan.outputs.vendor != '[]'
    runs-on: [self-hosted, "${{ matrix.runner }}"]
    timeout-minutes: 240
    strategy:
      fail-fast: false
      matrix:
        include: ${{ fromJSON(needs.plan.outputs.vendor) }}
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - name: Build with the vendor tool
        env:
          CORES: ${{ join(matrix.cores, ' ') }}
          TARGETS: ${{ join(matrix.targets, ' ') }}
        run: |
          python3 -m venv .venv && .venv/bin/pip install -e .
          filters=()
          for core in $CORES; do filters+=(--core "$core"); done
          for target in $TARGETS; do filters+=(--target "$target"); done
          .venv/bin/robobench run "${filters[@]}" --reports out --store out/store.csv --results-only
      - uses: actions/upload-artifact@65c4c4a1ddee5b72f698fdd19549f0f0fb45cf08 # v4.6.0
        with:
          name: results-${{ matrix.id }}
          path: out/results.csv

  suite:
    name: The test suite with the nightly's large settings
    runs-on: ubuntu-24.04
    timeout-minutes: 240
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - name: Cache the YoWASP tools' compiled WebAssembly
        uses: actions/cache@1bd1e32a3bdc45362d1e726936510720a7c30a57 # v4.2.0
        with:
          path: ~/.cache/YoWASP
          key: yowasp-${{ hashFiles('pyproject.toml') }}
      - name: Test, ten times the vision scenes and 500 examples a parser property
        env:
          ROBOBENCH_SWEEP: "1"
          ROBOBENCH_PROPERTY_EXAMPLES: "500"
        run: |
          python3 -m venv .venv && .venv/bin/pip install -e '.[test]'
          .venv/bin/pytest
      - name: The pipeline's cost over the tools it runs
        run: |
          .venv/bin/robobench measure overhead --reports build/measured
          cat build/measured/overhead.md >> "$GITHUB_STEP_SUMMARY"

  collate:
    name: Collate, goals and the regression gate
    needs: [open, vendor]
    if: always() && needs.open.result != 'cancelled'
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@fa0a91b85d4f404e444e00e005971372dc801d16 # v4.1.8
        with:
          pattern: results-*
          path: collected
      - name: Merge, render, gate
        run: |
          python3 -m venv .venv && .venv/bin/pip install -e .
          .venv/bin/robobench merge collected/*/results.csv
          cat reports/goals.md >> "$GITHUB_STEP_SUMMARY"
          .venv/bin/robobench regress --summary "$GITHUB_STEP_SUMMARY"
      - uses: actions/upload-artifact@65c4c4a1ddee5b72f698fdd19549f0f0fb45cf08 # v4.6.0
        if: always()
        with:
          name: nightly-reports
          path: reports/
          retention-days: 90
