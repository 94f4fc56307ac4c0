/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_args.h - fxrt's command line: one table of options, which the parser
 * and --help both walk, so that the two cannot drift apart; the checks of the
 * options against each other; and, once the scene is loaded, the options put
 * into its camera and render options.  Every error is a usage error: a
 * message, and exit status 2. */
#ifndef FXRT_ARGS_H
#define FXRT_ARGS_H

#include "fxrt_builtin.h"
#include "fxrt_render.h"
#include "image_out.h"
#include "nff_file.h"

#define FXRT_PROGRAM "fxrt"

typedef struct fxrt_args {
    const fxrt_builtin *builtin; /* the scene unless scene_path */
    const char *scene_path;      /* NULL: the built-in scene */
    const char *output;          /* "-" for standard output; never NULL after fxrt_args_parse */
    const char *sampling, *camera, *order; /* as given, or NULL */
    const char *keyframes;                 /* --keyframes FILE, or NULL */
    const char *fov_text;
    const char *tree_svg, *tree_obj; /* NULL: not drawn */
    nff_file_flags nff;
    long width, height, depth; /* 0: the scene's */
    long threads;
    long row_a, row_b;   /* -1: every row */
    long bands, band;    /* --bands N --band K; 0: not given */
    long frames, frame;  /* --frames N [--frame K]; 0: not given */
    long chroma;         /* --chroma 420 or 444 of a .y4m film; 0: not given */
    fx_real orbit;       /* --orbit DEG: the film's turn in all */
    int have_orbit;
    long tree_x, tree_y; /* -1: no --ray-tree */
    fx_real fov;
    int have_builtin, have_fov;
    image_out_format format; /* --format */
    int srgb, stats, use_bvh;
    int print_bands; /* --print-bands: the bands' rows on standard output, no image */
    int show_progress; /* -1: when standard error is a terminal */
    char default_output[64];
} fxrt_args;

/* Prints "fxrt: " and the message to standard error with a hint at --help,
 * and exits with status 2. */
void fxrt_usage_error(const char *format, ...);
/* A whole number in [lo, hi] from text, or a usage error naming the option. */
long fxrt_args_whole(const char *text, const char *option, long lo, long hi);
/* A number in the build's number type from text, or a usage error. */
fx_real fxrt_args_real(const char *text, const char *option);

/* Reads the command line into *args and checks the options against each
 * other; --help and --version print and exit with status 0. */
void fxrt_args_parse(fxrt_args *args, int argc, char **argv);

/* Puts the options into the loaded scene's camera and render options and sets
 * up *view; a usage error when they do not fit the scene (e.g. --rows beyond
 * its image, more --bands than it has rows, a field of view its camera cannot
 * take).  The rows are the whole image's with --bands: band_cuts.h chooses a
 * band's. */
void fxrt_args_apply(const fxrt_args *args, fxrt_scene *scene, fxrt_render_options *options, fxrt_view *view);

/* "center", "corners", "grid:4", "adaptive": the sampling of the options, as
 * --sampling spells it, in text[size] when it needs the room. */
const char *fxrt_args_sampling_name(const fxrt_render_options *options, char *text, size_t size);

#endif
