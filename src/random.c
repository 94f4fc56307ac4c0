/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* random.c - the seeds of eye rays (random.h). */
#include "random.h"

uint32_t fxrt_sample_seed(uint32_t x, uint32_t y, uint32_t sample)
{
    /* the hash is a bijection of 32 bits, so pixels of sides below 65536 get
     * distinct numbers before the sample's odd multiple (the golden ratio's) is
     * added; every use hashes the seed again */
    return fxrt__hash((x & 0xFFFFu) | y << 16) + sample * 0x9E3779B9u;
}
