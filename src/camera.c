/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* camera.c - eye rays for the pin-hole, orthographic, fish-eye, dome, panorama
 * and cylindrical cameras. */
#include "fxrt_camera.h"

#define PI_Q FX_CONST(3.14159265358979)

/* degrees to radians without losing the small angles: deg * pi / 180 */
static fx_real radians(fx_real degrees)
{
    return fx_div(fx_mul(degrees, PI_Q), fx_from_int(180));
}

/* The pin-hole's and cylinder's image plane: its distance in pixels, center /
 * tan_half, kept below 2^14 (in pixels of 2^-k, view->pixel, when a narrow view
 * of a wide image puts it farther), so that the direction of an eye ray,
 * forward x scale + right x dx + up x dy, no longer than
 * sqrt(scale^2 + dx^2 + dy^2) < 2^15 with dx and dy at most
 * FXRT_MAX_IMAGE_SIZE / 2 = 2^13, fits Q16.16 in every component.  Pixels of
 * 2^-16 are the finest: a view narrower still is refused. */
static fxrt_status image_plane(fxrt_view *view, fx_real center, fx_real tan_half)
{
    int32_t k;
    for (k = 0; k <= 16; k++) {
        view->pixel = fx_div(FX_ONE, fx_from_int((int32_t)1 << k)); /* exact in every type */
        view->scale = fx_div(fx_mul(center, view->pixel), tan_half);
        if (view->scale < fx_from_int(16384))
            return FXRT_OK;
    }
    return FXRT_ERR_ARGUMENT;
}

int fxrt_camera_fov_valid(uint8_t kind, fx_real fov)
{
    switch (kind) {
    case FXRT_CAMERA_PINHOLE:
    case FXRT_CAMERA_CYLINDER:
        return FXRT_HAS_CAMERA(kind) && fov > 0 && fov < fx_from_int(180);
    case FXRT_CAMERA_ORTHO:
        return FXRT_HAS_CAMERA(FXRT_CAMERA_ORTHO) && fov > 0;
    case FXRT_CAMERA_FISHEYE:
        return FXRT_HAS_CAMERA(FXRT_CAMERA_FISHEYE) && fov > 0 && fov <= fx_from_int(360);
    case FXRT_CAMERA_DOME:
    case FXRT_CAMERA_PANORAMA:
        return FXRT_HAS_CAMERA(kind);
    default:
        return 0;
    }
}

fxrt_status fxrt_view_setup(const fxrt_camera *camera, uint32_t width, uint32_t height,
                            fxrt_view *view)
{
    fx_vec3 forward = fx_vec3_sub(camera->at, camera->from), right;
    fx_real w, h, half, focus;
    if (width == 0 || height == 0 || width > FXRT_MAX_IMAGE_SIZE || height > FXRT_MAX_IMAGE_SIZE)
        return FXRT_ERR_ARGUMENT;
    if (forward.x == 0 && forward.y == 0 && forward.z == 0)
        return FXRT_ERR_ARGUMENT;
    if (camera->kind < FXRT_CAMERA_KINDS && !FXRT_HAS_CAMERA(camera->kind))
        return FXRT_ERR_FEATURE;
    if (!fxrt_camera_fov_valid(camera->kind, camera->fov))
        return FXRT_ERR_ARGUMENT;
    /* (at - from, not yet a unit vector: the distance in focus by default) */
    focus = camera->focus > 0 ? camera->focus : fx_vec3_length(forward);
    forward = fx_vec3_normalize(forward);
    right = fx_vec3_cross(forward, camera->up); /* NFF: screen right = (at - from) x up */
    if (right.x == 0 && right.y == 0 && right.z == 0)
        return FXRT_ERR_ARGUMENT;
    view->from = camera->from;
    view->forward = forward;
    view->right = fx_vec3_normalize(right);
    view->up = fx_vec3_normalize(fx_vec3_cross(view->right, forward));
    view->kind = camera->kind;
    view->hither = camera->hither;
    view->lens_radius = camera->kind == FXRT_CAMERA_PINHOLE ? camera->lens_radius : 0;
    view->focus = focus;
    view->pixel = FX_ONE;
    w = fx_from_int((int32_t)width);
    h = fx_from_int((int32_t)height);
    view->center_x = fx_mul(w, FX_HALF);
    view->center_y = fx_mul(h, FX_HALF);
    half = fx_mul(camera->fov, FX_HALF);
    /* Each kind keeps what turns pixels into its angle or offset with a multiply
     * and one divide per pixel: a per-pixel step stored in Q16.16 would carry a
     * relative error of up to 1/2000 into the whole field of view. */
    switch (camera->kind) {
    case FXRT_CAMERA_PINHOLE: /* the distance of the image plane, in pixels */
    case FXRT_CAMERA_CYLINDER:
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_PINHOLE) && !FXRT_HAS_CAMERA(FXRT_CAMERA_CYLINDER))
            return FXRT_ERR_FEATURE;
        return image_plane(view, camera->kind == FXRT_CAMERA_PINHOLE ? view->center_x : view->center_y,
                           fx_tan(radians(half)));
    case FXRT_CAMERA_ORTHO: /* half the width of the view, in scene units */
        if (FXRT_HAS_CAMERA(FXRT_CAMERA_ORTHO))
            view->scale = half;
        break;
    case FXRT_CAMERA_FISHEYE: /* half the field of view, in radians */
        if (FXRT_HAS_CAMERA(FXRT_CAMERA_FISHEYE))
            view->scale = radians(half);
        break;
    case FXRT_CAMERA_DOME: /* 90 degrees from the zenith to the inscribed circle */
        if (FXRT_HAS_CAMERA(FXRT_CAMERA_DOME))
            view->scale = radians(fx_from_int(90));
        break;
    case FXRT_CAMERA_PANORAMA:
        if (FXRT_HAS_CAMERA(FXRT_CAMERA_PANORAMA))
            view->scale = PI_Q;
        break;
    default:
        return FXRT_ERR_ARGUMENT;
    }
    return FXRT_OK;
}

/* forward cos(a) + (right cos(b) + up sin(b)) sin(a): a from the axis, b around it */
static fx_vec3 around_forward(const fxrt_view *v, fx_real a, fx_real b)
{
    fx_vec3 side = fx_vec3_add(fx_vec3_scale(v->right, fx_cos(b)), fx_vec3_scale(v->up, fx_sin(b)));
    return fx_vec3_normalize(fx_vec3_add(fx_vec3_scale(v->forward, fx_cos(a)), fx_vec3_scale(side, fx_sin(a))));
}

/* v * scale / range, rounded once */
static fx_real ratio_of(fx_real v, fx_real scale, fx_real range)
{
    return fx_div(fx_mul(v, scale), range);
}

int fxrt_view_ray(const fxrt_view *view, fx_real x, fx_real y, fxrt_ray *ray)
{
    fx_real dx = fx_sub(x, view->center_x), dy = fx_sub(view->center_y, y); /* y up */
    ray->origin = view->from;
    ray->t_min = view->hither;
    /* the code of a kind left out goes (fxrt_view_setup makes no view of it):
     * no ray */
    switch (view->kind) {
#if FXRT_CAMERA_MASK & FXRT_CAMERA_BIT_PINHOLE /* (a test in the case would move code) */
    case FXRT_CAMERA_PINHOLE:
        /* exact in pixel units until the one normalisation */
        if (view->pixel != FX_ONE) {
            dx = fx_mul(dx, view->pixel);
            dy = fx_mul(dy, view->pixel);
        }
        ray->direction = fx_vec3_normalize(fx_vec3_add(
            fx_vec3_scale(view->forward, view->scale),
            fx_vec3_add(fx_vec3_scale(view->right, dx), fx_vec3_scale(view->up, dy))));
        return 1;
#endif
    case FXRT_CAMERA_ORTHO:
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_ORTHO))
            return 0;
        ray->origin = fx_vec3_add(
            view->from, fx_vec3_add(fx_vec3_scale(view->right, ratio_of(dx, view->scale, view->center_x)),
                                    fx_vec3_scale(view->up, ratio_of(dy, view->scale, view->center_x))));
        ray->direction = view->forward;
        return 1;
    case FXRT_CAMERA_FISHEYE:
    case FXRT_CAMERA_DOME: {
        /* equidistant: the angle from the axis grows linearly with the radius */
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_FISHEYE) && !FXRT_HAS_CAMERA(FXRT_CAMERA_DOME))
            return 0;
        fx_real r = fx_vec3_length(fx_vec3_make(dx, dy, 0));
        fx_real limit = view->kind == FXRT_CAMERA_DOME ? fx_min(view->center_x, view->center_y)
                                                       : view->center_x;
        if (r > limit)
            return 0;
        ray->direction = around_forward(view, ratio_of(r, view->scale, limit), fx_atan2(dy, dx));
        return 1;
    }
    case FXRT_CAMERA_PANORAMA: {
        /* longitude around up, latitude from the horizon */
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_PANORAMA))
            return 0;
        fx_real lon = ratio_of(dx, view->scale, view->center_x);
        fx_real lat = ratio_of(dy, view->scale, fx_add(view->center_x, view->center_x));
        fx_vec3 level = fx_vec3_add(fx_vec3_scale(view->forward, fx_cos(lon)),
                                    fx_vec3_scale(view->right, fx_sin(lon)));
        ray->direction = fx_vec3_normalize(
            fx_vec3_add(fx_vec3_scale(level, fx_cos(lat)), fx_vec3_scale(view->up, fx_sin(lat))));
        return 1;
    }
    default: { /* cylinder: around like the panorama, up like the pin-hole */
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_CYLINDER))
            return 0;
        fx_real lon = ratio_of(dx, PI_Q, view->center_x);
        if (view->pixel != FX_ONE)
            dy = fx_mul(dy, view->pixel);
        fx_vec3 level = fx_vec3_add(fx_vec3_scale(view->forward, fx_cos(lon)),
                                    fx_vec3_scale(view->right, fx_sin(lon)));
        ray->direction = fx_vec3_normalize(
            fx_vec3_add(fx_vec3_scale(level, view->scale), fx_vec3_scale(view->up, dy)));
        return 1;
    }
    }
}

int fxrt_view_lens_ray(const fxrt_view *view, fx_real x, fx_real y, fx_real u, fx_real v, fxrt_ray *ray)
{
    fx_real r, angle, along;
    fx_vec3 focal, lens;
    if (!fxrt_view_ray(view, x, y, ray))
        return 0;
    if (!FXRT_LENS || view->lens_radius <= 0)
        return 1;
    /* the point in focus: where the pin-hole ray crosses the plane of focus
     * (d . forward > 0 for every pin-hole ray: the field of view is < 180) */
    along = fx_vec3_dot(ray->direction, view->forward);
    focal = fxrt_ray_at(ray, fx_div(view->focus, along));
    /* a point of the lens disc, uniform in area */
    r = fx_mul(view->lens_radius, fx_sqrt(u));
    angle = fx_mul(v, fx_add(PI_Q, PI_Q));
    lens = fx_vec3_add(view->from, fx_vec3_add(fx_vec3_scale(view->right, fx_mul(r, fx_cos(angle))),
                                               fx_vec3_scale(view->up, fx_mul(r, fx_sin(angle)))));
    ray->origin = lens;
    ray->direction = fx_vec3_normalize(fx_vec3_sub(focal, lens));
    return 1;
}
