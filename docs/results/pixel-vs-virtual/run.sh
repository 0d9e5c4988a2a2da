#!/bin/bash
# Re-runs docs/results/pixel-vs-virtual: 8 seeds of ball homing with virtual-sensor (Lee) and
# pixel-level controllers at the same GP budget (configs/ball_homing.yaml and
# configs/pixel/ball_homing.yaml: population 30, 50 steady-state generations), evolved by the two
# homing studies, which test them on fresh trials in lut and in bullet with the OSMesa camera and
# motion blur; the summary table and the fitness-curve figure from the studies' runs; then the
# monolithic push-to-goal studies. Usage:
# EVOBALL=build/ci/src/cli/evoball run.sh [RUNS_DIR]
set -euo pipefail
E=${EVOBALL:-evoball}
RUNS=${1:-runs/pixel-vs-virtual}
HERE=docs/results/pixel-vs-virtual
mkdir -p "$RUNS" "$HERE/controllers"
# Homing: the two studies evolve their own eight runs each (`evolve:` blocks, seeds 1-8), then
# test the best-of-runs on fresh trials in lut and in bullet.
for side in virtual pixel; do
  nice "$E" study "configs/studies/${side}_homing.yaml" --out "$RUNS/study-$side" --threads 2
  mkdir -p "$HERE/study-$side"
  cp "$RUNS/study-$side"/{summary.md,summary.json,cells.csv,trials.csv} "$HERE/study-$side/"
done
for s in 1 2 3 4 5 6 7 8; do
  cp "$RUNS/study-virtual/runs/homing-lee/s$s/best_primitive.txt" "$HERE/controllers/homing-lee-s$s.txt"
  cp "$RUNS/study-pixel/runs/homing-pixel/s$s/best_primitive.txt" "$HERE/controllers/homing-pixel-s$s.txt"
done
/usr/bin/python3 "$HERE/summarise.py" "$RUNS/study-virtual" "$RUNS/study-pixel" > "$HERE/runs.md"
/usr/bin/python3 tools/plot_run.py fitness \
  --group "virtual sensors (Lee):$(ls -d "$RUNS"/study-virtual/runs/homing-lee/s? | paste -sd,)" \
  --group "pixel-level:$(ls -d "$RUNS"/study-pixel/runs/homing-pixel/s? | paste -sd,)" --max 200 \
  --title "Ball homing on lut, 8 seeds each: best and mean fitness" -o "$HERE/homing_fitness.png"
# Monolithic push-to-goal: the two studies evolve their own eight runs each (a quarter of the
# configs' budget: gp.generations 25), then test them on fresh trials in lut and in bullet.
for side in pixel virtual; do
  nice "$E" study "configs/studies/${side}_push_to_goal.yaml" --out "$RUNS/ptg-$side" --threads 2
done
/usr/bin/python3 "$HERE/summarise_push.py" "$RUNS/ptg-pixel" "$RUNS/ptg-virtual" > "$HERE/push_runs.md"
/usr/bin/python3 tools/plot_run.py fitness \
  --group "virtual sensors (Lee):$(ls -d "$RUNS"/ptg-virtual/runs/virtual/s? | paste -sd,)" \
  --group "pixel-level:$(ls -d "$RUNS"/ptg-pixel/runs/pixel/s? | paste -sd,)" --max 500 \
  --title "Monolithic push-to-goal on lut, 8 seeds each: best and mean fitness" \
  -o "$HERE/push_to_goal_fitness.png"
for side in pixel virtual; do
  mkdir -p "$HERE/study-ptg-$side"
  cp "$RUNS/ptg-$side"/{summary.md,summary.json,cells.csv,trials.csv} "$HERE/study-ptg-$side/"
  for s in 1 2 3 4 5 6 7 8; do
    cp "$RUNS/ptg-$side/runs/$side/s$s/best.sexpr" "$HERE/controllers/ptg-$side-s$s.sexpr"
  done
done
# the virtual-sensor controllers in bullet on the sensor tables they were evolved on
nice "$E" study configs/studies/virtual_push_to_goal_tables.yaml --out "$RUNS/ptg-virtual-tables" --threads 2
mkdir -p "$HERE/study-ptg-virtual-tables"
cp "$RUNS/ptg-virtual-tables"/{summary.md,summary.json,cells.csv,trials.csv} "$HERE/study-ptg-virtual-tables/"
