#!/usr/bin/env bash
# Regenerates the pictures in doc/gallery/ (and its README.md) from CGAL's meshes.
# Usage: doc/gallery/make_gallery.sh [BUILD_DIR]     (default: build, as scripts/setup.sh makes)
# Needs a built msseg and CGAL's data folder, which CMake extracts into BUILD_DIR/cgal-data.
set -euo pipefail

gallery=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$gallery/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
msseg="$build/msseg"
meshes="$build/cgal-data/data/meshes"
[ -x "$msseg" ] || { echo "make_gallery: no $msseg; build first (scripts/setup.sh)" >&2; exit 2; }
[ -f "$meshes/fandisk.off" ] ||
  { echo "make_gallery: no CGAL meshes in $meshes (install libcgal-demo, rerun cmake)" >&2; exit 2; }
for sub in segment smooth render; do
  "$msseg" "$sub" --help >/dev/null 2>&1 ||
    { echo "make_gallery: 'msseg $sub' is not available in $msseg" >&2; exit 2; }
done
# VSA labels come from 'msseg compare' if it can save each method's labels.
vsa=no
compare_help=$("$msseg" compare --help 2>/dev/null || true)
case $compare_help in *--save-labels*) vsa=yes ;; esac

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
say() { echo "make_gallery: $*" >&2; }

# segment NAME MESH CHARTS [segment options...]: labels into $work/NAME.seg
segment() {
  local name=$1 mesh=$2 charts=$3
  shift 3
  "$msseg" segment "$mesh" -o "$work/$name.ply" --charts "$charts" --labels "$work/$name.seg" \
    --quiet "$@"
}

# 1. Ours, MCGIM (its edge cost on the raw normals) and VSA at the same N_c, one view each.
#    name       mesh                 N_c  view       up
comparisons=(
  "fandisk    fandisk.off          20   iso        0,1,0"
  "mannequin  mannequin-devil.off  20   0.5,-1,0.3 0,0,1"
  "camel      camel.off            20   1,0.3,0.5  0,1,0"
  "joint      joint.off            12   iso        0,1,0"
)
for row in "${comparisons[@]}"; do
  read -r name file charts view up <<<"$row"
  mesh="$meshes/$file"
  say "$name: ours, mcgim$([ $vsa = yes ] && echo ', vsa') with N_c = $charts"
  segment "$name-ours" "$mesh" "$charts"
  segment "$name-mcgim" "$mesh" "$charts" --chart-cost mcgim --no-mean-shift
  panels=("$work/$name-ours.seg" "$work/$name-mcgim.seg")
  size=600x300
  if [ $vsa = yes ]; then
    mkdir -p "$work/$name-compare"
    "$msseg" compare "$mesh" --charts "$charts" --methods vsa --save-labels "$work/$name-compare" \
      >/dev/null
    panels+=("$work/$name-compare/vsa.seg")
    size=900x300
  fi
  "$msseg" render "$mesh" "${panels[@]}" -o "$gallery/compare_$name.png" \
    --views "$view" --up "$up" --size "$size"
done

# 2a. A noisy mechanical part: the default chart cost against the paper's eq. 3. The noise is
#     uniform in a ball of 0.3 mean edges per vertex (fixed seed), written as OFF with Python.
noisy="$work/fandisk-noisy.off"
say "noisy fandisk: default against --chart-cost feature"
python3 - "$meshes/fandisk.off" "$noisy" <<'PY'
import math, random, sys
words = open(sys.argv[1]).read().split()
nv, nf = int(words[1]), int(words[2])
v = [[float(x) for x in words[4 + 3 * i:7 + 3 * i]] for i in range(nv)]
at = 4 + 3 * nv
faces = [words[at + 4 * k + 1:at + 4 * k + 4] for k in range(nf)]
edges = [(int(f[i]), int(f[(i + 1) % 3])) for f in faces for i in range(3)]
mean_edge = sum(math.dist(v[a], v[b]) for a, b in edges) / len(edges)
rng = random.Random(1)
with open(sys.argv[2], "w") as out:
    out.write("OFF\n%d %d 0\n" % (nv, nf))
    for p in v:
        while True:
            d = [rng.uniform(-1, 1) for _ in range(3)]
            if sum(x * x for x in d) <= 1:
                break
        out.write(" ".join(repr(x + 0.3 * mean_edge * y) for x, y in zip(p, d)) + "\n")
    for f in faces:
        out.write("3 " + " ".join(f) + "\n")
PY
segment noisy-default "$noisy" 12
segment noisy-feature "$noisy" 12 --chart-cost feature
"$msseg" render "$noisy" "$work/noisy-feature.seg" "$work/noisy-default.seg" \
  -o "$gallery/default_noisy_fandisk.png" --views -1,0.5,-1 --up 0,1,0 --size 600x300

# 2. The paper's Figure 5: h_g = 0.0125, 0.05, 0.1, 0.2 with h_n = 0.3 and N_c = 30.
head="$meshes/mannequin-devil.off"
sweep=()
for hg in 0.0125 0.05 0.1 0.2; do
  say "bandwidth sweep: h_g = $hg"
  segment "sweep-$hg" "$head" 30 --hg "$hg" --hn 0.3
  sweep+=("$work/sweep-$hg.seg")
done
"$msseg" render "$head" "${sweep[@]}" -o "$gallery/bandwidth_hg.png" \
  --views 0,-1,0.15 --up 0,0,1 --size 800x300

# 3. The paper's Figure 3: the bunny, then mean-shift smoothing with h_g = 0.03 and
#    h_n = 0.2, 0.5, 1.0, in one colour.
bunny="$meshes/bunny00.off"
smoothed=()
for hn in 0.2 0.5 1.0; do
  say "smoothing: h_n = $hn"
  "$msseg" smooth "$bunny" -o "$work/bunny-$hn.off" --hg 0.03 --hn "$hn" --quiet
  smoothed+=("$work/bunny-$hn.off")
done
"$msseg" render "$bunny" "${smoothed[@]}" -o "$gallery/smoothing_hn.png" \
  --views front --size 800x250

# 4. The automatic chart count (--charts auto): a part where it finds the count, one where not.
say "automatic chart count: fandisk, mannequin"
"$msseg" segment "$meshes/fandisk.off" -o "$work/auto-fandisk.ply" --charts auto \
  --labels "$work/auto-fandisk.seg" --quiet
"$msseg" render "$meshes/fandisk.off" "$work/auto-fandisk.seg" -o "$gallery/auto_count_fandisk.png" \
  --views iso --up 0,1,0 --size 400x300
"$msseg" segment "$head" -o "$work/auto-mannequin.ply" --charts auto \
  --labels "$work/auto-mannequin.seg" --quiet
"$msseg" render "$head" "$work/auto-mannequin.seg" -o "$gallery/auto_count_mannequin.png" \
  --views 0.5,-1,0.3 --up 0,0,1 --size 400x300

# 5. Feature seeding on a noisy turned part of bench/quality's test split (issue 27): the
#    reference patches, the paper's seeding (--seeding paper), the default, at N = every patch.
quality="$build/bench/quality/bench_quality"
if [ -x "$quality" ]; then
  say "noisy turned part: reference, --seeding paper, default"
  "$quality" --families turned --split test --parts 2 --part-noise-seeds 1 --n-convention all \
    --methods default --dump "$work/parts" -o "$work/parts.md" >/dev/null
  part="$work/parts/turned/turned_01__noise_0_4__seed_1"
  patches=$(sort -u "$part.seg" | wc -l)
  segment turned-paper "$part.off" "$patches" --seeding paper
  segment turned-default "$part.off" "$patches"
  "$msseg" render "$part.off" "$part.seg" "$work/turned-paper.seg" "$work/turned-default.seg" \
    -o "$gallery/feature_seeding_turned.png" --views 1,0.6,0.4 --size 900x300
else
  say "no $quality (configure with the bench on): the turned part's panel is left as it is"
fi

vsa_note="Right: VSA (CGAL's \`Variational_shape_approximation\`: L21 metric,
hierarchical seeding, relaxation, region teleportation), the labels of
\`msseg compare --methods vsa --save-labels DIR\`."
[ $vsa = yes ] || vsa_note="VSA is left out: this msseg's \`compare\` cannot save
labels (\`--save-labels DIR\`); rerun the script once it can."
cat >"$gallery/README.md" <<EOF
# Gallery

Made by \`doc/gallery/make_gallery.sh\` from CGAL's meshes (Debian's libcgal-demo); rerun it
to regenerate everything here. Charts have the colours of \`src/chart_colors.h\`, with dark
lines on chart boundaries and silhouettes (see \`doc/rendering.md\`).

## Ours, MCGIM and VSA at the same number of charts (the paper's Figure 6)

Left: ours (\`msseg segment\`, default bandwidths). Second: MCGIM's edge cost on the raw
face normals (\`--chart-cost mcgim --no-mean-shift\`). $vsa_note

| picture | mesh | N_c |
|---|---|---|
| ![](compare_fandisk.png) | fandisk.off | 20 |
| ![](compare_mannequin.png) | mannequin-devil.off | 20 |
| ![](compare_camel.png) | camel.off | 20 |
| ![](compare_joint.png) | joint.off | 12 |

## The default chart cost on a noisy mechanical part

![](default_noisy_fandisk.png)

fandisk.off with every vertex moved uniformly in a ball of 0.3 mean edges, N_c = 12 (its crease
patches, as in \`test_segment_fandisk\`), seen from below the fan. Left: the
paper's eq. 3 (\`--chart-cost feature\`, the previous default): it adds up the turning of the
curved faces and cuts them, leaving crease-bounded faces without a chart. Right: the default,
\`crease-concavity\` (\`doc/manual.md\`, "The default chart cost"), whose charts follow the
creases.

## Geometric bandwidth (the paper's Figure 5)

![](bandwidth_hg.png)

mannequin-devil.off, N_c = 30, h_n = 0.3; from left to right h_g = 0.0125, 0.05, 0.1, 0.2
(relative to the longest edge of the bounding box).

## Mean-shift smoothing (the paper's Figure 3)

![](smoothing_hn.png)

bunny00.off: the original, then \`msseg smooth\` with h_g = 0.03 and, from left to right,
h_n = 0.2, 0.5, 1.0.

## The number of charts, found automatically (\`--charts auto\`)

| ![](auto_count_fandisk.png) | ![](auto_count_mannequin.png) |
|---|---|
| fandisk.off: 19 charts, every patch between its creases (narrow bands and the smallest faces included: it is clean) | mannequin-devil.off: 11 charts, the creased small parts (third eye, lid, tongue, teeth); head, neck and ears meet at no feature and stay one |

See \`doc/manual.md\`, "The number of charts, found automatically".

## A texture atlas from the charts (\`msseg atlas\`)

| ![](atlas_fandisk_layout.png) | ![](atlas_fandisk_checker.png) |
|---|---|
| fandisk.obj (../shared/data): the UV layout of its 20 charts, coloured as \`msseg segment\` colours them, packed by their outlines (0.68 of the square covered; a small chart can sit in a larger one's hollow) | the same atlas rendered with a checkerboard through the UVs: squares keep their size and shape across the mesh (L2 stretch 1.000), and 80 % of the seam length lies on creases sharper than 30 degrees |

Made by \`build/msseg atlas ../shared/data/meshes/fandisk.obj -o fandisk_atlas.obj --png atlas_fandisk_layout.png --checker atlas_fandisk_checker.png\`
(../shared/data is not CGAL's data, so this script leaves these two pictures as they are).
See \`doc/manual.md\`, "Atlas".

## Feature seeding on a noisy turned part (issue 27)

![](feature_seeding_turned.png)

Part 01 of \`bench/quality\`'s turned family (test split, noise 0.4 of the mean edge, noise seed 1;
13,320 faces, 17 crease patches), at N_c = 17. Left: the reference patches. Middle: the paper's
seeding (\`--seeding paper\`, the default before issue 27): the largest shaft section shares a
chart with a step, along a ragged boundary, while the end rings get several. Right: the
default, feature seeding (\`doc/manual.md\`, stage 2, step 1): one chart per section and step.
Matched area 0.814 and 0.859, crossed creases 0.205 and 0.115
(\`bench_quality --families turned --split test --parts 2 --part-noise-seeds 1 --methods
default,paper-seeding --per-case\`). This is one of the test cases that the fillet rule of
2026-12-22 (\`doc/benchmarks.md\`, "Fillets against creases") lowered: the default gave 0.876
before it, while the test split's mean rose.
EOF

ls -l "$gallery"/*.png >&2
