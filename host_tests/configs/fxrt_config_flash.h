/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* A configuration for scripts/check_flash.sh: scene arrays and the library's
 * tables in a program memory that only the accessors can read.  FXRT_FLASH
 * puts a table in the section fxrt_flash; host_tests/flash_guard.c scrambles
 * that section before the render and the accessors unscramble what they read,
 * so a plain read of such a table (one that would read RAM on AVR) gets wrong
 * numbers and the image differs from the desktop's. */
#include <stddef.h>
#include <stdint.h>

#ifndef FXRT_SCENE_IN_FLASH /* (0 for check_flash.sh's self-test: plain reads get caught) */
#define FXRT_SCENE_IN_FLASH 1
#endif
#define FXRT_FLASH __attribute__((section("fxrt_flash")))
#define FXRT_FLASH_U8(p) fxrt_guard_u8(p)
#define FXRT_FLASH_U16(p) fxrt_guard_u16(p)
#define FXRT_FLASH_U32(p) fxrt_guard_u32(p)
#define FXRT_FLASH_COPY(d, s, n) fxrt_guard_copy((d), (s), (n))

uint8_t fxrt_guard_u8(const void *p);
uint16_t fxrt_guard_u16(const void *p);
uint32_t fxrt_guard_u32(const void *p);
void *fxrt_guard_copy(void *d, const void *s, size_t n);
