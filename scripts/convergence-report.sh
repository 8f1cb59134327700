#!/usr/bin/env bash
# Regenerates docs/reports/convergence.md from real runs. The document is written entirely
# by this script: edit the ladders and prose here.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
skid=target/release/skid
out=docs/reports/convergence.md
{
  cat <<'MD'
# Convergence reports

Generated from real runs by `scripts/convergence-report.sh` (2-core machine of
docs/performance.md). Each ladder flags an observed order more than 0.2 from the scheme's
nominal order (exit code 1). The `error` column is against the Richardson extrapolate of the
last three levels.

## Wet model: inclined pad (§3.4.1.1), lift per width against grid cells, central wedge (nominal order 2)

`skid converge wet-inclined-pad --param numerics.wet.grid --levels 25,50,100,200,400 --quantity 'wet.lift_n[0]' --order 2`

```
MD
  "$skid" converge wet-inclined-pad --param numerics.wet.grid --levels 25,50,100,200,400 \
    --quantity 'wet.lift_n[0]' --order 2 --out target/converge --quiet 2>&1
  cat <<'MD'
```

Closed form (formulas.md): W' = (6ηUL²/h_T²)(ln(1+k) − 2k/(2+k))/k² = 2152.44 N/m; the
Richardson extrapolate agrees to six figures.

## Wet model: steady tire film on a smooth pavement (§3.4.1.1), total drag against grid cells, upwind flux (nominal order 1)

`skid converge wet-smooth-65mph --param numerics.wet.grid --levels 12,24,48,96 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  "$skid" converge wet-smooth-65mph --param numerics.wet.grid --levels 12,24,48,96 \
    --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge --quiet 2>&1
  cat <<'MD'
```

**Not in the asymptotic range.** The drag falls from 12 to 48 cells and rises again at 96:
the differences change sign, so no observed order is claimed (`skid converge` reports none
for an oscillating ladder). The drag is almost all viscous shear over the contact at h_min,
and the contact boundary moves across nodes as the grid is refined, so the drag carries a
node-scale (first-order, sign-changing) error; the spread over 24–96 cells is ±2 %. The
transient rough runs (§3.5's grid and time-step study) are not in this report yet: their
ladders need the rough transient at full resolution (issue #5). FE ladders are to come.
MD
} > "$out.new"
mv "$out.new" "$out"
echo "wrote $out"
