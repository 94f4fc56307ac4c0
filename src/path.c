/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* path.c - camera paths: an orbit about the view's centre, linear keyframes. */
#include "fxrt_path.h"
#include "fx_internal.h"

fxrt_status fxrt_camera_orbit(const fxrt_camera *base, fx_real degrees, uint32_t frame, uint32_t frames,
                              fxrt_camera *camera)
{
    fx_vec3 u, v, along, across, side;
    fx_real angle, c, s, turn = fx_from_int(360), half = fx_from_int(180);
    if (!base || !camera || frames == 0 || frame >= frames || frames > (uint32_t)INT32_MAX ||
        degrees > fx_from_int(32767) || degrees < fx_from_int(-32767) || fx_vec3_dot(base->up, base->up) <= 0)
        return FXRT_ERR_ARGUMENT;
    /* degrees * frame / frames, the fraction frame / frames rounded in the
     * number type (to 2^-16 in the fixed build), then reduced to (-180, 180] */
    angle = fx_mul(degrees, fx_ratio((int32_t)frame, (int32_t)frames));
    while (angle > half)
        angle = fx_sub(angle, turn);
    while (angle <= -half)
        angle = fx_add(angle, turn);
    /* to radians by 64 pi / 180, then / 64: pi / 180 itself in Q16.16 would be
     * 1.7e-4 off, 5 thousandths of a unit at 10 units half a turn round */
    angle = fx_div(fx_mul(angle, FX_CONST(1.1170107212763709)), fx_from_int(64));
    c = fx_cos(angle);
    s = fx_sin(angle);
    /* the eye's offset from the centre, split along the unit up vector and across
     * it; the part across turns in the plane of it and up x it */
    u = fx_vec3_normalize(base->up);
    v = fx_vec3_sub(base->from, base->at);
    along = fx_vec3_scale(u, fx_vec3_dot(v, u));
    across = fx_vec3_sub(v, along);
    side = fx_vec3_cross(u, across);
    *camera = *base;
    camera->from = fx_vec3_add(fx_vec3_add(base->at, along),
                               fx_vec3_add(fx_vec3_scale(across, c), fx_vec3_scale(side, s)));
    return FXRT_OK;
}

/* a + (b - a) t, t in [0, 1] */
static fx_real lerp(fx_real a, fx_real b, fx_real t) { return fx_add(a, fx_mul(fx_sub(b, a), t)); }

static fx_vec3 lerp3(fx_vec3 a, fx_vec3 b, fx_real t)
{
    return fx_vec3_make(lerp(a.x, b.x, t), lerp(a.y, b.y, t), lerp(a.z, b.z, t));
}

fxrt_status fxrt_camera_keyframes(const fxrt_camera *base, const fxrt_keyframe *keys, uint32_t count, uint32_t frame,
                                  fxrt_camera *camera)
{
    uint32_t i;
    const fxrt_keyframe *a, *b;
    fx_real t;
    if (!base || !keys || !camera || count == 0)
        return FXRT_ERR_ARGUMENT;
    for (i = 1; i < count; i++)
        if (keys[i].frame <= keys[i - 1].frame)
            return FXRT_ERR_ARGUMENT;
    *camera = *base;
    if (frame <= keys[0].frame || count == 1) {
        a = b = &keys[frame <= keys[0].frame ? 0 : count - 1];
        t = 0;
    } else if (frame >= keys[count - 1].frame) {
        a = b = &keys[count - 1];
        t = 0;
    } else {
        for (i = 1; keys[i].frame <= frame; i++)
            ;
        a = &keys[i - 1];
        b = &keys[i];
        /* (frame - a) / (b - a) of two frame counts, rounded in the number type,
         * for any gap (the frames are below 2^31) */
        t = fx_ratio((int32_t)(frame - a->frame), (int32_t)(b->frame - a->frame));
    }
    camera->from = lerp3(a->from, b->from, t);
    camera->at = lerp3(a->at, b->at, t);
    camera->fov = lerp(a->fov, b->fov, t);
    return FXRT_OK;
}
