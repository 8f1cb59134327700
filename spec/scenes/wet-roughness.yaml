# Dissertation §3.6.5 (Fig. 3.18): drag against average roughness height, 0.1 to 3 mm
# (read as the rms of the normally distributed heights, as in every §3.6 scene), with
# 45 mph, 25 psi, 80 mm contact width, 4850 N and 1 mm of standing water. Pavement and tire
# as wet-water-depth (docs/models/wet.md). The five sweep values are skid's choice (the
# dissertation gives the range only). It reports that the drag rises with the roughness
# (§3.6.5); wet.csv and `skid reproduce` record whether skid's model shows it. A point whose
# transient does not converge is a row with converged = false and its typed error in
# summary.json (until session 15 the 3 mm point at ci and the 2-3 mm points at full).
schema: 1
name: wet-roughness
title: "Drag against average roughness height, 0.1-3 mm at 45 mph (dissertation §3.6.5, Fig. 3.18)"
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
# 24 steps. The full level allows 150 Newton iterations per solve instead of 60 (session 14): the
# 1 mm point then converges (17.26 N; session 13). Both levels allow 4 levels of time-step
# halving instead of 1 (session 15, docs/models/wet.md "Time-step halving"): at ci the 3 mm
# point then converges, at full the 2 mm point (33 min; its steps halve down to a quarter
# step) and the 3 mm point (57 min; one step needs all 4 levels), which failed at transient
# step 1 with one level; the scene at full took about an hour on 2 cores (estimated
# from the point times). Since session 21 4 levels are the default and halving is the first
# fallback ("Halving before the other fallbacks"): the scene at full takes 9.6 min on 2 threads,
# and the 0.5-3 mm points halve 29-120 of their 120 steps. At 2-3 mm on 40 cells the pressure drag
# is not grid-converged (3 mm: total -12.9 N at full, -4.0 N before session 21's solver path,
# +29.0 N at ci; docs/models/wet.md). At
# full the 3 mm point's contact form drag is +14.9 N (the whole horizontal force +10.8 N) and
# its power balance misses by 0.86 (wet.csv's energy_balance_error; session 16).
numerics:
  wet: { grid: { full: 40 }, steps: { full: 120 }, max_iterations: { full: 150 }, max_halvings: 4 }
sweep:
  path: pavement.rms
  values: [0.1 mm, 0.5 mm, 1 mm, 2 mm, 3 mm]
