# Regression baseline of FPSO DICAS spread mooring, restoring curves in surge, sway and yaw.
# Generated: do not edit by hand. Regenerate deliberately with
#   moorlab validate <suite> --update-baselines
# and review the diff it prints before committing.
generated_by: moorlab validate --update-baselines
case: FPSO DICAS spread mooring, restoring curves in surge, sway and yaw
expect:
- {channel: vessel.x, statistic: mean, value: -3.454205738098547, rel: 1.0e-06, abs: 3.454205738098547e-06, unit: m}
- {channel: vessel.y, statistic: mean, value: 2.098504349103464e-14, rel: 1.0e-06, abs: 3.454205738098547e-06, unit: m}
- {channel: vessel.heading, statistic: mean, value: -1.5595955226153333e-14, rel: 1.0e-06, abs: 1.0e-09, unit: deg}
- {channel: vessel.offset, statistic: mean, value: 0.0, rel: 1.0e-06, abs: 3.454205738098547e-06, unit: m}
- {channel: line.1.tension, statistic: mean, value: 2817660.849788085, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.2.tension, statistic: mean, value: 2132201.5403879452, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.3.tension, statistic: mean, value: 1008160.0263329956, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.4.tension, statistic: mean, value: 1370138.6187440592, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.5.tension, statistic: mean, value: 749121.5202308323, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.6.tension, statistic: mean, value: 1370138.6187440592, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.7.tension, statistic: mean, value: 1008160.0263329956, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.8.tension, statistic: mean, value: 2132201.5403879452, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {channel: line.9.tension, statistic: mean, value: 2817660.849788085, rel: 1.0e-06, abs: 7.658652587787087, unit: N}
- {summary: rest.x_m, value: -3.454205738098547, rel: 1.0e-06, abs: 3.454205738098547e-06}
- {summary: rest.y_m, value: 2.098504349103464e-14, rel: 1.0e-06, abs: 3.454205738098547e-06}
- {summary: rest.heading_deg, value: -1.5595955226153333e-14, rel: 1.0e-06, abs: 1.0e-09}
- {summary: stiffness_at_rest.matrix.0.0, value: 59292.46541181156, rel: 1.0e-06, abs: 0.19639514660258206}
- {summary: stiffness_at_rest.matrix.0.1, value: 2.546585164964199e-11, rel: 1.0e-06, abs: 0.19639514660258206}
- {summary: stiffness_at_rest.matrix.0.2, value: 4.190951585769653e-09, rel: 1.0e-06, abs: 21.62943838440129}
- {summary: stiffness_at_rest.matrix.1.0, value: 2.546585164964199e-11, rel: 1.0e-06, abs: 0.19639514660258206}
- {summary: stiffness_at_rest.matrix.1.1, value: 196395.14660258207, rel: 1.0e-06, abs: 0.19639514660258206}
- {summary: stiffness_at_rest.matrix.1.2, value: 21629438.38440129, rel: 1.0e-06, abs: 21.62943838440129}
- {summary: stiffness_at_rest.matrix.2.0, value: 4.190951585769653e-09, rel: 1.0e-06, abs: 21.62943838440129}
- {summary: stiffness_at_rest.matrix.2.1, value: 21629438.38440129, rel: 1.0e-06, abs: 21.62943838440129}
- {summary: stiffness_at_rest.matrix.2.2, value: 2951523676.7865753, rel: 1.0e-06, abs: 2951.5236767865754}
- {summary: curves.0.largest_tension_n, value: 4087027.9268611926, rel: 1.0e-06, abs: 7.658652587787087}
- {summary: curves.0.restoring_at_max_offset, value: 3304257.095855064, rel: 1.0e-06, abs: 3.304257095855064}
- {summary: curves.0.restoring_at_min_offset, value: -2211442.922335234, rel: 1.0e-06, abs: 3.304257095855064}
- {summary: curves.1.largest_tension_n, value: 6952857.370305508, rel: 1.0e-06, abs: 7.658652587787087}
- {summary: curves.1.restoring_at_max_offset, value: 10342449.466084192, rel: 1.0e-06, abs: 10.342449466084192}
- {summary: curves.1.restoring_at_min_offset, value: -10342449.46608419, rel: 1.0e-06, abs: 10.342449466084192}
- {summary: curves.2.largest_tension_n, value: 7658652.587787087, rel: 1.0e-06, abs: 7.658652587787087}
- {summary: curves.2.restoring_at_max_offset, value: 7892196.456399946, rel: 1.0e-06, abs: 10.20597788827443}
- {summary: curves.2.restoring_at_min_offset, value: -10205977.888274431, rel: 1.0e-06, abs: 10.20597788827443}
- {summary: curves.3.largest_tension_n, value: 5485411.2753210645, rel: 1.0e-06, abs: 7.658652587787087}
- {summary: curves.3.restoring_at_max_offset, value: 900818313.0052909, rel: 1.0e-06, abs: 900.8183130052909}
- {summary: curves.3.restoring_at_min_offset, value: -900818313.0052876, rel: 1.0e-06, abs: 900.8183130052909}
