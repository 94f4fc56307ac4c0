/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_arduino_config.h - the configuration of the fxrt Arduino library: the
 * file to edit, in the installed library's src/ folder (for example
 * Arduino/libraries/fxrt/src/fxrt_arduino_config.h).
 *
 * The Arduino IDE and arduino-cli pass no -D flags of a sketch to a library,
 * and they do not put the sketch's folder on a library's include path, so a
 * header next to the sketch cannot configure it.  The library's copy of
 * fxrt_options.h therefore names this header as its FXRT_CONFIG_FILE unless
 * the build defines FXRT_CONFIG_FILE itself (arduino-cli's --build-property
 * can: docs/ARDUINO.md).  Every source of the library and every sketch that
 * includes fxrt's headers reads it, so they agree on the options.
 *
 * Change it and the whole library is compiled anew (the IDE and arduino-cli
 * see the header changed). */
#ifndef FXRT_ARDUINO_CONFIG_H
#define FXRT_ARDUINO_CONFIG_H

/* The profile: 1 for the tiny one (fxrt/profiles/tiny.h: spheres, planes,
 * the checker pattern, point lights, mirrors and glass, the pin-hole camera,
 * centre sampling, a ray tree 4 deep), 0 for the full one (every part).  Both
 * fit the Mega 2560 (256 KB of flash); the Uno's 32 KB fit neither.  The
 * example sketches render with either. */
#ifndef FXRT_ARDUINO_TINY
#define FXRT_ARDUINO_TINY 1
#endif

/* Small helpers (products, sums) called, not inlined: on AVR, where every
 * 32-bit product is a library call anyway, inlining them doubles the code for
 * about 8% of speed (the card sketch: 42.9 KB with the tiny profile, 124.5 KB
 * with the full one; inlined, 65.2 KB and 241.7 KB).  1 to inline them. */
#ifndef FXRT_FORCE_INLINE
#define FXRT_FORCE_INLINE 0
#endif

/* On AVR the library's constant tables stay in flash (PROGMEM; the first
 * 64 KB, where the Arduino core's linker script puts them), not in RAM. */
#include "fxrt/flash/avr.h"

/* Options of your own go here, above the profile, which sets only what is
 * still undefined; every option and its meaning: docs/OPTIONS.md.  E.g.
 *   #define FXRT_MAX_DEPTH 3
 *   #define FXRT_SAMPLING_MASK (FXRT_SAMPLING_BIT_CENTER | FXRT_SAMPLING_BIT_CORNERS)
 */

#if FXRT_ARDUINO_TINY
#include "fxrt/profiles/tiny.h"
#else
#include "fxrt/profiles/full.h"
#endif

#endif /* FXRT_ARDUINO_CONFIG_H */
