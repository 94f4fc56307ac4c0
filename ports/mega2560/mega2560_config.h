/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* mega2560_config.h - the library's configuration on the Arduino Mega 2560
 * (FXRT_CONFIG_FILE, with -Iports/mega2560): constant tables in program
 * memory (fxrt_flash.h) with avr-libc's near reads, then the profile the
 * build names in MEGA2560_PROFILE (e.g. "fxrt/profiles/tiny.h"), or the
 * defaults.  avr-gcc copies every other const table into RAM at start-up.
 *
 * pgm_read_* and memcpy_P reach the first 64 KB of flash only: mega2560.x
 * places .progmem* right after the vectors, and its ASSERT stops a link
 * whose tables end beyond.  (Far reads, pgm_read_*_far, take a 32-bit
 * address from pgm_get_far_address(table's name), which the 16-bit pointer
 * an accessor is given cannot carry: docs/BOARDS.md.) */
#ifndef MEGA2560_CONFIG_H
#define MEGA2560_CONFIG_H

#include <avr/pgmspace.h>

#define FXRT_FLASH PROGMEM
#define FXRT_FLASH_U8(p) pgm_read_byte(p)
#define FXRT_FLASH_U16(p) pgm_read_word(p)
#define FXRT_FLASH_U32(p) pgm_read_dword(p)
#define FXRT_FLASH_COPY(d, s, n) memcpy_P((d), (s), (n))

#if defined(MEGA2560_PROFILE)
#include MEGA2560_PROFILE
#endif

#endif /* MEGA2560_CONFIG_H */
