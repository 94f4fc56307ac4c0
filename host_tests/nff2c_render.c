/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff2c_render.c - renders the scene of nff2c's C tables on the host, for
 * scripts/check_nff2c.sh to compare with `fxrt SCENE.nff` byte for byte, and
 * checks that the tree in the tables is the one fxrt builds at run time.
 *
 *     nff2c_render WIDTH HEIGHT center|corners|grid OUT.ppm
 *
 * (grid: the tables' own grid, fxrt_builtin.grid, rays per side.)  Prints the
 * render's ray counts on standard output as fxrt --stats names them
 * (primary_rays, primary_hits, shadow_rays, reflected_rays, refracted_rays).
 *
 * Built with the tables (-DNFF2C_SCENE=fxrt_builtin_NAME) and a library.  The
 * tree check rebuilds the BVH of the tables' scene with fxrt_bvh_build and
 * compares it field by field with the one in the tables (when they have one):
 * nff2c must have written every box bit for bit.  Exit status 0, or 1 with a
 * message on stderr.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "fxrt_bvh.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"

#ifndef NFF2C_SCENE
#error "build with -DNFF2C_SCENE=fxrt_builtin_NAME and nff2c's NAME.c"
#endif
extern const fxrt_builtin NFF2C_SCENE;

static int fail(const char *message)
{
    fprintf(stderr, "nff2c_render: %s: %s\n", NFF2C_SCENE.name, message);
    return 1;
}

static int file_sink(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : 1;
}

static int same_node(const fxrt_bvh_node *a, const fxrt_bvh_node *b)
{
    int k;
    for (k = 0; k < 3; k++)
        if (a->lo[k] != b->lo[k] || a->hi[k] != b->hi[k])
            return 0;
    return a->index == b->index && a->count == b->count;
}

/* 0 when the tables' tree is the run-time build's, node for node. */
static int check_tree(const fxrt_scene *tables)
{
    fxrt_scene scene = *tables;
    uint32_t n = fxrt_bvh_primitive_count(&scene), i;
    uint32_t capacity = n ? 2 * n - 1 : 1;
    fxrt_bvh_node *nodes = malloc(capacity * sizeof *nodes);
    fxrt_bvh_ref *refs = malloc((n ? n : 1) * sizeof *refs);
    fxrt_bvh built;
    const fxrt_bvh *given = tables->bvh;
    int bad = 0;
    if (!nodes || !refs) {
        free(nodes);
        free(refs);
        return fail("out of memory");
    }
    scene.bvh = NULL;
    if (fxrt_bvh_build(&built, &scene, nodes, capacity, refs, n) != FXRT_OK)
        bad = fail("fxrt_bvh_build failed on the tables' scene");
    else if (!given) {
        /* no tree in the tables: --no-bvh, no bounded primitive, or not the fixed build */
        if (FXRT_NUMBER == FXRT_NUMBER_FIXED && built.node_count)
            fprintf(stderr, "nff2c_render: %s: the tables have no tree (--no-bvh?)\n", NFF2C_SCENE.name);
    } else if (given->node_count != built.node_count || given->ref_count != built.ref_count ||
               given->depth != built.depth) {
        bad = fail("the tables' tree differs in size or depth from the run-time build");
    } else {
        for (i = 0; i < built.node_count && !bad; i++)
            if (!same_node(&given->nodes[i], &built.nodes[i]))
                bad = fail("a node of the tables' tree differs from the run-time build");
        for (i = 0; i < built.ref_count && !bad; i++)
            if (given->refs[i].index != built.refs[i].index || given->refs[i].kind != built.refs[i].kind)
                bad = fail("a reference of the tables' tree differs from the run-time build");
    }
    free(nodes);
    free(refs);
    return bad;
}

int main(int argc, char **argv)
{
    fxrt_scene scene;
    fxrt_render_options options;
    fxrt_ppm ppm;
    fxrt_row_output rows;
    fxrt_status status;
    fxrt_stats stats;
    void *workspace;
    size_t size;
    FILE *out;
    long w, h;
    uint8_t sampling = 0;

    if (argc != 5 || (w = strtol(argv[1], NULL, 10)) < 1 || (h = strtol(argv[2], NULL, 10)) < 1 ||
        w > (long)FXRT_MAX_IMAGE_SIZE || h > (long)FXRT_MAX_IMAGE_SIZE ||
        fxrt_sampling_from_name(argv[3], &sampling) != FXRT_OK || sampling == FXRT_SAMPLING_ADAPTIVE) {
        fprintf(stderr, "usage: nff2c_render WIDTH HEIGHT center|corners|grid OUT.ppm\n");
        return 1;
    }
    if (fxrt_builtin_load(&NFF2C_SCENE, &scene, NULL, &options) != FXRT_OK)
        return fail("cannot load the scene");
    if (check_tree(&scene))
        return 1;
    options.width = (uint32_t)w;
    options.height = (uint32_t)h;
    options.row_begin = 0;
    options.row_end = options.height;
    options.sampling = sampling;
    size = fxrt_render_workspace_size(&options);
    workspace = malloc(size);
    if (!workspace)
        return fail("out of memory");
    out = fopen(argv[4], "wb");
    if (!out) { /* freed on every exit: check_nff2c.sh runs this under LeakSanitizer too */
        free(workspace);
        return fail("cannot create the output file");
    }
    rows.sink = fxrt_ppm_row;
    rows.context = &ppm;
    status = fxrt_ppm_begin(&ppm, file_sink, out, options.width, options.height, 0);
    memset(&stats, 0, sizeof stats);
    if (status == FXRT_OK)
        status = fxrt_render(&scene, &options, workspace, size, &rows, &stats);
    free(workspace);
    if (fclose(out) != 0 || status != FXRT_OK)
        return fail(status != FXRT_OK ? fxrt_status_text(status) : "cannot write the output file");
    printf("primary_rays: %llu\nprimary_hits: %llu\nshadow_rays: %llu\nreflected_rays: %llu\nrefracted_rays: %llu\n",
           (unsigned long long)stats.primary_rays, (unsigned long long)stats.primary_hits,
           (unsigned long long)stats.shadow_rays, (unsigned long long)stats.reflected_rays,
           (unsigned long long)stats.refracted_rays);
    return 0;
}
