// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_parse.cpp - decimal text to the number type.  The fixed build is checked
// against an exact rational oracle (128-bit integers), ties included.
#include "test_support.h"

#include <cstring>

namespace {
struct Parsed {
    fxrt_status status;
    fx_real value;
    size_t used;
};
Parsed parse(const std::string &s, fx_real initial = 12345)
{
    Parsed p{FXRT_OK, initial, 99};
    p.status = fx_parse(s.data(), s.size(), &p.value, &p.used);
    return p;
}
} // namespace

TEST(ParseAllTypes, SyntaxAndConsumedBytes)
{
    for (const char *bad : {"", "-", "+", ".", "-.", "e5", ".e1", " 1", "x1", "--1", "+-1"}) {
        Parsed p = parse(bad);
        EXPECT_EQ(p.status, FXRT_ERR_SYNTAX) << "'" << bad << "'";
        EXPECT_EQ(p.value, 12345) << "value must stay unchanged for '" << bad << "'";
        EXPECT_EQ(p.used, 0u);
    }
    struct {
        const char *text;
        size_t used;
    } cases[] = {{"1", 1},     {"1.5x", 3},   {"1e", 1},     {"1e+", 1},    {"2.5E+2 ", 6},
                 {"-.5,", 3},  {"7.", 2},     {"3e-1e2", 4}, {"0.25\n", 4}, {"1 2", 1},
                 {"+4", 2},    {"00012", 5},  {"1.e2", 4},   {".5e1", 4}};
    for (auto c : cases) {
        Parsed p = parse(c.text);
        EXPECT_EQ(p.status, FXRT_OK) << c.text;
        EXPECT_EQ(p.used, c.used) << c.text;
    }
    EXPECT_EQ(parse("2.5E+2").value, fx_from_int(250));
    EXPECT_EQ(parse("-.5").value, -FX_HALF);
    EXPECT_EQ(parse("1.e2").value, fx_from_int(100));
    EXPECT_EQ(parse(".5e1").value, fx_from_int(5));
    EXPECT_EQ(parse("3e-1e2").value, FX_CONST(0.3));
    // a length shorter than the text: only that much is read
    fx_real v = 0;
    size_t used = 0;
    EXPECT_EQ(fx_parse("1234", 2, &v, &used), FXRT_OK);
    EXPECT_EQ(v, fx_from_int(12));
    EXPECT_EQ(used, 2u);
    EXPECT_EQ(fx_parse(nullptr, 3, &v, &used), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fx_parse("1", 1, nullptr, &used), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fx_parse("1", 1, &v, nullptr), FXRT_OK);
}

TEST(ParseAllTypes, Values)
{
    EXPECT_NEAR((double)to_ld(parse("3.0827").value), 3.0827, 1e-5);
    EXPECT_NEAR((double)to_ld(parse("-101.148").value), -101.148, 1e-4);
    EXPECT_NEAR((double)to_ld(parse("4.81884e0").value), 4.81884, 1e-5);
    EXPECT_EQ(parse("0").value, 0);
    EXPECT_EQ(parse("-0.0").value, 0);
    EXPECT_EQ(parse("0e999999999999").value, 0);
    EXPECT_EQ(parse("1e-999999999999").value, 0);
    EXPECT_EQ(parse(std::string("0.") + std::string(5000, '0') + "1").value, 0);
    EXPECT_EQ(parse("1e999999999").status, FXRT_ERR_RANGE);
    EXPECT_EQ(parse(std::string(5000, '9')).status, FXRT_ERR_RANGE);
    Parsed p = parse("1e999999999", 777);
    EXPECT_EQ(p.value, 777) << "value must stay unchanged on a range error";
    EXPECT_EQ(p.used, 0u);
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {
typedef unsigned __int128 u128;

// round(N / 10^k * 2^16) to nearest, ties to even, for N < 10^21 and k <= 38
u128 exact_q16(u128 n, int k)
{
    u128 p = 1;
    for (int i = 0; i < k; i++) p *= 10;
    u128 scaled = n << 16, q = scaled / p, r = scaled % p;
    if (2 * r > p || (2 * r == p && (q & 1))) q++;
    return q;
}
} // namespace

TEST(Parse, RangeOfQ16)
{
    EXPECT_EQ(parse("32767.99997").value, INT32_MAX - 1);   // 2147483646.03
    EXPECT_EQ(parse("32767.999992").value, INT32_MAX);      // 2147483647.48
    EXPECT_EQ(parse("-32767.999992").value, -INT32_MAX);
    EXPECT_EQ(parse("32767.999993").status, FXRT_ERR_RANGE); // 2147483647.54 -> 2^31
    EXPECT_EQ(parse("32768").status, FXRT_ERR_RANGE);
    EXPECT_EQ(parse("-32768").status, FXRT_ERR_RANGE); // the range is symmetric
    EXPECT_EQ(parse("3.2768e4").status, FXRT_ERR_RANGE);
    EXPECT_EQ(parse("0.000327675e8").value, INT32_MAX - 32767);
    EXPECT_EQ(parse("100000").status, FXRT_ERR_RANGE);
}

TEST(Parse, TiesRoundToEven)
{
    // k / 2^17 for odd k lies exactly between two Q16.16 values
    EXPECT_EQ(parse("0.00000762939453125").value, 0);         // 0.5 ulp -> 0
    EXPECT_EQ(parse("0.00002288818359375").value, 2);         // 1.5 ulp -> 2
    EXPECT_EQ(parse("0.00003814697265625").value, 2);         // 2.5 ulp -> 2
    EXPECT_EQ(parse("0.000007629394531250000000001").value, 1); // just above 0.5 ulp
    EXPECT_EQ(parse("0.000007629394531249999999999").value, 0); // just below
    EXPECT_EQ(parse("-0.00002288818359375").value, -2);
    EXPECT_EQ(parse("762939453125e-17").value, 0);
    EXPECT_EQ(parse("762939453125.0000000000000000000000000001e-17").value, 1);
}

TEST(Parse, RandomDecimalsAreCorrectlyRounded)
{
    for (int i = 0; i < 300000; i++) {
        // N with up to 20 digits, written with the point k digits from the end
        int digits = 1 + (int)(rng()() % 20);
        std::string ds;
        for (int d = 0; d < digits; d++) ds += (char)('0' + rng()() % 10);
        int k = (int)(rng()() % 26);
        u128 n = 0;
        for (char c : ds) n = n * 10 + (u128)(c - '0');
        u128 want = exact_q16(n, k);
        if (want > INT32_MAX) continue;
        std::string text;
        switch (rng()() % 3) {
        case 0: // plain: insert the point
            if (k >= (int)ds.size())
                text = "0." + std::string((size_t)k - ds.size(), '0') + ds;
            else
                text = ds.substr(0, ds.size() - (size_t)k) + "." + ds.substr(ds.size() - (size_t)k);
            break;
        case 1: text = ds + "e-" + std::to_string(k); break;
        default: text = "0." + ds + "e" + std::to_string((int)ds.size() - k); break;
        }
        bool negative = rng()() & 1;
        if (negative) text = "-" + text;
        Parsed p = parse(text);
        ASSERT_EQ(p.status, FXRT_OK) << text;
        ASSERT_EQ(p.used, text.size()) << text;
        ASSERT_EQ(p.value, negative ? -(fx_real)want : (fx_real)want) << text;
    }
}

#endif

#if FXRT_NUMBER == FXRT_NUMBER_FLOAT
TEST(ParseFloat, Range)
{
    EXPECT_EQ(parse("1e39").status, FXRT_ERR_RANGE);
    EXPECT_EQ(parse("3e38").status, FXRT_OK);
}
#endif
#if FXRT_NUMBER == FXRT_NUMBER_DOUBLE
TEST(ParseDouble, RangeAndPrecision)
{
    EXPECT_EQ(parse("1e309").status, FXRT_ERR_RANGE);
    EXPECT_EQ(parse("1e308").status, FXRT_OK);
    EXPECT_DOUBLE_EQ(parse("0.1").value, 0.1);
    EXPECT_DOUBLE_EQ(parse("123456.789e-3").value, 123.456789);
}
#endif

// The converter under fx_parse and the NFF reader (src/fx_decimal.h), in every
// build: exact rounding at any binary scale against a 128-bit oracle.
#include "fx_decimal.h"

namespace {
typedef unsigned __int128 u128;

// Scans the text as the NFF reader does; *complete: whether it is one number.
fx__decimal scan_decimal(const std::string &text, bool *complete)
{
    fx__decimal d;
    fx__decimal_reset(&d);
    for (char c : text) fx__decimal_char(&d, c);
    *complete = fx__decimal_end(&d) != 0;
    return d;
}
} // namespace

TEST(Decimal, CharactersOfANumber)
{
    for (const char *good : {"0", "-0", "+1", "1.", ".5", "1e5", "1.5E-3", "-.5e+2", "007"}) {
        bool complete = false;
        scan_decimal(good, &complete);
        EXPECT_TRUE(complete) << good;
    }
    for (const char *bad : {"", "-", ".", "1e", "1e+", "1.5e-", "e5", "1x", "1..2", "1e5.", "+-1", ".e1"}) {
        bool complete = true;
        scan_decimal(bad, &complete);
        EXPECT_FALSE(complete) << bad;
    }
    // the first character that cannot continue a number is refused, and the
    // number read so far is kept
    fx__decimal d;
    fx__decimal_reset(&d);
    EXPECT_EQ(fx__decimal_char(&d, '2'), 1);
    EXPECT_EQ(fx__decimal_char(&d, 'e'), 1);
    EXPECT_EQ(fx__decimal_complete(&d), 0);
    EXPECT_EQ(fx__decimal_char(&d, 'x'), 0);
    fx__decimal_end(&d);
    uint64_t m = 0;
    int exact = 0;
    ASSERT_EQ(fx__decimal_scaled(&d, 16, &m, &exact), 1);
    EXPECT_EQ(m, (uint64_t)2 << 16);
    EXPECT_EQ(exact, 1);
}

TEST(Decimal, RoundsExactlyAtAnyScale)
{
    for (int i = 0; i < 200000; i++) {
        // N with up to 20 digits and the point k digits from its end, at 2^bits
        int digits = 1 + (int)(rng()() % 20), k = (int)(rng()() % 31);
        int bits = (int)(rng()() % 61) - 20;
        std::string ds;
        for (int j = 0; j < digits; j++) ds += (char)('0' + rng()() % 10);
        u128 n = 0, p = 1;
        for (char c : ds) n = n * 10 + (u128)(c - '0');
        for (int j = 0; j < k; j++) p *= 10;
        // n 2^bits / p: n < 2^67, so n 2^40 fits; 10^30 2^20 < 2^120
        u128 num = bits >= 0 ? n << bits : n, den = bits >= 0 ? p : p << -bits;
        u128 q = num / den, r = num % den;
        bool tie_up = 2 * r > den || (2 * r == den && (q & 1));
        u128 want = q + (tie_up ? 1 : 0);
        std::string text = (rng()() & 1 ? "-" : "") + ds + "e-" + std::to_string(k);
        bool complete = false;
        fx__decimal d = scan_decimal(text, &complete);
        ASSERT_TRUE(complete) << text;
        uint64_t m = 12345;
        int exact = 7;
        int fits = fx__decimal_scaled(&d, bits, &m, &exact);
        u128 ten19 = 10000000000000000000u;
        if (want >= ((u128)1 << 62) || n / p >= ten19) {
            ASSERT_EQ(fits, 0) << text << " at 2^" << bits;
            continue;
        }
        if (want >= ((u128)1 << 61) && !fits)
            continue; // refused: allowed from 2^61
        ASSERT_EQ(fits, 1) << text << " at 2^" << bits;
        ASSERT_EQ((u128)m, want) << text << " at 2^" << bits;
        ASSERT_EQ(exact, r == 0 ? 1 : 0) << text << " at 2^" << bits;
    }
}

TEST(Decimal, DigitsBeyondThoseKeptDecideTies)
{
    const std::string zeros(60, '0');
    struct Case {
        std::string text;
        int bits;
        uint64_t want;
        int exact;
    } cases[] = {
        {"0.5" + zeros, 0, 0, 0},         // a tie, to even
        {"0.5" + zeros + "1", 0, 1, 0},   // just above it, 62 digits in
        {"1.5" + zeros, 0, 2, 0},
        {"2" + zeros + "e-60", 1, 4, 1},  // zeros dropped: still exact
        {"3" + zeros + "1e-61", 0, 3, 0}, // 3.000...01: rounded down, not exact
    };
    for (const Case &c : cases) {
        bool complete = false;
        fx__decimal d = scan_decimal(c.text, &complete);
        ASSERT_TRUE(complete) << c.text;
        uint64_t m = 0;
        int exact = -1;
        ASSERT_EQ(fx__decimal_scaled(&d, c.bits, &m, &exact), 1) << c.text;
        EXPECT_EQ(m, c.want) << c.text;
        EXPECT_EQ(exact, c.exact) << c.text;
    }
}
