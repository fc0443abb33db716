<?xml version="1.0" encoding="utf-8"?>
<testsuites errors="0" failures="0" skipped="0" tests="25" time="134.914988">
  <testsuite name="schemathesis" hostname="vm" errors="0" failures="0" skipped="0" tests="25" time="134.914988">
    <testcase name="POST /v1/cases" time="92.357873" />
    <testcase name="GET /healthz" time="0.152776" />
    <testcase name="GET /metrics" time="0.164390" />
    <testcase name="GET /readyz" time="0.144949" />
    <testcase name="GET /v1/schema/case" time="0.140472" />
    <testcase name="GET /v1/studies" time="0.588172" />
    <testcase name="GET /v1/cases/{case_id}" time="0.220662" />
    <testcase name="POST /v1/jobs" time="11.230420" />
    <testcase name="POST /v1/studies" time="18.308446" />
    <testcase name="GET /v1/jobs" time="1.164985" />
    <testcase name="POST /v1/jobs/{job_id}/cancel" time="0.339673" />
    <testcase name="POST /v1/studies/{study_id}/cancel" time="0.277158" />
    <testcase name="GET /v1/jobs/{job_id}" time="0.405087" />
    <testcase name="GET /v1/jobs/{job_id}/download" time="0.197237" />
    <testcase name="GET /v1/jobs/{job_id}/events" time="0.169506" />
    <testcase name="GET /v1/jobs/{job_id}/plots" time="0.189612" />
    <testcase name="GET /v1/jobs/{job_id}/plots/{name}.{fmt}" time="0.969342" />
    <testcase name="GET /v1/jobs/{job_id}/result" time="0.158673" />
    <testcase name="GET /v1/jobs/{job_id}/series/{block}" time="1.334387" />
    <testcase name="GET /v1/jobs/{job_id}/spectra" time="1.510983" />
    <testcase name="GET /v1/jobs/{job_id}/statistics" time="0.688638" />
    <testcase name="GET /v1/jobs/{job_id}/timeseries" time="1.285711" />
    <testcase name="GET /v1/studies/{study_id}" time="0.253115" />
    <testcase name="GET /v1/studies/{study_id}/comparison" time="1.100988" />
    <testcase name="Stateful tests" time="1.561733" />
  </testsuite>
</testsuites>