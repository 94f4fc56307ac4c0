/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* hand_scene.h - a scene written by hand in plain C99, as a user writes one
 * (hand_scene.c), and zeroed parts made there with = {0}. */
#ifndef HAND_SCENE_H
#define HAND_SCENE_H

#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A grey floor 3 below a red ball of radius 1 at the origin, seen from above
 * and in front with the ball in the middle, lit by hand_point_light at the
 * ball's centre: the floor lies in the ball's shadow, unless the light is the
 * ball's own (FXRT_LIGHT_ON_SPHERE with sphere 0), which the ball does not
 * block. */
extern const fxrt_scene hand_scene;
/* FXRT_POINT_LIGHT at the origin, white; the one light of hand_scene. */
extern const fxrt_light hand_point_light;
/* FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.8, 0.8)), as a static const initialiser. */
extern const fxrt_material hand_diffuse;
/* FXRT_COUNT of hand_scene's materials, as a static const initialiser. */
extern const uint32_t hand_material_count;

/* Parts initialised with = {0}. */
fxrt_light hand_zero_light(void);
fxrt_material hand_zero_material(void);
fxrt_camera hand_zero_camera(void);

#ifdef __cplusplus
}
#endif

#endif /* HAND_SCENE_H */
