#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The BVH over 500,000 copies of one sphere, in the program as a user runs it:
# per ray (eye, shadow and mirror rays, from --stats) at most 10 times the node
# visits and the sphere tests of 500,000 distinct random spheres in the same box,
# and the 8x8 image that --no-bvh renders.  Prints the numbers.  Needs make tools;
# FXRT_BIN_DIR names the folder of fxrt (default build).
set -eu
cd "$(dirname "$0")/.."
bin=${FXRT_BIN_DIR:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
view='v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 0.01\nresolution 8 8\nb 0.2 0.3 0.5\nl 3 4 -5\n'
view="${view}f 0.8 0.4 0.3 0.7 0.3 20 0 1\n"
{ printf "$view"; yes 's 0 0 0 1' | head -n 500000; } >"$tmp/copies.nff"
{ printf "$view"; awk 'BEGIN { srand(16); for (i = 0; i < 500000; i++)
      printf "s %.6f %.6f %.6f 0.01\n", 2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1 }'; } >"$tmp/distinct.nff"

# per_ray NAME: renders NAME.nff with --stats, prints "node visits, sphere tests" per ray
per_ray() {
    "$bin/fxrt" "$tmp/$1.nff" --stats -o "$tmp/$1.ppm" 2>"$tmp/$1.stats"
    awk -F': ' '{ v[$1] = $2 } END {
        rays = v["primary_rays"] + v["shadow_rays"] + v["reflected_rays"] + v["refracted_rays"]
        printf "%.2f %.2f\n", v["node_visits"] / rays, v["sphere_tests"] / rays }' "$tmp/$1.stats"
}
read -r copies_visits copies_tests < <(per_ray copies)
read -r distinct_visits distinct_tests < <(per_ray distinct)
echo "500,000 copies of a sphere:      $copies_visits node visits, $copies_tests sphere tests per ray"
echo "500,000 distinct random spheres: $distinct_visits node visits, $distinct_tests sphere tests per ray"
awk -v a="$copies_visits" -v b="$distinct_visits" -v c="$copies_tests" -v d="$distinct_tests" \
    'BEGIN { exit !(a <= 10 * b && c <= 10 * d) }' ||
    { echo "check_bvh_copies: the copies cost more than 10 times the distinct spheres" >&2; exit 1; }
"$bin/fxrt" "$tmp/copies.nff" --no-bvh -o "$tmp/copies-no-bvh.ppm"
cmp "$tmp/copies.ppm" "$tmp/copies-no-bvh.ppm" ||
    { echo "check_bvh_copies: the image differs from the --no-bvh one" >&2; exit 1; }
echo "the 8x8 image of the copies is the --no-bvh one"
