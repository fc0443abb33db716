# Regression baseline of FPSO DICAS, MARINTEK test 342 (time domain, short CI run).
# Generated: do not edit by hand. Regenerate deliberately with
#   moorlab validate <suite> --update-baselines
# and review the diff it prints before committing.
generated_by: moorlab validate --update-baselines
case: FPSO DICAS, MARINTEK test 342 (time domain, short CI run)
expect:
- {channel: vessel.heading, statistic: mean, value: -30.009245904561617, rel: 0.0001, abs: 0.003046794211022676, unit: deg}
- {channel: vessel.heading, statistic: std, value: 2.2095774623561626, rel: 0.0001, abs: 0.003046794211022676, unit: deg}
- {channel: point.bow.offset, statistic: mean, value: 24.810413489772714, rel: 0.0001, abs: 0.008868467006306158, unit: m}
- {channel: point.bow.offset, statistic: std, value: 7.617004298832598, rel: 0.0001, abs: 0.008868467006306158, unit: m}
- {channel: line.1.tension, statistic: mean, value: 5005026.51506279, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.1.tension, statistic: std, value: 524519.3648648588, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.2.tension, statistic: mean, value: 4048586.0543921683, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.2.tension, statistic: std, value: 589743.1824518655, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.3.tension, statistic: mean, value: 1934967.5030461329, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.3.tension, statistic: std, value: 293089.6315556199, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.4.tension, statistic: mean, value: 3836049.4265946154, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.4.tension, statistic: std, value: 845590.2849471464, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.5.tension, statistic: mean, value: 1807480.8463784172, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.5.tension, statistic: std, value: 360960.259880904, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.6.tension, statistic: mean, value: 2392830.95098796, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.6.tension, statistic: std, value: 337899.8247824422, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.7.tension, statistic: mean, value: 702497.3286444427, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.7.tension, statistic: std, value: 36504.152687289854, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.8.tension, statistic: mean, value: 1458661.332331207, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.8.tension, statistic: std, value: 83276.27743656546, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.9.tension, statistic: mean, value: 1682932.942953607, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {channel: line.9.tension, statistic: std, value: 157518.46382825638, rel: 0.0001, abs: 500.50265150627905, unit: N}
- {summary: natural_periods_s.0, value: 89.92995358384783, rel: 0.0001, abs: 0.0271933599958085}
- {summary: natural_periods_s.1, value: 219.9736654792881, rel: 0.0001, abs: 0.0271933599958085}
- {summary: natural_periods_s.2, value: 271.933599958085, rel: 0.0001, abs: 0.0271933599958085}
- {summary: static_mean.x_m, value: 26.922878728099658, rel: 0.0001, abs: 0.008868467006306158}
- {summary: static_mean.y_m, value: 88.68467006306157, rel: 0.0001, abs: 0.008868467006306158}
- {summary: static_mean.heading_deg, value: -30.46794211022676, rel: 0.0001, abs: 0.003046794211022676}
