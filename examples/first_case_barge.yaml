# The first case of the README's tutorial ("A first case, from scratch"): written from nothing
# but the README, checked with `moorlab check`, run with `moorlab run`.
name: My first barge
description: A 120 m barge on four chain lines in 100 m of water, pushed by 200 kN from the side.
vessel:
  name: barge
  length_m: 120.0
  breadth_m: 30.0
  draft_m: 6.0
  depth_m: 10.0
  mass_kg: 2.1e7
environment:
  water_depth_m: 100.0
mooring:
  lines:
    - name: NE
      fairlead: {x_m: 55.0, y_m: 14.0, z_m: -2.0}
      anchor: {kind: pretension, pretension_n: 400000.0, azimuth_deg: 45}
      segments:
        - {length_m: 600.0, material: {kind: chain_studless, grade: R3, diameter_m: 0.076}}
    - name: NW
      fairlead: {x_m: -55.0, y_m: 14.0, z_m: -2.0}
      anchor: {kind: pretension, pretension_n: 400000.0, azimuth_deg: 135}
      segments:
        - {length_m: 600.0, material: {kind: chain_studless, grade: R3, diameter_m: 0.076}}
    - name: SW
      fairlead: {x_m: -55.0, y_m: -14.0, z_m: -2.0}
      anchor: {kind: pretension, pretension_n: 400000.0, azimuth_deg: 225}
      segments:
        - {length_m: 600.0, material: {kind: chain_studless, grade: R3, diameter_m: 0.076}}
    - name: SE
      fairlead: {x_m: 55.0, y_m: -14.0, z_m: -2.0}
      anchor: {kind: pretension, pretension_n: 400000.0, azimuth_deg: 315}
      segments:
        - {length_m: 600.0, material: {kind: chain_studless, grade: R3, diameter_m: 0.076}}
analysis:
  kind: static
  steady_load: {fx_n: 0.0, fy_n: 2.0e5, mz_n_m: 0.0}
