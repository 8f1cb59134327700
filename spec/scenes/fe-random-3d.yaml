# The FE sliding procedure (issue #7) in 3-D over a random pavement: the dissertation's
# moist-LWST FE model (§2.2.3–2.2.5, Fig. 2.5) slides a tire on a three-dimensional random
# surface. Here a periodic H8 cell one period of a Gaussian height field both ways (the FFT
# synthesis is periodic; the field is a tensor-product periodic cubic spline, its highest
# sample at the rubber), 2 mm of rubber pressed by a rigid plate to the LWST inflation
# pressure (24 psi, §1.8.2.4), slid two periods at 30 mph; friction over the last period.
# One element per surface sample along x and across (0.25 mm). SYNTHETIC rubber (the
# hysteresis-synthetic Prony terms) — not a tire compound: its numbers are not predictions
# for any real tire; and a 4 mm period holds only four correlation lengths, short of
# §2.2.5's ten asperity spacings (a 10 mm cell would be 1600 elements per layer).
schema: 1
name: fe-random-3d
title: "FE sliding cell on a random height field at 24 psi, 3-D (synthetic rubber, exercise scene)"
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
  length: 3 mm
  width: 3 mm
  spacing: 0.25 mm
  seed: 11
conditions:
  speed: [30 mph]
  temperature: 20 degC
analyses: [fe]
numerics:
  fe:
    procedure: sliding
    dimension: 3
    block_height: 2 mm
    grading: 4
    press_time: 1 s
    elements_per_pitch: 12
    steps_per_pitch: { ci: 16, full: 64 }
    slide_pitches: 2
