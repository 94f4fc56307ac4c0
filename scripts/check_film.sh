#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt's films (--frames N --orbit DEG): numbered PPM files, of which frame K
# rendered alone (--frame K, as a job runner would) has the same bytes, and
# the first frame is the scene's own image; YUV4MPEG2 streams in 4:2:0 and
# 4:4:4 that ffprobe (Debian's ffmpeg) reads with the size, pixel format and
# number of frames asked for, and whose frames are the PPM files' converted;
# keyframes from a file (and a bad line's file:line:column); scripts/farm.sh
# --frames renders the frames with GNU parallel (-j2), the same files; and the
# usage errors.  Needs build/fxrt.
set -u
cd "$(dirname "$0")/.." || exit 1
fxrt=$PWD/build/fxrt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "check_film: $*"; fail=1; }
ok() { echo "ok: $*"; }
scene=(--builtin gallery --size 40x30)
"$fxrt" "${scene[@]}" --frames 5 --orbit 72 -o "$tmp/g_%03d.ppm" || bad "the film did not render"
n=$(find "$tmp" -name 'g_*.ppm' | wc -l)
[ "$n" = 5 ] && [ -f "$tmp/g_001.ppm" ] && [ -f "$tmp/g_005.ppm" ] || bad "5 numbered files expected, found $n"
"$fxrt" "${scene[@]}" -o "$tmp/still.ppm" && cmp -s "$tmp/still.ppm" "$tmp/g_001.ppm" &&
    ok "frame 1 is the scene's own image" || bad "frame 1 differs from the still image"
cmp -s "$tmp/g_002.ppm" "$tmp/g_003.ppm" && bad "frames 2 and 3 are the same: the camera did not move"
for k in 2 5; do
    "$fxrt" "${scene[@]}" --frames 5 --orbit 72 --frame $k -o "$tmp/one_%03d.ppm" &&
        cmp -s "$tmp/g_00$k.ppm" "$tmp/one_00$k.ppm" && ok "--frame $k alone: the bytes of the film's frame $k" ||
        bad "--frame $k differs from the film's frame $k"
done
for chroma in 420 444; do
    f=$tmp/film$chroma.y4m
    "$fxrt" "${scene[@]}" --frames 5 --orbit 72 --chroma $chroma -o "$f" || { bad "the $chroma film did not render"; continue; }
    got=$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=width,height,pix_fmt,nb_read_frames -of csv=p=0 "$f" 2>&1)
    want="40,30,yuv${chroma}p,5"
    [ "$got" = "$want" ] && ok "ffprobe reads the $chroma film: $got" || bad "ffprobe of the $chroma film: '$got', not '$want'"
done
# the 4:4:4 stream's frame 3 is the PPM file's frame 3 converted: ffmpeg back to
# RGB stays within the rounding of BT.601 studio range
ffmpeg -v error -i "$tmp/film444.y4m" -vf "select=eq(n\,2)" -frames:v 1 -pix_fmt rgb24 -f rawvideo "$tmp/f3.rgb" &&
    python3 - "$tmp/f3.rgb" "$tmp/g_003.ppm" <<'PY' && ok "the stream's frame 3 is the file's frame 3 (within BT.601's rounding)" || bad "the stream's frame 3 is not the file's"
import sys
rgb = open(sys.argv[1], "rb").read()
ppm = open(sys.argv[2], "rb").read()
pixels = ppm[-len(rgb):]
worst = max(abs(a - b) for a, b in zip(rgb, pixels))
print("largest difference:", worst, "levels")
sys.exit(0 if len(rgb) == 40 * 30 * 3 and worst <= 6 else 1)
PY
# keyframes from a file: frame K alone is the film's frame K; a bad line is
# named by file, line and column, and nothing is written
printf '%s\n' '# eye, target, field of view' '1 0 2 -12 0 1 0 40' '3 6 3 -8 0 1 0 55  # wider' '5 6 8 -4 0 0 0 30' \
    >"$tmp/keys.txt"
"$fxrt" "${scene[@]}" --frames 5 --keyframes "$tmp/keys.txt" -o "$tmp/k_%d.ppm" &&
    "$fxrt" "${scene[@]}" --frames 5 --keyframes "$tmp/keys.txt" --frame 4 -o "$tmp/k1_%d.ppm" &&
    cmp -s "$tmp/k_4.ppm" "$tmp/k1_4.ppm" && ! cmp -s "$tmp/k_2.ppm" "$tmp/k_3.ppm" &&
    ok "keyframes: frame 4 alone is the film's frame 4; the camera moves" || bad "the keyframes film"
printf '1 0 2 -12 0 1 0 40\n1 6 3 -8 0 1 0\n' >"$tmp/keys_bad.txt"
out=$("$fxrt" "${scene[@]}" --frames 5 --keyframes "$tmp/keys_bad.txt" -o "$tmp/bad_%d.ppm" 2>&1)
if [ $? = 1 ] && grep -q "keys_bad.txt:2:15: expected the field of view" <<<"$out" && ! ls "$tmp"/bad_* >/dev/null 2>&1; then
    ok "a bad keyframe line: $out"
else
    bad "a bad keyframe line gave: $out"
fi
# the 4:2:0 stream's frame 3: its chroma is the mean of 2x2 pixels, so only
# close on average to the file's frame 3
ffmpeg -v error -i "$tmp/film420.y4m" -vf "select=eq(n\,2)" -frames:v 1 -pix_fmt rgb24 -f rawvideo "$tmp/f3_420.rgb" &&
    python3 - "$tmp/f3_420.rgb" "$tmp/g_003.ppm" <<'PY' && ok "the 4:2:0 stream's frame 3 is close to the file's" || bad "the 4:2:0 stream's frame 3 is not the file's"
import sys
rgb = open(sys.argv[1], "rb").read()
pixels = open(sys.argv[2], "rb").read()[-len(rgb):]
mean = sum(abs(a - b) for a, b in zip(rgb, pixels)) / len(rgb)
print("mean difference: %.2f levels" % mean)
sys.exit(0 if len(rgb) == 40 * 30 * 3 and mean <= 6 else 1)
PY
out=$(scripts/farm.sh --fxrt "$fxrt" --frames 5 -o "$tmp/x.y4m" -- "${scene[@]}" 2>&1)
[ $? = 2 ] && grep -q "one .y4m stream is one process's" <<<"$out" && ok "farm.sh --frames refuses a .y4m" ||
    bad "farm.sh --frames -o x.y4m: $out"
# frames across processes with GNU parallel
if scripts/farm.sh --fxrt "$fxrt" --jobs 2 --frames 5 -o "$tmp/p_%03d.ppm" -- "${scene[@]}" --orbit 72 >"$tmp/farm.log" 2>&1; then
    same=1
    for k in 1 2 3 4 5; do cmp -s "$tmp/g_00$k.ppm" "$tmp/p_00$k.ppm" || same=0; done
    [ $same = 1 ] && ok "farm.sh --frames 5 with parallel -j2: the same 5 files" || bad "farm.sh's frames differ"
else
    bad "farm.sh --frames failed: $(cat "$tmp/farm.log")"
fi
expect_usage() { # message, arguments...
    local want=$1 out; shift
    out=$("$fxrt" "$@" 2>&1)
    if [ $? = 2 ] && grep -q -- "$want" <<<"$out"; then ok "refused: $*"; else bad "not refused as expected: $* -> $out"; fi
}
expect_usage "is not one of the 5 frames" "${scene[@]}" --frames 5 --frame 6 -o "$tmp/x_%d.ppm"
expect_usage "are for a film" "${scene[@]}" --orbit 90
expect_usage "a pattern with one %d" "${scene[@]}" --frames 3 -o "$tmp/x.ppm"
expect_usage "is for a .y4m film" "${scene[@]}" --frames 3 --chroma 444 -o "$tmp/x_%d.ppm"
expect_usage "give one of them" "${scene[@]}" --frames 3 --orbit 90 --keyframes "$tmp/keys.txt" -o "$tmp/x_%d.ppm"
expect_usage "not with --bands, --rows" "${scene[@]}" --frames 3 --rows 0:10 -o "$tmp/x_%d.ppm"
[ $fail = 0 ] && echo "check_film: all passed"
exit $fail
