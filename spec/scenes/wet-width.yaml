# Dissertation §3.6.4 (Fig. 3.17): drag against contact width, 80 to 105 mm, with 45 mph,
# 25 psi, 0.1 mm average roughness height, 4850 N and 1 mm of standing water. Pavement and
# tire as wet-water-depth (docs/models/wet.md); the patch length follows from load,
# inflation and width (L = W/(p·B)), so the nominal patch area W/p is the same at every
# width. The six sweep values are skid's choice (the dissertation gives the range only). It
# reports a drag minimum near 100 mm (§3.6.4); wet.csv and `skid reproduce` record whether
# skid's model shows it. The film grid samples the white pavement at different places for
# each width: at the ci level (16 cells) that alone moves the drag by several per cent.
schema: 1
name: wet-width
title: "Drag against contact width, 80-105 mm at 45 mph (dissertation §3.6.4, Fig. 3.17)"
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
  path: tire.width
  values: [80 mm, 85 mm, 90 mm, 95 mm, 100 mm, 105 mm]
