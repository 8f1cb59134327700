# Dissertation §3.6.3 (Fig. 3.16): drag against inflation pressure, 18 to 35 psi, with
# 45 mph, 80 mm contact width, 0.1 mm average roughness height, 4850 N and 1 mm of standing
# water. Pavement and tire as wet-water-depth (docs/models/wet.md); the patch length follows
# from load, inflation and width (L = W/(p·B)) and the spring bed from eqs. 3.12/3.14. The
# five sweep values are skid's choice (the dissertation gives the range only). It reports
# the drag highest near 25 psi (§3.6.3); wet.csv and `skid reproduce` record whether skid's
# model shows it.
schema: 1
name: wet-inflation
title: "Drag against inflation pressure, 18-35 psi at 45 mph (dissertation §3.6.3, Fig. 3.16)"
tire:
  load: 4850 N
  inflation: 25 psi
  radius: 0.35 m
  width: 80 mm
pavement:
  kind: gaussian
  rms: 0.1 mm
  length: 1 m
  width: 0.1 m
  spacing: 0.5 mm
  seed: 314
water: { depth: 1 mm }
conditions:
  speed: [45 mph]
analyses: [wet]
# Numerics (skid's choice, docs/models/wet.md "§3.6 scenes' full level"): the full level runs
# 40 × 40 cells and 120 steps, not the dissertation's 100 × 100 and 1500 — on this pavement
# 64² × 192 takes 5–8 min per point (it converges since the linear-gap face of session 13:
# wet-speed 9.80 N at 30 mph, 13.24 N at 60 mph; it did not before) and 100² × 1500 would take
# about half an hour per point (≈ 1 s per step, estimated from the 101² steady solve's 60 ms per Newton
# iteration, with the arithmetic face of until session 12); the drag is not in its
# asymptotic range (wet-speed, 16/24/32/40 cells at 30 mph: 9.90/8.84/8.96/9.18 N with the
# linear-gap face of session 13, 4 % from 24 to 40 cells; 25/32/40/50/64 cells with three domain
# crossings of steps: 8.83/9.00/9.18/9.47/9.80 N, Fig. 3.13a at full; docs/reports/convergence.md). ci keeps 16 × 16 and
# 24 steps.
numerics:
  wet: { grid: { full: 40 }, steps: { full: 120 } }
sweep:
  path: tire.inflation
  values: [18 psi, 21 psi, 25 psi, 30 psi, 35 psi]
