/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff.c - the NFF reader: text to a scene in the caller's arrays.
 *
 * Bytes go through a small state machine one at a time, so a source may hand
 * them over in chunks of any size.  Whitespace and # comments separate tokens;
 * a token that starts with a digit, a sign or a point is a number, scanned into
 * its decimal digits as it arrives; any other is a keyword.  Each number joins
 * the group its entity is reading (s: 4 numbers, f: 8, a polygon vertex: 3...),
 * and each complete group is checked and stored.  A UTF-8 byte-order mark at
 * the very start is skipped.
 *
 * A comment line that starts with the word #fxrt is a directive instead (its
 * words go through the same tokens): fxrt's extensions for distribution ray
 * tracing live in comments so that every other NFF reader skips them.  gloss,
 * abbe and light leave values for the next f or l; lens sets the camera's.
 *
 * Numbers are converted exactly, with integers only (fx_decimal.h): rounded
 * once, to nearest with ties to even, at the binary scale the value needs
 * (2^-16 for Q16.16, 2^-(16+k) for a coordinate scaled by 2^k, 2^-30 for a
 * direction).  The checks of numbers
 * (syntax, range) are made on these integers in every number type, so every
 * build finds the same such errors; the checks of geometry (collinear polygon
 * vertices, coincident cone ends, the view's frame) use the number type, so a
 * polygon at the edge of its resolution can be degenerate in the fixed build
 * and not in the float and double ones.
 *
 * With the auto scale, a first pass reads the structure and the magnitudes of
 * the positions and of the directives' reaches only; the second converts,
 * checks, stores and warns (of polygons left out, of primitives under
 * FXRT_NFF_SMALL_ULPS across), on the same exact integers in every build.
 *
 * The reader's files (nff_internal.h) take one responsibility each.
 */
#include "nff_internal.h"

static void reader_init(reader *r, const fxrt_nff_options *options, const fxrt_nff_arrays *arrays,
                        int measuring, int32_t scale)
{
    unsigned char *bytes = (unsigned char *)r;
    size_t i;
    for (i = 0; i < sizeof *r; i++)
        bytes[i] = 0;
    r->options = options;
    r->arrays = arrays;
    r->measuring = (uint8_t)measuring;
    r->scale = scale;
    r->lex.line = 1;
    r->lex.column = 1;
    r->lex.line_blank = 1;
    fxrt__nff_default_camera(&r->camera);
}

static const char *arguments_problem(const fxrt_nff_options *o, const fxrt_nff_arrays *a)
{
    const fxrt_nff_counts *c = &a->capacity;
    if ((c->materials && !a->materials) || (c->spheres && !a->spheres) ||
        (c->polygons && (!a->polygons || !a->polygon_fits)) || (c->vertices && !a->vertices) ||
        (c->patches && (!a->patches || !a->patch_fits)) || (c->cones && (!a->cones || !a->cone_fits)) ||
        (c->lights && !a->lights))
        return "an array with a capacity is NULL";
    if (o->lighting > FXRT_NFF_LIGHTING_RAW)
        return "unknown lighting convention";
    if (!o->auto_scale && (o->scale_log2 < FXRT_NFF_SCALE_MIN || o->scale_log2 > FXRT_NFF_SCALE_MAX))
        return "scale_log2 is outside -24..16";
    return NULL;
}

static fxrt_status load(const input *in, const fxrt_nff_options *options, const fxrt_nff_arrays *arrays,
                        fxrt_scene *scene, fxrt_nff_info *info)
{
    reader r;
    fxrt_nff_options defaults;
    const char *problem = NULL;
    fxrt_status status;
    int32_t scale = 0;
    uint32_t scale_line = 0, scale_column = 0, i;

    if (!options) {
        fxrt_nff_defaults(&defaults);
        options = &defaults;
    }
    if (!scene || !arrays)
        problem = "the scene or the arrays are NULL";
    else if (in->source && !in->source->read)
        problem = "the source has no read function";
    else if (in->source && options->auto_scale && !in->source->rewind)
        problem = "the auto scale reads twice: the source needs rewind";
    else if (!in->source && !in->text && in->length)
        problem = "the text is NULL";
    else
        problem = arguments_problem(options, arrays);
    reader_init(&r, options, arrays, 1, 0);
    if (problem) {
        fxrt__nff_fail_at(&r, FAILURE(FXRT_ERR_ARGUMENT, FXRT_NFF_PROBLEM_NONE), 0, 0);
        fxrt__nff_say(&r, problem);
    }
    if (!r.failed && options->auto_scale) {
        fxrt__nff_run(&r, in);
        if (!r.failed)
            fxrt__nff_check_capacity(&r);
        if (!r.failed)
            fxrt__nff_auto_scale(&r, &scale, &scale_line, &scale_column);
        if (!r.failed && in->source && in->source->rewind(in->source->context) != 0) {
            fxrt__nff_fail_at(&r, FAILURE(FXRT_ERR_INPUT, FXRT_NFF_PROBLEM_NONE), 0, 0);
            fxrt__nff_say(&r, "the byte source cannot start again");
        }
    } else {
        scale = options->scale_log2;
    }
    if (!r.failed) {
        reader_init(&r, options, arrays, 0, scale);
        r.scale_line = scale_line;
        r.scale_column = scale_column;
        fxrt__nff_run(&r, in);
        if (!r.failed)
            fxrt__nff_check_capacity(&r);
        if (!r.failed)
            fxrt__nff_check_geometry(&r);
        if (!r.failed)
            fxrt__nff_build_scene(&r, scene);
    }
    if (r.failed && scene)
        fxrt__nff_empty_scene(scene, arrays);
    status = r.failed ? r.error.status : FXRT_OK;
    if (info) {
        /* a failed load tells its error, counts and lines, and 0 for the rest:
         * the reader made again holds those zeros (a load that did not fail
         * has an error of zeros: FXRT_OK, no problem, no position, "") */
        fxrt_nff_error error = r.error;
        fxrt_nff_counts needed = r.needed;
        info->lines = r.lex.column > 1 ? r.lex.line : r.lex.line - 1;
        if (r.failed)
            reader_init(&r, options, arrays, 0, 0);
        info->scale_log2 = r.scale;
        info->scale_line = r.scale_line;
        info->scale_column = r.scale_column;
        info->width = r.width;
        info->height = r.height;
        info->has_view = r.has_view;
        info->needed = needed;
        info->dropped = r.dropped;
        info->warning_count = r.warning_count;
        for (i = 0; i < FXRT_NFF_WARNINGS; i++)
            info->warnings[i] = r.warnings[i];
        info->error = error;
    }
    return status;
}

void fxrt_nff_defaults(fxrt_nff_options *options)
{
    options->auto_scale = 1;
    options->scale_log2 = 0;
    options->two_sided = 1;
    options->drop_degenerate = 0;
    options->small_is_error = 0;
    options->lighting = FXRT_NFF_LIGHTING_SPD;
}

fxrt_status fxrt_nff_load(const fxrt_nff_source *source, const fxrt_nff_options *options,
                          const fxrt_nff_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info)
{
    input in;
    in.source = source;
    in.text = NULL;
    in.length = 0;
    if (!source) {
        static const fxrt_nff_source none = {NULL, NULL, NULL};
        in.source = &none;
    }
    return load(&in, options, arrays, scene, info);
}

fxrt_status fxrt_nff_load_buffer(const char *text, size_t length, const fxrt_nff_options *options,
                                 const fxrt_nff_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info)
{
    input in;
    in.source = NULL;
    in.text = text;
    in.length = length;
    return load(&in, options, arrays, scene, info);
}

const char *fxrt_nff_problem_name(uint32_t problem)
{
    static const char *const names[FXRT_NFF_PROBLEMS] = {
        "", "unknown keyword", "missing numbers", "extra numbers", "malformed number",
        "end of file inside an entity", "degenerate geometry", "zero-length normal", "empty scene"};
    return problem < FXRT_NFF_PROBLEMS ? names[problem] : "unknown problem";
}
