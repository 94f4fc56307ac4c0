/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* keyframes.c - a film's keyframes from a text file (keyframes.h). */
#include "keyframes.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_BYTES 1024

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* The line's eight numbers into *key: 0, or the column (from 1) where a number
 * is missing, malformed or out of range; *what says which. */
static size_t parse_line(const char *line, fxrt_keyframe *key, const char **what)
{
    static const char *const names[8] = {"the frame number", "from x", "from y", "from z",
                                         "at x",             "at y",   "at z",   "the field of view"};
    fx_real v[8];
    size_t at = 0, n = strlen(line), used;
    int k;
    for (k = 0; k < 8; k++) {
        while (at < n && is_blank(line[at]))
            at++;
        *what = names[k];
        if (k == 0) { /* a whole number */
            unsigned long frame = 0;
            size_t d = at;
            for (; d < n && line[d] >= '0' && line[d] <= '9' && frame <= 1000000ul; d++)
                frame = frame * 10 + (unsigned long)(line[d] - '0');
            if (d == at || frame < 1 || frame > 1000000ul || (d < n && !is_blank(line[d])))
                return at + 1;
            key->frame = (uint32_t)frame;
            at = d;
            continue;
        }
        if (at == n || fx_parse(line + at, n - at, &v[k], &used) != FXRT_OK ||
            (at + used < n && !is_blank(line[at + used])))
            return at + 1;
        at += used;
    }
    while (at < n && is_blank(line[at]))
        at++;
    if (at < n) {
        *what = "the end of the line (eight numbers a keyframe)";
        return at + 1;
    }
    key->from = fx_vec3_make(v[1], v[2], v[3]);
    key->at = fx_vec3_make(v[4], v[5], v[6]);
    key->fov = v[7];
    return 0;
}

int keyframes_read(const char *program, const char *path, fxrt_keyframe **keys, uint32_t *count)
{
    char line[LINE_MAX_BYTES + 2];
    unsigned long number = 0;
    FILE *f = fopen(path, "r");
    *keys = NULL;
    *count = 0;
    if (!f) {
        fprintf(stderr, "%s: cannot open %s: %s\n", program, path, strerror(errno));
        return 1;
    }
    *keys = malloc(KEYFRAMES_MAX * sizeof **keys);
    if (!*keys) {
        fclose(f);
        fprintf(stderr, "%s: out of memory for %s's keyframes\n", program, path);
        return 1;
    }
    while (fgets(line, sizeof line, f)) {
        char *hash = strchr(line, '#'), *end = strchr(line, '\n');
        const char *what = "";
        size_t column, k;
        number++;
        if (!end && !feof(f)) {
            fprintf(stderr, "%s:%lu:1: a line longer than %d bytes\n", path, number, LINE_MAX_BYTES);
            goto failed;
        }
        if (end)
            *end = '\0';
        if (hash)
            *hash = '\0';
        for (k = 0; is_blank(line[k]); k++)
            ;
        if (line[k] == '\0')
            continue;
        if (*count == KEYFRAMES_MAX) {
            fprintf(stderr, "%s:%lu:1: more than %d keyframes\n", path, number, KEYFRAMES_MAX);
            goto failed;
        }
        column = parse_line(line, &(*keys)[*count], &what);
        if (column) {
            fprintf(stderr, "%s:%lu:%lu: expected %s\n", path, number, (unsigned long)column, what);
            goto failed;
        }
        if (*count > 0 && (*keys)[*count].frame <= (*keys)[*count - 1].frame) {
            fprintf(stderr, "%s:%lu:%lu: frame %u does not follow frame %u: keyframes ascend\n", path, number,
                    (unsigned long)k + 1, (*keys)[*count].frame, (*keys)[*count - 1].frame);
            goto failed;
        }
        (*count)++;
    }
    if (ferror(f)) {
        fprintf(stderr, "%s: cannot read %s: %s\n", program, path, strerror(errno));
        goto failed;
    }
    fclose(f);
    if (*count == 0) {
        fprintf(stderr, "%s: %s holds no keyframe\n", program, path);
        free(*keys);
        *keys = NULL;
        return 1;
    }
    return 0;
failed:
    fclose(f);
    free(*keys);
    *keys = NULL;
    *count = 0;
    return 1;
}
