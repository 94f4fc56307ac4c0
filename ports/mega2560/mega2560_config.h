/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* mega2560_config.h - the library's configuration on the Arduino Mega 2560
 * (FXRT_CONFIG_FILE, with -Iports/mega2560): constant tables in program
 * memory with avr-libc's near reads (fxrt/flash/avr.h: they reach the first
 * 64 KB, and mega2560.x places .progmem* right after the vectors, with an
 * ASSERT that stops a link whose tables end beyond), then the profile the
 * build names in MEGA2560_PROFILE (e.g. "fxrt/profiles/tiny.h"), or the
 * defaults.  avr-gcc copies every other const table into RAM at start-up. */
#ifndef MEGA2560_CONFIG_H
#define MEGA2560_CONFIG_H

#include "fxrt/flash/avr.h"

#if defined(MEGA2560_PROFILE)
#include MEGA2560_PROFILE
#endif

#endif /* MEGA2560_CONFIG_H */
