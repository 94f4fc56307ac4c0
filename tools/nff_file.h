/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_file.h - an NFF file read into heap arrays, for the desktop programs
 * (fxrt and nff2c).  The library allocates nothing; these tools size the arrays
 * by a first load with no room, which reports what the file needs. */
#ifndef NFF_FILE_H
#define NFF_FILE_H

#include <stddef.h>

#include "cli.h"
#include "fxrt_nff.h"
#include "fxrt_render.h"

typedef struct nff_file_arrays {
    fxrt_nff_arrays arrays; /* on the heap; nff_file_free releases them */
    size_t bytes;           /* the file's size */
    double seconds;         /* spent parsing (both loads), not reading the file */
} nff_file_arrays;

/* Reads and loads the file.  On an error prints it on stderr, as
 * PATH:LINE:COLUMN: kind: message (or PROGRAM: ... for a file that cannot be
 * read), frees what it took, and returns 1; else 0. */
int nff_file_load(const char *program, const char *path, const fxrt_nff_options *options,
                  nff_file_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info);

/* The render settings of an NFF scene: the file's resolution (512x512 when it
 * gives none) and the library's defaults; with spd, the SPD test procedure
 * (NFF.md: 512x512, rays through pixel corners, depth 5, no adaptive cut-off,
 * a mirror ray at every reflective or transmitting hit: fxrt_trace_options.spd). */
void nff_file_render_options(const fxrt_nff_info *info, int spd, fxrt_render_options *options);

void nff_file_free(nff_file_arrays *arrays);

/* The NFF options both programs take: --spd, --two-sided, --strict,
 * --scale K, --lighting spd|notes|raw. */
typedef struct nff_file_flags {
    int spd, two_sided, strict, have_scale, scale, lighting;
} nff_file_flags;

void nff_file_flags_init(nff_file_flags *flags);
/* 1 when the command line's argument is one of those options, taken with its
 * value; 0 when it is not.  A missing or bad value is the command line's usage
 * error (c->fail). */
int nff_file_flag(cli *c, nff_file_flags *flags);
/* Whether any of them differs from its default. */
int nff_file_flags_given(const nff_file_flags *flags);
/* The reader's options they ask for. */
void nff_file_options(const nff_file_flags *flags, fxrt_nff_options *options);

/* The file's name without its folder and ".nff", cut to size - 1 bytes. */
void nff_file_name(const char *path, char *name, size_t size);

#endif
