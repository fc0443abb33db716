# MARINTEK model test 342 of the FPSO DICAS spread: the FULL comparison (5 seeds x 3 h).
#
# Not run by CI (directory suites are not recursive): run it on its own, e.g. nightly,
#     moorlab validate validation/full/ --timeout 3600 --junit test342.xml
# (in-process, about a minute on one core), or against a service with --url. The printed table
# with every error is `python tools/fpso_test342.py` (add --variants for the physics variants).
#
# Numbers: model-test means and standard deviations of Brinati et al. (1997), Table 6, as
# transcribed in ../shared/cases/fpso_dicas.json (results_test_342.model_test), converted to SI.
# The paper gives each line's top tension. Every line of the case is one chain (count 1: a D
# line, "double chain, 119 mm", is read as one chain of twice the 84 mm chain's cross-section
# carrying the whole published pretension; see the case's assumptions), so moorlab's
# line.N.tension channel is the line's tension and the references are the published values.
# Tolerances are the targets of issue 5 (not what the model reaches): mean bow offset 15 %, mean
# yaw 3 deg, mean tensions 15 % (the issue asks 15 % on average; here each line), tension
# standard deviations 40 %; offset and yaw standard deviations 40 %. With the case's public-source
# hull models 15 of the 22 expectations pass; the 7 that FAIL (5 seeds x 3 h, as of this file):
# the mean bow offset (24.2 m, -43 %), the yaw std (1.53 deg, +47 %), line 1's mean tension
# (+17 %), and the tension std of lines 1, 2, 3 and 7 (-58, -60, -69, -42 %: quasi-static lines
# miss most of the wave-frequency tension). The mean yaw (-30.1 deg, -2.3 deg) and the average
# mean-tension error (6 %) meet the targets. On the bow offset: the position that the model
# test's own nine mean tensions imply through the case's line model (least squares, 3 % rms;
# engine.mooring.inverse) has a bow offset of 29 m, not 42 m (17-33 m over plausible fairlead
# and chain choices), so no load model can bring the offset within 15 % without spoiling the
# tensions; the simulated 24.2 m is -17 % of that implied offset. See the closing note of
# issue 5 and tools/fpso_test342.py.
suite: fpso-marintek-test-342-full
description: >
  Mean and standard deviation of the bow offset, the heading and the nine line tensions over
  five 3-hour irregular-sea simulations of test 342, against the model test.
source: >
  Brinati, Nishimoto, Fucatu, Masetti, Fuljahn (1997), "The effects of mooring line damping and
  wave drift damping on moored tanker dynamics", Offshore Engineering, Trans. Built Environment
  vol. 29, WIT Press; Table 6 (model test 342), via ../shared/cases/fpso_dicas.json.
enabled: true
cases:
  - name: fpso-test-342-3h
    case: ../../examples/fpso_dicas_test342.yaml
    timeout_s: 3600
    expect:
      - channel: point.bow.offset
        statistic: mean
        value: 42.2
        rel: 0.15
        unit: m
        source: Brinati et al. (1997) Table 6, model test 342, res_bow mean 42.2 m
        note: resultant horizontal offset of the bow point from its position at rest
      - channel: point.bow.offset
        statistic: std
        value: 4.13
        rel: 0.4
        unit: m
        source: Brinati et al. (1997) Table 6, model test 342, res_bow std 4.13 m
      - channel: vessel.heading
        statistic: mean
        value: -27.8
        abs: 3.0
        unit: deg
        source: Brinati et al. (1997) Table 6, model test 342, yaw mean -27.8 deg
        note: the rest heading is 0 deg, so the heading is the yaw from rest
      - channel: vessel.heading
        statistic: std
        value: 1.04
        rel: 0.4
        unit: deg
        source: Brinati et al. (1997) Table 6, model test 342, yaw std 1.04 deg
      - channel: line.1.tension
        statistic: mean
        value: 4264000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 1 mean 4264 kN
      - channel: line.1.tension
        statistic: std
        value: 946000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 1 std 946 kN
      - channel: line.2.tension
        statistic: mean
        value: 3903000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 2 mean 3903 kN
      - channel: line.2.tension
        statistic: std
        value: 984000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 2 std 984 kN
      - channel: line.3.tension
        statistic: mean
        value: 1888000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 3 mean 1888 kN
      - channel: line.3.tension
        statistic: std
        value: 612000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 3 std 612 kN
      - channel: line.4.tension
        statistic: mean
        value: 3351000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 4 mean 3351 kN
      - channel: line.4.tension
        statistic: std
        value: 590000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 4 std 590 kN
      - channel: line.5.tension
        statistic: mean
        value: 1673000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 5 mean 1673 kN
      - channel: line.5.tension
        statistic: std
        value: 312000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 5 std 312 kN
      - channel: line.6.tension
        statistic: mean
        value: 2429000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 6 mean 2429 kN
      - channel: line.6.tension
        statistic: std
        value: 323000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 6 std 323 kN
      - channel: line.7.tension
        statistic: mean
        value: 725000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 7 mean 725 kN
      - channel: line.7.tension
        statistic: std
        value: 45000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 7 std 45 kN
      - channel: line.8.tension
        statistic: mean
        value: 1464000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 8 mean 1464 kN
      - channel: line.8.tension
        statistic: std
        value: 88000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 8 std 88 kN
      - channel: line.9.tension
        statistic: mean
        value: 1730000.0
        rel: 0.15
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 9 mean 1730 kN
      - channel: line.9.tension
        statistic: std
        value: 116000.0
        rel: 0.4
        unit: N
        source: Brinati et al. (1997) Table 6, model test 342, line 9 std 116 kN
