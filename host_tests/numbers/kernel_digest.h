/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* kernel_digest.h - a 64-bit digest of what each fixed-point kernel returns over
 * a fixed set of inputs: equal digests mean equal bits, on every compiler, path
 * and target.  Plain C99 so board programs can run it as well. */
#ifndef KERNEL_DIGEST_H
#define KERNEL_DIGEST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct kernel_digest {
    const char *name;
    uint64_t digest;
} kernel_digest;

/* Fills up to `capacity` digests, each over `count` inputs; returns how many. */
size_t kernel_digests(kernel_digest *out, size_t capacity, uint32_t count);

#ifdef __cplusplus
}
#endif

#endif
