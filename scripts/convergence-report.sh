#!/usr/bin/env bash
# Regenerates docs/reports/convergence.md from real runs. The document is written entirely
# by this script: edit the ladders and prose here.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
skid=target/release/skid
# The FE sliding cell's ladder over numerics path $1 at levels $2, for μ from energy and
# from force: each as its command line and its converge.csv in a fenced block.
fe_ladders() {
  local q
  for q in mu_energy mu_force; do
    printf '`skid converge fe-sliding-2d --param %s --levels %s --quantity '"'"'fe.%s[0]'"'"'`\n\n```\n' "$1" "$2" "$q"
    "$skid" converge fe-sliding-2d --param "$1" --levels "$2" \
      --quantity "fe.$q[0]" --out target/converge --quiet 2>&1
    printf '```\n\n'
  done
}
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

`skid converge wet-smooth-65mph --param numerics.wet.grid --levels 25,50,100,200,400 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  "$skid" converge wet-smooth-65mph --param numerics.wet.grid --levels 25,50,100,200,400 \
    --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge --quiet 2>&1
  cat <<'MD'
```

**Not in the asymptotic range.** The dissertation's grid values and two more doublings (25
since session 14, when the λ continuation learned to restart a failed first stage; 400 since
session 18, ≈ 1 min and 1.8 GB). With the linear-gap face conductance (the default since session
13) the film lifts the tire at every level — 4641 / 4688 / 4686 / 4676 / 4667 N of the 4850 N
load at 25 / 50 / 100 / 200 / 400 cells — and the drag falls from 25 to 100 cells, then rises
by more at each doubling (the differences change sign at 100 cells, then grow), so no observed
order is claimed. The
two directions behave differently; `numerics.wet.grid_across` (session 18) refines one at a
time:

*Across (100 cells along x, cells across varied).*

`skid converge <wet-smooth-65mph with grid: 100> --param numerics.wet.grid_across --levels 50,100,200,400 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  mkdir -p target/converge
  sed 's/^    steps: 0$/    steps: 0\n    grid: 100/' spec/scenes/wet-smooth-65mph.yaml \
    > target/converge/wet-smooth-65mph-across.yaml
  "$skid" converge target/converge/wet-smooth-65mph-across.yaml --param numerics.wet.grid_across \
    --levels 50,100,200,400 --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge \
    --quiet 2>&1 || true
  cat <<'MD'
```

*Along x (100 cells across, cells along x varied).*

`skid converge <wet-smooth-65mph with grid_across: 100> --param numerics.wet.grid --levels 50,100,200,400,800 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  sed 's/^    steps: 0$/    steps: 0\n    grid_across: 100/' spec/scenes/wet-smooth-65mph.yaml \
    > target/converge/wet-smooth-65mph-along.yaml
  "$skid" converge target/converge/wet-smooth-65mph-along.yaml --param numerics.wet.grid \
    --levels 50,100,200,400,800 --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge \
    --quiet 2>&1 || true
  cat <<'MD'
```

Across, the drag settles fast (10.95 → 10.87 → 10.86 N from 100 to 400 cells, the last change
5e-4 relative, observed orders 1.5 then 3.9: faster than the nominal 1 of the upwind wedge,
which acts along x only — across, the scheme is the central diffusion, and the FLAG is the
tool's |p − 1| > 0.2; the lateral contact strip along the edges, 160–170 N, is resolved once Δy
is below the bed's spreading length ℓ = √(LB)/100 = 1.7 mm). Along x it does not settle at all:
the drag rises 10.85 / 10.95 / 11.17 / 11.50 / 11.96 N from 50 to 800 cells, by more at every
doubling (one run at 1600 cells, 7.4 min: 12.35 N, the first increment that shrinks, 0.45 →
0.39 N), while the film at the patch centre thins (58.6 / 55.2 / 52.8 µm at 50 / 100 / 200
cells, 47.9 µm at 800) — so the
non-convergence of the diagonal ladder is the x-direction's, not the lateral edge strip's, as
this report said until session 17. The x-scale that is not resolved is the film's **inlet zone**,
where the gap closes on the tire's steep flank: with the bed locally a Winkler foundation
(p ≈ k_a(h − g), g = h0 + x²/2R the undeformed gap), Reynolds' equation integrated once gives
h' = g' + 6ηV(h − h_c)/(k_a h³), so the pressure builds over gaps of
h_i ≈ √(6ηV/(k_a g')) ≈ 0.13 mm on a length h_i/g' ≈ 0.5 mm at the point x ≈ −93 mm where the
undeformed tire meets the road (g' = x/R ≈ 0.27; k_a = 3.9e7 N/m³, V = 29 m/s). The
dissertation's 100 cells along the 352 mm domain are 3.5 mm, seven times that length; 800 cells
(0.44 mm) reach it. The film thickness the tire rides on is set in that zone, so every tire
film of these parameters is pre-asymptotic in x at every grid skid or the dissertation runs; a
grid graded towards the inlet and exit (or ≈ 7000 uniform cells along x) is what an asymptotic
ladder needs. With the arithmetic face (until session 12) the film rested on the h_min floor at
≈ 44 N and lifted the tire only at 200 cells (docs/models/wet.md, "Face conductance").

*Along x on a grid refined over the inlet zone (session 19; 48 cells across).*
`numerics.wet.grading: { at: -93 mm, width: 2 mm, finest_ratio: 0.05 }` — the nodes
equidistribute a density 1 + A exp(−((x − at)/width)²), finest cell 0.05 of the uniform one at
the zone, the far cells 1.24 of it; the map is fixed while the cells are doubled, every level's
nodes a subset of the next's (docs/models/wet.md, "Session 19: a graded grid along x").

`skid converge <wet-smooth-65mph with grid_across: 48 and that grading> --param numerics.wet.grid --levels 100,200,400,800,1600 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  sed 's/^    steps: 0$/    steps: 0\n    grid_across: 48\n    grading: { at: -93 mm, width: 2 mm, finest_ratio: 0.05 }/' \
    spec/scenes/wet-smooth-65mph.yaml > target/converge/wet-smooth-65mph-graded.yaml
  "$skid" converge target/converge/wet-smooth-65mph-graded.yaml --param numerics.wet.grid \
    --levels 100,200,400,800,1600 --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge \
    --quiet 2>&1 || true
  cat <<'MD'
```

*The same grid, second-order upwind wedge (`wedge: upwind2`, nominal order 2).*

`skid converge <the same scene with wedge: upwind2> --param numerics.wet.grid --levels 100,200,400,800 --quantity 'wet.total_drag_n[0]' --order 2`

```
MD
  sed 's/^    steps: 0$/    steps: 0\n    wedge: upwind2/' target/converge/wet-smooth-65mph-graded.yaml \
    > target/converge/wet-smooth-65mph-graded-upwind2.yaml
  "$skid" converge target/converge/wet-smooth-65mph-graded-upwind2.yaml --param numerics.wet.grid \
    --levels 100,200,400,800 --quantity 'wet.total_drag_n[0]' --order 2 --out target/converge \
    --quiet 2>&1 || true
  cat <<'MD'
```

With the zone resolved the ladder converges: the increments fall at every doubling (0.47 /
0.28 / 0.13 / 0.075 N), the observed orders (0.73 / 1.11 / 0.82) scatter about the upwind
wedge's nominal 1, and the steady power balance's mismatch falls with them (9.5e-3 → 1.9e-4;
docs/models/wet.md). The second-order wedge, which on uniform grids falls to the floor solution
of this film, lifts the tire here and converges from above (14.31 / 13.39 / 13.22 / 13.15 N,
observed orders 2.4 then 1.4): the two schemes bracket the drag (upwind 13.06 N at 1600 cells
from below, upwind2 13.15 N at 800 from above), and the extrapolates fall together — upwind
13.13 N at p = 1 and 13.16 N at its observed order, upwind2 13.13 N at p = 2 and 13.11 N at its
observed order: 13.13 ± 0.03 N. Taking 13.13 N, the uniform
grid's 1600-cell drag (12.56 N with 48 across) is 4.3 % below it, the dissertation-size uniform
100 cells 14.6 %. Across, at 800 graded cells along x, the drag is 13.544 / 12.982 / 12.780 N
at 24 / 48 / 96 cells (order 1.5, extrapolate ≈ 12.67 N): the film's grid-converged drag is
≈ 12.8 N against 10.945 N on the dissertation's uniform 100 × 100 grid.

## Wet model: rough transient on the field pavement (`lwst-wet-field`, the default scene), total drag at 30 mph against grid cells (nominal order 1)

The 2-D random surface of MTD 1.12 mm, cell-averaged, 6.5 mm of water. The ladders of this
and the next two sections give `numerics.wet.crossings: 3` in place of the scenes' `steps`
(session 22): every rung slides three domain lengths and averages the last two, the same
stretch of pavement at every level; at 40 cells that is the scenes' full 120 steps. (Until
session 22 the rungs kept 120 steps and so averaged different stretches — 6.5 domain lengths
at 16 cells, 2 at 40; the drags moved by at most 0.06 N with the fixed window.)

`skid converge <lwst-wet-field with crossings: 3> --param numerics.wet.grid --levels 16,24,32,40 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  mkdir -p target/converge
  for scene in lwst-wet-field lwst-wet-field-turbulent; do
    sed 's/^    steps: { ci: 24, full: 120 }$/    crossings: 3/' "spec/scenes/$scene.yaml" \
      > "target/converge/$scene-crossings.yaml"
  done
  sed 's/steps: { full: 120 }/crossings: { full: 3 }/' spec/scenes/wet-speed.yaml \
    > target/converge/wet-speed-crossings.yaml
  "$skid" converge target/converge/lwst-wet-field-crossings.yaml --param numerics.wet.grid --levels 16,24,32,40 \
    --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge --quiet 2>&1
  cat <<'MD'
```

The same ladder's power balance (`energy_balance_error`: |V·(viscous + pressure + contact form
drag) − Φ − storage| / Φ, docs/models/wet.md "Contact form drag and the power balance"), an
identity of the continuum film that the discrete one meets as the grid resolves its pressure
gradients:

`skid converge <lwst-wet-field with crossings: 3> --param numerics.wet.grid --levels 16,24,32,40 --quantity 'wet.energy_balance_error[0]' --order 1`

```
MD
  "$skid" converge target/converge/lwst-wet-field-crossings.yaml --param numerics.wet.grid --levels 16,24,32,40 \
    --quantity 'wet.energy_balance_error[0]' --order 1 --out target/converge --quiet 2>&1 || true
  cat <<'MD'
```

The mismatch falls with every level, from 0.50 at 16 cells to 0.23 at 40. Its limit is known,
0, and against it the fall is first order: mismatch × cells = 7.9 / 9.2 / 9.3 / 9.0. The FLAG is
the tool's three-level Richardson estimate, which takes the limit as unknown (its extrapolate
is negative) and does not apply to a quantity whose limit is 0. Where the drag ladder above is
not asymptotic, the balance says the film is still being resolved, not that a limit has been
reached.

## Wet model: rough transient on the §3.6 pavement (`wet-speed`), total drag at 30 mph against grid cells (nominal order 1)

0.1 mm rms, point-sampled, 1 mm of water, 25 psi, 80 mm; three domain crossings (`crossings: 3`, the scene's full 120 steps at 40 cells).

`skid converge <wet-speed with crossings: {full: 3}> --param numerics.wet.grid --levels 16,24,32,40 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  "$skid" converge target/converge/wet-speed-crossings.yaml --param numerics.wet.grid --levels 16,24,32,40 \
    --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge --quiet 2>&1
  cat <<'MD'
```

**Neither ladder is in the asymptotic range** (session 13, linear-gap face): the drag falls
from 16 to 24 cells and rises from 24 to 40, by 10.2 % on the field pavement and 3.3 % on the
§3.6 pavement, so no order and no error estimate is claimed for these scenes' drag. On the
field pavement the cell average keeps more of the texture as the cells shrink (resolved rms
0.037 mm at 16 cells, 0.086 mm at 40; docs/models/wet.md), and the lifted film's drag rises
with the roughness it sees, so each grid solves a slightly rougher problem; the
point-sampled §3.6 pavement shows the same rise with a smaller amplitude. Both ladders stop at
40 cells, the scenes' full level (each level costs ≈ 2.5× the last; the dissertation's
25–201 cells are out of reach). With the arithmetic face (until session 12) the drag fitted
D∞ + c/N over 16–40 with the tire resting on the h_min floor; that regime was the face's
leak (docs/models/wet.md, "Face conductance").

*With the pavement held fixed (session 23, `numerics.wet.pavement_filter`).* The default
scene at 30 mph, point-sampled after an 8.8 mm square moving average of the surface (the
full level's cell along x), so that every level sees the same pavement:

`skid converge <lwst-wet-field at 30 mph with pavement_sampling: point, pavement_filter: 8.8 mm and crossings: 3> --param numerics.wet.grid --levels 10,20,40,80 --quantity 'wet.total_drag_n[0]' --order 1 --level full`

```
MD
  sed -e 's/^    pavement_sampling: cell_average$/    pavement_sampling: point\n    pavement_filter: 8.8 mm/' \
    -e 's/^    steps: { ci: 24, full: 120 }$/    crossings: 3/' \
    -e 's/speed: \[30 mph, 40 mph, 50 mph, 60 mph\]/speed: [30 mph]/' \
    -e 's/analyses: \[texture, hydroplaning, wet\]/analyses: [wet]/' \
    spec/scenes/lwst-wet-field.yaml > target/converge/lwst-wet-field-filtered.yaml
  "$skid" converge target/converge/lwst-wet-field-filtered.yaml --param numerics.wet.grid \
    --levels 10,20,40,80 --quantity 'wet.total_drag_n[0]' --order 1 --level full \
    --out target/converge --quiet 2>&1 || true
  cat <<'MD'
```

The near-equality at 40 and 80 cells (+0.19 %, the tool's sign change) is not convergence:
one more level (160 cells, one `skid run`, 18 min on one core, not regenerated by this
script) gives 8.389 N, 6.3 % higher — the viscous drag rising ≈ 0.6 N per doubling (6.33 /
6.91 / 7.55 N at 40 / 80 / 160) with the contact load (280 / 299 / 311 N) while the pressure
drag settles (1.55 / 0.99 / 0.84 N) and the power-balance miss falls at first order (0.23 /
0.074 / 0.021). The filtered surface keeps 0.048 mm of the field's 0.82 mm rms at every
level, so the surface is no longer what moves; what is left is the solid contact at the
10 µm film threshold, as on the graded rough ladder below. With a 4.4 mm filter: 9.060 /
8.371 / 8.842 N at 20 / 40 / 80. Parts per level: docs/models/wet.md "A fixed pavement
filter".

*Beyond the scenes' full level (session 17, one run, not regenerated by this script).* With
the conforming time-step start (docs/models/wet.md, "A conforming start and a stall exit")
the field-pavement ladder was run on to 64 cells, 30 mph alone (`spec/scenes/lwst-wet-field.yaml`
with `speed: [30 mph]`, `skid converge … --levels 16,24,32,40,48,56,64`): drag 9.58 / 8.71 /
8.91 / 9.54 / 10.76 / 11.46 / 11.73 N, 10 min in all while two other runs shared the 2 cores
(56 cells 2.4 min, 64 cells 7 min). The drag keeps rising; the increments shrink
(1.22 / 0.70 / 0.27 N from 40 to 64), but the apparent order of successive triples moves from
2.3 (40/48/56) to 5.6 (48/56/64) and the three-level extrapolates from 13.1 to 12.0 N, so the
ladder is still not asymptotic and no error is claimed. The cell average resolves more of the
texture on every finer grid (cells of 23 → 5.7 mm along x and 5 → 1.25 mm across, the
pavement given at 0.5 mm), so each level
is a slightly rougher problem; the grid limit of the cell-averaged field lies where the cells
resolve the texture, beyond this ladder.

*At the dissertation's sizes (session 24, one `skid run` each, not regenerated by this
script).* The same case at 30 mph, `numerics.wet: { grid: G, steps: N }`, the dissertation's
1500 steps on 25 / 50 / 75 / 100 cells: 8.784 / 9.403 / 10.451 / 11.467 N (+7 / +11 / +10 %
per step of 25 cells: no flattening up to 100 cells; viscous drag and contact load rise,
pressure drag falls, as on every rough ladder at the 10 µm threshold); 250 / 500 / 1000 / 1500
steps on 100 cells: 11.366 / 11.396 / 11.486 / 11.467 N. Session 25 (the checked multifrontal
LU, a different round-off path): 1500 / 2000 steps on 100 cells 11.470 / 11.462 N (27.1 / 34.3
CPU-min), −0.07 % from 1500 to 2000, within the time-average error; 125 cells at 1500 steps
11.887 N (50.7 CPU-min), +3.6 % over 100 cells — the rise slows (+7 / +11 / +10 / +3.6 % per 25
cells) but has not stopped. Table, costs and verdicts: docs/models/wet.md "§3.5 at the
dissertation's sizes". 150–201 cells and 3000 steps were not run (≈ half a day of one core).

## Wet model: rough transient, time step refined at a fixed grid (`wet-time-steps`), total drag at 30 mph against sub-steps per cell (backward Euler, nominal order 1)

The §3.5 tire at 30 mph over 1 mm of water, 24² cells, 48 whole steps, on the §3.6 pavement
grid with 0.5 mm rms and a 20 mm correlation length (skid's choice: smooth at a sub-step's
travel, so the ladder has a limit). Each cell of pavement travel is taken in m backward-Euler
steps, Δt = Δx/(mV), the pavement sampled at its own position every sub-step
(`numerics.wet.substeps`; docs/models/wet.md "Sub-steps"); m = 1 is the dissertation's step.
The averaging window and the grid are the same on every rung, so the ladder isolates the
time discretisation.

`skid converge wet-time-steps --param numerics.wet.substeps --levels 1,2,4,8,16,32 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  "$skid" converge wet-time-steps --param numerics.wet.substeps --levels 1,2,4,8,16,32 \
    --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge --quiet 2>&1
  cat <<'MD'
```

**In the asymptotic range, first order.** The differences halve with every doubling of m
from m = 2 on (observed orders 0.91 / 0.89 / 0.94 over the last three triples), as backward
Euler's squeeze term should; the dissertation's one step per cell carries a time error of
2 % of the drag, the scene's full m = 8 one of 0.3 %. This is the time-step convergence of
§3.5 done at a fixed grid; the grid ladders above vary the time step with the grid
(Δt = Δx/V) and are dominated by the space discretisation. Registered check
`wet.tire.time_step_order` runs m = 8/16/32 of this case.

## Wet model: rough transient on a grid refined over the inlet zone, total drag at 30 mph against grid cells along x (nominal order 1)

The pavement and tire of `wet-time-steps` (0.5 mm rms, 20 mm correlation length, 30 mph,
1 mm of water), 24 cells across, one step per cell (Δt = Δx/V, the dissertation's step, so the
time step is refined with the grid), cells along x graded about the inlet zone
(`grading: { at: -91 mm, width: 2 mm, finest_ratio: 0.05 }`, docs/models/wet.md "A graded grid
along x"), and `crossings: 2`: every rung slides two domain lengths and averages over the
second, the same stretch of pavement at every level (with a fixed `steps` each rung would
average a different one).

`skid converge <wet-time-steps with that grid and crossings: 2> --param numerics.wet.grid --levels 48,96,192,384,768 --quantity 'wet.total_drag_n[0]' --order 1`

```
MD
  mkdir -p target/converge
  sed 's/^  wet: { grid: .*$/  wet: { grid: 48, grid_across: 24, crossings: 2, substeps: 1, grading: { at: -91 mm, width: 2 mm, finest_ratio: 0.05 } }/' \
    spec/scenes/wet-time-steps.yaml > target/converge/wet-rough-graded.yaml
  "$skid" converge target/converge/wet-rough-graded.yaml --param numerics.wet.grid \
    --levels 48,96,192,384,768 --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge \
    --quiet 2>&1
  cat <<'MD'
```

**Converging, but below first order from 192 cells on.** The increments fall at every
doubling (0.73 / 0.36 / 0.23 / 0.16 N) but by less each time: the observed order is 1.04 over
48–192 (session 19 stopped there), 0.62 over 96–384 and 0.52 over 192–768, so the tool flags it,
and no Richardson error is claimed (at the last ratio, 0.70, the increments would sum to a
further ≈ 0.4 N, 6 %). The parts, from the same ladder at 32 cells across (one run each, not
regenerated by this script; total drag 4.264 / 5.020 / 5.386 / 5.624 / 5.792 N):

| cells along x | 48 | 96 | 192 | 384 | 768 |
|---|---|---|---|---|---|
| pressure drag (N) | −3.672 | −3.029 | −2.836 | −2.803 | −2.800 |
| viscous drag (N) | 7.936 | 8.049 | 8.222 | 8.427 | 8.592 |
| contact load (N) | 332.7 | 349.2 | 362.8 | 373.2 | 380.3 |
| power-balance mismatch | 0.163 | 0.053 | 0.017 | 0.0062 | 0.0025 |
| run time, one core | 9 s | 17 s | 69 s | 237 s | 878 s |

The pressure drag has settled by 384 cells and the power balance closes at first order or
better (ratios 0.33 / 0.32 / 0.36 / 0.41), so the film's pressure is resolved. What still
moves is the solid contact and, with it, the viscous drag: the contact load's increments
(16.5 / 13.7 / 10.3 / 7.2 N) fall by 0.83 / 0.76 / 0.69 per doubling, ≈ half order at the
end, and the viscous drag's
(0.11 / 0.17 / 0.21 / 0.17 N) only began to fall at 768. The film threshold h_min matters (the two
ladders below); one candidate: next to each contact spot the gap rises from h_min, and the shear ηV/h there
is set over a rim of width ≈ √(h_min R) (R the asperity radius, ≈ ℓ²/(σ√12) ≈ 230 mm for this
Gaussian surface of σ = 0.5 mm and ℓ = 20 mm: ≈ 1.5 mm at 10 µm), which the cells away from
the inlet zone (0.57 mm at 768) only begin to resolve; the uniform part of the grid is where it
would need refining. So on a resolved pavement the rough transient converges, at ≈ half order up to
768 cells; on the dissertation's uniform grid of ≈ 100 cells the drag is ≈ 21 % below the
768-cell one (4.61 N at 96 uniform cells, docs/models/wet.md "A graded grid along x").

*Across, and along x at twice the cells across* (session 23; one `skid run` each of that
scene with `grid` and `grid_across` set, one core, not regenerated by this script — `skid
converge --param numerics.wet.grid_across` runs the same films):

| cells along x × across | 192 × 12 | 192 × 24 | 192 × 48 | 192 × 96 | 96 × 48 | 384 × 48 |
|---|---|---|---|---|---|---|
| total drag (N) | 5.907 | 5.462 | 5.261 | 5.186 | 4.895 | 5.503 |
| viscous drag (N) | 8.736 | 8.318 | 8.118 | 8.032 | 7.941 | 8.332 |
| pressure drag (N) | −2.829 | −2.856 | −2.857 | −2.845 | −3.047 | −2.829 |
| contact load (N) | 474.4 | 375.9 | 355.5 | 355.5 | 342.3 | 366.1 |
| power-balance mismatch | 0.016 | 0.017 | 0.017 | 0.017 | 0.054 | 0.0062 |
| run time | 25 s | 56 s | 168 s | 450 s | 57 s | 556 s |

Across, the drag converges at about first order or better (increments −0.45 / −0.20 /
−0.07 N, orders 1.1 and 1.4; the contact load has settled by 48 across, 355.5 N at 48 and 96)
and falls as the cells across shrink, while it rises along x: at 24 across the ladder above
carries an across error of ≈ +0.3 N (6 %; the last three across levels extrapolate to
≈ 5.14 N at 192 along x). Along x at 48 across the increments are those at 24 (0.37 / 0.24 N
against 0.36 / 0.23; observed order 0.60 against 0.62 over 96–384), and the 48-across drag sits
0.19–0.21 N below the 24-across one at every level: the two errors add, and the slow order
along x is not the fixed resolution across. With both, the ladder's finest film (768 × 24,
5.855 N) is ≈ 0.3 N above its across limit and below its x limit by the tail of the x
increments (the last, 0.16 N, continued at the last ratio 0.70: 0.37 N; at 0.8: 0.64 N) — a
grid-converged drag of ≈ 5.9–6.2 N for this pavement and threshold, the spread being the
unsettled order along x. Nor is it the time step, which the ladder refines with the grid
(Δt = Δx/V): two sub-steps per cell (`substeps: 2`, 24 across, one run each) move the drag by
+0.017 N at 192 cells (5.462 → 5.479 N, 70 s) and +0.015 N at 384 (5.693 → 5.708 N, 268 s) —
a time error of the dissertation's step of ≈ 0.03 N (0.5 %), a tenth of the x increments, that
hardly falls as Δt halves.

*The same ladder with the film threshold four times thicker and four times thinner*
(`numerics.wet.min_film`: 40 µm and 2.5 µm instead of the default 10 µm, the rim width √(h_min R)
twice and half as wide):

MD
  for um in 40 2.5; do
    printf '`skid converge <that scene with min_film: %s um> --param numerics.wet.grid --levels 48,96,192,384 --quantity '"'"'wet.total_drag_n[0]'"'"' --order 1`\n\n```\n' "$um"
    sed "s/crossings: 2,/crossings: 2, min_film: $um um,/" target/converge/wet-rough-graded.yaml \
      > "target/converge/wet-rough-graded-${um}um.yaml"
    "$skid" converge "target/converge/wet-rough-graded-${um}um.yaml" --param numerics.wet.grid \
      --levels 48,96,192,384 --quantity 'wet.total_drag_n[0]' --order 1 --out target/converge \
      --quiet 2>&1 || true
    printf '```\n\n'
  done
  cat <<'MD'
At 40 µm the drag has settled by 96 cells: 5.111 / 5.123 / 5.110 N at 96 / 192 / 384, within
0.25 % and changing sign (so the tool finds no order). At 2.5 µm the increments are those of
10 µm (0.68 / 0.35 / 0.24 against 0.73 / 0.36 / 0.23 N; orders 0.95 → 0.56), the drag 0.8 N
higher. So the film threshold h_min — how thin the film may get before the pavement carries
the load, a model parameter (skid's default 10 µm, "the scale of the unresolved
microtexture"; the dissertation's value is not printed) — sets both the grid-converged drag
(≈ 5.11 N at 40 µm; above 5.86 N at 10 µm and 6.53 N at 2.5 µm, both still rising) and whether
a ladder of ≤ 768 cells reaches its asymptotic range. The rim width √(h_min R) fits the 40 µm
ladder's early convergence, but not the near-equal increments at 10 and 2.5 µm, so the
mechanism is not settled; the measured fact is that below ≈ 10 µm the drag is not
grid-converged at 768 cells.

## Wet model: the turbulent film on the field pavement (`lwst-wet-field-turbulent`), total drag and contact load at 40 mph against grid cells (nominal order 1)

The default scene with `water.turbulence: {}` (docs/models/wet.md, "Turbulent film").

`skid converge <lwst-wet-field-turbulent with crossings: 3> --param numerics.wet.grid --levels 16,24,32,40 --quantity 'wet.total_drag_n[1]' --order 1`

```
MD
  "$skid" converge target/converge/lwst-wet-field-turbulent-crossings.yaml --param numerics.wet.grid --levels 16,24,32,40 \
    --quantity 'wet.total_drag_n[1]' --order 1 --out target/converge --quiet 2>&1 || true
  cat <<'MD'
```

`skid converge <lwst-wet-field-turbulent with crossings: 3> --param numerics.wet.grid --levels 16,24,32,40 --quantity 'wet.contact_load_n[1]' --order 1`

```
MD
  "$skid" converge target/converge/lwst-wet-field-turbulent-crossings.yaml --param numerics.wet.grid --levels 16,24,32,40 \
    --quantity 'wet.contact_load_n[1]' --order 1 --out target/converge --quiet 2>&1 || true
  cat <<'MD'
```

**Settling, not asymptotic.** With the linear-gap face (session 13) the 40 mph turbulent
film is lifted at every level (contact 301 / 221 / 202 / 202 N of the 4826 N load at
16 / 24 / 32 / 40 cells) and its drag settles, 16.89 / 14.83 / 14.19 / 14.21 N: 0.1 % from 32
to 40 cells, but the differences change sign, so no order and no error estimate is claimed.
With the arithmetic face (until session 12) the film carried 19–28 N from 16 to 32 cells and
1073 N at 40: the grid decided whether it lifted the tire at all.

## FE model: sliding cell on 2 mm hemispheres (`fe-sliding-2d`), friction at 30 mph against time steps per pitch

The exercise scene (synthetic rubber, 24 psi, 20 elements per pitch, 10 pitches slid; the
other levels as the scene's full level). μ from the energy dissipated over the last pitch
and from the mean tangential force over it.

MD
  fe_ladders numerics.fe.steps_per_pitch 20,40,80,160
  cat <<'MD'
Both converge at an observed order of ≈ 1.6–1.8 (the Prony update is exact for a history
linear within a step, second order; contact nodes switching on and off between steps cost
the rest), and their extrapolates agree to 0.6 % (0.03952 and 0.03975): the energy and
force routes to μ meet in the limit, as eqs. 1.6–1.8 say they must in steady sliding. At the
old full-level default of 20 steps per pitch μ_E was 16 % low and 8 % from μ_F — the step
(7.5 µs at 30 mph) is comparable to the synthetic rubber's 10 µs branch. The full level now
takes 80 steps per pitch: μ within 1.6 % of the extrapolate, μ_E and μ_F within 1.4 %, the
three speeds in ≈ 21 s on 2 cores (run times above). Work–precision: each doubling of the
steps costs ≈ 1.7× the time and divides the error by ≈ 3.

## FE model: the same cell against elements per pitch (80 steps per pitch)

MD
  fe_ladders numerics.fe.elements_per_pitch 10,20,40
  cat <<'MD'
Second order under mesh refinement (observed ≈ 2.6–2.8; Q1/P0 elements, the cap's contact
patch resolved by more nodes): at the default 20 elements per pitch (0.1 mm, issue #7) the mesh
error is 0.3 %, below the 1.6 % time-step error at 80 steps per pitch, so the default mesh
stays; μ_E and μ_F differ by 1.3–1.4 % at every mesh of the ladder — that gap is the time
step's (it falls ≈ 3× per doubling of the steps, above), not the contact mesh's.
MD
} > "$out.new"
mv "$out.new" "$out"
echo "wrote $out"
