/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_path.h - camera paths for animation: the camera of frame k of an orbit
 * about the view's centre, or between linear keyframes.  A frame's camera is a
 * function of its number alone, so a film's frames come out the same however
 * they are shared among processes or machines.
 */
#ifndef FXRT_PATH_H
#define FXRT_PATH_H

#include "fxrt_scene.h"
#include "fxrt_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Frame `frame` (0 .. frames - 1) of an orbit of `degrees` in all: `camera` is
 * `base` with its eye turned about the axis through base->at along base->up by
 * degrees * frame / frames (frame / frames rounded in the number type), counter-
 * clockwise seen from above the up vector, at the same distance and height;
 * at, up and everything else stay.  With 360 degrees the frame after the last
 * would be frame 0 again: a loop.
 * FXRT_ERR_ARGUMENT for a null pointer, frames 0, frame >= frames, |degrees|
 * above 32767 (what the fixed build holds: 91 turns), or an up vector of length 0; *camera is then untouched. */
fxrt_status fxrt_camera_orbit(const fxrt_camera *base, fx_real degrees, uint32_t frame, uint32_t frames,
                              fxrt_camera *camera);

/* Where the camera is at a keyframe: its frame number, eye, target and field
 * of view. */
typedef struct fxrt_keyframe {
    uint32_t frame;
    fx_vec3 from, at;
    fx_real fov;
} fxrt_keyframe;

/* The camera of frame `frame` between keyframes: `base` with from, at and fov
 * each linear between the two keyframes around the frame (rounded in the
 * number type), the first keyframe's before it, the last's after it.
 * FXRT_ERR_ARGUMENT for a null pointer, no keyframes, or frame numbers not
 * strictly ascending; *camera is then untouched. */
fxrt_status fxrt_camera_keyframes(const fxrt_camera *base, const fxrt_keyframe *keys, uint32_t count, uint32_t frame,
                                  fxrt_camera *camera);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_PATH_H */
