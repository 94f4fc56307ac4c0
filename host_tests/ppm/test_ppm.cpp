// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_ppm.cpp - the PPM writer refuses the rows it must not write, with
// nothing written: a row of a writer fxrt_ppm_begin did not set up, a row out of
// turn, beyond the height or of another width, in P6 and P3 alike.
#include "test_support.h"

#include <string>

#include "fxrt_ppm.h"

// A PPM writer not set up by fxrt_ppm_begin (width 0) writes no P3 line at
// line[-1]: it refuses the row.
TEST(Limits, PpmRowOfWidthZero)
{
    fxrt_ppm ppm{};
    ppm.text = 1;
    int calls = 0;
    ppm.sink = [](void *context, const uint8_t *, size_t) {
        ++*static_cast<int *>(context);
        return 0;
    };
    ppm.context = &calls;
    uint8_t rgb[3] = {1, 2, 3};
    EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 0), 0);
    EXPECT_EQ(calls, 0);
}

// Rows go to a PPM file top to bottom, each where it belongs: a row out of turn
// (row 99 of a 2-row image, one again, one skipped) or beyond the height is
// refused with nothing written, in P6 and P3 alike.
TEST(Limits, PpmRowsInTurn)
{
    for (int text = 0; text < 2; text++) {
        std::string bytes;
        fxrt_ppm ppm;
        auto sink = [](void *context, const uint8_t *b, size_t n) {
            static_cast<std::string *>(context)->append(reinterpret_cast<const char *>(b), n);
            return 0;
        };
        ASSERT_EQ(fxrt_ppm_begin(&ppm, sink, &bytes, 2, 2, text), FXRT_OK);
        const size_t header = bytes.size();
        uint8_t rgb[6] = {1, 2, 3, 4, 5, 6};
        EXPECT_NE(fxrt_ppm_row(&ppm, 99, rgb, 2), 0) << "row 99 of a 2-row image";
        EXPECT_NE(fxrt_ppm_row(&ppm, 1, rgb, 2), 0) << "row 1 before row 0";
        EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 3), 0) << "a row of another width";
        EXPECT_EQ(bytes.size(), header) << "nothing written for a refused row";
        EXPECT_EQ(fxrt_ppm_row(&ppm, 0, rgb, 2), 0);
        EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 2), 0) << "row 0 again";
        EXPECT_EQ(fxrt_ppm_row(&ppm, 1, rgb, 2), 0);
        const size_t whole = bytes.size();
        EXPECT_NE(fxrt_ppm_row(&ppm, 2, rgb, 2), 0) << "a row beyond the height";
        EXPECT_EQ(bytes.size(), whole);
        EXPECT_EQ(whole - header, text ? 2 * std::string("1 2 3 4 5 6\n").size() : 12u);
    }
}
