/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* scene_read.h - how the render path reads the entries of a scene's arrays
 * (private).  With FXRT_SCENE_IN_FLASH 1 (fxrt_options.h) the arrays may be
 * tables in program memory, read only through FXRT_FLASH_COPY (fxrt_flash.h)
 * into a local copy; with 0 these are the plain reads they stand for, the same
 * code as without them.
 *   FXRT_SCENE_ENTRY(type, name, address)  declares `const type *name`, the
 *       entry at `address` (a pointer into a scene array) or a copy of it
 *       that lives as long as the enclosing block
 *   FXRT_SCENE_READ(dst, address)  sets the object dst to the entry at address */
#ifndef FXRT_SCENE_READ_H
#define FXRT_SCENE_READ_H

#include <string.h> /* memcpy: FXRT_FLASH_COPY's default */

#include "fxrt_options.h"

#if FXRT_SCENE_IN_FLASH
#define FXRT_SCENE_ENTRY(type, name, address)                                                       \
    type name##_copy;                                                                               \
    const type *name = (FXRT_FLASH_COPY(&name##_copy, (address), sizeof(type)), &name##_copy)
#define FXRT_SCENE_READ(dst, address) ((void)FXRT_FLASH_COPY(&(dst), (address), sizeof(dst)))
#else
#define FXRT_SCENE_ENTRY(type, name, address) const type *name = (address)
#define FXRT_SCENE_READ(dst, address) ((dst) = *(address))
#endif

#endif /* FXRT_SCENE_READ_H */
