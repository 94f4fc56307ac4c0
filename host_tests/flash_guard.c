/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* flash_guard.c - renders nff2c's tables of a scene with the library built as
 * host_tests/configs/fxrt_config_flash.h says (FXRT_SCENE_IN_FLASH 1), after
 * scrambling every FXRT_FLASH table: the image equals the desktop's only when
 * the library reads those tables through the accessors alone, as it must on a
 * Harvard core (scripts/check_flash.sh).  Prints how many reads each accessor
 * served.
 *
 *     flash_guard WIDTH HEIGHT OUT.ppm   (built with -DNFF2C_SCENE=fxrt_builtin_NAME)
 */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"

#ifndef NFF2C_SCENE
#error "build with -DNFF2C_SCENE=fxrt_builtin_NAME and nff2c's NAME.c"
#endif
extern const fxrt_builtin NFF2C_SCENE;

/* the section's bounds, from the linker */
extern const unsigned char __start_fxrt_flash[], __stop_fxrt_flash[];

#define SCRAMBLE 0x5Au
static unsigned long reads[4];

void *fxrt_guard_copy(void *d, const void *s, size_t n)
{
    const unsigned char *from = s;
    unsigned char *to = d;
    size_t i;
    if (from < __start_fxrt_flash || from + n > __stop_fxrt_flash) {
        fprintf(stderr, "flash_guard: a flash read outside the flash tables\n");
        exit(1);
    }
    for (i = 0; i < n; i++)
        to[i] = (unsigned char)(from[i] ^ SCRAMBLE);
    reads[3]++;
    return d;
}

/* a read of one value: counted by its accessor, kind 0 to 2 */
static void counted(void *d, const void *s, size_t n, int kind)
{
    fxrt_guard_copy(d, s, n);
    reads[kind]++;
}
uint8_t fxrt_guard_u8(const void *p) { uint8_t v; counted(&v, p, sizeof v, 0); return v; }
uint16_t fxrt_guard_u16(const void *p) { uint16_t v; counted(&v, p, sizeof v, 1); return v; }
uint32_t fxrt_guard_u32(const void *p) { uint32_t v; counted(&v, p, sizeof v, 2); return v; }

/* XORs the section in place: writable for the moment (whole pages around it). */
static int scramble(void)
{
    uintptr_t page = (uintptr_t)sysconf(_SC_PAGESIZE);
    uintptr_t lo = (uintptr_t)__start_fxrt_flash & ~(page - 1);
    uintptr_t hi = ((uintptr_t)__stop_fxrt_flash + page - 1) & ~(page - 1);
    unsigned char *p;
    if (mprotect((void *)lo, hi - lo, PROT_READ | PROT_WRITE) != 0)
        return 1;
    for (p = (unsigned char *)(uintptr_t)__start_fxrt_flash; p < __stop_fxrt_flash; p++)
        *p ^= SCRAMBLE;
    return mprotect((void *)lo, hi - lo, PROT_READ) != 0;
}

static int file_sink(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : 1;
}

int main(int argc, char **argv)
{
    fxrt_scene scene;
    fxrt_render_options options;
    fxrt_row_output rows;
    fxrt_ppm ppm;
    uint8_t *workspace;
    FILE *out;
    int failed;
    if (argc != 4) {
        fprintf(stderr, "usage: flash_guard WIDTH HEIGHT OUT.ppm\n");
        return 2;
    }
    if (fxrt_builtin_load(&NFF2C_SCENE, &scene, NULL, &options) != FXRT_OK)
        return fprintf(stderr, "flash_guard: cannot load the scene\n"), 1;
    options.width = (uint32_t)atoi(argv[1]);
    options.height = (uint32_t)atoi(argv[2]);
    if (scramble() != 0)
        return fprintf(stderr, "flash_guard: cannot scramble the tables\n"), 1;
    workspace = malloc(FXRT_RENDER_WORKSPACE(options.width));
    out = fopen(argv[3], "wb");
    if (!workspace || !out)
        return fprintf(stderr, "flash_guard: no memory or no %s\n", argv[3]), 1;
    failed = fxrt_ppm_begin(&ppm, file_sink, out, options.width, options.height, 0) != FXRT_OK;
    rows.sink = fxrt_ppm_row;
    rows.context = &ppm;
    failed = failed || fxrt_render(&scene, &options, workspace, FXRT_RENDER_WORKSPACE(options.width), &rows,
                                   NULL) != FXRT_OK;
    failed = fclose(out) != 0 || failed;
    free(workspace);
    if (failed)
        return fprintf(stderr, "flash_guard: the render failed\n"), 1;
    printf("reads: u8 %lu, u16 %lu, u32 %lu, copies %lu\n", reads[0], reads[1], reads[2],
           reads[3] - reads[0] - reads[1] - reads[2]);
    return 0;
}
