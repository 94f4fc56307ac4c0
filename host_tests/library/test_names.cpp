// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_names.cpp - the names of the library's enums (camera kinds, primitive
// kinds, sampling modes, ray kinds, NFF lighting, statuses) read back as the
// values they name, and names of nothing are refused.
#include "test_support.h"

#include <cstring>
#include <set>
#include <string>

#include "fxrt_nff.h"
#include "fxrt_render.h"

namespace {
using NameOf = const char *(*)(uint8_t);
using ValueOf = fxrt_status (*)(const char *, uint8_t *);

// Every value of 0..count-1 has a name of its own that reads back as it; the
// value just beyond (and the largest) is "unknown", which reads back as none;
// so do a name of nothing, a prefix, a different case and an empty name; null
// pointers are refused.
void check_names(NameOf name_of, ValueOf value_of, uint8_t count, const char *what)
{
    std::set<std::string> seen;
    for (uint8_t v = 0; v < count; v++) {
        const char *name = name_of(v);
        ASSERT_NE(name, nullptr) << what << " " << int(v);
        EXPECT_STRNE(name, "unknown") << what << " " << int(v);
        EXPECT_TRUE(seen.insert(name).second) << what << ": '" << name << "' twice";
        uint8_t back = 0xEE;
        EXPECT_EQ(value_of(name, &back), FXRT_OK) << what << " " << name;
        EXPECT_EQ(back, v) << what << " " << name;
        std::string upper(name);
        for (char &c : upper) c = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        std::string prefix(name, std::strlen(name) - 1);
        for (const std::string &wrong : {upper, prefix, std::string(name) + " ", std::string(name) + "x"}) {
            back = 0xEE;
            EXPECT_EQ(value_of(wrong.c_str(), &back), FXRT_ERR_SYNTAX) << what << " '" << wrong << "'";
            EXPECT_EQ(back, 0xEE) << what << ": left untouched";
        }
    }
    EXPECT_STREQ(name_of(count), "unknown") << what;
    EXPECT_STREQ(name_of(255), "unknown") << what;
    uint8_t back = 0xEE;
    EXPECT_EQ(value_of("unknown", &back), FXRT_ERR_SYNTAX) << what;
    EXPECT_EQ(value_of("", &back), FXRT_ERR_SYNTAX) << what;
    EXPECT_EQ(value_of("no such name", &back), FXRT_ERR_SYNTAX) << what;
    EXPECT_EQ(back, 0xEE) << what;
    EXPECT_EQ(value_of(nullptr, &back), FXRT_ERR_ARGUMENT) << what;
    EXPECT_EQ(value_of(name_of(0), nullptr), FXRT_ERR_ARGUMENT) << what;
}
} // namespace

TEST(Names, CameraKinds)
{
    check_names(fxrt_camera_kind_name, fxrt_camera_kind_from_name, FXRT_CAMERA_KINDS, "camera kind");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_PINHOLE), "pinhole");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_ORTHO), "ortho");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_FISHEYE), "fisheye");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_DOME), "dome");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_PANORAMA), "panorama");
    EXPECT_STREQ(fxrt_camera_kind_name(FXRT_CAMERA_CYLINDER), "cylinder");
    EXPECT_EQ(FXRT_CAMERA_KINDS, FXRT_CAMERA_CYLINDER + 1);
}

TEST(Names, PrimitiveKinds)
{
    check_names(fxrt_kind_name, fxrt_kind_from_name, FXRT_KINDS, "primitive kind");
    EXPECT_STREQ(fxrt_kind_name(FXRT_KIND_SPHERE), "sphere");
    EXPECT_STREQ(fxrt_kind_name(FXRT_KIND_PLANE), "plane");
    EXPECT_STREQ(fxrt_kind_name(FXRT_KIND_POLYGON), "polygon");
    EXPECT_STREQ(fxrt_kind_name(FXRT_KIND_PATCH), "patch");
    EXPECT_STREQ(fxrt_kind_name(FXRT_KIND_CONE), "cone");
    EXPECT_EQ(FXRT_KINDS, FXRT_KIND_CONE + 1);
    // fxrt_stats counts tests per kind
    EXPECT_EQ(sizeof(fxrt_stats{}.tests) / sizeof(fxrt_stats{}.tests[0]), size_t(FXRT_KINDS));
}

TEST(Names, SamplingModes)
{
    check_names(fxrt_sampling_name, fxrt_sampling_from_name, FXRT_SAMPLINGS, "sampling");
    EXPECT_STREQ(fxrt_sampling_name(FXRT_SAMPLING_CENTER), "center");
    EXPECT_STREQ(fxrt_sampling_name(FXRT_SAMPLING_CORNERS), "corners");
    EXPECT_STREQ(fxrt_sampling_name(FXRT_SAMPLING_GRID), "grid");
    EXPECT_STREQ(fxrt_sampling_name(FXRT_SAMPLING_ADAPTIVE), "adaptive");
    EXPECT_EQ(FXRT_SAMPLINGS, FXRT_SAMPLING_ADAPTIVE + 1);
    uint8_t back = 0xEE;
    EXPECT_EQ(fxrt_sampling_from_name("grid:4", &back), FXRT_ERR_SYNTAX) << "the grid's size is the caller's";
}

TEST(Names, RowOrders)
{
    check_names(fxrt_row_order_name, fxrt_row_order_from_name, FXRT_ORDERS, "row order");
    EXPECT_STREQ(fxrt_row_order_name(FXRT_ORDER_TOP_DOWN), "top-down");
    EXPECT_STREQ(fxrt_row_order_name(FXRT_ORDER_PROGRESSIVE), "progressive");
    EXPECT_EQ(FXRT_ORDERS, FXRT_ORDER_PROGRESSIVE + 1);
}

TEST(Names, RayKinds)
{
    check_names(fxrt_ray_kind_name, fxrt_ray_kind_from_name, FXRT_RAY_KINDS, "ray kind");
    EXPECT_STREQ(fxrt_ray_kind_name(FXRT_RAY_PRIMARY), "primary");
    EXPECT_STREQ(fxrt_ray_kind_name(FXRT_RAY_REFLECTED), "reflected");
    EXPECT_STREQ(fxrt_ray_kind_name(FXRT_RAY_REFRACTED), "refracted");
    EXPECT_STREQ(fxrt_ray_kind_name(FXRT_RAY_SHADOW), "shadow");
    EXPECT_EQ(FXRT_RAY_KINDS, FXRT_RAY_SHADOW + 1);
}

TEST(Names, NffLighting)
{
    check_names(fxrt_nff_lighting_name, fxrt_nff_lighting_from_name, FXRT_NFF_LIGHTINGS, "lighting");
    EXPECT_STREQ(fxrt_nff_lighting_name(FXRT_NFF_LIGHTING_SPD), "spd");
    EXPECT_STREQ(fxrt_nff_lighting_name(FXRT_NFF_LIGHTING_NOTES), "notes");
    EXPECT_STREQ(fxrt_nff_lighting_name(FXRT_NFF_LIGHTING_RAW), "raw");
    EXPECT_EQ(FXRT_NFF_LIGHTINGS, FXRT_NFF_LIGHTING_RAW + 1);
}

TEST(Names, StatusTextsReadBack)
{
    std::set<std::string> seen;
    for (int v = FXRT_OK; v >= FXRT_ERR_FEATURE; v--) {
        const char *text = fxrt_status_text(fxrt_status(v));
        EXPECT_STRNE(text, "unknown status") << v;
        EXPECT_TRUE(seen.insert(text).second) << "'" << text << "' twice";
        fxrt_status back = fxrt_status(1);
        EXPECT_EQ(fxrt_status_from_text(text, &back), FXRT_OK) << text;
        EXPECT_EQ(back, fxrt_status(v)) << text;
    }
    EXPECT_STREQ(fxrt_status_text(fxrt_status(FXRT_ERR_FEATURE - 1)), "unknown status");
    fxrt_status back = fxrt_status(1);
    EXPECT_EQ(fxrt_status_from_text("unknown status", &back), FXRT_ERR_SYNTAX);
    EXPECT_EQ(fxrt_status_from_text("OK", &back), FXRT_ERR_SYNTAX);
    EXPECT_EQ(fxrt_status_from_text("", &back), FXRT_ERR_SYNTAX);
    EXPECT_EQ(back, fxrt_status(1)) << "left untouched";
    EXPECT_EQ(fxrt_status_from_text(nullptr, &back), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_status_from_text("ok", nullptr), FXRT_ERR_ARGUMENT);
}
