/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_camera.h - views: the camera of a scene (fxrt_camera, in fxrt_scene.h)
 * set up for an image, and the eye rays through its points.
 */
#ifndef FXRT_CAMERA_H
#define FXRT_CAMERA_H

#include "fxrt_ray.h"
#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The largest image side fxrt_view_setup and fxrt_render take, and the one
 * limit of the whole project: an NFF `resolution` beyond it is a range error,
 * `fxrt --size` beyond it a usage error.  16384, so that the desktop program's
 * whole image at that size, 16384 x 16384 RGB pixels (768 MiB), fits a 32-bit
 * address space (32767 a side would be 3 GiB, asked for by a 70-byte file);
 * pixel coordinates up to it (corners included) are fx_real in Q16.16, and a
 * workspace for it fits a 32-bit size_t. */
#define FXRT_MAX_IMAGE_SIZE 16384u

typedef struct fxrt_view {
    fx_vec3 from, forward, right, up; /* an orthonormal frame */
    fx_real scale;   /* per kind: image-plane units or radians per pixel */
    fx_real pixel;   /* the pin-hole's and cylinder's pixel in the units of scale: 1,
                      * or 2^-k for a narrow view of a wide image, whose distance
                      * of the image plane in pixels the number type cannot hold */
    fx_real center_x, center_y; /* the image centre, in pixels */
    fx_real hither;
    fx_real lens_radius, focus; /* the thin lens (pin-hole only; radius 0: none) */
    uint8_t kind;
} fxrt_view;

/* Whether fxrt_view_setup takes the field of view fov (fxrt_camera.fov) for a
 * camera of this kind: above 0 and below 180 degrees for the pin-hole and the
 * cylinder, above 0 and at most 360 degrees for the fish-eye, above 0 (a width
 * in scene units) for the orthographic camera; any fov for the dome and the
 * panorama, whose angles are fixed and which do not read it; none for a kind
 * beyond enum fxrt_camera_kind or one the build leaves out (FXRT_CAMERA_MASK). */
int fxrt_camera_fov_valid(uint8_t kind, fx_real fov);

/* The camera's frame for an image of width x height pixels.  FXRT_ERR_ARGUMENT
 * when from == at, the up vector is parallel to the view, the size is 0 or above
 * FXRT_MAX_IMAGE_SIZE, the field of view is outside its kind's range
 * (fxrt_camera_fov_valid), or a
 * pin-hole's or cylinder's view is too narrow for the image's width to be
 * resolved (below about 0.001 degrees at 16384 pixels); FXRT_ERR_FEATURE for
 * a kind the build leaves out (FXRT_CAMERA_MASK in fxrt_options.h). */
fxrt_status fxrt_view_setup(const fxrt_camera *camera, uint32_t width, uint32_t height,
                            fxrt_view *view);
/* The eye ray through the image point (x, y), in pixels from the top-left corner.
 * Returns 0 for points outside the image circle of the fish-eye and dome (and
 * for a view of a kind the build leaves out, which fxrt_view_setup makes not). */
int fxrt_view_ray(const fxrt_view *view, fx_real x, fx_real y, fxrt_ray *ray);
/* The same through the point of the thin lens that (u, v) in [0, 1)^2 picks
 * (radius R sqrt(u), angle 2 pi v; fxrt_render draws them from the eye ray's
 * seed): from there toward where the pin-hole ray meets the plane of focus.
 * Without a lens, or in a build without lenses (FXRT_LENS 0), fxrt_view_ray. */
int fxrt_view_lens_ray(const fxrt_view *view, fx_real x, fx_real y, fx_real u, fx_real v, fxrt_ray *ray);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_CAMERA_H */
