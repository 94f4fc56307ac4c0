/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt.h - the public API of fxrt, a Whitted ray tracer in portable C99 that
 * computes with fixed-point integers only: every public header of the library.
 *
 *   fxrt_options.h    compile-time options and their defaults
 *   fxrt_flash.h      constant tables in program memory: FXRT_FLASH, its accessors
 *   fxrt_version.h    FXRT_VERSION and its parts; what the library was built as
 *   fxrt_status.h     fxrt_status: errors are values
 *   fxrt_real.h       fx_real, the number type (fixed Q16.16, float or double)
 *   fxrt_vec.h        fx_vec3, 3-vectors of fx_real
 *   fxrt_scene.h      materials, primitives, lights, camera: a scene; check, prepare
 *   fxrt_ray.h        fxrt_ray
 *   fxrt_intersect.h  a ray against one primitive or a prepared scene
 *   fxrt_bvh.h        a bounding volume hierarchy over a scene
 *   fxrt_camera.h     views: eye rays through the points of an image
 *   fxrt_path.h       camera paths for films: an orbit, keyframes
 *   fxrt_ray_tree.h   the rays of one pixel, recorded, and as text
 *   fxrt_trace.h      the colour seen along one eye ray (the ray tree)
 *   fxrt_render.h     an image, a row at a time, to a callback
 *   fxrt_ppm.h        a PPM writer through a byte sink
 *   fxrt_pixels.h     rows in display formats (RGB565, grey, 1-bit), strips to flush
 *   fxrt_nff.h        reading NFF scenes into the caller's arrays
 *
 * Not included: fxrt_builtin.h, the built-in scenes (scenes/), which are built
 * on this API as any scene of a program is; include it to use them.
 * Names with a double underscore (fx__, FX__) in these headers implement their
 * inline functions and are not part of the API.
 */
#ifndef FXRT_H
#define FXRT_H

#include "fxrt_options.h"
#include "fxrt_flash.h"
#include "fxrt_version.h"
#include "fxrt_status.h"
#include "fxrt_real.h"
#include "fxrt_vec.h"
#include "fxrt_scene.h"
#include "fxrt_ray.h"
#include "fxrt_intersect.h"
#include "fxrt_bvh.h"
#include "fxrt_camera.h"
#include "fxrt_path.h"
#include "fxrt_ray_tree.h"
#include "fxrt_trace.h"
#include "fxrt_render.h"
#include "fxrt_ppm.h"
#include "fxrt_pixels.h"
#include "fxrt_nff.h"

#endif /* FXRT_H */
