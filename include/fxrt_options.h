/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_options.h - every compile-time option of fxrt, with its default.
 *
 * To change an option, either pass -DNAME=VALUE or write a header of your own and
 * name it with -DFXRT_CONFIG_FILE='"my_fxrt_config.h"'; it is included first, so
 * anything it defines wins over the defaults below.  Every option carries a value
 * (0/1/N) and is tested with #if, so a build with -Wundef -Werror catches a
 * misspelled option.  Defaults suit the small target: a board with 16 KB of RAM.
 * Impossible values stop the build in the one validation block at the end.
 */
#ifndef FXRT_OPTIONS_H
#define FXRT_OPTIONS_H

/* The bits of the masks FXRT_CAMERA_MASK and FXRT_SAMPLING_MASK (below): 1 << enum
 * fxrt_camera_kind, 1 << enum fxrt_sampling.  Defined before the configuration
 * header is read, so that it can use them. */
#define FXRT_CAMERA_BIT_PINHOLE 0x01
#define FXRT_CAMERA_BIT_ORTHO 0x02
#define FXRT_CAMERA_BIT_FISHEYE 0x04
#define FXRT_CAMERA_BIT_DOME 0x08
#define FXRT_CAMERA_BIT_PANORAMA 0x10
#define FXRT_CAMERA_BIT_CYLINDER 0x20
#define FXRT_CAMERA_MASK_ALL 0x3F
#define FXRT_SAMPLING_BIT_CENTER 0x01
#define FXRT_SAMPLING_BIT_CORNERS 0x02
#define FXRT_SAMPLING_BIT_GRID 0x04
#define FXRT_SAMPLING_BIT_ADAPTIVE 0x08
#define FXRT_SAMPLING_MASK_ALL 0x0F

#if defined(FXRT_CONFIG_FILE)
#include FXRT_CONFIG_FILE
#endif

#include <stdint.h>

/* The three number types one source builds in. */
#define FXRT_NUMBER_FIXED 0  /* Q16.16 in int32_t, int64_t intermediates, no floating point */
#define FXRT_NUMBER_FLOAT 1  /* what a user would write instead: soft-float on an MCU */
#define FXRT_NUMBER_DOUBLE 2 /* the accuracy reference for the fixed build */

/* The scalar type of the tracer.  Fixed point unless you have a reason. */
#if !defined(FXRT_NUMBER)
#define FXRT_NUMBER FXRT_NUMBER_FIXED
#endif

/* Fixed multiply through four 16x16->32 products instead of one 32x32->64 product.
 * Cores without a long multiply (Cortex-M0/M0+/M23: no SMULL) pay ~51 instructions
 * for libgcc's __aeabi_lmul; the split product costs ~36.  Same results either way. */
#if !defined(FXRT_MUL_SPLIT)
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define FXRT_MUL_SPLIT 1
#else
#define FXRT_MUL_SPLIT 0
#endif
#endif

/* Fixed divide with the C compiler's 64-bit '/' (1), or by two-digit long division
 * built on 32/32-bit divides (0).  A 64-bit host divides 64 bits in hardware; a
 * 32-bit core would call a ~500-instruction library routine for it.  Same results
 * either way: both are correctly rounded. */
#if !defined(FXRT_DIV_WIDE)
#if UINTPTR_MAX > 0xFFFFFFFFu
#define FXRT_DIV_WIDE 1
#else
#define FXRT_DIV_WIDE 0
#endif
#endif

/* Square roots from multiplies only (1), or with 32/32-bit divides (0).  Cores
 * without a divide instruction (Cortex-M0/M0+) would call libgcc's __aeabi_uidiv
 * (~40 instructions) for each; cores with one divide faster than the reciprocal
 * square root takes.  Same results either way: both are settled exactly. */
#if !defined(FXRT_DIVIDE_FREE)
#if defined(__ARM_ARCH_6M__)
#define FXRT_DIVIDE_FREE 1
#else
#define FXRT_DIVIDE_FREE 0
#endif
#endif

/* The deepest ray tree a render may ask for (the eye ray is depth 1).  The
 * explicit trace stack holds FXRT_TRACE_STACK (fxrt_render.h) pending rays of
 * 44 bytes each, and 4 bytes each of the recorder's parent numbers, on the C
 * stack of fxrt_trace: 5 gives the SPD's depth; with dispersion 11 rays, 528
 * bytes (without, 6 rays, 288 bytes). */
#if !defined(FXRT_MAX_DEPTH)
#define FXRT_MAX_DEPTH 5
#endif

/* Dispersion (fxrt_material.abbe): 0 removes it, and the trace stack's room for
 * the FXRT_BANDS - 1 more rays a split leaves pending; a material with an Abbe
 * number above 0 is then refused, as a feature switch's part is (below). */
#if !defined(FXRT_DISPERSION)
#define FXRT_DISPERSION 1
#endif

/* Count rays by kind and intersection tests (struct fxrt_stats).  0 removes the
 * counting code entirely. */
#if !defined(FXRT_STATS)
#define FXRT_STATS 1
#endif

/* Record the ray tree of a pixel when asked to (fxrt_ray_tree.h: fxrt_trace's
 * tree, fxrt_trace_pixel).  Unasked, recording costs a test of a null pointer
 * per ray and light (about 1% of a render on Cortex-M0 and M3); 0 removes the
 * code, and fxrt_trace and fxrt_trace_pixel then record nothing. */
#if !defined(FXRT_RAY_TREE)
#define FXRT_RAY_TREE 1
#endif

/* Feature switches: 1 compiles a part of the tracer in, 0 leaves its code out
 * of the library to save flash.  The types and struct layouts stay the same in
 * every build, so one scene can be checked against any of them, and a scene
 * that needs a part a build leaves out is refused, never drawn without it:
 * fxrt_scene_check and fxrt_scene_prepare return FXRT_ERR_FEATURE and name the
 * part (a primitive kind's first entry; the scene itself for a BVH), the NFF
 * reader FXRT_ERR_FEATURE at the keyword.  The functions of a part left out
 * stay declared and do nothing (fxrt_intersect.h, fxrt_bvh.h say what each
 * answers).  One switch per kind of primitive: */
#if !defined(FXRT_SPHERES)
#define FXRT_SPHERES 1
#endif
#if !defined(FXRT_PLANES)
#define FXRT_PLANES 1
#endif
#if !defined(FXRT_POLYGONS)
#define FXRT_POLYGONS 1
#endif
#if !defined(FXRT_PATCHES)
#define FXRT_PATCHES 1
#endif
#if !defined(FXRT_CONES)
#define FXRT_CONES 1
#endif
/* The bounding volume hierarchy (fxrt_bvh.h): 0 leaves out its build and
 * traversal; every primitive is then tested in turn, as with scene->bvh NULL
 * (the same answers, slower for many primitives). */
#if !defined(FXRT_BVH)
#define FXRT_BVH 1
#endif
/* The parts of materials and lights: the checker pattern (fxrt_material's
 * pattern, pattern_scale, color2), Lambert-Beer absorption inside transmitting
 * materials (absorption) and the area lights, shapes FXRT_LIGHT_SPHERE and
 * FXRT_LIGHT_RECT with their stratified shadow rays.  A material or light that
 * asks for one a build leaves out is refused at its index. */
#if !defined(FXRT_PATTERNS)
#define FXRT_PATTERNS 1
#endif
#if !defined(FXRT_BEER_LAMBERT)
#define FXRT_BEER_LAMBERT 1
#endif
#if !defined(FXRT_AREA_LIGHTS)
#define FXRT_AREA_LIGHTS 1
#endif
/* Shading and the lens: glossy reflection (fxrt_material's gloss above 0), the
 * thin lens of a pin-hole camera (lens_radius above 0; fxrt_view_lens_ray then
 * gives the pin-hole ray), and each of the two Fresnel modes of fxrt_material's
 * fresnel (both at 0: no Fresnel code at all; the switches are named apart from
 * enum fxrt_fresnel's FXRT_FRESNEL_EXACT and FXRT_FRESNEL_SCHLICK).  A material,
 * or the camera, that asks for one a build leaves out is refused; the NFF reader
 * refuses '#fxrt gloss' and '#fxrt lens' at their word.  FXRT_NFF_DIRECTIVES 0
 * leaves out the reader's #fxrt directives (fxrt_nff.h): it refuses a directive
 * line at its '#', and ordinary comments stay comments. */
#if !defined(FXRT_GLOSS)
#define FXRT_GLOSS 1
#endif
#if !defined(FXRT_LENS)
#define FXRT_LENS 1
#endif
#if !defined(FXRT_EXACT_FRESNEL)
#define FXRT_EXACT_FRESNEL 1
#endif
#if !defined(FXRT_SCHLICK_FRESNEL)
#define FXRT_SCHLICK_FRESNEL 1
#endif
#if !defined(FXRT_NFF_DIRECTIVES)
#define FXRT_NFF_DIRECTIVES 1
#endif
/* Text read into values: fx_parse, fxrt_status_from_text and the *_from_name
 * functions (a desktop program's command line).  0 leaves their code out: each
 * then returns FXRT_ERR_FEATURE (fx_parse with *consumed 0).  The names of
 * values (fxrt_status_text, the *_name functions) and the NFF reader stay. */
#if !defined(FXRT_TEXT)
#define FXRT_TEXT 1
#endif

/* The camera kinds and sampling modes a build has, as masks of the bits above
 * (e.g. FXRT_CAMERA_BIT_PINHOLE | FXRT_CAMERA_BIT_ORTHO): the code of the others
 * is left out.  A scene whose camera is of a kind left out is refused by
 * fxrt_scene_check and fxrt_scene_prepare (FXRT_ERR_FEATURE, the camera part)
 * and by fxrt_view_setup; a sampling mode left out by fxrt_render and
 * fxrt_trace_pixel (FXRT_ERR_FEATURE).  FXRT_HAS_CAMERA(kind) and
 * FXRT_HAS_SAMPLING(mode) say whether the build has a kind or mode of the enum
 * (only for values of it: a shift by more would be undefined); constant 1 in a
 * build with all, so that the tests cost nothing there. */
#if !defined(FXRT_CAMERA_MASK)
#define FXRT_CAMERA_MASK FXRT_CAMERA_MASK_ALL
#endif
#if !defined(FXRT_SAMPLING_MASK)
#define FXRT_SAMPLING_MASK FXRT_SAMPLING_MASK_ALL
#endif
#define FXRT_HAS_CAMERA(kind) (FXRT_CAMERA_MASK == FXRT_CAMERA_MASK_ALL || ((FXRT_CAMERA_MASK >> (kind)) & 1))
#define FXRT_HAS_SAMPLING(mode) (FXRT_SAMPLING_MASK == FXRT_SAMPLING_MASK_ALL || ((FXRT_SAMPLING_MASK >> (mode)) & 1))

/* The most stack, in bytes, the render path (fxrt_render and everything it
 * calls) may take on any of the board CPUs, as GCC's call graph with stack
 * usage gives it (scripts/stack_report.sh --check, run by make test, fails
 * beyond it, and on any recursion or dynamic stack frame).  A budget for the
 * library, not an option of it: a board's stack must hold this plus its own.
 * The deepest frames are fxrt_trace's (its explicit stack of pending rays,
 * including one per wavelength band of dispersion), the local shading's (the
 * area lights' sampling) and the sampler's; docs/BOARDS.md gives each CPU's
 * figure.  The budget leaves about 200 bytes of headroom on the deepest, M0. */
#if !defined(FXRT_STACK_BUDGET)
#define FXRT_STACK_BUDGET 4608
#endif

/* Bytes the NFF reader asks its byte source for at a time; they live in the
 * reader's frame on the C stack.  Larger chunks mean fewer calls of the source. */
#if !defined(FXRT_NFF_CHUNK)
#define FXRT_NFF_CHUNK 64
#endif

/* Scene arrays (fxrt_scene's materials, primitives, vertices, lights, fits and
 * BVH) in program memory: 1 makes the render path (fxrt_render,
 * fxrt_trace_pixel, fxrt_trace, fxrt_scene_hit, fxrt_scene_blocked) read them
 * only through fxrt_flash.h's accessors, as a local copy of each entry it
 * looks at, so that they may be FXRT_FLASH tables (tools/nff2c writes them so).
 * Such a scene must come prepared, with its fits (nff2c's tables do):
 * fxrt_scene_check, fxrt_scene_prepare, fxrt_bvh_build and the NFF reader
 * read and write scene arrays in RAM only.  The fxrt_scene itself and the
 * struct fxrt_bvh it points at stay in RAM.  0: plain reads, the code of a
 * build without this option. */
#if !defined(FXRT_SCENE_IN_FLASH)
#define FXRT_SCENE_IN_FLASH 0
#endif

/* Always inline the small arithmetic helpers of fxrt_real.h and fxrt_vec.h
 * (where the compiler allows it): at -Os gcc would otherwise call an
 * out-of-line copy of fx_mul for every product, 20% of a render on Cortex-M3 and
 * 44% on RV32.  Off by default on the cores of FXRT_MUL_SPLIT (Cortex-M0), whose
 * products are calls anyway and whose flash is small: there it gains 4% for 12 KB. */
#if !defined(FXRT_FORCE_INLINE)
#define FXRT_FORCE_INLINE (!FXRT_MUL_SPLIT)
#endif
/* The sphere test's pretest in 16-bit values and 32-bit products
 * (src/intersect_sphere_plane.c), before its exact test's 64-bit products: on
 * by default where those are split (FXRT_MUL_SPLIT, Cortex-M0), where it takes
 * 3% to 4% of a render's instructions away for 192 bytes; elsewhere a 64-bit
 * product is one instruction and the pretest costs more than it saves.  The
 * images are the same either way. */
#if !defined(FXRT_SPHERE_PRETEST)
#define FXRT_SPHERE_PRETEST FXRT_MUL_SPLIT
#endif
/* ---- validation: the one place that refuses impossible configurations ---- */

#if FXRT_NUMBER != FXRT_NUMBER_FIXED && FXRT_NUMBER != FXRT_NUMBER_FLOAT && \
    FXRT_NUMBER != FXRT_NUMBER_DOUBLE
#error "FXRT_NUMBER must be FXRT_NUMBER_FIXED, FXRT_NUMBER_FLOAT or FXRT_NUMBER_DOUBLE"
#endif
#if FXRT_MUL_SPLIT != 0 && FXRT_MUL_SPLIT != 1
#error "FXRT_MUL_SPLIT must be 0 or 1"
#endif
#if FXRT_DIV_WIDE != 0 && FXRT_DIV_WIDE != 1
#error "FXRT_DIV_WIDE must be 0 or 1"
#endif
#if FXRT_DIVIDE_FREE != 0 && FXRT_DIVIDE_FREE != 1
#error "FXRT_DIVIDE_FREE must be 0 or 1"
#endif
#if FXRT_FORCE_INLINE != 0 && FXRT_FORCE_INLINE != 1
#error "FXRT_FORCE_INLINE must be 0 or 1"
#endif
#if FXRT_MAX_DEPTH < 1 || FXRT_MAX_DEPTH > 64
#error "FXRT_MAX_DEPTH must be between 1 and 64"
#endif
#if FXRT_DISPERSION != 0 && FXRT_DISPERSION != 1
#error "FXRT_DISPERSION must be 0 or 1"
#endif
#if FXRT_RAY_TREE != 0 && FXRT_RAY_TREE != 1
#error "FXRT_RAY_TREE must be 0 or 1"
#endif
#if FXRT_STATS != 0 && FXRT_STATS != 1
#error "FXRT_STATS must be 0 or 1"
#endif
#if FXRT_SPHERES != 0 && FXRT_SPHERES != 1
#error "FXRT_SPHERES must be 0 or 1"
#endif
#if FXRT_PLANES != 0 && FXRT_PLANES != 1
#error "FXRT_PLANES must be 0 or 1"
#endif
#if FXRT_POLYGONS != 0 && FXRT_POLYGONS != 1
#error "FXRT_POLYGONS must be 0 or 1"
#endif
#if FXRT_PATCHES != 0 && FXRT_PATCHES != 1
#error "FXRT_PATCHES must be 0 or 1"
#endif
#if FXRT_CONES != 0 && FXRT_CONES != 1
#error "FXRT_CONES must be 0 or 1"
#endif
#if FXRT_BVH != 0 && FXRT_BVH != 1
#error "FXRT_BVH must be 0 or 1"
#endif
#if FXRT_PATTERNS != 0 && FXRT_PATTERNS != 1
#error "FXRT_PATTERNS must be 0 or 1"
#endif
#if FXRT_BEER_LAMBERT != 0 && FXRT_BEER_LAMBERT != 1
#error "FXRT_BEER_LAMBERT must be 0 or 1"
#endif
#if FXRT_AREA_LIGHTS != 0 && FXRT_AREA_LIGHTS != 1
#error "FXRT_AREA_LIGHTS must be 0 or 1"
#endif
#if FXRT_CAMERA_MASK < 1 || FXRT_CAMERA_MASK > FXRT_CAMERA_MASK_ALL
#error "FXRT_CAMERA_MASK must be a nonzero mask of FXRT_CAMERA_BIT_* bits"
#endif
#if FXRT_SAMPLING_MASK < 1 || FXRT_SAMPLING_MASK > FXRT_SAMPLING_MASK_ALL
#error "FXRT_SAMPLING_MASK must be a nonzero mask of FXRT_SAMPLING_BIT_* bits"
#endif
#if FXRT_GLOSS != 0 && FXRT_GLOSS != 1
#error "FXRT_GLOSS must be 0 or 1"
#endif
#if FXRT_LENS != 0 && FXRT_LENS != 1
#error "FXRT_LENS must be 0 or 1"
#endif
#if FXRT_EXACT_FRESNEL != 0 && FXRT_EXACT_FRESNEL != 1
#error "FXRT_EXACT_FRESNEL must be 0 or 1"
#endif
#if FXRT_SCHLICK_FRESNEL != 0 && FXRT_SCHLICK_FRESNEL != 1
#error "FXRT_SCHLICK_FRESNEL must be 0 or 1"
#endif
#if FXRT_NFF_DIRECTIVES != 0 && FXRT_NFF_DIRECTIVES != 1
#error "FXRT_NFF_DIRECTIVES must be 0 or 1"
#endif
#if FXRT_TEXT != 0 && FXRT_TEXT != 1
#error "FXRT_TEXT must be 0 or 1"
#endif
#if FXRT_SCENE_IN_FLASH != 0 && FXRT_SCENE_IN_FLASH != 1
#error "FXRT_SCENE_IN_FLASH must be 0 or 1"
#endif
#if FXRT_SPHERE_PRETEST != 0 && FXRT_SPHERE_PRETEST != 1
#error "FXRT_SPHERE_PRETEST must be 0 or 1"
#endif
#if FXRT_NFF_CHUNK < 1 || FXRT_NFF_CHUNK > 65536
#error "FXRT_NFF_CHUNK must be between 1 and 65536"
#endif
/* Fixed-point rounding relies on >> of a negative value being an arithmetic shift.
 * C99 leaves that implementation-defined (not undefined); gcc and clang define it
 * as arithmetic.  Refuse a compiler that does otherwise rather than round wrongly. */
#if (-1 >> 1) != -1
#error "fxrt needs an arithmetic right shift of negative integers"
#endif

/* The options that change the library's results or types, as one number: a
 * program can compare fxrt_build_options() (what the library was built with)
 * with FXRT_BUILD_OPTIONS (what the program was built with). */
#define FXRT_BUILD_OPTIONS_MUL_SPLIT 0x10u
#define FXRT_BUILD_OPTIONS_DIV_WIDE 0x20u
#define FXRT_BUILD_OPTIONS                                                                     \
    ((uint32_t)FXRT_NUMBER | (FXRT_MUL_SPLIT ? FXRT_BUILD_OPTIONS_MUL_SPLIT : 0u) |              \
     (FXRT_DIV_WIDE ? FXRT_BUILD_OPTIONS_DIV_WIDE : 0u))

/* FX_INLINE: how the helpers are declared, from FXRT_FORCE_INLINE */
#if FXRT_FORCE_INLINE && (defined(__GNUC__) || defined(__clang__))
#define FX_INLINE static inline __attribute__((always_inline))
#else
#define FX_INLINE static inline
#endif

/* FXRT_FLASH and its accessors: the configuration header's, or plain reads */
#include "fxrt_flash.h"

#endif /* FXRT_OPTIONS_H */
