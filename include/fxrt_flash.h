/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_flash.h - constant tables in program memory, for Harvard cores.
 *
 * On a core whose flash is not in the data address space (AVR), a `const`
 * table is copied into RAM at start-up unless it is placed in program memory,
 * and then an ordinary read of it reads RAM at the table's flash address.  The
 * library's own tables (the kernels' coefficients, the dispersion bands) and
 * the scene tables of tools/nff2c are declared with FXRT_FLASH and read only
 * through the accessors below:
 *   FXRT_FLASH               the qualifier of such a table, after `const`
 *   FXRT_FLASH_U8(p)         the byte at p (a pointer into such a table)
 *   FXRT_FLASH_U16(p)        the 16 bits at p, as uint16_t (p: of a
 *                            uint16_t or int16_t)
 *   FXRT_FLASH_U32(p)        the 32 bits at p, as uint32_t (p: of a uint32_t
 *                            or an int32_t, which the library converts back)
 * (The defaults read *p in its own type, which the conversions leave as it
 * is.)
 *   FXRT_FLASH_COPY(d, s, n) copies n bytes from the table at s to RAM at d
 * Defaults: no qualifier, plain reads and memcpy (of <string.h>, which a file
 * that copies includes), the same code as without this header.  A target
 * defines all five in its configuration header (FXRT_CONFIG_FILE, included
 * before this one), or none; fxrt/flash/avr.h does it with avr-libc's
 * PROGMEM, pgm_read_byte/word/dword and memcpy_P.
 * Those reach the first 64 KB of flash only: the program must place the
 * tables there (avr-libc's linker scripts put .progmem* right after the
 * vectors).  Far reads (pgm_read_*_far) take a 32-bit address from the
 * table's name (pgm_get_far_address), which the pointer an accessor is given
 * (16 bits on AVR) cannot carry.
 *
 * Scene tables are read through them only where FXRT_SCENE_IN_FLASH is 1
 * (fxrt_options.h), which says what the library then requires of a scene. */
#ifndef FXRT_FLASH_H
#define FXRT_FLASH_H

/* the configuration header first (fxrt_options.h includes this one at its end) */
#include "fxrt_options.h"

#if defined(FXRT_FLASH) || defined(FXRT_FLASH_U8) || defined(FXRT_FLASH_U16) || \
    defined(FXRT_FLASH_U32) || defined(FXRT_FLASH_COPY)
#if !defined(FXRT_FLASH) || !defined(FXRT_FLASH_U8) || !defined(FXRT_FLASH_U16) || \
    !defined(FXRT_FLASH_U32) || !defined(FXRT_FLASH_COPY)
#error "FXRT_FLASH, FXRT_FLASH_U8, FXRT_FLASH_U16, FXRT_FLASH_U32 and FXRT_FLASH_COPY are defined together or not at all"
#endif
#else
#define FXRT_FLASH
#define FXRT_FLASH_U8(p) (*(p))
#define FXRT_FLASH_U16(p) (*(p))
#define FXRT_FLASH_U32(p) (*(p))
#define FXRT_FLASH_COPY(d, s, n) memcpy((d), (s), (n))
#endif

#endif /* FXRT_FLASH_H */
