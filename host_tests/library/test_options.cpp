// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_options.cpp - the options header reaches both the library and its users,
// and the number type is what the build asked for.
#include "test_support.h"

#include <cstring>

TEST(Options, NumberTypeMatchesTheBuild)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    EXPECT_EQ(sizeof(fx_real), 4u);
    EXPECT_TRUE((std::is_same<fx_real, int32_t>::value));
    EXPECT_EQ(FX_ONE, 65536);
#elif FXRT_NUMBER == FXRT_NUMBER_FLOAT
    EXPECT_TRUE((std::is_same<fx_real, float>::value));
#else
    EXPECT_TRUE((std::is_same<fx_real, double>::value));
#endif
}

TEST(Options, LibraryWasBuiltWithTheSameOptions)
{
    // a program and a library built with different options would disagree on
    // fx_real itself; fxrt_build_options() lets a program check
    EXPECT_EQ(fxrt_build_options(), (uint32_t)FXRT_BUILD_OPTIONS);
#ifdef FXRT_TEST_CONFIG_NAME
    EXPECT_STREQ(FXRT_TEST_CONFIG_NAME, "narrow");
    EXPECT_EQ(FXRT_MUL_SPLIT, 1);
    EXPECT_EQ(FXRT_DIV_WIDE, 0);
    EXPECT_NE(fxrt_build_options() & FXRT_BUILD_OPTIONS_MUL_SPLIT, 0u);
#endif
}

TEST(Options, StatusTexts)
{
    EXPECT_STREQ(fxrt_status_text(FXRT_OK), "ok");
    EXPECT_STREQ(fxrt_status_text(FXRT_ERR_RANGE), "value out of range");
    EXPECT_STREQ(fxrt_status_text(FXRT_ERR_SYNTAX), "syntax error");
    EXPECT_STREQ(fxrt_status_text(FXRT_ERR_ARGUMENT), "invalid argument");
    EXPECT_STREQ(fxrt_status_text((fxrt_status)-99), "unknown status");
    EXPECT_STREQ(fxrt_version(), FXRT_VERSION);
}

// The version macros are plain integers (usable in #if), FXRT_VERSION is
// "MAJOR.MINOR.PATCH" of them, and the library was built as that version.
#if !(FXRT_VERSION_MAJOR >= 0 && FXRT_VERSION_MINOR >= 0 && FXRT_VERSION_PATCH >= 0)
#error "the FXRT_VERSION_* macros must be non-negative integers"
#endif
TEST(Version, StringIsTheMacrosAndTheLibrarysOwn)
{
    std::string parts = std::to_string(FXRT_VERSION_MAJOR) + "." + std::to_string(FXRT_VERSION_MINOR) +
                        "." + std::to_string(FXRT_VERSION_PATCH);
    EXPECT_EQ(std::string(FXRT_VERSION), parts);
    EXPECT_STREQ(fxrt_version(), FXRT_VERSION);
}
