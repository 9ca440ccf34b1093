#!/usr/bin/env bash
# Hostile mesh files read by CGAL 5.5 alone (read_polygon_soup, repair_polygon_soup,
# orient_polygon_soup; `bench_read_mesh --cgal-only`) and by `msseg segment`, side by side:
# the evidence for doc/robustness.md, "msseg's code or CGAL's". Each run is limited to 2 GB of
# address space and 20 s. Usage: bench/io_robustness.sh [BUILD_DIR]
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bench="$build/bench/bench_read_mesh"
tool="$build/msseg"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

tet_v='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
ply_head='ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
declare -A files=(
  [huge_counts.off]="OFF\n2000000000 2000000000 0\n0 0 0\n"
  [face_size_minus_1.off]="OFF\n4 1 0\n${tet_v}-1 0 1 2\n"
  [face_size_1e300.off]="OFF\n4 1 0\n${tet_v}1e300 0 1 2\n"
  [colour_entries.off]="COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 255 0 0\n0 1 0\n3 0 1 2\n"
  [nan.off]="OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"
  [bom.off]="\xef\xbb\xbfOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
  [cr_only.off]="OFF\r3 1 0\r0 0 0\r1 0 0\r0 1 0\r3 0 1 2\r"
  [index_4294967300.obj]="v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 4294967300\nf 1 2 3\n"
  [index_zero.obj]="v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"
  [nan.stl]="solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"
  [property_before_element.ply]="ply\nformat ascii 1.0\nproperty float x\nend_header\n"
  [list_length_255.ply]="${ply_head}0 0 0\n1 0 0\n0 1 0\n255 0 1 2\n"
  [int_coordinates.ply]="ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty int y\nproperty int z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
)
for name in "${!files[@]}"; do printf "${files[$name]}" > "$dir/$name"; done
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' | gzip > "$dir/gzip.off"
ln -s /dev/zero "$dir/dev_zero.off"

echo "| file | CGAL 5.5 alone | msseg segment |"
echo "|---|---|---|"
for file in $(ls "$dir" | sort); do
  cgal=$( (ulimit -v 2000000; timeout 20 "$bench" --cgal-only "$dir/$file" 2>&1); echo "exit $?")
  ours=$( (ulimit -v 2000000; timeout 20 "$tool" segment "$dir/$file" -o "$dir/out.ply" --quiet 2>&1); echo "exit $?")
  echo "| $file | $(echo "$cgal" | tr '\n' ';' | sed "s#$dir/##g") | $(echo "$ours" | tr '\n' ';' | sed "s#$dir/##g") |"
done
