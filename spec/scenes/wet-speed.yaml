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
