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
echo "targets: whole / VSA <= 0.2 on stanford-bunny, igea and igea (Loop x1), <= 0.35 on fandisk and"
echo "camel; igea whole < 1.5 s; igea (Loop x1) whole < 6 s and peak MB (whole) < 600; igea (Loop x2)"
echo "whole < 25 s and peak MB (whole) < 2500; growth ns / face & it flat along the ladder; the"
echo "full-resolution iterations do not grow with the mesh"
echo "VSA as msseg compare runs it (src/segmentation_methods.cpp): L21 metric, hierarchical seeding"
echo "to 30 proxies with 5 relaxations, 20 iterations, teleport_proxies(7, 5), 10 more iterations"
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
  # The 4.3M rung: twice subdivided. VSA would take minutes there and has no target at this size.
  "$bench" "$shared/meshes/igea.off" --loop-subdivide 2 --no-sdf --no-vsa --tool "$tool"
fi
