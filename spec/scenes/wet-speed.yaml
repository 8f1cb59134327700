# Dissertation §3.6.2 (Fig. 3.15): drag against sliding speed, 30 to 60 mph, with 25 psi,
# 80 mm contact width, 0.1 mm average roughness height, 4850 N and 1 mm of standing water.
# Pavement and tire as wet-water-depth (docs/models/wet.md). The dissertation reports that
# the drag decreases with speed at 1 mm of water (§3.6.2); wet.csv records whether skid's
# model shows it.
schema: 1
name: wet-speed
title: "Drag against sliding speed, 30-60 mph at 1 mm of water (dissertation §3.6.2, Fig. 3.15)"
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
  speed: [30 mph, 40 mph, 50 mph, 60 mph]
analyses: [wet]
# Numerics (skid's choice, docs/models/wet.md "§3.6 scenes' full level"): the full level runs
# 40 × 40 cells and 120 steps, not the dissertation's 100 × 100 and 1500 — on this pavement
# 64² × 192 takes 5–8 min per point (it converges since the linear-gap face of session 13:
# wet-speed 9.80 N at 30 mph, 13.24 N at 60 mph; it did not before) and 100² × 1500 takes
# 46 min per point (measured at 30 mph in session 21: 11.467 N, ≈ 52 Newton iterations per
# step; docs/models/wet.md "Halving before the other fallbacks"); the drag is not in its
# asymptotic range (wet-speed, 16/24/32/40 cells at 30 mph: 9.90/8.84/8.96/9.18 N with the
# linear-gap face of session 13, 4 % from 24 to 40 cells; 25/32/40/50/64 cells with three domain
# crossings of steps: 8.83/9.00/9.18/9.47/9.80 N, Fig. 3.13a at full; docs/reports/convergence.md). ci keeps 16 × 16 and
# 24 steps.
numerics:
  wet: { grid: { full: 40 }, steps: { full: 120 } }
