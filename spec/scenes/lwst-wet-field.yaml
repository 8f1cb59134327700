# Dissertation §3.7 (Fig. 3.19): locked-wheel skid tests on a wet pavement with 6.5 mm
# of standing water at 30, 40, 50 and 60 mph; CT Meter MTD 1.12 mm, from which the
# dissertation generates a normally distributed random surface (§3.4.2).
# The surface is a 2-D height field (0.1 m wide, wrapping periodically across), as the
# dissertation's three-dimensional random surface (§2.2.3; Fig. 3.11); a 1-D profile would
# be extruded into ridges spanning the whole tire width.
# Tire: ASTM E524 smooth tire at its standard 24 psi and 1085 lbf (E274 LWST);
# contact width 80 mm as §3.4 assigns it. The tire radius is not in the dissertation:
# 0.35 m is a stand-in for the E524 tire's rolling radius (see docs/models/wet.md).
# Numerics (skid's choice, docs/models/wet.md "Field pavement"): each node sees the mean
# pavement height over its cell (the film grid's cells along x — 9 mm at 40 cells, 3.6 mm
# at 100 — cannot resolve the texture; point samples alias it into node heights that jump by the full rms at every step),
# on 40 × 40 cells and 120 steps at the full level — the dissertation's 100 × 100 cells and
# 1500 steps do not fit a run of minutes with skid's direct Newton solve (its steady rough
# start alone took > 12 min at 100², 2 cores). The drag is not in its asymptotic range
# (16/24/32/40 cells, 30 mph: 9.58/8.71/8.91/9.54 N with the linear-gap face of session 13 —
# the cell average resolves more texture on finer grids; docs/reports/convergence.md, rerun by
# `skid converge lwst-wet-field --param numerics.wet.grid --levels 16,24,32,40`).
schema: 1
name: lwst-wet-field
title: "LWST field comparison, 6.5 mm water, MTD 1.12 mm (dissertation §3.7, Fig. 3.19)"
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
conditions:
  speed: [30 mph, 40 mph, 50 mph, 60 mph]
  temperature: 20 degC
analyses: [texture, hydroplaning, wet]
numerics:
  wet:
    pavement_sampling: cell_average
    grid: { ci: 16, full: 40 }
    steps: { ci: 24, full: 120 }
