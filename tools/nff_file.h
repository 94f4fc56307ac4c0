/* nff_file.h - an NFF file read into heap arrays, for the desktop programs
 * (fxrt and nff2c).  The library allocates nothing; these tools size the arrays
 * by a first load with no room, which reports what the file needs. */
#ifndef NFF_FILE_H
#define NFF_FILE_H

#include <stddef.h>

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
 * (NFF.md: 512x512, rays through pixel corners, depth 5, no adaptive cut-off). */
void nff_file_render_options(const fxrt_nff_info *info, int spd, fxrt_render_options *options);

void nff_file_free(nff_file_arrays *arrays);

#endif
