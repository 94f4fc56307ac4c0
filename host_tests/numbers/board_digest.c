/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* board_digest.c - runs on a QEMU board: prints the kernel digests in the format
 * of host_tests/numbers/golden_digests.inc, so the board test can compare them with the
 * host's line for line. */
#include <stdio.h>

#include "kernel_digest.h"

int main(void)
{
    kernel_digest d[32];
    size_t n = kernel_digests(d, 32, 100000), i;
    for (i = 0; i < n; i++)
        printf("    {\"%s\", UINT64_C(0x%08lX%08lX)},\n", d[i].name,
               (unsigned long)(d[i].digest >> 32), (unsigned long)(d[i].digest & 0xFFFFFFFFu));
    return n > 0 ? 0 : 1;
}
