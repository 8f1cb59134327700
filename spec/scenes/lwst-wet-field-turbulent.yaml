# The default scene (lwst-wet-field: dissertation §3.7, Fig. 3.19) with the optional
# turbulent-film correction beyond the dissertation's laminar film (its §3.8 limitation):
# Hirs' bulk flow with Blasius' constants, no laminar range (`turbulence: {}`; see
# docs/models/wet.md "Turbulent film"). Same tire, pavement, water and numerics, so that
# the two wet.csv files compare row by row. With the linear-gap face conductance (the
# default since session 13) the laminar film already carries ≈ 93–96 % of the load at every
# speed, and the correction raises the drag rather than the lift (40 mph at full: 14.2 N
# turbulent, 10.8 N laminar; its grid ladder settles to 0.4 % from 32 to 40 cells,
# docs/reports/convergence.md). Until session 12, with the arithmetic face, the laminar
# film carried < 0.1 % and the turbulent one 1.7 / 22 / 74 / 89 % at 30 / 40 / 50 / 60 mph.
schema: 1
name: lwst-wet-field-turbulent
title: "LWST field comparison with a turbulent film, 6.5 mm water, MTD 1.12 mm (§3.7 beyond the dissertation)"
tire:
  load: 1085 lbf
  inflation: 24 psi
  radius: 0.35 m
  width: 80 mm
pavement:
  kind: gaussian
  mtd: 1.12 mm
  length: 1 m
  width: 0.1 m
  spacing: 0.5 mm
  seed: 3719
water:
  depth: 6.5 mm
  turbulence: {}
conditions:
  speed: [30 mph, 40 mph, 50 mph, 60 mph]
  temperature: 20 degC
analyses: [texture, hydroplaning, wet]
numerics:
  wet:
    pavement_sampling: cell_average
    grid: { ci: 16, full: 40 }
    steps: { ci: 24, full: 120 }
