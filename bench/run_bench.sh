#!/usr/bin/env bash
# Runs bench_segmenters on the mesh ladder, one process per mesh, and prints a Markdown table:
# the whole `msseg segment` process (reading and writing included) against VSA, then each
# stage. Usage: bench/run_bench.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shared=${2:-../shared/data}
bench="$build/bench/bench_segmenters"
tool="$build/msseg"
cgal="$build/cgal-data/data/meshes"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F)"
echo "targets: whole / VSA <= 0.2; read+write share <= 0.10 on igea; igea whole < 2.5 s and"
echo "stage 2 < 1 s; igea (Loop x1) whole < 8 s and peak MB (whole) < 1024; growth ns / face & it flat"
echo
first=--header
for mesh in "$cgal/fandisk.off" "$cgal/camel.off" "$cgal/mannequin-devil.off" \
            "$shared/meshes/stanford-bunny.obj" "$shared/meshes/crank.off" "$shared/meshes/igea.off"; do
  [ -f "$mesh" ] || { echo "(missing: $mesh)"; continue; }
  "$bench" "$mesh" --tool "$tool" $first
  first=
done
# The 1M-triangle rung: one Loop subdivision of igea. SDF would take many minutes there.
if [ -f "$shared/meshes/igea.off" ]; then
  "$bench" "$shared/meshes/igea.off" --loop-subdivide 1 --no-sdf --tool "$tool"
fi
