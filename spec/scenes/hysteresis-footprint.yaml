# Issue #7: the dissertation's two hysteresis methods meet (§2.2.1–2.2.4, Fig. 2.6): the
# analytical model of hysteresis-synthetic takes its patch pressure from the FE tire
# footprint instead of the random or parabolic one. The tire is a plane-strain section of
# tread on a belt (fe::footprint), inflated to 24 psi and loaded to 1085 lbf over the 80 mm
# contact width, on a flat ground; the tread is the rubber below, relaxed (quasi-static).
# The section (10 mm tread, 2 mm belt of 1 GPa) and the rubber are skid's stand-ins — the
# dissertation gives neither the E524 tire's construction nor its SBR's constants (issue #4)
# — so this is an exercise scene, not a prediction for a real tire. Outputs: footprint.csv
# (the FE contact pressure along the footprint), patch_pressure.csv and hysteresis.csv.
schema: 1
name: hysteresis-footprint
title: "Hysteresis model on the FE tire footprint (exercise scene: stand-in section and synthetic rubber)"
tire:
  load: 1085 lbf
  inflation: 24 psi
  radius: 0.35 m
  width: 80 mm
  rubber:
    e_inf: 3 MPa
    prony:
      - { e: 20 MPa, tau: 1e-7 s }
      - { e: 8 MPa, tau: 1e-5 s }
      - { e: 4 MPa, tau: 1e-3 s }
      - { e: 1 MPa, tau: 0.1 s }
    wlf: { c1: 8.86, c2: 101.6, t_ref: 20 degC }
pavement:
  kind: self_affine
  fractal_dimension: 2.3
  xi_par: 8 mm
  xi_perp: 0.8 mm
  lambda_min: 0.2 mm
  length: 1 m
  spacing: 0.05 mm
  seed: 7
conditions:
  speed: [30 mph, 40 mph, 50 mph]
  temperature: 20 degC
analyses: [texture, hysteresis]
numerics:
  hysteresis: { pressure: fe }
