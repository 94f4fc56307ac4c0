/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt/profiles/tiny.h - the smallest useful tracer: a configuration header for
 * -DFXRT_CONFIG_FILE='"fxrt/profiles/tiny.h"' (include/ on the include path),
 * for the library and every program that includes fxrt's headers.
 *
 * It keeps: spheres and infinite planes, the checker pattern, point lights
 * (hard shadows), mirror reflection and refraction with Schlick's Fresnel
 * term, the pin-hole camera, centre sampling, the NFF reader's standard
 * keywords, and a ray tree 4 deep.  It leaves out polygons, patches, cones,
 * the BVH, exact Fresnel terms, gloss, the thin lens, dispersion, Lambert-Beer
 * absorption, area lights, the other cameras and sampling modes, the ray-tree
 * recorder, the statistics, the reader's `#fxrt` directives and the reading of
 * text into values (fx_parse, the *_from_name functions).  A scene that
 * asks for a part left out is refused (FXRT_ERR_FEATURE), never drawn without
 * it.  The built-in scene `tiny` (scenes/tiny.c) is what this profile can
 * draw, and it draws it with the full build's bytes.
 *
 * It sets what it changes, then includes full.h for the rest, so every
 * option has a value here and a build with this profile does not change when
 * a default of fxrt_options.h does.  Anything defined before this header
 * wins: it only sets what is still undefined. */
#ifndef FXRT_PROFILE_TINY_H
#define FXRT_PROFILE_TINY_H

/* primitives: spheres and planes stay (full.h) */
#ifndef FXRT_POLYGONS
#define FXRT_POLYGONS 0
#endif
#ifndef FXRT_PATCHES
#define FXRT_PATCHES 0
#endif
#ifndef FXRT_CONES
#define FXRT_CONES 0
#endif
#ifndef FXRT_BVH
#define FXRT_BVH 0
#endif

/* materials and lights: the checker pattern and Schlick's term stay */
#ifndef FXRT_EXACT_FRESNEL
#define FXRT_EXACT_FRESNEL 0
#endif
#ifndef FXRT_GLOSS
#define FXRT_GLOSS 0
#endif
#ifndef FXRT_BEER_LAMBERT
#define FXRT_BEER_LAMBERT 0
#endif
#ifndef FXRT_DISPERSION
#define FXRT_DISPERSION 0
#endif
#ifndef FXRT_AREA_LIGHTS
#define FXRT_AREA_LIGHTS 0
#endif

/* the camera: the mask's bit macros come from fxrt_options.h,
 * which defines them before it includes this header */
#ifndef FXRT_CAMERA_MASK
#define FXRT_CAMERA_MASK FXRT_CAMERA_BIT_PINHOLE
#endif
#ifndef FXRT_LENS
#define FXRT_LENS 0
#endif

/* one ray through each pixel's centre */
#ifndef FXRT_SAMPLING_MASK
#define FXRT_SAMPLING_MASK FXRT_SAMPLING_BIT_CENTER
#endif

/* The deepest ray tree: 4 is the eye ray, its way into a glass ball, out of
 * it, and what is seen through it (the floor, lit or in shadow), and a mirror
 * ball's view of the floor or the other balls' surfaces.  A glass ball seen in
 * the mirror is cut at its back face; the built-in `tiny` asks for this depth.
 * The trace stack holds 5 pending rays (220 bytes on the C stack). */
#ifndef FXRT_MAX_DEPTH
#define FXRT_MAX_DEPTH 4
#endif

/* The render path's stack on the deepest CPU (scripts/stack_report.sh --check
 * --profile tiny fails beyond it): 2 KB, for parts with 4 to 8 KB of RAM. */
#ifndef FXRT_STACK_BUDGET
#define FXRT_STACK_BUDGET 2048
#endif

/* what a program may ask for at run time */
#ifndef FXRT_RAY_TREE
#define FXRT_RAY_TREE 0
#endif
#ifndef FXRT_STATS
#define FXRT_STATS 0
#endif
#ifndef FXRT_NFF_DIRECTIVES
#define FXRT_NFF_DIRECTIVES 0
#endif
/* no text read into values (fx_parse, the *_from_name functions): a desktop
 * program's command line; the names of values stay */
#ifndef FXRT_TEXT
#define FXRT_TEXT 0
#endif

/* every part not named above, as the full profile has it */
#include "full.h"

#endif /* FXRT_PROFILE_TINY_H */
