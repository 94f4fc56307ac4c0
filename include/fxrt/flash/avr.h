/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt/flash/avr.h - the flash accessors of fxrt_flash.h for AVR with
 * avr-libc: the library's constant tables (and nff2c's, with
 * FXRT_SCENE_IN_FLASH 1) stay in program memory instead of being copied into
 * RAM at start-up, as avr-gcc does with every other const table.  Include it
 * from a configuration header (FXRT_CONFIG_FILE), e.g.
 *     #include "fxrt/flash/avr.h"
 *     #include "fxrt/profiles/tiny.h"
 * It uses PROGMEM, pgm_read_byte/word/dword and memcpy_P, which reach the
 * first 64 KB of flash only: the program must place the tables there, as
 * avr-libc's linker scripts do (.progmem* right after the vectors).  Far
 * reads (pgm_read_*_far) take a 32-bit address from the table's name
 * (pgm_get_far_address), which the 16-bit pointer an accessor is given cannot
 * carry.  Elsewhere than AVR it defines nothing: the defaults, plain reads. */
#ifndef FXRT_FLASH_AVR_H
#define FXRT_FLASH_AVR_H

#if defined(__AVR__)
#include <avr/pgmspace.h>

#define FXRT_FLASH PROGMEM
#define FXRT_FLASH_U8(p) pgm_read_byte(p)
#define FXRT_FLASH_U16(p) pgm_read_word(p)
#define FXRT_FLASH_U32(p) pgm_read_dword(p)
#define FXRT_FLASH_COPY(d, s, n) memcpy_P((d), (s), (n))
#endif

#endif /* FXRT_FLASH_AVR_H */
