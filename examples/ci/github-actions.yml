# Validate your mooring designs on every change: copy this file to .github/workflows/moorlab.yml
# in your repository, put your suite in validation/ (suite YAML files, cases, baselines; see
# moorlab's own validation/ folder for the format) and push.
#
# The job installs moorlab, starts the service on loopback (SQLite, one worker per core),
# submits every case of the suite as a job, compares the results with the expected values and
# publishes the JUnit report. It fails when any expectation fails (exit 1) or the suite is
# invalid (exit 2) or the service cannot be reached (exit 3).
#
# To validate against a shared moorlab service instead, delete the "Start" step, set MOORLAB_URL
# to its address and store its API token as the repository secret MOORLAB_TOKEN.
name: moorlab validation

on:
  push:
  pull_request:

permissions:
  contents: read
  checks: write # the JUnit report action publishes a check run

jobs:
  validate:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    env:
      MOORLAB_URL: http://127.0.0.1:8000
      MOORLAB_TOKEN: ${{ secrets.MOORLAB_TOKEN }}
      MOORLAB_SUITE: validation/
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"

      - name: Install moorlab
        # pin the version your baselines were made with, e.g. "moorlab==0.1.0", or install
        # from a clone: python -m pip install "moorlab @ git+https://<host>/<org>/moorlab@<tag>"
        run: python -m pip install moorlab

      - name: Start the moorlab service
        run: |
          moorlab serve --port 8000 --database "sqlite:///$RUNNER_TEMP/moorlab.db" \
            > "$RUNNER_TEMP/moorlab-serve.log" 2>&1 &
          for _ in $(seq 1 120); do
            curl -fsS "$MOORLAB_URL/readyz" > /dev/null && exit 0
            sleep 0.5
          done
          echo "the service did not start"; cat "$RUNNER_TEMP/moorlab-serve.log"; exit 1

      - name: Validate the suite
        run: >
          moorlab validate "$MOORLAB_SUITE" --url "$MOORLAB_URL" --jobs 4 --timeout 1800
          --junit "$RUNNER_TEMP/moorlab-report.xml" --json "$RUNNER_TEMP/moorlab-report.json"

      - name: Keep the reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: moorlab-validation
          path: |
            ${{ runner.temp }}/moorlab-report.xml
            ${{ runner.temp }}/moorlab-report.json
            ${{ runner.temp }}/moorlab-serve.log
          if-no-files-found: ignore

      - name: Show each expectation as a test
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: ${{ runner.temp }}/moorlab-report.xml
          check_name: moorlab validation
