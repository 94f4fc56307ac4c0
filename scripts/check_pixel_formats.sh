#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt --format writes what the library converts: the card scene at 37x23 (an
# odd width, so the 1-bit rows end in padding bits) in every --format but p6
# equals the P6 render converted row by row with fxrt_pixels_convert by a small
# program built here against build/libfxrt.a, with PGM's P5 and PBM's P4
# headers; the Bayer rows of two bands (--rows) stack into the whole image's;
# mono-fs with --rows or --bands is a usage error (exit 2), and with --order
# progressive gives the top-down bytes.  Needs make libs and build/fxrt.
set -u
cd "$(dirname "$0")/.."
fxrt=build/fxrt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
warnings=$(make --no-print-directory -s print-warnings)
cat >"$tmp/convert.c" <<'C'
/* reads a P6 image (fxrt's header: "P6\nW H\n255\n") on stdin, writes its rows
 * in the format named by argv[1], after a P5 or P4 header when argv[2] is "pnm" */
#include <stdio.h>
#include <string.h>
#include "fxrt.h"
int main(int argc, char **argv)
{
    static uint8_t rgb[3 * 16384], out[3 * 16384];
    static int16_t error[16386];
    unsigned w, h, y;
    uint8_t format;
    fxrt_pixels p;
    if (argc != 3 || scanf("P6 %u %u 255", &w, &h) != 2 || getchar() != '\n' ||
        fxrt_pixel_format_from_name(argv[1], &format) != FXRT_OK ||
        fxrt_pixels_init(&p, format, error, 16386) != FXRT_OK)
        return 1;
    if (strcmp(argv[2], "pnm") == 0)
        printf(format == FXRT_PIXEL_GREY ? "P5\n%u %u\n255\n" : "P4\n%u %u\n", w, h);
    for (y = 0; y < h; y++) {
        size_t n = fxrt_pixel_row_bytes(format, w);
        if (fread(rgb, 3, w, stdin) != w || fxrt_pixels_convert(&p, y, rgb, w, out, sizeof out) != FXRT_OK ||
            fwrite(out, 1, n, stdout) != n)
            return 1;
    }
    return 0;
}
C
# shellcheck disable=SC2086 # the warning list is several words
gcc $warnings -Iinclude "$tmp/convert.c" build/libfxrt.a -o "$tmp/convert" ||
    { echo "check_pixel_formats: the converter does not build"; exit 1; }
args=(--builtin card --size 37x23 --no-progress)
"$fxrt" "${args[@]}" -o "$tmp/card.ppm" || { echo "check_pixel_formats: fxrt fails"; exit 1; }
# --format name, then the library format and whether a header comes first
for spec in "pgm grey pnm" "pbm-bayer mono-bayer pnm" "pbm-fs mono-fs pnm" "rgb565le rgb565le raw" \
    "rgb565be rgb565be raw" "bgr565 bgr565 raw" "grey grey raw" "mono-bayer mono-bayer raw" "mono-fs mono-fs raw"; do
    read -r option format header <<<"$spec"
    "$fxrt" "${args[@]}" --format "$option" -o "$tmp/$option.out" ||
        { echo "fxrt --format $option fails"; fail=1; continue; }
    "$tmp/convert" "$format" "$header" <"$tmp/card.ppm" >"$tmp/$option.want" ||
        { echo "the converter fails for $format"; fail=1; continue; }
    cmp -s "$tmp/$option.out" "$tmp/$option.want" ||
        { echo "fxrt --format $option: other bytes than the library's $format conversion of the P6"; fail=1; }
done
# the Bayer pattern follows the image's row numbers: bands stack into the whole
"$fxrt" "${args[@]}" --format mono-bayer --rows 0:9 -o "$tmp/top.raw" &&
    "$fxrt" "${args[@]}" --format mono-bayer --rows 9:23 -o "$tmp/bottom.raw" &&
    cat "$tmp/top.raw" "$tmp/bottom.raw" | cmp -s - "$tmp/mono-bayer.out" ||
    { echo "fxrt --format mono-bayer: the bands 0:9 and 9:23 do not stack into the whole image"; fail=1; }
"$fxrt" "${args[@]}" --format mono-fs --rows 0:9 -o "$tmp/fs.raw" 2>/dev/null
status=$?
[ "$status" = 2 ] || { echo "fxrt --format mono-fs --rows 0:9 exits $status, not 2 (a usage error)"; fail=1; }
[ ! -e "$tmp/fs.raw" ] || { echo "fxrt --format mono-fs --rows 0:9 wrote a file"; fail=1; }
"$fxrt" "${args[@]}" --format pbm-fs --bands 3 --band 2 -o "$tmp/fs.pbm" 2>/dev/null
status=$?
[ "$status" = 2 ] && [ ! -e "$tmp/fs.pbm" ] ||
    { echo "fxrt --format pbm-fs --bands 3 --band 2 exits $status, not 2 (a usage error), or wrote a file"; fail=1; }
# on the desktop the finished image is converted in row order, so progressive
# order leaves Floyd-Steinberg's bytes as they are
"$fxrt" "${args[@]}" --format mono-fs --order progressive -o "$tmp/fs-progressive.raw" &&
    cmp -s "$tmp/fs-progressive.raw" "$tmp/mono-fs.out" ||
    { echo "fxrt --format mono-fs --order progressive differs from top-down"; fail=1; }
[ "$fail" = 0 ] && echo "fxrt --format: 9 formats equal the library's conversion of the P6; Bayer bands stack"
exit "$fail"
