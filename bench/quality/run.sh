#!/usr/bin/env bash
# Runs the quality benchmark (issue 10) and prints its Markdown tables.
# Usage: bench/quality/run.sh BUILD_DIR [SHARED_DATA_DIR] [bench_quality options...]
#   e.g. bench/quality/run.sh build ../shared/data --quick
#        bench/quality/run.sh build ../shared/data --families polyhedra,cad -o quality.md
# BUILD_DIR must hold bench/quality/bench_quality (cmake --build BUILD_DIR --target
# bench_quality) and CGAL's extracted data (BUILD_DIR/cgal-data, made at configure time).
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ $# -lt 1 ] || [ "${1:0:1}" = "-" ]; then
  echo "usage: bench/quality/run.sh BUILD_DIR [SHARED_DATA_DIR] [bench_quality options]" >&2
  exit 2
fi
build=$1
shift
shared=../shared/data
if [ $# -gt 0 ] && [ "${1:0:1}" != "-" ]; then
  shared=$1
  shift
fi
bench="$build/bench/quality/bench_quality"
[ -x "$bench" ] || { echo "run.sh: no $bench (build the target bench_quality)" >&2; exit 2; }
meshes="$build/cgal-data/data/meshes"
[ -f "$meshes/fandisk.off" ] || { echo "run.sh: no CGAL data in $meshes (configure $build)" >&2; exit 2; }
exec "$bench" --cgal-data "$meshes" --shared-data "$shared" "$@"
