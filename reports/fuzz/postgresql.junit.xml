<?xml version="1.0" encoding="utf-8"?>
<testsuites errors="0" failures="0" skipped="0" tests="25" time="107.914152">
  <testsuite name="schemathesis" hostname="vm" errors="0" failures="0" skipped="0" tests="25" time="107.914152">
    <testcase name="POST /v1/cases" time="64.055787" />
    <testcase name="GET /healthz" time="0.204034" />
    <testcase name="GET /metrics" time="0.292736" />
    <testcase name="GET /readyz" time="0.059241" />
    <testcase name="GET /v1/schema/case" time="0.178935" />
    <testcase name="GET /v1/studies" time="0.726568" />
    <testcase name="GET /v1/cases/{case_id}" time="0.216465" />
    <testcase name="POST /v1/jobs" time="14.729452" />
    <testcase name="POST /v1/studies" time="15.506981" />
    <testcase name="GET /v1/jobs" time="0.897180" />
    <testcase name="POST /v1/jobs/{job_id}/cancel" time="0.262411" />
    <testcase name="POST /v1/studies/{study_id}/cancel" time="0.222717" />
    <testcase name="GET /v1/jobs/{job_id}" time="0.297734" />
    <testcase name="GET /v1/jobs/{job_id}/download" time="0.229461" />
    <testcase name="GET /v1/jobs/{job_id}/events" time="0.220920" />
    <testcase name="GET /v1/jobs/{job_id}/plots" time="0.241447" />
    <testcase name="GET /v1/jobs/{job_id}/plots/{name}.{fmt}" time="0.855546" />
    <testcase name="GET /v1/jobs/{job_id}/result" time="0.246337" />
    <testcase name="GET /v1/jobs/{job_id}/series/{block}" time="1.388734" />
    <testcase name="GET /v1/jobs/{job_id}/spectra" time="1.275310" />
    <testcase name="GET /v1/jobs/{job_id}/statistics" time="0.661579" />
    <testcase name="GET /v1/jobs/{job_id}/timeseries" time="1.456322" />
    <testcase name="GET /v1/studies/{study_id}" time="0.507128" />
    <testcase name="GET /v1/studies/{study_id}/comparison" time="0.691294" />
    <testcase name="Stateful tests" time="2.489832" />
  </testsuite>
</testsuites>