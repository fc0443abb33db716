<?xml version="1.0" encoding="utf-8"?>
<testsuites errors="0" failures="0" skipped="0" tests="25" time="217.934258">
  <testsuite name="schemathesis" hostname="vm" errors="0" failures="0" skipped="0" tests="25" time="217.934258">
    <testcase name="POST /v1/cases" time="140.380266" />
    <testcase name="GET /healthz" time="0.354523" />
    <testcase name="GET /metrics" time="0.457325" />
    <testcase name="GET /readyz" time="0.333730" />
    <testcase name="GET /v1/schema/case" time="0.312633" />
    <testcase name="GET /v1/studies" time="0.931118" />
    <testcase name="GET /v1/cases/{case_id}" time="0.232197" />
    <testcase name="POST /v1/jobs" time="35.780128" />
    <testcase name="POST /v1/studies" time="28.140892" />
    <testcase name="GET /v1/jobs" time="1.120127" />
    <testcase name="POST /v1/jobs/{job_id}/cancel" time="0.315125" />
    <testcase name="POST /v1/studies/{study_id}/cancel" time="0.254576" />
    <testcase name="GET /v1/jobs/{job_id}" time="0.398620" />
    <testcase name="GET /v1/jobs/{job_id}/download" time="0.276022" />
    <testcase name="GET /v1/jobs/{job_id}/events" time="0.273776" />
    <testcase name="GET /v1/jobs/{job_id}/plots" time="0.168719" />
    <testcase name="GET /v1/jobs/{job_id}/plots/{name}.{fmt}" time="1.071876" />
    <testcase name="GET /v1/jobs/{job_id}/result" time="0.476786" />
    <testcase name="GET /v1/jobs/{job_id}/series/{block}" time="0.982615" />
    <testcase name="GET /v1/jobs/{job_id}/spectra" time="1.030136" />
    <testcase name="GET /v1/jobs/{job_id}/statistics" time="0.644601" />
    <testcase name="GET /v1/jobs/{job_id}/timeseries" time="1.040557" />
    <testcase name="GET /v1/studies/{study_id}" time="0.243153" />
    <testcase name="GET /v1/studies/{study_id}/comparison" time="0.685421" />
    <testcase name="Stateful tests" time="2.029336" />
  </testsuite>
</testsuites>