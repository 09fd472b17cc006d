name: ci

on:
  push:
  pull_request:

permissions:
  contents: read

jobs:
  test:
    name: Tests (the README's test command)
    runs-on: ubuntu-24.04
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - name: Run .ci/run
        # The shared report fixtures live beside the clone on the project's own machines, not on GitHub.
        env:
          ROBOBENCH_ALLOW_MISSING_FIXTURES: "1"
        run: bash .ci/run

  open-builds:
    name: Open-flow builds of what the change touches, against the baseline
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@11bd71901bbe5b1630ceea73d27597364c9af683 # v4.2.2
        with:
          persist-credentials: false
          fetch-depth: 0  # the base of the change, to diff against
      - uses: actions/setup-python@0b93645e9fea7318ecaed2b359559ac225c90a2b # v5.3.0
        with:
          python-version: "3.11"
      - name: Cache the YoWASP tools' compiled WebAssembly
        uses: actions/cache@1bd1e32a3bdc45362d1e726936510720a7c30a57 # v4.2.0
        with:
          path: ~/.cache/YoWASP
          key: yowasp-${{ hashFiles('pyproject.toml') }}
      - name: Install
        run: python3 -m venv .venv && .venv/bin/pip install -e .
      - name: Build what changed
        env:
          BASE_REF: ${{ github.base_ref }}
          BEFORE: ${{ github.event.before }}
        run: |
          if [ -n "$BASE_REF" ]; then base="origin/$BASE_REF"; else base="$BEFORE"; fi
          if git cat-file -e "$base^{commit}" 2>/dev/null; then
            .venv/bin/robobench run --changed-since "$base"
          else
            .venv/bin/robobench run  # a new branch: no base to diff against, build everything
          fi
      - name: Regression gate (the job summary)
        run: |
          if [ -f reports/results.csv ]; then
            .venv/bin/robobench regress --summary "$GITHUB_STEP_SUMMARY"
          fi
