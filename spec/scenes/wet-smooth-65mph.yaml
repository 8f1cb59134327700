# Dissertation §3.4.1.1 (Figs. 3.6, 3.8): the steady film of a smooth tire on a smooth
# wet pavement at 65 mph ("65 mph (10 m/s)" in the text; 65 mph = 29.06 m/s is used), on
# the 100 × 100 grid of §3.4.1.1. Tire as the parametric study's constants (§3.6): 4850 N,
# 25 psi, 80 mm contact width; the radius is not in the dissertation (0.35 m stand-in, see
# docs/models/wet.md). The water depth is not given for this case: 1 mm as §3.6's baseline.
# The pavement section is required by the schema; `steps: 0` makes the film smooth.
schema: 1
name: wet-smooth-65mph
title: "Steady film on a smooth pavement at 65 mph (dissertation §3.4.1.1, Figs. 3.6, 3.8)"
tire:
  load: 4850 N
  inflation: 25 psi
  radius: 0.35 m
  width: 80 mm
pavement: { kind: gaussian, rms: 0.1 mm, length: 0.2 m }
water: { depth: 1 mm }
conditions:
  speed: [65 mph]
analyses: [wet]
numerics:
  wet:
    steps: 0
