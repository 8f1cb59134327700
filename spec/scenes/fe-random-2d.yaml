# The FE sliding procedure (issue #7) over a random pavement instead of hemispheres: the
# dissertation's FE model slides on a random surface generated from texture statistics
# (§2.2.3; its summits smoothed, which a correlation length does here). A periodic
# plane-strain cell one period of a Gaussian profile long (the FFT synthesis is periodic with
# its length; the profile is a periodic cubic spline, its highest summit at the rubber),
# 4 mm of rubber pressed by a rigid plate to the LWST inflation pressure (24 psi, §1.8.2.4),
# slid two periods at 30 and 50 mph; friction over the last period (10 mm, about ten
# correlation lengths: §2.2.5's "ten asperity spacings"). One element per surface sample
# at ci (0.25 mm), two at full; 80 (ci) or 320 (full) time steps per period (the check cell
# fe.sliding.random_profile_*: μ_E and μ_F within 1.7 % at 320, 5.8 % at 80). SYNTHETIC rubber (the hysteresis-synthetic Prony
# terms) — not a tire compound: its numbers are not predictions for any real tire.
schema: 1
name: fe-random-2d
title: "FE sliding cell on a random profile at 24 psi (synthetic rubber, exercise scene)"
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
    poisson: 0.4995
pavement:
  kind: gaussian
  rms: 0.2 mm
  correlation_length: 1 mm
  length: 10 mm
  spacing: 0.25 mm
  seed: 11
conditions:
  speed: [30 mph, 50 mph]
  temperature: 20 degC
analyses: [fe]
numerics:
  fe:
    procedure: sliding
    dimension: 2
    block_height: 4 mm
    grading: 4
    # Creep under the plate settles (e^-10 of the slowest branch, 0.1 s) before sliding.
    press_time: 1 s
    elements_per_pitch: { ci: 40, full: 80 }
    steps_per_pitch: { ci: 80, full: 320 }
    slide_pitches: 2
    # §2.2.5's "with minus without viscoelasticity": each speed is slid again without the
    # Prony branches; fe.csv's mu_difference is the difference of the drive work
    elastic_reference: true
