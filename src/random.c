/* random.c - the seeds of eye rays (fxrt_random.h). */
#include "fxrt_random.h"

uint32_t fxrt_sample_seed(uint32_t x, uint32_t y, uint32_t sample)
{
    /* nested, so that (x, y, s) and its permutations give different seeds */
    return fxrt_hash(x ^ fxrt_hash(y ^ fxrt_hash(sample)));
}
