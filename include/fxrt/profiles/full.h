/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt/profiles/full.h - every part of the tracer: the defaults of the parts in
 * fxrt_options.h (and its depth) written out, as a configuration header for
 * -DFXRT_CONFIG_FILE='"fxrt/profiles/full.h"' (include/ on the include path).
 * A build with it is the default build, byte for byte.
 *
 * It keeps: spheres, planes, polygons, patches, cones and the BVH; the checker
 * pattern, exact and Schlick Fresnel terms, gloss, Lambert-Beer absorption,
 * dispersion; point, on-sphere and area lights; every camera kind (pin-hole,
 * orthographic, fisheye, dome, panorama, cylinder) and the thin lens; the
 * ray-tree recorder, the statistics and the NFF reader's `#fxrt` directives;
 * a ray tree 5 deep (the SPD test procedure's depth).  A start for a
 * configuration of your own: anything defined before this header wins. */
#ifndef FXRT_PROFILE_FULL_H
#define FXRT_PROFILE_FULL_H

/* primitives */
#ifndef FXRT_SPHERES
#define FXRT_SPHERES 1
#endif
#ifndef FXRT_PLANES
#define FXRT_PLANES 1
#endif
#ifndef FXRT_POLYGONS
#define FXRT_POLYGONS 1
#endif
#ifndef FXRT_PATCHES
#define FXRT_PATCHES 1
#endif
#ifndef FXRT_CONES
#define FXRT_CONES 1
#endif
#ifndef FXRT_BVH
#define FXRT_BVH 1
#endif

/* materials and lights */
#ifndef FXRT_PATTERNS
#define FXRT_PATTERNS 1
#endif
#ifndef FXRT_SCHLICK_FRESNEL
#define FXRT_SCHLICK_FRESNEL 1
#endif
#ifndef FXRT_EXACT_FRESNEL
#define FXRT_EXACT_FRESNEL 1
#endif
#ifndef FXRT_GLOSS
#define FXRT_GLOSS 1
#endif
#ifndef FXRT_BEER_LAMBERT
#define FXRT_BEER_LAMBERT 1
#endif
#ifndef FXRT_DISPERSION
#define FXRT_DISPERSION 1
#endif
#ifndef FXRT_AREA_LIGHTS
#define FXRT_AREA_LIGHTS 1
#endif

/* the cameras (bit macros from fxrt_options.h) */
#ifndef FXRT_CAMERA_MASK
#define FXRT_CAMERA_MASK FXRT_CAMERA_MASK_ALL
#endif
#ifndef FXRT_LENS
#define FXRT_LENS 1
#endif

/* the sampling modes */
#ifndef FXRT_SAMPLING_MASK
#define FXRT_SAMPLING_MASK FXRT_SAMPLING_MASK_ALL
#endif

/* the deepest ray tree: the SPD test procedure's depth */
#ifndef FXRT_MAX_DEPTH
#define FXRT_MAX_DEPTH 5
#endif

/* the render path's stack budget (scripts/stack_report.sh --check) */
#ifndef FXRT_STACK_BUDGET
#define FXRT_STACK_BUDGET 4608
#endif

/* what a program may ask for at run time */
#ifndef FXRT_RAY_TREE
#define FXRT_RAY_TREE 1
#endif
#ifndef FXRT_STATS
#define FXRT_STATS 1
#endif
#ifndef FXRT_NFF_DIRECTIVES
#define FXRT_NFF_DIRECTIVES 1
#endif
#ifndef FXRT_TEXT
#define FXRT_TEXT 1
#endif

#endif /* FXRT_PROFILE_FULL_H */
