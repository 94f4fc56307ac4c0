// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_digest.cpp - the fixed build gives the same bits on every path, compiler
// and sanitizer configuration: digests of every kernel over 100,000 inputs each
// must equal the golden ones below.  A change that alters results on purpose
// updates them (the failure message prints the new ones); anything else is a bug.
#include "test_support.h"

#include <cinttypes>
#include <map>

#include "kernel_digest.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

TEST(Digest, EveryKernelMatchesTheGoldenBits)
{
    const std::map<std::string, uint64_t> golden = {
#include "golden_digests.inc"
    };
    kernel_digest d[32];
    size_t n = kernel_digests(d, 32, 100000);
    std::string now;
    for (size_t i = 0; i < n; i++) {
        char line[96];
        std::snprintf(line, sizeof line, "    {\"%s\", UINT64_C(0x%016" PRIX64 ")},\n", d[i].name,
                      d[i].digest);
        now += line;
    }
    ASSERT_EQ(n, golden.size()) << "host_tests/numbers/golden_digests.inc becomes:\n" << now;
    for (size_t i = 0; i < n; i++) {
        auto it = golden.find(d[i].name);
        ASSERT_NE(it, golden.end()) << d[i].name;
        EXPECT_EQ(it->second, d[i].digest)
            << d[i].name << " returns other bits than before; if that is intended, "
            << "host_tests/numbers/golden_digests.inc becomes:\n" << now;
    }
}

#endif
