# Dissertation §3.6.1 (Fig. 3.14): drag against standing water depth, 1 to 10.5 mm, with
# 25 psi, 80 mm contact width, 0.1 mm average roughness height and 30 mph; the load is
# §3.6's 4850 N. The "average roughness height" is read as the standard deviation of the
# normally distributed heights (§3.4.2), white at the pavement's 0.5 mm sampling, 2-D; the
# radius (0.35 m) is a stand-in (docs/models/wet.md). The dissertation reports a drag
# minimum near 6 mm (§3.6.1); wet.csv records whether skid's model shows it.
schema: 1
name: wet-water-depth
title: "Drag against water depth, 1-10.5 mm at 30 mph (dissertation §3.6.1, Fig. 3.14)"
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
  speed: [30 mph]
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
  path: water.depth
  values: [1 mm, 3 mm, 6 mm, 10.5 mm]
