// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_pixels.cpp - the display formats of fxrt_pixels.h byte for byte on rows
// of known colours; the Bayer pattern on flat grey rows; Floyd-Steinberg on a
// 2 x 3 image worked out by hand, and its refusal of rows out of order; the
// rectangles of the flush adapter in order and out of order; a progressive
// render into Bayer and RGB565 rows (the top-down bytes) and into Floyd-Steinberg
// (refused).
#include "test_support.h"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_pixels.h"
#include "fxrt_render.h"

namespace {

typedef std::vector<uint8_t> bytes;

// red, green, blue, white, black, 0x80 grey, 0x7F grey, (0x12, 0x34, 0x56)
const uint8_t colours[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0,
                           128, 128, 128, 127, 127, 127, 0x12, 0x34, 0x56};
const uint32_t colour_count = 8;

bytes convert(uint8_t format, uint32_t row, const uint8_t *rgb, uint32_t width, fxrt_pixels *p = nullptr)
{
    fxrt_pixels own;
    if (!p) {
        EXPECT_EQ(fxrt_pixels_init(&own, format, nullptr, 0), FXRT_OK);
        p = &own;
    }
    bytes out(fxrt_pixel_row_bytes(format, width), 0xEE);
    EXPECT_EQ(fxrt_pixels_convert(p, row, rgb, width, out.data(), out.size()), FXRT_OK);
    return out;
}

// a row of width pixels of grey g
std::vector<uint8_t> flat(uint32_t width, uint8_t g) { return std::vector<uint8_t>(3u * width, g); }

} // namespace

TEST(Pixels, RowBytes)
{
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_RGB888, 10), 30u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_RGB565LE, 10), 20u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_RGB565BE, 10), 20u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_BGR565, 10), 20u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_GREY, 10), 10u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_MONO_BAYER, 10), 2u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_MONO_FS, 8), 1u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_MONO_FS, 9), 2u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_FORMATS, 10), 0u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_GREY, 0), 0u);
    EXPECT_EQ(fxrt_pixel_row_bytes(FXRT_PIXEL_GREY, FXRT_MAX_IMAGE_SIZE + 1), 0u);
}

TEST(Pixels, Names)
{
    const char *names[] = {"rgb888", "rgb565le", "rgb565be", "bgr565", "grey", "mono-bayer", "mono-fs"};
    for (uint8_t f = 0; f < FXRT_PIXEL_FORMATS; f++) {
        EXPECT_STREQ(fxrt_pixel_format_name(f), names[f]);
        uint8_t back = 99;
#if FXRT_TEXT
        EXPECT_EQ(fxrt_pixel_format_from_name(names[f], &back), FXRT_OK);
        EXPECT_EQ(back, f);
#endif
    }
    EXPECT_STREQ(fxrt_pixel_format_name(FXRT_PIXEL_FORMATS), "unknown");
#if FXRT_TEXT
    uint8_t f = 42;
    EXPECT_EQ(fxrt_pixel_format_from_name("unknown", &f), FXRT_ERR_SYNTAX);
    EXPECT_EQ(f, 42);
    EXPECT_EQ(fxrt_pixel_format_from_name(nullptr, &f), FXRT_ERR_ARGUMENT);
#endif
}

TEST(Pixels, EveryFormatOnKnownColours)
{
    EXPECT_EQ(convert(FXRT_PIXEL_RGB888, 0, colours, colour_count), bytes(colours, colours + sizeof colours));
    EXPECT_EQ(convert(FXRT_PIXEL_RGB565LE, 0, colours, colour_count),
              (bytes{0x00, 0xF8, 0xE0, 0x07, 0x1F, 0x00, 0xFF, 0xFF, 0x00, 0x00, 0x10, 0x84, 0xEF, 0x7B, 0xAA,
                     0x11}));
    EXPECT_EQ(convert(FXRT_PIXEL_RGB565BE, 0, colours, colour_count),
              (bytes{0xF8, 0x00, 0x07, 0xE0, 0x00, 0x1F, 0xFF, 0xFF, 0x00, 0x00, 0x84, 0x10, 0x7B, 0xEF, 0x11,
                     0xAA}));
    EXPECT_EQ(convert(FXRT_PIXEL_BGR565, 0, colours, colour_count),
              (bytes{0x1F, 0x00, 0xE0, 0x07, 0x00, 0xF8, 0xFF, 0xFF, 0x00, 0x00, 0x10, 0x84, 0xEF, 0x7B, 0xA2,
                     0x51}));
    // (77 R + 150 G + 29 B + 128) >> 8
    EXPECT_EQ(convert(FXRT_PIXEL_GREY, 0, colours, colour_count), (bytes{77, 149, 29, 255, 0, 128, 127, 46}));
    // Bayer, row 0: M = 0 32 8 40 2 34 10 42, white where g >= 4 M + 2 = 2 130
    // 34 162 10 138 42 170: black at blue, black, 128 and the last
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 0, colours, colour_count), bytes{0x2D});
    // Floyd-Steinberg along one row: 77 black (right 35), 149 + 35 white
    // (right -32), 29 - 32 black, 255 - 3 white, 0 - 3 black, 128 - 3 black
    // (right 56), 127 + 56 white (right -33), 46 - 33 black
    int16_t error[FXRT_PIXEL_ERROR_COUNT(8)];
    fxrt_pixels fs;
    ASSERT_EQ(fxrt_pixels_init(&fs, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(8)), FXRT_OK);
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_FS, 0, colours, colour_count, &fs), bytes{0xAD});
}

TEST(Pixels, BayerOnFlatGrey)
{
    // 10 pixels wide: the last two in the second byte's top bits, the rest 0
    auto grey128 = flat(10, 128);
    // row 0: M = 0 32 8 40 2 34 10 42 | 0 32: white where M <= 31
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 0, grey128.data(), 10), (bytes{0x55, 0x40}));
    // row 1: M = 48 16 56 24 50 18 58 26 | 48 16
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 1, grey128.data(), 10), (bytes{0xAA, 0x80}));
    // the pattern repeats every 8 rows, in any order of rows
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 9, grey128.data(), 10), (bytes{0xAA, 0x80}));
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 8, grey128.data(), 10), (bytes{0x55, 0x40}));
    // grey 2: white only where M is 0 (row 0, x 0 and 8); 255 all white, 1 all black
    auto grey2 = flat(10, 2), white = flat(10, 255), grey1 = flat(10, 1);
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 0, grey2.data(), 10), (bytes{0x7F, 0x40}));
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 3, white.data(), 10), (bytes{0x00, 0x00}));
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_BAYER, 5, grey1.data(), 10), (bytes{0xFF, 0xC0}));
    // over the 64 entries of the matrix, grey 128 is white at half of them
    int white_bits = 0;
    for (uint32_t row = 0; row < 8; row++) {
        auto b = convert(FXRT_PIXEL_MONO_BAYER, row, grey128.data(), 8);
        for (int bit = 0; bit < 8; bit++)
            white_bits += !(b[0] >> bit & 1);
    }
    EXPECT_EQ(white_bits, 32);
}

// Greys 100 200 50 over 150 100 0, worked by hand (see docs/DISPLAYS.md for
// the rule; errors split e/16, 3e/16, 5e/16 truncated, the rest to the right):
// row 0: 100 black (e 100: 6, 18, 31, right 45); 200 + 45 = 245 white (e -10:
// 0, -1, -3, right -6); 50 - 6 = 44 black (e 44: 2, 8, 13): bits 101, the
// error row 18 30 11 13 2.  Row 1: 150 + 30 = 180 white (e -75: -4, -14, -23,
// right -34); 100 + 11 - 34 = 77 black (e 77: 4, 14, 24, right 35); 0 + 13 +
// 35 = 48 black (e 48: 3, 9, 15): bits 011, the error row -14 -9 29 19 3
// (error[0], what falls off the left edge, starts each row at 0).
TEST(Pixels, FloydSteinbergByHand)
{
    const uint8_t row0[] = {100, 100, 100, 200, 200, 200, 50, 50, 50};
    const uint8_t row1[] = {150, 150, 150, 100, 100, 100, 0, 0, 0};
    int16_t error[FXRT_PIXEL_ERROR_COUNT(3)] = {99, 99, 99, 99, 99}; // row 0 clears them
    fxrt_pixels p;
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(3)), FXRT_OK);
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_FS, 0, row0, 3, &p), bytes{0xA0});
    EXPECT_EQ(std::vector<int16_t>(error, error + 5), (std::vector<int16_t>{18, 30, 11, 13, 2}));
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_FS, 1, row1, 3, &p), bytes{0x60});
    EXPECT_EQ(std::vector<int16_t>(error, error + 5), (std::vector<int16_t>{-14, -9, 29, 19, 3}));
    // row 0 again starts a new image: the same bytes
    EXPECT_EQ(convert(FXRT_PIXEL_MONO_FS, 0, row0, 3, &p), bytes{0xA0});
}

TEST(Pixels, FloydSteinbergRefusesRowsOutOfOrder)
{
    auto grey = flat(4, 90);
    int16_t error[FXRT_PIXEL_ERROR_COUNT(4)];
    uint8_t out[1];
    fxrt_pixels p;
    EXPECT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, nullptr, 0), FXRT_ERR_ARGUMENT);
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(4)), FXRT_OK);
    EXPECT_EQ(fxrt_pixels_convert(&p, 1, grey.data(), 4, out, 1), FXRT_ERR_ARGUMENT); // 0 first
    EXPECT_EQ(fxrt_pixels_convert(&p, 0, grey.data(), 4, out, 1), FXRT_OK);
    EXPECT_EQ(fxrt_pixels_convert(&p, 2, grey.data(), 4, out, 1), FXRT_ERR_ARGUMENT); // 1 skipped
    EXPECT_EQ(fxrt_pixels_convert(&p, 1, grey.data(), 4, out, 1), FXRT_OK);
    EXPECT_EQ(fxrt_pixels_convert(&p, 1, grey.data(), 4, out, 1), FXRT_ERR_ARGUMENT); // twice
    EXPECT_EQ(fxrt_pixels_convert(&p, 2, grey.data(), 5, out, 1), FXRT_ERR_CAPACITY); // out too small
    EXPECT_EQ(fxrt_pixels_convert(&p, 2, grey.data(), 4, out, 1), FXRT_OK);
    // the sink says why it stopped
    fxrt_pixel_sink sink;
    uint8_t row[1];
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(4)), FXRT_OK);
    ASSERT_EQ(fxrt_pixel_sink_init(&sink, &p, row, sizeof row,
                                   [](void *, uint32_t, const uint8_t *, size_t, uint32_t) { return 0; }, nullptr),
              FXRT_OK);
    EXPECT_NE(fxrt_pixel_sink_row(&sink, 3, grey.data(), 4), 0);
    EXPECT_EQ(sink.status, FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_pixel_sink_row(&sink, 0, grey.data(), 4), 0);
    EXPECT_EQ(sink.status, FXRT_OK);
}

// The error stays small on any picture: random greys, all-white and all-black
// stretches, over many rows (the conversion's products fit a 16-bit int).
TEST(Pixels, FloydSteinbergErrorStaysSmall)
{
    const uint32_t width = 61;
    int16_t error[FXRT_PIXEL_ERROR_COUNT(width)];
    std::vector<uint8_t> rgb(3 * width), out(8);
    fxrt_pixels p;
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(width)), FXRT_OK);
    uint32_t seed = 1;
    for (uint32_t row = 0; row < 400; row++) {
        for (uint32_t i = 0; i < width; i++) {
            seed = seed * 1103515245u + 12345u;
            uint8_t g = row < 100 ? (uint8_t)(seed >> 24) : row < 200 ? (i & 1 ? 255 : 0) : row < 300 ? 254 : 1;
            rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = g;
        }
        ASSERT_EQ(fxrt_pixels_convert(&p, row, rgb.data(), width, out.data(), out.size()), FXRT_OK);
        for (int16_t e : error)
            ASSERT_LT(e < 0 ? -e : e, 1024);
    }
}

TEST(Pixels, SinkHandsOnConvertedRows)
{
    std::string got;
    fxrt_pixels p;
    fxrt_pixel_sink sink;
    uint8_t row[16];
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_RGB565BE, nullptr, 0), FXRT_OK);
    ASSERT_EQ(fxrt_pixel_sink_init(&sink, &p, row, sizeof row,
                                   [](void *c, uint32_t r, const uint8_t *b, size_t n, uint32_t w) {
                                       auto *s = static_cast<std::string *>(c);
                                       *s += std::to_string(r) + ":" + std::to_string(w) + ":";
                                       s->append(reinterpret_cast<const char *>(b), n);
                                       return r == 7 ? 1 : 0;
                                   },
                                   &got),
              FXRT_OK);
    EXPECT_EQ(fxrt_pixel_sink_row(&sink, 5, colours, 2), 0);
    EXPECT_EQ(got, std::string("5:2:\xF8\x00\x07\xE0", 8));
    EXPECT_NE(fxrt_pixel_sink_row(&sink, 7, colours, 2), 0); // the next sink says stop
    EXPECT_EQ(sink.status, FXRT_ERR_OUTPUT);
    EXPECT_NE(fxrt_pixel_sink_row(&sink, 0, colours, 9), 0); // 18 bytes into 16
    EXPECT_EQ(sink.status, FXRT_ERR_CAPACITY);
}

namespace {

struct rectangles {
    std::string log; // "x,y,w,h;" per flush
    std::vector<uint8_t> pixels; // every flushed byte
};

int record(uint32_t x, uint32_t y, uint32_t w, uint32_t h, const uint8_t *pixels, void *user)
{
    auto *r = static_cast<rectangles *>(user);
    r->log += std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(w) + "," + std::to_string(h) + ";";
    r->pixels.insert(r->pixels.end(), pixels, pixels + w * h);
    return 0;
}

// row y of a grey image 3 wide: 10 y, 10 y + 1, 10 y + 2
std::vector<uint8_t> image_row(uint32_t y)
{
    std::vector<uint8_t> rgb;
    for (uint32_t x = 0; x < 3; x++)
        rgb.insert(rgb.end(), 3, (uint8_t)(10 * y + x));
    return rgb;
}

// A flush adapter of grey rows into the strip, its rectangles into r, fed
// rows (image_row) in the order given.
void flush_rows(uint8_t *strip, size_t size, uint32_t strip_rows, uint32_t end_row,
                std::initializer_list<uint32_t> rows, rectangles *r, fxrt_flush *f)
{
    fxrt_pixels p;
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_GREY, nullptr, 0), FXRT_OK);
    ASSERT_EQ(fxrt_flush_init(f, &p, strip, size, strip_rows, end_row, record, r), FXRT_OK);
    for (uint32_t y : rows)
        ASSERT_EQ(fxrt_flush_row(f, y, image_row(y).data(), 3), 0);
}

} // namespace

// 10 rows in strips of 4: two full strips and one of 2, flushed with row 9
// (end_row 10); fxrt_flush_finish then has nothing left.
TEST(Flush, StripsInOrder)
{
    rectangles r;
    uint8_t strip[4 * 3];
    fxrt_flush f;
    flush_rows(strip, sizeof strip, 4, 10, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, &r, &f);
    EXPECT_EQ(r.log, "0,0,3,4;0,4,3,4;0,8,3,2;");
    EXPECT_EQ(fxrt_flush_finish(&f), FXRT_OK);
    EXPECT_EQ(r.log, "0,0,3,4;0,4,3,4;0,8,3,2;");
    std::vector<uint8_t> want;
    for (uint32_t y = 0; y < 10; y++)
        for (uint32_t x = 0; x < 3; x++)
            want.push_back((uint8_t)(10 * y + x));
    EXPECT_EQ(r.pixels, want);
}

// Rows out of order, strips of 3, the last row not known (end_row 0): a
// rectangle ends where the rows stop following each other, and
// fxrt_flush_finish flushes the last.
TEST(Flush, RowsOutOfOrder)
{
    rectangles r;
    uint8_t strip[3 * 3];
    fxrt_flush f;
    flush_rows(strip, sizeof strip, 3, 0, {0, 1, 5, 6, 7, 8, 2}, &r, &f);
    EXPECT_EQ(r.log, "0,0,3,2;0,5,3,3;0,8,3,1;");
    EXPECT_EQ(fxrt_flush_finish(&f), FXRT_OK);
    EXPECT_EQ(r.log, "0,0,3,2;0,5,3,3;0,8,3,1;0,2,3,1;");
    EXPECT_EQ(r.pixels[r.pixels.size() - 3], 20);
}

// A strip too small for its rows, a flush that says stop, Floyd-Steinberg rows
// out of order: refused, with the status saying which.
TEST(Flush, Refusals)
{
    rectangles r;
    uint8_t strip[8];
    int16_t error[FXRT_PIXEL_ERROR_COUNT(3)];
    fxrt_pixels p;
    fxrt_flush f;
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_RGB565LE, nullptr, 0), FXRT_OK);
    EXPECT_EQ(fxrt_flush_init(&f, &p, strip, sizeof strip, 0, 0, record, &r), FXRT_ERR_ARGUMENT); // 0 rows
    ASSERT_EQ(fxrt_flush_init(&f, &p, strip, sizeof strip, 2, 0, record, &r), FXRT_OK);
    EXPECT_NE(fxrt_flush_row(&f, 0, image_row(0).data(), 3), 0); // 2 rows of 6 bytes in 8
    EXPECT_EQ(f.status, FXRT_ERR_CAPACITY);
    ASSERT_EQ(fxrt_flush_init(&f, &p, strip, sizeof strip, 2, 0,
                              [](uint32_t, uint32_t, uint32_t, uint32_t, const uint8_t *, void *) { return 1; },
                              nullptr),
              FXRT_OK);
    EXPECT_EQ(fxrt_flush_row(&f, 0, image_row(0).data(), 2), 0);
    EXPECT_NE(fxrt_flush_row(&f, 1, image_row(1).data(), 2), 0);
    EXPECT_EQ(f.status, FXRT_ERR_OUTPUT);
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error, FXRT_PIXEL_ERROR_COUNT(3)), FXRT_OK);
    ASSERT_EQ(fxrt_flush_init(&f, &p, strip, sizeof strip, 4, 0, record, &r), FXRT_OK);
    EXPECT_EQ(fxrt_flush_row(&f, 0, image_row(0).data(), 3), 0);
    EXPECT_NE(fxrt_flush_row(&f, 2, image_row(2).data(), 3), 0);
    EXPECT_EQ(f.status, FXRT_ERR_ARGUMENT);
}

// fxrt_render in progressive order straight into display formats: Bayer's
// rows, which depend on the row number only, equal top-down order's byte for
// byte; Floyd-Steinberg, which needs the rows in order, stops the render with a
// clear status on the first row out of turn.
TEST(Pixels, ProgressiveRenderIntoDisplayFormats)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    l.options.width = 24;
    l.options.height = 17;
    std::vector<uint8_t> workspace(fxrt_render_workspace_size(&l.options));
    for (uint8_t format : {FXRT_PIXEL_MONO_BAYER, FXRT_PIXEL_RGB565LE}) {
        std::vector<std::vector<uint8_t>> rows[2];
        for (uint8_t order : {FXRT_ORDER_TOP_DOWN, FXRT_ORDER_PROGRESSIVE}) {
            fxrt_render_options o = l.options;
            o.order = order;
            fxrt_pixels p;
            fxrt_pixel_sink sink;
            uint8_t row[64];
            std::vector<std::vector<uint8_t>> &got = rows[order];
            got.resize(17);
            ASSERT_EQ(fxrt_pixels_init(&p, format, nullptr, 0), FXRT_OK);
            ASSERT_EQ(fxrt_pixel_sink_init(&sink, &p, row, sizeof row,
                                           [](void *c, uint32_t r, const uint8_t *b, size_t n, uint32_t) {
                                               (*static_cast<std::vector<std::vector<uint8_t>> *>(c))[r].assign(b, b + n);
                                               return 0;
                                           },
                                           &got),
                      FXRT_OK);
            fxrt_row_output out = {fxrt_pixel_sink_row, &sink};
            ASSERT_EQ(fxrt_render(&l.scene, &o, workspace.data(), workspace.size(), &out, nullptr), FXRT_OK);
        }
        EXPECT_EQ(rows[0], rows[1]) << "format " << int(format);
    }
    // the flush adapter in progressive order: every row reaches the display,
    // the last one (row 15, not row 16) through fxrt_flush_finish
    {
        fxrt_render_options o = l.options;
        o.order = FXRT_ORDER_PROGRESSIVE;
        fxrt_pixels p;
        fxrt_flush f;
        uint8_t strip[4 * 24 * 2];
        rectangles r;
        ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_RGB565LE, nullptr, 0), FXRT_OK);
        ASSERT_EQ(fxrt_flush_init(&f, &p, strip, sizeof strip, 4, 17, record, &r), FXRT_OK);
        fxrt_row_output out = {fxrt_flush_row, &f};
        ASSERT_EQ(fxrt_render(&l.scene, &o, workspace.data(), workspace.size(), &out, nullptr), FXRT_OK);
        EXPECT_EQ(std::count(r.log.begin(), r.log.end(), ';'), 16) << "one row waits in the strip: " << r.log;
        ASSERT_EQ(fxrt_flush_finish(&f), FXRT_OK);
        EXPECT_EQ(std::count(r.log.begin(), r.log.end(), ';'), 17) << r.log;
        EXPECT_NE(r.log.find("0,15,24,1;"), std::string::npos) << r.log;
    }
    fxrt_render_options o = l.options;
    o.order = FXRT_ORDER_PROGRESSIVE;
    std::vector<int16_t> error(FXRT_PIXEL_ERROR_COUNT(24));
    fxrt_pixels p;
    fxrt_pixel_sink sink;
    uint8_t row[64];
    uint32_t delivered = 0;
    ASSERT_EQ(fxrt_pixels_init(&p, FXRT_PIXEL_MONO_FS, error.data(), error.size()), FXRT_OK);
    ASSERT_EQ(fxrt_pixel_sink_init(&sink, &p, row, sizeof row,
                                   [](void *c, uint32_t, const uint8_t *, size_t, uint32_t) {
                                       ++*static_cast<uint32_t *>(c);
                                       return 0;
                                   },
                                   &delivered),
              FXRT_OK);
    fxrt_row_output out = {fxrt_pixel_sink_row, &sink};
    EXPECT_EQ(fxrt_render(&l.scene, &o, workspace.data(), workspace.size(), &out, nullptr), FXRT_ERR_OUTPUT);
    EXPECT_EQ(sink.status, FXRT_ERR_ARGUMENT) << "the row out of turn is named as the reason";
    EXPECT_EQ(delivered, 1u) << "row 0 goes out, row 8 (the second of the first pass) is refused";
}
