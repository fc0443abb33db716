<?xml version="1.0" encoding="utf-8"?>
<testsuites errors="0" failures="0" skipped="0" tests="25" time="113.163410">
  <testsuite name="schemathesis" hostname="vm" errors="0" failures="0" skipped="0" tests="25" time="113.163410">
    <testcase name="POST /v1/cases" time="70.930987" />
    <testcase name="GET /healthz" time="0.143191" />
    <testcase name="GET /metrics" time="0.330927" />
    <testcase name="GET /readyz" time="0.075042" />
    <testcase name="GET /v1/schema/case" time="0.204744" />
    <testcase name="GET /v1/studies" time="0.633783" />
    <testcase name="GET /v1/cases/{case_id}" time="0.227469" />
    <testcase name="POST /v1/jobs" time="14.423208" />
    <testcase name="POST /v1/studies" time="14.968073" />
    <testcase name="GET /v1/jobs" time="0.843877" />
    <testcase name="POST /v1/jobs/{job_id}/cancel" time="0.208147" />
    <testcase name="POST /v1/studies/{study_id}/cancel" time="0.228496" />
    <testcase name="GET /v1/jobs/{job_id}" time="0.326082" />
    <testcase name="GET /v1/jobs/{job_id}/download" time="0.256794" />
    <testcase name="GET /v1/jobs/{job_id}/events" time="0.232548" />
    <testcase name="GET /v1/jobs/{job_id}/plots" time="0.250393" />
    <testcase name="GET /v1/jobs/{job_id}/plots/{name}.{fmt}" time="0.915443" />
    <testcase name="GET /v1/jobs/{job_id}/result" time="0.233037" />
    <testcase name="GET /v1/jobs/{job_id}/series/{block}" time="1.359024" />
    <testcase name="GET /v1/jobs/{job_id}/spectra" time="1.273925" />
    <testcase name="GET /v1/jobs/{job_id}/statistics" time="0.559835" />
    <testcase name="GET /v1/jobs/{job_id}/timeseries" time="1.337982" />
    <testcase name="GET /v1/studies/{study_id}" time="0.233889" />
    <testcase name="GET /v1/studies/{study_id}/comparison" time="0.683115" />
    <testcase name="Stateful tests" time="2.283399" />
  </testsuite>
</testsuites>