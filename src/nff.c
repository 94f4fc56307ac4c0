/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff.c - the NFF reader: text to a scene in the caller's arrays.
 *
 * Bytes go through a small state machine one at a time, so a source may hand
 * them over in chunks of any size.  Whitespace and # comments separate tokens;
 * a token that starts with a digit, a sign or a point is a number, scanned into
 * its decimal digits as it arrives; any other is a keyword.  Each number joins
 * the group its entity is reading (s: 4 numbers, f: 8, a polygon vertex: 3...),
 * and each complete group is checked and stored.  A UTF-8 byte-order mark at
 * the very start is skipped.
 *
 * A comment line that starts with the word #fxrt is a directive instead (its
 * words go through the same tokens): fxrt's extensions for distribution ray
 * tracing live in comments so that every other NFF reader skips them.  gloss,
 * abbe and light leave values for the next f or l; lens sets the camera's.
 *
 * Numbers are converted exactly, with integers only: the decimal fraction, in
 * base-10^9 limbs, is multiplied by a power of two (its integer part is the
 * binary fraction), and the result is rounded once, to nearest with ties to
 * even, at the binary scale the value needs (2^-16 for Q16.16, 2^-(16+k) for a
 * coordinate scaled by 2^k, 2^-30 for a direction).  The checks of numbers
 * (syntax, range) are made on these integers in every number type, so every
 * build finds the same such errors; the checks of geometry (collinear polygon
 * vertices, coincident cone ends, the view's frame) use the number type, so a
 * polygon at the edge of its resolution can be degenerate in the fixed build
 * and not in the float and double ones.
 *
 * With the auto scale, a first pass reads the structure and the magnitudes of
 * the positions and of the directives' reaches only; the second converts,
 * checks, stores and warns (of polygons left out, of primitives under
 * FXRT_NFF_SMALL_ULPS across), on the same exact integers in every build.
 */
#include "fxrt_nff.h"

#include "fxrt_intersect.h"
#include "fxrt_camera.h" /* FXRT_MAX_IMAGE_SIZE */
#include "fxrt_trace.h"  /* FXRT_SURFACE_OFFSET */
#include "fx_internal.h"

#define KEEP 24          /* characters of a token kept for messages */
#define MAX_DIGITS 48    /* significant digits kept: all that rounding at 2^-34 can need */
#define FRACTION_LIMBS 4 /* 36 fraction digits converted exactly; later ones only say "more" */
#define LIMB 1000000000u
#define POINT_LIMIT 100000L /* |decimal exponent| beyond which any value is 0 or huge */
#define MAX_VALUES 9

/* magnitudes in units of 2^-16 */
/* Where the auto scale puts the largest coordinate: (512, 1024].  The fixed
 * build's images against the double build's are as close (within 1.5 dB) for a
 * largest coordinate of 128 as of 8192 on the SPD scenes, and worse below 32; the
 * float build needs it small, since its resolution at 8192 (0.001) is coarser
 * than FXRT_SURFACE_OFFSET (0.00024) and secondary rays then start inside their
 * surfaces (rings_1: 7.8 dB at 8192, 76 dB at 1024, float against double). */
#define TARGET ((uint64_t)1024 << 16)
#define LIMIT ((uint64_t)16384 << 16) /* FXRT_COORD_LIMIT: no coordinate may reach it */
/* Where the reach of an area light or the lens must lie (fxrt_nff.h): half
 * LIMIT, so that the rounding of its two or three terms at the scale, a few
 * ulps, cannot carry it to LIMIT. */
#define REACH_TARGET ((uint64_t)8192 << 16)
/* A focus distance beyond LIMIT at the scale is read as this: the largest
 * whole number below it, the same in every number type. */
#define FOCUS_LARGEST 16383
#define SMALL ((uint64_t)FXRT_NFF_SMALL_ULPS)
#define MAGNITUDE_LIMIT ((uint64_t)1 << 62)      /* larger than anything that can be scaled */
#define BIG_SHINE ((uint64_t)32767 << 16)

/* ---- decimal numbers ---------------------------------------------------- */

enum number_state { N_START, N_SIGN, N_INT, N_DOT, N_FRAC, N_E, N_ESIGN, N_EXP, N_BAD };

typedef struct decimal {
    uint8_t digit[MAX_DIGITS]; /* significant digits, the first nonzero first */
    uint8_t count;             /* how many are stored */
    uint8_t negative, sticky;  /* sticky: a nonzero digit was dropped after those */
    uint8_t state, exponent_negative;
    int32_t point;             /* value = 0.d1 d2 d3 ... x 10^point */
    int32_t exponent;
} decimal;

static void decimal_reset(decimal *d)
{
    d->count = 0;
    d->negative = 0;
    d->sticky = 0;
    d->state = N_START;
    d->exponent_negative = 0;
    d->point = 0;
    d->exponent = 0;
}

static void mantissa_digit(decimal *d, int value, int after_point)
{
    if (d->count == 0 && value == 0) { /* a leading zero */
        if (after_point && d->point > -POINT_LIMIT)
            d->point--;
        return;
    }
    if (d->count < MAX_DIGITS)
        d->digit[d->count++] = (uint8_t)value;
    else if (value != 0)
        d->sticky = 1;
    if (!after_point && d->point < POINT_LIMIT)
        d->point++;
}

/* [+-] (digits [. digits] | . digits) [(e|E) [+-] digits], one character at a time */
static void number_char(decimal *d, char c)
{
    int digit = c >= '0' && c <= '9';
    int sign = c == '+' || c == '-';
    switch (d->state) {
    case N_START:
    case N_SIGN:
        if (sign && d->state == N_START) {
            d->negative = c == '-';
            d->state = N_SIGN;
        } else if (digit) {
            mantissa_digit(d, c - '0', 0);
            d->state = N_INT;
        } else {
            d->state = c == '.' ? N_DOT : N_BAD;
        }
        return;
    case N_INT:
        if (digit)
            mantissa_digit(d, c - '0', 0);
        else
            d->state = c == '.' ? N_FRAC : (c == 'e' || c == 'E') ? N_E : N_BAD;
        return;
    case N_DOT:
    case N_FRAC:
        if (digit) {
            mantissa_digit(d, c - '0', 1);
            d->state = N_FRAC;
        } else {
            d->state = (d->state == N_FRAC && (c == 'e' || c == 'E')) ? N_E : N_BAD;
        }
        return;
    case N_E:
    case N_ESIGN:
    case N_EXP:
        if (sign && d->state == N_E) {
            d->exponent_negative = c == '-';
            d->state = N_ESIGN;
        } else if (digit) {
            if (d->exponent < POINT_LIMIT)
                d->exponent = d->exponent * 10 + (c - '0');
            d->state = N_EXP;
        } else {
            d->state = N_BAD;
        }
        return;
    default:
        return;
    }
}

/* Ends the number: 1 when the text was one. */
static int number_end(decimal *d)
{
    if (d->state != N_INT && d->state != N_FRAC && d->state != N_EXP)
        return 0;
    d->point += d->exponent_negative ? -d->exponent : d->exponent;
    return 1;
}

static unsigned digit_at(const decimal *d, int32_t index)
{
    return index >= 0 && index < d->count ? d->digit[index] : 0u;
}

static const uint32_t powers_of_ten[10] = {1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u,
                                           10000000u, 100000000u, 1000000000u};

/* t = floor(|d| x 2^b) and whether anything was dropped, for the usual number:
 * at most 19 digits, of which at most 9 after the point, and 0 <= b <= 33; then
 * the digits as one integer M = q 10^f + r, and t = q 2^b + r 2^b / 10^f exactly
 * in 64 bits.  Returns 0 for any other number. */
static int scaled_short(const decimal *d, int b, uint64_t *t, int *sticky)
{
    int32_t f = d->count - d->point; /* digits after the point */
    uint64_t m = 0, q, r, p;
    int32_t i;
    if (d->count > 19 || f < 0 || f > 9 || b < 0 || b > 33)
        return 0;
    for (i = 0; i < d->count; i++)
        m = m * 10u + d->digit[i];
    p = powers_of_ten[f];
    q = m / p;
    r = m % p;
    if ((q >> (62 - b)) != 0)
        return 0;
    *t = (q << b) | ((r << b) / p);
    *sticky = ((r << b) % p) != 0;
    return 1;
}

/* The same for any number: the fraction digits, in base-10^9 limbs, times 2^b
 * in steps of up to 30 bits; what carries out of the top limb are the next bits
 * of the binary fraction.  Returns 0 when t would reach 2^63. */
static int scaled_long(const decimal *d, int b, uint64_t *t, int *sticky)
{
    uint32_t limb[FRACTION_LIMBS];
    uint64_t whole = 0;
    int j;
    int32_t i;
    if (d->point > 19)
        return 0; /* 10^19 or more */
    for (i = 0; i < d->point; i++)
        whole = whole * 10u + digit_at(d, i);
    for (j = 0; j < FRACTION_LIMBS; j++)
        limb[j] = 0;
    for (j = 0; j < 9 * FRACTION_LIMBS; j++)
        limb[j / 9] = limb[j / 9] * 10u + digit_at(d, d->point + j);
    for (i = d->point + 9 * FRACTION_LIMBS > 0 ? d->point + 9 * FRACTION_LIMBS : 0; i < d->count; i++)
        if (d->digit[i] != 0)
            *sticky = 1;
    if (b >= 0) {
        uint64_t fraction = 0;
        int left = b;
        if (b > 62 || (whole >> (62 - b)) != 0)
            return 0;
        while (left > 0) {
            int step = left < 30 ? left : 30;
            uint64_t carry = 0;
            for (j = FRACTION_LIMBS - 1; j >= 0; j--) {
                uint64_t x = ((uint64_t)limb[j] << step) + carry;
                limb[j] = (uint32_t)(x % LIMB);
                carry = x / LIMB;
            }
            fraction = (fraction << step) | carry;
            left -= step;
        }
        *t = (whole << b) | fraction;
    } else {
        int s = -b;
        *t = s >= 64 ? 0 : whole >> s;
        if (s >= 64 ? whole != 0 : (whole & (((uint64_t)1 << s) - 1)) != 0)
            *sticky = 1;
    }
    for (j = 0; j < FRACTION_LIMBS; j++)
        if (limb[j] != 0)
            *sticky = 1;
    return 1;
}

/* round(|d| x 2^bits), to nearest with ties to even, into *magnitude; *exact
 * says whether nothing was rounded off.  Returns 0 when it is 2^62 or more.
 * bits from -60 to 60. */
static int to_scaled(const decimal *d, int bits, uint64_t *magnitude, int *exact)
{
    uint64_t t = 0, r; /* floor(|d| x 2^(bits + 1)): the result and a rounding bit */
    int b = bits + 1, sticky = d->sticky;
    *exact = 1;
    *magnitude = 0;
    if (d->count == 0)
        return 1;
    if (!scaled_short(d, b, &t, &sticky) && !scaled_long(d, b, &t, &sticky))
        return 0;
    r = t >> 1;
    if ((t & 1) && (sticky || (r & 1)))
        r++;
    *exact = !(t & 1) && !sticky;
    if (r >= MAGNITUDE_LIMIT)
        return 0;
    *magnitude = r;
    return 1;
}

#if FXRT_NUMBER != FXRT_NUMBER_FIXED
/* The value times 2^bits in the float or double build: the first 19 digits, a
 * power of ten and a power of two, within a few ulps of double. */
static fx_real to_real(const decimal *d, int bits)
{
    double mantissa = 0, scale = 1, v;
    int32_t exponent, i, n = d->count < 19 ? d->count : 19;
    for (i = 0; i < n; i++)
        mantissa = mantissa * 10 + d->digit[i];
    exponent = d->point - n;
    if (n == 0 || exponent < -400)
        return 0;
    if (exponent > 400)
        exponent = 400;
    for (i = 0; i < (exponent < 0 ? -exponent : exponent); i++)
        scale *= 10;
    v = exponent < 0 ? mantissa / scale : mantissa * scale;
    for (; bits > 0; bits--)
        v *= 2;
    for (; bits < 0; bits++)
        v /= 2;
    return (fx_real)(d->negative ? -v : v);
}
#endif

/* ---- the reader --------------------------------------------------------- */

enum keyword { K_NONE, K_V, K_FROM, K_AT, K_UP, K_ANGLE, K_HITHER, K_RESOLUTION,
               K_B, K_L, K_F, K_C, K_S, K_P, K_PP, K_COUNT };
static const char *const keyword_names[K_COUNT] = {"", "v", "from", "at", "up", "angle", "hither",
                                                   "resolution", "b", "l", "f", "c", "s", "p", "pp"};

/* the groups of numbers an entity reads */
enum group { G_NONE, G_FROM, G_AT, G_UP, G_ANGLE, G_HITHER, G_RESOLUTION, G_BACKGROUND, G_LIGHT,
             G_LIGHT_COLOR, G_FILL, G_CONE, G_SPHERE, G_COUNT, G_VERTEX, G_PATCH_VERTEX };
static const uint8_t group_size[] = {0, 3, 3, 3, 1, 1, 2, 3, 3, 3, 8, 8, 4, 1, 3, 6};
FXRT__STATIC_ASSERT(sizeof group_size == G_PATCH_VERTEX + 1, a_size_for_every_group);

/* how a number is converted */
enum role { R_COORD, R_RADIUS, R_DISTANCE, R_FOCUS, R_PLAIN, R_SHINE, R_DIRECTION, R_WHOLE };

enum array { A_MATERIALS, A_SPHERES, A_POLYGONS, A_VERTICES, A_PATCHES, A_CONES, A_LIGHTS };
static const char *const array_names[] = {"materials", "spheres", "polygons", "polygon vertices",
                                          "patches", "cones", "lights"};

/* #fxrt directives (fxrt_nff.h); light takes a shape word, sphere or rect */
enum directive { D_NONE, D_GLOSS, D_ABBE, D_LIGHT, D_LENS, D_COUNT };
static const char *const directive_names[D_COUNT] = {"", "gloss", "abbe", "light", "lens"};
#define DIRECTIVE_WORD "#fxrt"
#define DIRECTIVE_LENGTH 5 /* of DIRECTIVE_WORD */

/* What a directive left for the next f, the next l, or (lens) the camera. */
typedef struct pending {
    uint8_t set;           /* read and not used yet (lens: read) */
    uint32_t line, column; /* of its word, for the errors about it */
} pending;

/* One number of the group being read. */
typedef struct slot {
    int64_t q;     /* the exact integer: Q(16 + scale) coordinates, Q16 plain values,
                    * Q30 directions, whole numbers; the first pass: Q16 magnitudes */
    fx_real value; /* the number in the number type (second pass) */
    uint32_t line, column;
    uint8_t nonzero; /* the text's value is not 0 */
    uint8_t rounded; /* a coordinate of the second pass: q is not the text's value exactly */
} slot;

typedef struct reader {
    const fxrt_nff_options *options;
    const fxrt_nff_arrays *arrays;
    uint8_t measuring; /* the first pass: structure and magnitudes only */
    uint8_t failed;
    int32_t scale;     /* of the second pass */
    uint32_t scale_line, scale_column; /* of the token that set the auto scale; 0: none did */
    fxrt_nff_error error;
    uint32_t message_length;

    /* the text */
    uint32_t line, column; /* of the next byte */
    uint32_t token_line, token_column;
    uint8_t mark; /* the bytes of a byte-order mark at the start so far, or MARK_DONE */
    uint8_t in_token, in_comment, token_is_number, text_length, text_cut;
    char text[KEEP + 1];
    decimal number;

    /* the entity being read */
    uint8_t entity, group, have, can_end, last_keyword, view_parts;
    uint32_t entity_line, entity_column;
    uint32_t part_line, part_column; /* of the view's part being read (from, at, ...) */
    slot values[MAX_VALUES];
    uint32_t vertex_total, vertex_index, polygon_first;
    uint8_t store_polygon, has_a, spans;
    uint8_t polygon_rounded, view_rounded; /* a vertex, or from or at, was rounded */
    int32_t low[3], high[3];          /* the box around the polygon's vertices (q, below LIMIT) */
    fx_vec3 v0, va, vprev, n0, nprev; /* for the collinearity test and the pp fan */
    uint32_t fan_dropped;             /* triangles of the pp left out: no area */

    /* what was read */
    fxrt_nff_counts needed;
    uint32_t polygons_stored, patches_stored, dropped;
    uint8_t overflow;  /* 1 + the first array that overflowed, or 0 */
    uint32_t overflow_line, overflow_column;
    uint64_t extent;   /* largest position magnitude seen (first pass), Q16 */
    uint32_t extent_line, extent_column;
    uint64_t reach;    /* largest reach of an area light or the lens (first pass), Q16 */
    uint32_t reach_line, reach_column;
    uint32_t warning_count;
    fxrt_nff_warning warnings[FXRT_NFF_WARNINGS];
    uint16_t material;
    uint8_t has_material, light_stored, has_view;
    int64_t from_q[3], at_q[3];
    fxrt_camera camera;
    fx_vec3 background;
    uint32_t width, height;

    /* the #fxrt directive being read (the rest of its line) */
    uint8_t line_blank;  /* only blanks so far on this line: a '#' here may start a directive */
    uint8_t hash_match;  /* in a comment: the characters of DIRECTIVE_WORD it starts with; 0: none */
    uint8_t in_directive, directive, directive_shape, directive_have;
    uint32_t hash_line, hash_column;           /* of its '#' */
    uint32_t directive_line, directive_column; /* of its word */
    /* what directives left */
    pending gloss, abbe, light, lens;
    fx_real gloss_value, abbe_value;
    uint8_t light_shape, light_samples;
    fx_real light_radius;
    fx_vec3 light_u, light_v;
    int64_t light_q[6];  /* the q of the radius ([0]) or of u and v: how far the light reaches */
    uint32_t light_line, light_column; /* of its first length */
    int64_t lens_q;      /* of the lens radius */
    uint32_t lens_line, lens_column;
} reader;

/* ---- messages ---- */

static void fail(reader *r, uint32_t code, uint32_t line, uint32_t column)
{
    r->failed = 1;
    r->error.code = code;
    r->error.line = line;
    r->error.column = column;
    r->error.message[0] = 0;
    r->message_length = 0;
}

/* Appends to the message, within FXRT_NFF_MESSAGE_SIZE bytes with its NUL.  A
 * message that does not fit ends in "...", so a cut is never silent; the parts
 * that matter come first (the capacity message's counts end by its 81st byte). */
FXRT__STATIC_ASSERT(FXRT_NFF_MESSAGE_SIZE >= 82, messages_keep_their_counts);
static void say_char(reader *r, char c)
{
    if (r->message_length + 1 < FXRT_NFF_MESSAGE_SIZE) {
        r->error.message[r->message_length++] = c;
        r->error.message[r->message_length] = 0;
    } else {
        r->error.message[FXRT_NFF_MESSAGE_SIZE - 4] = '.';
        r->error.message[FXRT_NFF_MESSAGE_SIZE - 3] = '.';
        r->error.message[FXRT_NFF_MESSAGE_SIZE - 2] = '.';
    }
}

static void say(reader *r, const char *text)
{
    while (*text)
        say_char(r, *text++);
}

static void say_u64(reader *r, uint64_t v)
{
    char digits[20];
    int n = 0;
    do {
        digits[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0 && n < 20);
    while (n > 0)
        say_char(r, digits[--n]);
}

/* " after H of its N numbers": how far an entity's or directive's numbers got */
static void say_numbers_read(reader *r, uint64_t have, uint64_t all)
{
    say(r, " after ");
    say_u64(r, have);
    say(r, " of its ");
    say_u64(r, all);
    say(r, " numbers");
}

static void say_int(reader *r, int32_t v)
{
    if (v < 0) {
        say_char(r, '-');
        say_u64(r, (uint64_t)(-(int64_t)v));
    } else {
        say_u64(r, (uint64_t)v);
    }
}

/* "LINE:COLUMN" */
static void say_position(reader *r, uint32_t line, uint32_t column)
{
    say_u64(r, line);
    say_char(r, ':');
    say_u64(r, column);
}

/* " at the scale 2^K", and " (set by LINE:COLUMN)" when a token set the auto
 * scale: for what the scale makes of the geometry */
static void say_scale(reader *r)
{
    say(r, " at the scale 2^");
    say_int(r, r->scale);
    if (r->scale_line) {
        say(r, " (set by ");
        say_position(r, r->scale_line, r->scale_column);
        say_char(r, ')');
    }
}

/* the current token in quotes, unprintable bytes as '?' */
static void say_token(reader *r)
{
    uint32_t i;
    say_char(r, '\'');
    for (i = 0; i < r->text_length; i++)
        say_char(r, r->text[i] >= ' ' && r->text[i] <= '~' ? r->text[i] : '?');
    if (r->text_cut)
        say(r, "...");
    say_char(r, '\'');
}

static void say_keyword(reader *r, uint8_t keyword)
{
    say_char(r, '\'');
    say(r, keyword_names[keyword < K_COUNT ? keyword : 0]);
    say_char(r, '\'');
}

/* fails at a slot of the current group */
static void fail_slot(reader *r, uint32_t code, uint32_t index)
{
    fail(r, code, r->values[index].line, r->values[index].column);
}

static void fail_entity(reader *r, uint32_t code)
{
    fail(r, code, r->entity_line, r->entity_column);
}

/* ---- counting and room ---- */

static uint32_t *count_of(fxrt_nff_counts *c, int which)
{
    switch (which) {
    case A_MATERIALS: return &c->materials;
    case A_SPHERES: return &c->spheres;
    case A_POLYGONS: return &c->polygons;
    case A_VERTICES: return &c->vertices;
    case A_PATCHES: return &c->patches;
    case A_CONES: return &c->cones;
    default: return &c->lights;
    }
}

static uint32_t capacity_of(const fxrt_nff_counts *c, int which)
{
    switch (which) {
    case A_MATERIALS: return c->materials;
    case A_SPHERES: return c->spheres;
    case A_POLYGONS: return c->polygons;
    case A_VERTICES: return c->vertices;
    case A_PATCHES: return c->patches;
    case A_CONES: return c->cones;
    default: return c->lights;
    }
}

/* Counts `add` more entries of an array: 1 when they fit, and then they may be
 * stored (in the second pass): every store goes to an index below the count,
 * so below the capacity.  A count that would pass UINT32_MAX stays there and
 * fits no array (its entries would have no uint32_t index). */
static int room(reader *r, int which, uint32_t add)
{
    uint32_t *needed = count_of(&r->needed, which), before = *needed;
    *needed = add >= UINT32_MAX - before ? UINT32_MAX : before + add;
    if (*needed < UINT32_MAX && *needed <= capacity_of(&r->arrays->capacity, which))
        return !r->measuring;
    if (!r->overflow) {
        r->overflow = (uint8_t)(1 + which);
        r->overflow_line = r->entity_line;
        r->overflow_column = r->entity_column;
    }
    return 0;
}

/* ---- numbers ---- */

static fx_vec3 slot_vec(const reader *r, uint32_t first)
{
    return fx_vec3_make(r->values[first].value, r->values[first + 1].value, r->values[first + 2].value);
}

static uint64_t magnitude(int64_t q)
{
    return q < 0 ? (uint64_t)-q : (uint64_t)q;
}

static void out_of_range(reader *r, const char *why)
{
    fail(r, FXRT_NFF_OUT_OF_RANGE, r->token_line, r->token_column);
    say(r, "number ");
    say_token(r);
    say(r, why);
}

/* Converts the number just read into a slot, as its role asks. */
static void convert(reader *r, slot *s, uint8_t role)
{
    const decimal *d = &r->number;
    uint64_t m = 0;
    int exact = 1, fits;
    s->nonzero = d->count != 0;
    s->rounded = 0;
    s->value = 0;
    switch (role) {
    case R_WHOLE:
        if (!to_scaled(d, 0, &m, &exact) || !exact || m > INT32_MAX) {
            out_of_range(r, " is not a whole number from 0 to 2147483647");
            return;
        }
        s->value = fx_from_int((int32_t)m);
        break;
    case R_COORD:
    case R_RADIUS:
    case R_DISTANCE:
        if (r->measuring) {
            if (!to_scaled(d, 16, &m, &exact))
                m = MAGNITUDE_LIMIT;
            break;
        }
        if (!to_scaled(d, 16 + r->scale, &m, &exact) || m >= LIMIT) {
            out_of_range(r, " is too large for the scale 2^");
            say_int(r, r->scale);
            say(r, " (16384 or more)");
            return;
        }
        s->rounded = (uint8_t)!exact;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
        s->value = d->negative ? -(fx_real)m : (fx_real)m;
#else
        s->value = to_real(d, r->scale);
#endif
        break;
    case R_FOCUS: /* it only aims the lens rays: one beyond the range is the largest it holds */
        if (r->measuring)
            return;
        fits = to_scaled(d, 16 + r->scale, &m, &exact) && m <= (uint64_t)FOCUS_LARGEST << 16;
        if (!fits)
            m = (uint64_t)FOCUS_LARGEST << 16;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
        s->value = d->negative ? -(fx_real)m : (fx_real)m;
#else
        s->value = fits ? to_real(d, r->scale) : (fx_real)(d->negative ? -FOCUS_LARGEST : FOCUS_LARGEST);
#endif
        break;
    case R_PLAIN:
    case R_SHINE:
        if (r->measuring)
            return;
        fits = to_scaled(d, 16, &m, &exact) && m <= INT32_MAX;
        if (!fits && role == R_SHINE && !d->negative) {
            m = BIG_SHINE; /* "very large means no highlight": the largest that fits */
        } else if (!fits) {
            out_of_range(r, " is beyond the range of +-32767.99998");
            return;
        }
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
        s->value = d->negative ? -(fx_real)m : (fx_real)m;
#else
        s->value = fits ? to_real(d, 0) : (fx_real)32767;
#endif
        break;
    default: /* R_DIRECTION: the vector is normalised when complete */
        if (r->measuring)
            return;
        if (!to_scaled(d, 30, &m, &exact)) {
            out_of_range(r, " is too large for a direction (at most 2^32)");
            return;
        }
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        s->value = to_real(d, 0);
#endif
        break;
    }
    s->q = d->negative ? -(int64_t)m : (int64_t)m;
}

static uint8_t role_of(uint8_t group, uint32_t index)
{
    switch (group) {
    case G_UP: return R_DIRECTION;
    case G_ANGLE:
    case G_BACKGROUND:
    case G_LIGHT_COLOR: return R_PLAIN;
    case G_HITHER: return R_DISTANCE;
    case G_RESOLUTION:
    case G_COUNT: return R_WHOLE;
    case G_FILL: return index == 5 ? R_SHINE : R_PLAIN;
    case G_CONE: return index == 3 || index == 7 ? R_RADIUS : R_COORD;
    case G_SPHERE: return index == 3 ? R_RADIUS : R_COORD;
    case G_PATCH_VERTEX: return index >= 3 ? R_DIRECTION : R_COORD;
    default: return R_COORD; /* from, at, light, vertex */
    }
}

/* The unit vector of three R_DIRECTION slots; 0 when it has no length. */
static int direction(const reader *r, uint32_t first, fx_vec3 *out)
{
    const slot *s = &r->values[first];
    if (s[0].q == 0 && s[1].q == 0 && s[2].q == 0)
        return 0;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    {
        /* Q30 components, brought within 32 bits keeping their ratios */
        uint64_t largest = magnitude(s[0].q);
        int64_t c[3];
        unsigned shift = 0, i;
        if (magnitude(s[1].q) > largest)
            largest = magnitude(s[1].q);
        if (magnitude(s[2].q) > largest)
            largest = magnitude(s[2].q);
        while ((largest >> shift) >= ((uint64_t)1 << 30))
            shift++;
        for (i = 0; i < 3; i++) {
            uint64_t m = magnitude(s[i].q);
            if (shift)
                m = (m + ((uint64_t)1 << (shift - 1))) >> shift;
            c[i] = s[i].q < 0 ? -(int64_t)m : (int64_t)m;
        }
        *out = fx_vec3_normalize(fx_vec3_make((fx_real)c[0], (fx_real)c[1], (fx_real)c[2]));
    }
#else
    *out = fx_vec3_normalize(slot_vec(r, first));
#endif
    return 1;
}

/* ---- the first pass: how large the scene is ---- */

static uint64_t add_magnitudes(uint64_t a, uint64_t b)
{
    return a + b >= MAGNITUDE_LIMIT ? MAGNITUDE_LIMIT : a + b;
}

/* a point of three coordinate slots, grown by a radius (a slot, or none) */
static void extent_of(reader *r, uint32_t first, int radius)
{
    uint64_t m = magnitude(r->values[first].q);
    uint32_t i;
    if (!r->measuring)
        return;
    for (i = 1; i < 3; i++)
        if (magnitude(r->values[first + i].q) > m)
            m = magnitude(r->values[first + i].q);
    if (radius >= 0)
        m = add_magnitudes(m, magnitude(r->values[radius].q));
    if (m > r->extent) {
        r->extent = m;
        r->extent_line = r->values[first].line;
        r->extent_column = r->values[first].column;
    }
}

/* a magnitude the scene must hold, found at that place */
static void extent_value(reader *r, uint64_t m, uint32_t line, uint32_t column)
{
    if (r->measuring && m > r->extent) {
        r->extent = m;
        r->extent_line = line;
        r->extent_column = column;
    }
}

/* a single coordinate slot (hither) */
static void extent_one(reader *r, uint32_t index)
{
    extent_value(r, magnitude(r->values[index].q), r->values[index].line, r->values[index].column);
}

/* how far an area light or the lens reaches, found at that place (its first length) */
static void reach_value(reader *r, uint64_t m, uint32_t line, uint32_t column)
{
    if (r->measuring && m > r->reach) {
        r->reach = m;
        r->reach_line = line;
        r->reach_column = column;
    }
}

/* The largest k with the extent times 2^k within target; 0 when none is. */
static int choose_scale(uint64_t extent, uint64_t target, int32_t *scale)
{
    uint64_t e = extent + 1; /* the magnitudes were rounded */
    int32_t k;
    if (extent >= MAGNITUDE_LIMIT)
        return 0;
    for (k = FXRT_NFF_SCALE_MAX; k >= FXRT_NFF_SCALE_MIN; k--) {
        uint64_t scaled = k >= 0 ? e : (e + ((uint64_t)1 << -k) - 1) >> -k;
        if (k >= 0 ? scaled <= (target >> k) : scaled <= target) {
            *scale = k;
            return 1;
        }
    }
    return 0;
}

/* ---- geometry checks ---- */

/* Whether o, a and b do not lie on one line: (a - o) x (b - o) != 0, exact in
 * the fixed build (coordinates below 2^30 ulps, so the products fit). */
static int not_collinear(const fx_vec3 *o, const fx_vec3 *a, const fx_vec3 *b)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int64_t ax = (int64_t)a->x - o->x, ay = (int64_t)a->y - o->y, az = (int64_t)a->z - o->z;
    int64_t bx = (int64_t)b->x - o->x, by = (int64_t)b->y - o->y, bz = (int64_t)b->z - o->z;
    return ay * bz - az * by != 0 || az * bx - ax * bz != 0 || ax * by - ay * bx != 0;
#else
    fx_vec3 c = fx_vec3_cross(fx_vec3_sub(*a, *o), fx_vec3_sub(*b, *o));
    return c.x != 0 || c.y != 0 || c.z != 0;
#endif
}

static int same_point(const fx_vec3 *a, const fx_vec3 *b)
{
    return a->x == b->x && a->y == b->y && a->z == b->z;
}

/* ---- warnings ---- */

/* A warning about the current entity: counted, and kept while there is room. */
static void warn(reader *r, uint16_t code, uint16_t kind, uint32_t value)
{
    if (r->warning_count < FXRT_NFF_WARNINGS) {
        fxrt_nff_warning *w = &r->warnings[r->warning_count];
        w->code = code;
        w->kind = kind;
        w->line = r->entity_line;
        w->column = r->entity_column;
        w->value = value;
    }
    if (r->warning_count < UINT32_MAX)
        r->warning_count++;
}

/* A primitive `across` ulps across at the scale (fxrt_nff.h): under SMALL, a
 * warning, or the error that small_is_error asks for. */
static void small_primitive(reader *r, uint16_t kind, uint64_t across)
{
    if (across >= SMALL)
        return;
    if (!r->options->small_is_error) {
        warn(r, FXRT_NFF_WARNING_SMALL, kind, (uint32_t)across);
        return;
    }
    fail(r, FXRT_NFF_DEGENERATE, r->entity_line, r->entity_column);
    say(r, "the ");
    say(r, fxrt_kind_name((uint8_t)kind)); /* a pp is a patch, as in the warning */
    say(r, " is ");
    say_u64(r, across);
    say(r, " ulps across");
    say_scale(r);
    say(r, ", under ");
    say_u64(r, SMALL);
}

/* ---- entities ---- */

static void default_camera(fxrt_camera *c)
{
    c->from = fx_vec3_make(0, 0, 0);
    c->at = fx_vec3_make(0, 0, fx_neg(FX_ONE));
    c->up = fx_vec3_make(0, FX_ONE, 0);
    c->fov = fx_from_int(45);
    c->hither = 0;
    c->kind = FXRT_CAMERA_PINHOLE;
    c->lens_radius = 0; /* a pin-hole */
    c->focus = 0;
}

static void default_material(fxrt_material *m, const fxrt_nff_options *options)
{
    m->color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    m->color2 = fx_vec3_make(0, 0, 0);
    m->pattern_scale = 0;
    m->ambient = options->lighting == FXRT_NFF_LIGHTING_SPD ? 0 : FX_ONE; /* 1 - Kd */
    m->diffuse = FX_ONE;
    m->specular = 0;
    m->shine = 0;
    m->reflect = 0;
    m->transmit = 0;
    m->ior = FX_ONE;
    m->absorption = fx_vec3_make(0, 0, 0);
    m->emission = fx_vec3_make(0, 0, 0);
    m->two_sided = options->two_sided ? 1 : 0;
    m->fresnel = FXRT_FRESNEL_OFF;
    m->pattern = FXRT_PATTERN_NONE;
    m->gloss = 0; /* a perfect mirror */
    m->abbe = 0;  /* no dispersion */
}

/* The material of the next object: the last f, or a default one before any. */
static uint16_t object_material(reader *r)
{
    if (!r->has_material) {
        if (room(r, A_MATERIALS, 1))
            default_material(&r->arrays->materials[r->needed.materials - 1], r->options);
        r->material = (uint16_t)(r->needed.materials - 1);
        r->has_material = 1;
    }
    return r->material;
}

/* Every slot of [first, first + count) at least 0. */
static int not_negative(reader *r, uint32_t first, uint32_t count, const char *what)
{
    uint32_t i;
    for (i = first; i < first + count; i++)
        if (r->values[i].q < 0) {
            fail_slot(r, FXRT_NFF_OUT_OF_RANGE, i);
            say(r, what);
            say(r, " must not be negative");
            return 0;
        }
    return 1;
}

/* Whether a pin-hole of angle `fov` (0 < fov < 180) can be set up at all, as
 * fxrt_scene_check tries it (fxrt_view_setup at 1 x 1 pixels): in Q16.16 the
 * tangent of half an angle below about 0.0002 degrees is 0. */
static int angle_resolves(fx_real fov)
{
    fxrt_camera c;
    fxrt_view view;
    c.from = fx_vec3_make(0, 0, 0);
    c.at = fx_vec3_make(0, 0, FX_ONE);
    c.up = fx_vec3_make(0, FX_ONE, 0);
    c.fov = fov;
    c.hither = 0;
    c.kind = FXRT_CAMERA_PINHOLE;
    c.lens_radius = 0;
    c.focus = 0;
    return fxrt_view_setup(&c, 1, 1, &view) == FXRT_OK;
}

static void view_part_done(reader *r)
{
    uint32_t i;
    switch (r->group) {
    case G_FROM:
    case G_AT:
        extent_of(r, 0, -1);
        for (i = 0; i < 3; i++) {
            (r->group == G_FROM ? r->from_q : r->at_q)[i] = r->values[i].q;
            r->view_rounded = (uint8_t)(r->view_rounded | r->values[i].rounded);
        }
        if (r->group == G_FROM)
            r->camera.from = slot_vec(r, 0);
        else
            r->camera.at = slot_vec(r, 0);
        return;
    case G_UP:
        if (!r->measuring && !direction(r, 0, &r->camera.up)) {
            fail_slot(r, FXRT_NFF_DEGENERATE, 0);
            say(r, "the up vector is zero");
        }
        return;
    case G_ANGLE:
        if (!r->measuring && (r->values[0].q <= 0 || r->values[0].q >= (int64_t)180 << 16)) {
            fail_slot(r, FXRT_NFF_OUT_OF_RANGE, 0);
            say(r, "the angle must be above 0 and below 180 degrees");
        } else if (!r->measuring && !angle_resolves(r->values[0].value)) {
            fail_slot(r, FXRT_NFF_OUT_OF_RANGE, 0);
            say(r, "the angle is too narrow for any view (its tangent rounds to 0)");
        }
        r->camera.fov = r->values[0].value;
        return;
    case G_HITHER:
        extent_one(r, 0);
        if (!not_negative(r, 0, 1, "hither"))
            return;
        r->camera.hither = r->values[0].value;
        return;
    default: /* G_RESOLUTION */
        for (i = 0; i < 2; i++)
            if (r->values[i].q < 1 || r->values[i].q > (int64_t)FXRT_MAX_IMAGE_SIZE) {
                fail_slot(r, FXRT_NFF_OUT_OF_RANGE, i);
                say(r, "the resolution must be from 1 to ");
                say_u64(r, FXRT_MAX_IMAGE_SIZE);
                say(r, " pixels");
                return;
            }
        r->width = (uint32_t)r->values[0].q;
        r->height = (uint32_t)r->values[1].q;
        return;
    }
}

static const uint8_t view_required[] = {K_FROM, K_AT, K_UP, K_ANGLE};

static void view_done(reader *r)
{
    uint32_t i;
    for (i = 0; i < sizeof view_required; i++)
        if (!(r->view_parts & (1u << view_required[i]))) {
            fail_entity(r, FXRT_NFF_MISSING_NUMBERS);
            say(r, "'v' has no ");
            say_keyword(r, view_required[i]);
            say(r, " line");
            return;
        }
    if (!(r->view_parts & (1u << K_HITHER)))
        r->camera.hither = 0;
    r->has_view = 1;
    if (r->measuring)
        return;
    if (r->from_q[0] == r->at_q[0] && r->from_q[1] == r->at_q[1] && r->from_q[2] == r->at_q[2]) {
        fail_entity(r, FXRT_NFF_DEGENERATE);
        say(r, "'from' and 'at' are the same point");
        if (r->view_rounded) /* the scale made them one, or they are one in the file too */
            say_scale(r);
        return;
    }
    {
        fx_vec3 forward = fx_vec3_normalize(fx_vec3_sub(r->camera.at, r->camera.from));
        fx_vec3 right = fx_vec3_cross(forward, r->camera.up);
        if (right.x == 0 && right.y == 0 && right.z == 0) {
            fail_entity(r, FXRT_NFF_DEGENERATE);
            say(r, "'up' is parallel to the view direction");
            if (r->view_rounded)
                say_scale(r);
        }
    }
}

/* How far an area light of the pending #fxrt light reaches from its position
 * along an axis: the radius of a sphere, |u| + |v| of a rectangle (the bound
 * fxrt_scene_check takes, a margin over the corners at +-u/2 +-v/2). */
static uint64_t light_reach(const reader *r, int axis)
{
    if (!r->light.set)
        return 0;
    if (r->light_shape == FXRT_LIGHT_SPHERE)
        return magnitude(r->light_q[0]);
    return add_magnitudes(magnitude(r->light_q[axis]), magnitude(r->light_q[3 + axis]));
}

static void light_done(reader *r)
{
    uint64_t reach = 0;
    int axis, area = r->light.set;
    /* the light's point is a position; all an area light reaches must be in
     * range too, like a sphere's, and it is the directive's length that makes
     * it reach further */
    extent_of(r, 0, -1);
    for (axis = 0; axis < 3; axis++) {
        uint64_t m = add_magnitudes(magnitude(r->values[axis].q), light_reach(r, axis));
        reach = m > reach ? m : reach;
    }
    if (area)
        reach_value(r, reach, r->light_line, r->light_column);
    r->light.set = 0; /* the directive was for this l */
    if (!r->measuring && reach >= LIMIT) { /* only with a scale given: the auto one fits it */
        fail_entity(r, FXRT_NFF_OUT_OF_RANGE);
        say(r, "the area light reaches 16384 or more at the scale 2^");
        say_int(r, r->scale);
        return;
    }
    r->light_stored = (uint8_t)room(r, A_LIGHTS, 1);
    if (r->light_stored) {
        fxrt_light *l = &r->arrays->lights[r->needed.lights - 1];
        l->position = slot_vec(r, 0);
        l->color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
        l->sphere = 0; /* (looked at for FXRT_LIGHT_ON_SPHERE only) */
        l->edge_u = l->edge_v = fx_vec3_make(0, 0, 0);
        l->radius = 0;
        l->shape = FXRT_LIGHT_POINT;
        l->samples = 1;
        if (area) {
            l->shape = r->light_shape;
            l->samples = r->light_samples;
            if (l->shape == FXRT_LIGHT_SPHERE) {
                l->radius = r->light_radius;
            } else {
                l->edge_u = r->light_u;
                l->edge_v = r->light_v;
            }
        }
    }
}

static void light_color_done(reader *r)
{
    uint32_t i;
    if (r->measuring || !not_negative(r, 0, 3, "a light colour"))
        return;
    for (i = 0; i < 3; i++)
        if ((uint64_t)r->values[i].q >= LIMIT) { /* fxrt_scene_check's bound */
            fail_slot(r, FXRT_NFF_OUT_OF_RANGE, i);
            say(r, "a light colour must be below 16384");
            return;
        }
    if (r->light_stored)
        r->arrays->lights[r->needed.lights - 1].color = slot_vec(r, 0);
}

static void fill_done(reader *r)
{
    static const char *const names[8] = {"red", "green", "blue", "Kd", "Ks", "Shine", "T", "ior"};
    int stored, glossy = r->gloss.set, dispersive = r->abbe.set;
    uint32_t i;
    r->gloss.set = r->abbe.set = 0; /* the directives were for this f */
    stored = room(r, A_MATERIALS, 1);
    if (r->needed.materials > 65535) {
        fail_entity(r, FXRT_NFF_OUT_OF_RANGE);
        say(r, "more than 65535 materials (f): the index has 16 bits");
        return;
    }
    r->material = (uint16_t)(r->needed.materials - 1);
    r->has_material = 1;
    if (r->measuring)
        return;
    for (i = 0; i < 7; i++)
        if (!not_negative(r, i, 1, names[i]))
            return;
    if (r->values[6].q > 0 && r->values[7].q <= 0) {
        fail_slot(r, FXRT_NFF_OUT_OF_RANGE, 7);
        say(r, "ior must be above 0 for a transmitting surface");
        return;
    }
    if (stored) {
        fxrt_material *m = &r->arrays->materials[r->material];
        default_material(m, r->options);
        m->color = slot_vec(r, 0);
        m->diffuse = r->values[3].value;
        m->specular = r->values[4].value; /* Ks: the Phong highlight ... */
        m->reflect = r->values[4].value;  /* ... and the mirror ray */
        m->shine = r->values[5].value;
        m->transmit = r->values[6].value;
        m->ior = r->values[6].q > 0 ? r->values[7].value : FX_ONE;
        if (r->options->lighting == FXRT_NFF_LIGHTING_SPD) /* 1 - Kd - Ks - T, from 0 */
            m->ambient = fx_max(0, fx_sub(fx_sub(fx_sub(FX_ONE, m->diffuse), m->specular), m->transmit));
        if (glossy)
            m->gloss = r->gloss_value;
        if (dispersive)
            m->abbe = r->abbe_value;
    }
}

static void radius_error(reader *r, uint32_t index, const char *what)
{
    fail_slot(r, FXRT_NFF_DEGENERATE, index);
    say(r, what);
    if (r->values[index].q == 0 && r->values[index].nonzero && r->values[index].q >= 0) {
        say(r, " rounds to 0");
        say_scale(r);
    } else {
        say(r, " must be above 0");
    }
}

static void sphere_done(reader *r)
{
    uint16_t material = object_material(r);
    int stored = room(r, A_SPHERES, 1);
    extent_of(r, 0, 3);
    if (r->measuring)
        return;
    if (r->values[3].q <= 0 || !r->values[3].nonzero) {
        radius_error(r, 3, "the sphere's radius");
        return;
    }
    small_primitive(r, FXRT_KIND_SPHERE, 2 * (uint64_t)r->values[3].q);
    if (stored && !r->failed) {
        fxrt_sphere *s = &r->arrays->spheres[r->needed.spheres - 1];
        s->center = slot_vec(r, 0);
        s->radius = r->values[3].value;
        s->material = material;
    }
}

/* A cone's size across in ulps: its length or its larger diameter, the less;
 * the length exact while it is below SMALL. */
static uint64_t cone_across(const reader *r)
{
    uint64_t rb = magnitude(r->values[3].q), ra = magnitude(r->values[7].q);
    uint64_t diameter = 2 * (rb > ra ? rb : ra), length2 = 0, length = 0;
    uint32_t i;
    for (i = 0; i < 3; i++) {
        uint64_t d = magnitude(r->values[4 + i].q - r->values[i].q);
        if (d >= SMALL)
            return diameter; /* the length is no less than SMALL */
        length2 += d * d;
    }
    while ((length + 1) * (length + 1) <= length2)
        length++;
    return length < diameter ? length : diameter;
}

static void cone_done(reader *r)
{
    uint16_t material = object_material(r);
    int stored = room(r, A_CONES, 1);
    int64_t rb = r->values[3].q, ra = r->values[7].q;
    fxrt_cone cone;
    fxrt_cone_fit fit;
    extent_of(r, 0, 3);
    extent_of(r, 4, 7);
    if (r->measuring)
        return;
    if ((rb > 0 && ra < 0) || (rb < 0 && ra > 0)) {
        fail_slot(r, FXRT_NFF_DEGENERATE, 7);
        say(r, "the cone's radii have opposite signs");
        return;
    }
    if (rb == 0 && ra == 0) {
        fail_slot(r, FXRT_NFF_DEGENERATE, 3);
        if (r->values[3].nonzero || r->values[7].nonzero) {
            say(r, "the cone's radii round to 0");
            say_scale(r);
        } else {
            say(r, "the cone's radii are both 0");
        }
        return;
    }
    if (r->values[0].q == r->values[4].q && r->values[1].q == r->values[5].q &&
        r->values[2].q == r->values[6].q) {
        uint32_t i;
        int rounded = 0;
        for (i = 0; i < 8; i++)
            rounded |= r->values[i].rounded;
        fail_entity(r, FXRT_NFF_DEGENERATE);
        say(r, "the cone's base and apex are the same point");
        if (rounded)
            say_scale(r);
        return;
    }
    /* negative radii (NFF: only the inside is seen) are drawn as positive ones */
    cone.base = slot_vec(r, 0);
    cone.apex = slot_vec(r, 4);
    cone.base_radius = fx_abs(r->values[3].value);
    cone.apex_radius = fx_abs(r->values[7].value);
    cone.material = material;
    if (!fxrt_fit_cone(&cone, &fit)) {
        fail_entity(r, FXRT_NFF_DEGENERATE);
        say(r, "the cone is too short to have an axis");
        say_scale(r);
        return;
    }
    small_primitive(r, FXRT_KIND_CONE, cone_across(r));
    if (stored && !r->failed)
        r->arrays->cones[r->needed.cones - 1] = cone;
}

static void background_done(reader *r)
{
    if (!r->measuring && not_negative(r, 0, 3, "the background colour"))
        r->background = slot_vec(r, 0);
}

/* p n / pp n: the count; the vertices follow */
static void count_done(reader *r)
{
    int64_t n = r->values[0].q;
    int patches = r->entity == K_PP;
    if (n < 0) {
        fail_slot(r, FXRT_NFF_OUT_OF_RANGE, 0);
        say(r, "a negative vertex count");
        return;
    }
    if (n < 3) {
        fail_slot(r, FXRT_NFF_DEGENERATE, 0);
        say(r, "a polygon of ");
        say_int(r, (int32_t)n);
        say(r, n == 1 ? " vertex" : " vertices");
        say(r, ": it needs at least 3");
        return;
    }
    if (n > 65535) {
        fail_slot(r, FXRT_NFF_OUT_OF_RANGE, 0);
        say(r, "a polygon of more than 65535 vertices");
        return;
    }
    (void)object_material(r);
    r->vertex_total = (uint32_t)n;
    r->vertex_index = 0;
    r->has_a = 0;
    r->spans = 0;
    r->fan_dropped = 0;
    r->polygon_rounded = 0;
    if (patches) {
        r->store_polygon = (uint8_t)room(r, A_PATCHES, (uint32_t)n - 2);
    } else {
        int polygon = room(r, A_POLYGONS, 1);
        r->polygon_first = r->needed.vertices;
        r->store_polygon = (uint8_t)(room(r, A_VERTICES, (uint32_t)n) && polygon);
    }
    r->group = patches ? G_PATCH_VERTEX : G_VERTEX;
}

static void vertex_done(reader *r)
{
    fx_vec3 v = slot_vec(r, 0), n = fx_vec3_make(0, 0, 0);
    uint32_t i = r->vertex_index++, axis;
    extent_of(r, 0, -1);
    if (r->measuring)
        return;
    for (axis = 0; axis < 3; axis++) {
        int32_t q = (int32_t)r->values[axis].q; /* a coordinate converted: below LIMIT, 2^30 */
        r->low[axis] = i == 0 || q < r->low[axis] ? q : r->low[axis];
        r->high[axis] = i == 0 || q > r->high[axis] ? q : r->high[axis];
        r->polygon_rounded = (uint8_t)(r->polygon_rounded | r->values[axis].rounded);
    }
    if (r->group == G_PATCH_VERTEX && !direction(r, 3, &n)) {
        fail_slot(r, FXRT_NFF_ZERO_NORMAL, 3);
        say(r, "the vertex normal has zero length");
        return;
    }
    /* the collinearity test, one vertex at a time */
    if (i == 0) {
        r->v0 = v;
        r->n0 = n;
    } else if (!r->has_a) {
        if (!same_point(&v, &r->v0)) {
            r->va = v;
            r->has_a = 1;
        }
    } else if (!r->spans) {
        r->spans = (uint8_t)not_collinear(&r->v0, &r->va, &v);
    }
    if (r->group == G_VERTEX) {
        if (r->store_polygon)
            r->arrays->vertices[r->polygon_first + i] = v;
    } else if (i >= 2) {
        /* pp: a fan of triangles from the first vertex; degenerate ones of a
         * larger polygon are left out */
        fxrt_patch p;
        fxrt_plane_fit fit;
        p.vertex[0] = r->v0;
        p.vertex[1] = r->vprev;
        p.vertex[2] = v;
        p.normal[0] = r->n0;
        p.normal[1] = r->nprev;
        p.normal[2] = n;
        p.material = r->material;
        if (!fxrt_fit_polygon(p.vertex, 3, &fit))
            r->fan_dropped++;
        else if (r->store_polygon)
            r->arrays->patches[r->patches_stored++] = p;
    }
    r->vprev = v;
    r->nprev = n;
}

/* Triangles or a polygon left out (drop_degenerate): counted and warned of. */
static void left_out(reader *r, uint32_t count)
{
    r->dropped += count;
    warn(r, FXRT_NFF_WARNING_LEFT_OUT, r->entity == K_PP ? FXRT_KIND_PATCH : FXRT_KIND_POLYGON, count);
}

/* A polygon without area: an error, or left out (drop_degenerate).  When its
 * vertices span a plane in the number type (`spans`: it is the resolution that
 * leaves no area) or were rounded, the error names the scale. */
static void degenerate_polygon(reader *r, int spans, uint32_t count)
{
    if (r->options->drop_degenerate) {
        left_out(r, count);
        return;
    }
    fail_entity(r, FXRT_NFF_DEGENERATE);
    if (spans || r->polygon_rounded) {
        say(r, r->vertex_total == 3 ? "the triangle has no area" : "the polygon has no area");
        say_scale(r);
    } else {
        say(r, "the polygon's vertices are collinear or fewer than 3 are distinct");
    }
}

/* The largest side of the box around the polygon's vertices, in ulps. */
static uint64_t polygon_across(const reader *r)
{
    uint64_t most = 0;
    uint32_t axis;
    for (axis = 0; axis < 3; axis++)
        if ((uint64_t)((int64_t)r->high[axis] - r->low[axis]) > most)
            most = (uint64_t)((int64_t)r->high[axis] - r->low[axis]);
    return most;
}

static void polygon_done(reader *r)
{
    fxrt_plane_fit fit;
    uint16_t kind = r->entity == K_PP ? FXRT_KIND_PATCH : FXRT_KIND_POLYGON;
    if (r->measuring)
        return;
    if (!r->spans) {
        /* a pp: every triangle of its fan is without area */
        degenerate_polygon(r, 0, r->entity == K_PP ? r->fan_dropped : 1);
        return;
    }
    if (r->entity == K_PP) {
        /* the fan's triangles without area are left out: a larger polygon may
         * have some, a triangle is then degenerate itself */
        if (r->vertex_total == 3 && r->fan_dropped) {
            degenerate_polygon(r, 1, 1);
            return;
        }
        if (r->fan_dropped)
            left_out(r, r->fan_dropped);
        small_primitive(r, kind, polygon_across(r));
        return;
    }
    if (r->store_polygon) {
        fxrt_polygon *p = &r->arrays->polygons[r->polygons_stored];
        if (!fxrt_fit_polygon(r->arrays->vertices + r->polygon_first, r->vertex_total, &fit)) {
            degenerate_polygon(r, 1, 1);
            return;
        }
        small_primitive(r, kind, polygon_across(r));
        if (r->failed)
            return;
        p->first = r->polygon_first;
        p->count = (uint16_t)r->vertex_total;
        p->material = r->material;
        r->polygons_stored++;
    }
}

/* A group of numbers is complete. */
static void group_done(reader *r)
{
    switch (r->group) {
    case G_FROM:
    case G_AT:
    case G_UP:
    case G_ANGLE:
    case G_HITHER:
    case G_RESOLUTION:
        view_part_done(r);
        r->last_keyword = (uint8_t)(K_FROM + (r->group - G_FROM));
        r->group = G_NONE; /* the next part, or the end of the view */
        return;
    case G_LIGHT:
        light_done(r);
        r->can_end = 1; /* a colour may follow */
        return;
    case G_COUNT:
        count_done(r);
        return;
    case G_VERTEX:
    case G_PATCH_VERTEX:
        vertex_done(r);
        if (r->vertex_index < r->vertex_total)
            return;
        polygon_done(r);
        break;
    case G_LIGHT_COLOR: light_color_done(r); break;
    case G_FILL: fill_done(r); break;
    case G_CONE: cone_done(r); break;
    case G_SPHERE: sphere_done(r); break;
    default: background_done(r); break;
    }
    r->last_keyword = r->entity;
    r->entity = K_NONE;
    r->group = G_NONE;
}

/* What the current group still lacks, for the messages. */
static void say_progress(reader *r)
{
    if (r->group == G_COUNT) {
        say(r, " before its vertex count");
    } else if (r->group == G_VERTEX || r->group == G_PATCH_VERTEX) {
        say(r, " in vertex ");
        say_u64(r, r->vertex_index + 1u);
        say(r, " of ");
        say_u64(r, r->vertex_total);
    } else if (r->group == G_LIGHT_COLOR) { /* l: its position, then its colour */
        say_numbers_read(r, group_size[G_LIGHT] + r->have, group_size[G_LIGHT] + group_size[G_LIGHT_COLOR]);
    } else {
        say_numbers_read(r, r->have, group_size[r->group]);
    }
}

static uint8_t group_keyword(const reader *r)
{
    return r->group >= G_FROM && r->group <= G_RESOLUTION ? (uint8_t)(K_FROM + (r->group - G_FROM))
                                                          : r->entity;
}

/* The current group's numbers end short: `found` (the current word, or the
 * directive word) came at line:column instead.  The error is where the group
 * starts: a polygon's vertex at its first number, a view's part at its word,
 * any other group at its entity's keyword. */
static void short_numbers(reader *r, int directive, uint32_t line, uint32_t column)
{
    uint8_t keyword = group_keyword(r);
    uint32_t at_line = r->entity_line, at_column = r->entity_column;
    if ((r->group == G_VERTEX || r->group == G_PATCH_VERTEX) && r->have > 0) {
        at_line = r->values[0].line;
        at_column = r->values[0].column;
    } else if (r->entity == K_V) {
        at_line = r->part_line;
        at_column = r->part_column;
    }
    fail(r, FXRT_NFF_MISSING_NUMBERS, at_line, at_column);
    say_keyword(r, keyword);
    say(r, " lacks numbers: found ");
    if (directive)
        say(r, "'" DIRECTIVE_WORD "'");
    else
        say_token(r);
    say(r, " at ");
    say_position(r, line, column);
    say_progress(r);
}

static void end_entity(reader *r)
{
    if (r->entity == K_V)
        view_done(r);
    if (r->entity == K_L)
        r->last_keyword = K_L;
    r->entity = K_NONE;
    r->group = G_NONE;
    r->can_end = 0;
}

static void begin_entity(reader *r, uint8_t k)
{
    r->entity_line = r->token_line;
    r->entity_column = r->token_column;
    r->have = 0;
    r->can_end = 0;
    switch (k) {
    case K_V: r->group = G_NONE; r->view_parts = 0; r->view_rounded = 0; break;
    case K_B: r->group = G_BACKGROUND; break;
    case K_L: r->group = G_LIGHT; break;
    case K_F: r->group = G_FILL; break;
    case K_C: r->group = G_CONE; break;
    case K_S: r->group = G_SPHERE; break;
    case K_P:
    case K_PP: r->group = G_COUNT; break;
    default:
        fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->token_line, r->token_column);
        if (k >= K_FROM && k <= K_RESOLUTION) {
            say_token(r);
            say(r, " outside a view: it belongs after 'v'");
        } else {
            say(r, "unknown keyword ");
            say_token(r);
        }
        return;
    }
    r->entity = k;
}

static uint8_t keyword_of(const char *text, uint32_t length)
{
    uint8_t k;
    for (k = 1; k < K_COUNT; k++) {
        const char *name = keyword_names[k];
        uint32_t i = 0;
        while (i < length && name[i] && name[i] == text[i])
            i++;
        if (i == length && name[i] == 0)
            return k;
    }
    return K_NONE;
}

static void on_word(reader *r)
{
    uint8_t k = r->text_cut ? (uint8_t)K_NONE : keyword_of(r->text, r->text_length);
    if (r->entity != K_NONE) {
        if (r->entity == K_V && r->group == G_NONE && k >= K_FROM && k <= K_RESOLUTION) {
            r->group = (uint8_t)(G_FROM + (k - K_FROM));
            r->have = 0;
            r->part_line = r->token_line;
            r->part_column = r->token_column;
            r->view_parts = (uint8_t)(r->view_parts | (1u << k));
            return;
        }
        if (r->group != G_NONE && !r->can_end) {
            short_numbers(r, 0, r->token_line, r->token_column);
            return;
        }
        end_entity(r);
        if (r->failed)
            return;
    }
    begin_entity(r, k);
}

static void on_number(reader *r)
{
    slot *s;
    if (r->entity == K_NONE || (r->entity == K_V && r->group == G_NONE)) {
        uint8_t last = r->last_keyword;
        fail(r, FXRT_NFF_EXTRA_NUMBERS, r->token_line, r->token_column);
        say(r, "number ");
        say_token(r);
        say(r, " where a keyword belongs");
        if (last == K_P || last == K_PP) {
            say(r, " (after the vertices of ");
            say_keyword(r, last);
            say_char(r, ')');
        } else if (last != K_NONE) {
            say(r, " (");
            say_keyword(r, last);
            say(r, " takes ");
            say(r, last == K_L ? "3 or 6" : last == K_ANGLE || last == K_HITHER ? "1"
                   : last == K_RESOLUTION ? "2" : last == K_S ? "4" : last == K_F || last == K_C ? "8" : "3");
            say(r, ")");
        }
        return;
    }
    if (r->can_end) { /* l: the colour follows its position */
        r->group = G_LIGHT_COLOR;
        r->have = 0;
        r->can_end = 0;
    }
    /* have < group_size[group] <= 8 < MAX_VALUES: every group a number reaches
     * here has a size of at least 1 (begin_entity gives every entity but v one,
     * and v's numbers need one of its parts), and group_done is called, and
     * have reset, when have reaches it */
    s = &r->values[r->have];
    s->line = r->token_line;
    s->column = r->token_column;
    convert(r, s, role_of(r->group, r->have));
    if (r->failed)
        return;
    if (++r->have == group_size[r->group]) {
        r->have = 0;
        group_done(r);
    }
}

/* ---- #fxrt directives ---- */

/* Whether the current word is `name`. */
static int word_is(const reader *r, const char *name)
{
    uint32_t i = 0;
    if (r->text_cut)
        return 0;
    while (i < r->text_length && name[i] && name[i] == r->text[i])
        i++;
    return i == r->text_length && name[i] == 0;
}

static pending *pending_of(reader *r, uint8_t directive)
{
    switch (directive) {
    case D_GLOSS: return &r->gloss;
    case D_ABBE: return &r->abbe;
    case D_LIGHT: return &r->light;
    default: return &r->lens;
    }
}

/* the numbers the directive takes: at most, and at least (lens: its focus may be left out) */
static uint32_t directive_most(const reader *r)
{
    switch (r->directive) {
    case D_LIGHT: return r->directive_shape == FXRT_LIGHT_RECT ? 7u : 2u;
    case D_LENS: return 2u;
    default: return 1u;
    }
}

static uint32_t directive_least(const reader *r)
{
    return r->directive == D_LENS ? 1u : directive_most(r);
}

static uint8_t directive_role(const reader *r, uint32_t index)
{
    switch (r->directive) {
    case D_LIGHT:
        if (index + 1 == directive_most(r))
            return R_WHOLE; /* the samples */
        return r->directive_shape == FXRT_LIGHT_RECT ? R_COORD : R_RADIUS;
    case D_LENS: return index == 0 ? R_RADIUS : R_FOCUS;
    default: return R_PLAIN; /* gloss, abbe: exponents and ratios do not scale */
    }
}

/* '#fxrt gloss', '#fxrt light rect' */
static void say_directive(reader *r)
{
    say(r, "'" DIRECTIVE_WORD " ");
    say(r, directive_names[r->directive < D_COUNT ? r->directive : 0]);
    if (r->directive == D_LIGHT && r->directive_shape != FXRT_LIGHT_POINT)
        say(r, r->directive_shape == FXRT_LIGHT_RECT ? " rect" : " sphere");
    say_char(r, '\'');
}

/* A value its check passed as not negative: one that rounds to 0 at 2^-16 is 0
 * in every build (a gloss of 1e-9 would be a perfect mirror in the fixed build
 * but a glossy one, and a dispersive glass, in the float build). */
static fx_real checked_value(const slot *s)
{
    return s->q <= 0 ? 0 : s->value;
}

/* 1 (and the error) when `bad` */
static int directive_out_of_range(reader *r, const slot *s, int bad, const char *what)
{
    if (bad) {
        fail(r, FXRT_NFF_OUT_OF_RANGE, s->line, s->column);
        say(r, what);
    }
    return bad;
}

/* The number `index` of the directive, converted: checked (in the second pass,
 * as the numbers of entities are) and kept for what it is for. */
static void directive_value(reader *r, const slot *s, uint32_t index)
{
    switch (r->directive) {
    case D_GLOSS:
        if (r->measuring)
            return;
        if (!directive_out_of_range(r, s, s->q < 0, "the gloss must not be negative"))
            r->gloss_value = checked_value(s);
        return;
    case D_ABBE:
        if (r->measuring)
            return;
        /* the fixed check of fxrt_scene_check, on the rounded value; the float
         * builds get the same answer from the same integer */
        if (!directive_out_of_range(r, s, s->q != 0 && s->q < (int64_t)4 << 16,
                                    "the Abbe number must be 0 (no dispersion) or at least 4"))
            r->abbe_value = s->q == 0 ? 0 : fx_max(s->value, FXRT_MIN_ABBE);
        return;
    case D_LIGHT:
        if (index + 1 == directive_most(r)) {
            if (!r->measuring &&
                !directive_out_of_range(r, s, s->q < 1 || s->q > FXRT_MAX_LIGHT_SAMPLES,
                                        "the light's samples must be from 1 to 16 (per side)"))
                r->light_samples = (uint8_t)s->q;
            return;
        }
        r->light_q[index] = s->q;
        if (index == 0) {
            r->light_line = s->line;
            r->light_column = s->column;
        }
        if (r->measuring)
            return;
        if (r->directive_shape == FXRT_LIGHT_SPHERE) {
            if (!directive_out_of_range(r, s, s->q < 0, "the light's radius must not be negative"))
                r->light_radius = checked_value(s);
        } else {
            fx_vec3 *edge = index < 3 ? &r->light_u : &r->light_v;
            *(index % 3 == 0 ? &edge->x : index % 3 == 1 ? &edge->y : &edge->z) = s->value;
        }
        return;
    default: /* D_LENS */
        if (index == 0) { /* its reach is measured at the end (end_directives); the focus never counts */
            r->lens_q = s->q;
            r->lens_line = s->line;
            r->lens_column = s->column;
        }
        if (r->measuring)
            return;
        if (directive_out_of_range(r, s, s->q < 0,
                                   index == 0 ? "the lens radius must not be negative"
                                              : "the focus distance must not be negative"))
            return;
        if (index == 0)
            r->camera.lens_radius = checked_value(s);
        else
            r->camera.focus = checked_value(s);
        return;
    }
}

/* "#fxrt" and a blank at the start of a line: its words follow. */
static void begin_directive(reader *r)
{
    r->in_comment = 0;
    r->in_directive = 1;
    r->directive = D_NONE;
    r->directive_shape = FXRT_LIGHT_POINT;
    r->directive_have = 0;
    if (r->group != G_NONE && !r->can_end) {
        /* amid an entity's numbers, whether it is for this f or l or for the
         * next would be a guess: an error, as a keyword there is */
        short_numbers(r, 1, r->hash_line, r->hash_column);
    }
}

static void directive_word(reader *r)
{
    uint8_t d;
    if (r->directive == D_NONE) {
        for (d = D_COUNT - 1; d > D_NONE && !word_is(r, directive_names[d]); d--)
            ;
        if (d == D_NONE) {
            fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->token_line, r->token_column);
            say(r, "unknown directive ");
            say_token(r);
            say(r, ": " DIRECTIVE_WORD " takes gloss, abbe, light or lens");
            return;
        }
        if (pending_of(r, d)->set) {
            /* the first would be lost (or, for the lens, overruled) without a word */
            fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->token_line, r->token_column);
            say(r, "a second '" DIRECTIVE_WORD " ");
            say(r, directive_names[d]);
            say(r, d == D_LENS ? "'" : d == D_LIGHT ? "' before its 'l'" : "' before its 'f'");
            say(r, " (the first: line ");
            say_u64(r, pending_of(r, d)->line);
            say_char(r, ')');
            return;
        }
        r->directive = d;
        r->directive_line = r->token_line;
        r->directive_column = r->token_column;
        return;
    }
    if (r->directive == D_LIGHT && r->directive_shape == FXRT_LIGHT_POINT) {
        r->directive_shape = word_is(r, "sphere") ? FXRT_LIGHT_SPHERE
                             : word_is(r, "rect") ? FXRT_LIGHT_RECT : FXRT_LIGHT_POINT;
        if (r->directive_shape == FXRT_LIGHT_POINT) {
            fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->token_line, r->token_column);
            say(r, "unknown light shape ");
            say_token(r);
            say(r, ": '" DIRECTIVE_WORD " light' takes sphere or rect");
        }
        return;
    }
    if (r->directive_have >= directive_least(r)) {
        fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->token_line, r->token_column);
        say_token(r);
        say(r, " after the numbers of ");
        say_directive(r);
        return;
    }
    fail(r, FXRT_NFF_MISSING_NUMBERS, r->token_line, r->token_column);
    say_directive(r);
    say(r, " lacks numbers: found ");
    say_token(r);
    say_numbers_read(r, r->directive_have, directive_most(r));
}

static void directive_number(reader *r)
{
    slot s;
    uint32_t index = r->directive_have;
    if (r->directive == D_NONE || (r->directive == D_LIGHT && r->directive_shape == FXRT_LIGHT_POINT)) {
        fail(r, FXRT_NFF_EXTRA_NUMBERS, r->token_line, r->token_column);
        say(r, "number ");
        say_token(r);
        say(r, r->directive == D_NONE ? " where a directive belongs: gloss, abbe, light or lens"
                                      : " where the light's shape belongs: sphere or rect");
        return;
    }
    if (index == directive_most(r)) {
        fail(r, FXRT_NFF_EXTRA_NUMBERS, r->token_line, r->token_column);
        say(r, "number ");
        say_token(r);
        say(r, " after the numbers of ");
        say_directive(r);
        say(r, " (it takes ");
        if (r->directive == D_LENS)
            say(r, "1 or 2");
        else
            say_u64(r, directive_most(r));
        say_char(r, ')');
        return;
    }
    s.q = 0; /* convert leaves it for plain values in the first pass */
    s.line = r->token_line;
    s.column = r->token_column;
    convert(r, &s, directive_role(r, index));
    if (r->failed)
        return;
    r->directive_have++;
    directive_value(r, &s, index);
}

/* The end of the directive's line (or of the text, or a '#' after it). */
static void end_directive(reader *r)
{
    r->in_directive = 0;
    if (r->failed)
        return;
    if (r->directive == D_NONE) {
        fail(r, FXRT_NFF_UNKNOWN_KEYWORD, r->hash_line, r->hash_column);
        say(r, "'" DIRECTIVE_WORD "' names no directive: gloss, abbe, light or lens");
        return;
    }
    if (r->directive == D_LIGHT && r->directive_shape == FXRT_LIGHT_POINT) {
        fail(r, FXRT_NFF_MISSING_NUMBERS, r->directive_line, r->directive_column);
        say(r, "'" DIRECTIVE_WORD " light' lacks its shape: sphere or rect");
        return;
    }
    if (r->directive_have < directive_least(r)) {
        fail(r, FXRT_NFF_MISSING_NUMBERS, r->directive_line, r->directive_column);
        say_directive(r);
        say(r, " lacks numbers: the line ends");
        say_numbers_read(r, r->directive_have, directive_most(r));
        return;
    }
    pending_of(r, r->directive)->set = 1;
    pending_of(r, r->directive)->line = r->directive_line;
    pending_of(r, r->directive)->column = r->directive_column;
    if (r->directive == D_LIGHT)
        r->light_shape = r->directive_shape;
}

/* At the end of the text: a gloss, abbe or light directive without its f or l
 * (the earliest is named); and the lens around `from` in range (the first pass
 * measures its reach, the second checks it, which only a scale given can fail). */
static void end_directives(reader *r)
{
    static const uint8_t waiting[] = {D_GLOSS, D_ABBE, D_LIGHT};
    const pending *first = NULL;
    uint8_t which = D_NONE;
    uint32_t i;
    for (i = 0; i < sizeof waiting; i++) {
        const pending *p = pending_of(r, waiting[i]);
        if (p->set && (!first || p->line < first->line)) {
            first = p;
            which = waiting[i];
        }
    }
    if (first) {
        fail(r, FXRT_NFF_END_OF_FILE, first->line, first->column);
        say(r, "'" DIRECTIVE_WORD " ");
        say(r, directive_names[which]);
        say(r, which == D_LIGHT ? "' has no 'l' after it" : "' has no 'f' after it");
        return;
    }
    if (r->lens.set) {
        uint64_t m = 0;
        for (i = 0; i < 3; i++)
            if (magnitude(r->from_q[i]) > m)
                m = magnitude(r->from_q[i]);
        m = add_magnitudes(m, magnitude(r->lens_q));
        reach_value(r, m, r->lens_line, r->lens_column);
        if (!r->measuring && m >= LIMIT) {
            fail(r, FXRT_NFF_OUT_OF_RANGE, r->lens_line, r->lens_column);
            say(r, "the lens reaches 16384 or more around 'from' at the scale 2^");
            say_int(r, r->scale);
        }
    }
}

static void end_token(reader *r)
{
    r->in_token = 0;
    r->text[r->text_length] = 0;
    if (!r->token_is_number) {
        if (r->in_directive)
            directive_word(r);
        else
            on_word(r);
    } else if (!number_end(&r->number)) {
        fail(r, FXRT_NFF_MALFORMED_NUMBER, r->token_line, r->token_column);
        say(r, "malformed number ");
        say_token(r);
    } else if (r->in_directive) {
        directive_number(r);
    } else {
        on_number(r);
    }
}

static int blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* The line and column after the character c. */
static void advance(reader *r, char c)
{
    if (c == '\n') {
        r->line++;
        r->column = 1;
        r->line_blank = 1;
    } else {
        r->column++;
    }
}

/* One byte of the text. */
static void feed_char(reader *r, char c)
{
    if (r->in_comment) {
        if (r->hash_match == DIRECTIVE_LENGTH && (blank(c) || c == '\n')) {
            begin_directive(r); /* c separates its first word */
        } else {
            r->hash_match = (uint8_t)(r->hash_match > 0 && r->hash_match < DIRECTIVE_LENGTH &&
                                              c == DIRECTIVE_WORD[r->hash_match]
                                          ? r->hash_match + 1
                                          : 0);
            if (c == '\n')
                r->in_comment = 0;
            advance(r, c);
            return;
        }
    }
    if (blank(c) || c == '\n' || c == '#') {
        if (r->in_token)
            end_token(r);
        if (c == '#') {
            if (r->in_directive)
                end_directive(r); /* the rest of its line is a comment */
            r->in_comment = 1;
            r->hash_match = r->line_blank; /* a directive is the first word of its line */
            r->line_blank = 0;
            r->hash_line = r->line;
            r->hash_column = r->column;
        }
        if (c == '\n' && r->in_directive)
            end_directive(r);
        advance(r, c);
        return;
    }
    r->line_blank = 0;
    if (!r->in_token) {
        r->in_token = 1;
        r->token_line = r->line;
        r->token_column = r->column;
        r->text_length = 0;
        r->text_cut = 0;
        r->token_is_number = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
        if (r->token_is_number)
            decimal_reset(&r->number);
    }
    if (r->text_length < KEEP)
        r->text[r->text_length++] = c;
    else
        r->text_cut = 1;
    if (r->token_is_number)
        number_char(&r->number, c);
    r->column++;
}

/* A UTF-8 byte-order mark, which editors may put at the start of a text file:
 * skipped there (it takes no column); its bytes anywhere else are text. */
static const unsigned char byte_order_mark[3] = {0xEFu, 0xBBu, 0xBFu};
#define MARK_DONE 3

/* The text did not start with the whole mark: the bytes of it seen are text. */
static void no_mark(reader *r)
{
    uint8_t i, seen = r->mark;
    r->mark = MARK_DONE;
    for (i = 0; i < seen && !r->failed; i++)
        feed_char(r, (char)byte_order_mark[i]);
}

static void feed(reader *r, const char *bytes, size_t n)
{
    size_t i;
    for (i = 0; i < n && !r->failed; i++) {
        if (r->mark < MARK_DONE) {
            if ((unsigned char)bytes[i] == byte_order_mark[r->mark]) {
                r->mark++;
                continue;
            }
            no_mark(r);
            if (r->failed)
                return;
        }
        feed_char(r, bytes[i]);
    }
}

/* The end of the text. */
static void finish(reader *r)
{
    if (r->mark < MARK_DONE)
        no_mark(r); /* a text of fewer bytes than the mark, or of its first ones */
    if (r->failed)
        return;
    if (r->in_comment && r->hash_match == DIRECTIVE_LENGTH)
        begin_directive(r); /* "#fxrt" at the very end: a directive without a word */
    if (r->in_token && !r->failed)
        end_token(r);
    if (r->in_directive)
        end_directive(r);
    if (r->failed)
        return;
    if (r->entity != K_NONE) {
        if (r->group != G_NONE && !r->can_end) {
            fail_entity(r, FXRT_NFF_END_OF_FILE);
            say(r, "the file ends inside ");
            say_keyword(r, group_keyword(r));
            say_progress(r);
            return;
        }
        end_entity(r);
        if (r->failed)
            return;
    }
    end_directives(r);
}

/* ---- loading ---- */

typedef struct input {
    const fxrt_nff_source *source; /* or, when NULL, the text */
    const char *text;
    size_t length;
} input;

static void run(reader *r, const input *in)
{
    if (in->source) {
        char chunk[FXRT_NFF_CHUNK];
        for (;;) {
            long n = in->source->read(in->source->context, chunk, sizeof chunk);
            if (n < 0 || (unsigned long)n > sizeof chunk) {
                fail(r, FXRT_NFF_READ_FAILED, r->line, r->column);
                say(r, "the byte source reported an error");
                return;
            }
            if (n == 0)
                break;
            feed(r, chunk, (size_t)n);
            if (r->failed)
                return;
        }
    } else {
        feed(r, in->text, in->length);
        if (r->failed)
            return;
    }
    finish(r);
}

static void reader_init(reader *r, const fxrt_nff_options *options, const fxrt_nff_arrays *arrays,
                        int measuring, int32_t scale)
{
    unsigned char *bytes = (unsigned char *)r;
    size_t i;
    for (i = 0; i < sizeof *r; i++)
        bytes[i] = 0;
    r->options = options;
    r->arrays = arrays;
    r->measuring = (uint8_t)measuring;
    r->scale = scale;
    r->line = 1;
    r->column = 1;
    r->line_blank = 1;
    default_camera(&r->camera);
}

/* After both passes: every array that overflowed makes the error. */
static void check_capacity(reader *r)
{
    int which, more = 0;
    if (!r->overflow)
        return;
    for (which = A_MATERIALS; which <= A_LIGHTS; which++)
        if (which != r->overflow - 1 &&
            *count_of(&r->needed, which) > capacity_of(&r->arrays->capacity, which))
            more++;
    which = r->overflow - 1;
    fail(r, FXRT_NFF_CAPACITY, r->overflow_line, r->overflow_column);
    say(r, "too many ");
    say(r, array_names[which]);
    say(r, ": room for ");
    say_u64(r, capacity_of(&r->arrays->capacity, which));
    say(r, ", the file needs ");
    say_u64(r, *count_of(&r->needed, which));
    if (*count_of(&r->needed, which) == UINT32_MAX)
        say(r, " or more");
    if (more) {
        say(r, " (and ");
        say_u64(r, (uint64_t)more);
        say(r, more == 1 ? " more array is too small)" : " more arrays are too small)");
    }
}

/* After the second pass: a scene with no primitive is an error (a file with
 * nothing to render is more likely a wrong file than a wanted black image). */
static void check_geometry(reader *r)
{
    if (r->needed.spheres || r->needed.cones || r->polygons_stored || r->patches_stored)
        return;
    fail(r, FXRT_NFF_EMPTY_SCENE, 0, 0);
    if (r->dropped) {
        say(r, "the file has no geometry left: ");
        say_u64(r, r->dropped);
        say(r, r->dropped == 1 ? " polygon without area was left out" : " polygons without area were left out");
    } else {
        say(r, "the file has no geometry: no s, c, p or pp");
    }
}

static void empty_scene(fxrt_scene *scene, const fxrt_nff_arrays *arrays)
{
    scene->materials = arrays ? arrays->materials : NULL;
    scene->spheres = arrays ? arrays->spheres : NULL;
    scene->planes = NULL;
    scene->polygons = arrays ? arrays->polygons : NULL;
    scene->vertices = arrays ? arrays->vertices : NULL;
    scene->patches = arrays ? arrays->patches : NULL;
    scene->cones = arrays ? arrays->cones : NULL;
    scene->lights = arrays ? arrays->lights : NULL;
    scene->polygon_fits = arrays ? arrays->polygon_fits : NULL;
    scene->patch_fits = arrays ? arrays->patch_fits : NULL;
    scene->cone_fits = arrays ? arrays->cone_fits : NULL;
    scene->material_count = scene->sphere_count = scene->plane_count = scene->polygon_count = 0;
    scene->vertex_count = scene->patch_count = scene->cone_count = scene->light_count = 0;
    scene->background = fx_vec3_make(0, 0, 0);
    scene->ambient = fx_vec3_make(0, 0, 0);
    default_camera(&scene->camera);
    scene->bvh = NULL;
}

/* 1 / sqrt(n) for n >= 1, the weight of each of n lights.  Beyond 32767 lights
 * n is no Q16.16 number: 1 / sqrt(n) = 2^-k / sqrt(n / 4^k) with n / 4^k below
 * 32768 (k <= 9 for n < 2^32; n / 4^k to 2^-16, rounded). */
static fx_real light_weight(uint32_t n)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int k = 1;
    fx_real x;
    if (n <= 32767)
        return fx_rsqrt(fx_from_int((int32_t)n));
    while ((n >> (2 * k)) > 32767)
        k++;
    /* n < 2^15 4^k, so n 2^(16 - 2k) < 2^31 */
    x = 2 * k <= 16 ? (fx_real)(n << (16 - 2 * k))
                    : (fx_real)((n >> (2 * k - 16)) + ((n >> (2 * k - 17)) & 1u));
    return fx_div(FX_ONE >> k, fx_sqrt(x));
#else
    return n <= 32767 ? fx_rsqrt(fx_from_int((int32_t)n)) : fx_rsqrt((fx_real)n);
#endif
}

/* The scene of a successful second pass: counts, lighting convention, fits. */
static void build_scene(reader *r, fxrt_scene *scene)
{
    const fxrt_nff_arrays *a = r->arrays;
    uint32_t i, n = r->needed.lights;
    fx_real light = FX_ONE, ambient = 0;
    uint32_t degenerate = 0;
    empty_scene(scene, a);
    scene->material_count = r->needed.materials;
    scene->sphere_count = r->needed.spheres;
    scene->polygon_count = r->polygons_stored;
    scene->vertex_count = r->needed.vertices;
    scene->patch_count = r->patches_stored;
    scene->cone_count = r->needed.cones;
    scene->light_count = n;
    if (r->options->lighting != FXRT_NFF_LIGHTING_RAW) {
        light = light_weight(n == 0 ? 1 : n);
        if (r->options->lighting == FXRT_NFF_LIGHTING_NOTES)
            light = fx_mul(light, FX_HALF); /* sqrt(n) / 2n */
        ambient = r->options->lighting == FXRT_NFF_LIGHTING_NOTES ? light : FX_ONE;
    }
    for (i = 0; i < n; i++)
        a->lights[i].color = fx_vec3_scale(a->lights[i].color, light);
    scene->background = r->background;
    scene->ambient = fx_vec3_make(ambient, ambient, ambient);
    scene->camera = r->camera;
    if (scene->material_count > 0) {
        fxrt_scene_fits fits;
        fits.polygon_fits = a->polygon_fits;
        fits.patch_fits = a->patch_fits;
        fits.cone_fits = a->cone_fits;
        if (fxrt_scene_prepare(scene, &fits, &degenerate) != FXRT_OK || degenerate != 0) {
            fail(r, FXRT_NFF_DEGENERATE, 0, 0);
            say(r, "a primitive is degenerate once prepared");
        }
    }
}

static fxrt_status status_of(uint32_t code)
{
    switch (code) {
    case FXRT_NFF_OK: return FXRT_OK;
    case FXRT_NFF_OUT_OF_RANGE: return FXRT_ERR_RANGE;
    case FXRT_NFF_CAPACITY: return FXRT_ERR_CAPACITY;
    case FXRT_NFF_DEGENERATE:
    case FXRT_NFF_ZERO_NORMAL:
    case FXRT_NFF_EMPTY_SCENE: return FXRT_ERR_SCENE;
    case FXRT_NFF_READ_FAILED: return FXRT_ERR_INPUT;
    case FXRT_NFF_BAD_ARGUMENT: return FXRT_ERR_ARGUMENT;
    default: return FXRT_ERR_SYNTAX;
    }
}

static const char *arguments_problem(const fxrt_nff_options *o, const fxrt_nff_arrays *a)
{
    const fxrt_nff_counts *c = &a->capacity;
    if ((c->materials && !a->materials) || (c->spheres && !a->spheres) ||
        (c->polygons && (!a->polygons || !a->polygon_fits)) || (c->vertices && !a->vertices) ||
        (c->patches && (!a->patches || !a->patch_fits)) || (c->cones && (!a->cones || !a->cone_fits)) ||
        (c->lights && !a->lights))
        return "an array with a capacity is NULL";
    if (o->lighting > FXRT_NFF_LIGHTING_RAW)
        return "unknown lighting convention";
    if (!o->auto_scale && (o->scale_log2 < FXRT_NFF_SCALE_MIN || o->scale_log2 > FXRT_NFF_SCALE_MAX))
        return "scale_log2 is outside -24..16";
    return NULL;
}

/* No scale brings `magnitude` (Q16, the largest of its kind, found at line:column) into range. */
static void too_large(reader *r, const char *what, uint64_t magnitude, uint32_t line, uint32_t column)
{
    fail(r, FXRT_NFF_OUT_OF_RANGE, line, column);
    say(r, "the scene is too large for fixed point: ");
    say(r, what);
    say_u64(r, magnitude >> 16);
    say(r, magnitude >= MAGNITUDE_LIMIT ? " or more" : "");
}

static fxrt_status load(const input *in, const fxrt_nff_options *options, const fxrt_nff_arrays *arrays,
                        fxrt_scene *scene, fxrt_nff_info *info)
{
    reader r;
    fxrt_nff_options defaults;
    const char *problem = NULL;
    int32_t scale = 0, reach_scale = 0;
    uint32_t scale_line = 0, scale_column = 0, i;
    fxrt_status status;

    if (!options) {
        fxrt_nff_defaults(&defaults);
        options = &defaults;
    }
    if (!scene || !arrays)
        problem = "the scene or the arrays are NULL";
    else if (in->source && !in->source->read)
        problem = "the source has no read function";
    else if (in->source && options->auto_scale && !in->source->rewind)
        problem = "the auto scale reads twice: the source needs rewind";
    else if (!in->source && !in->text && in->length)
        problem = "the text is NULL";
    else
        problem = arguments_problem(options, arrays);
    reader_init(&r, options, arrays, 1, 0);
    if (problem) {
        fail(&r, FXRT_NFF_BAD_ARGUMENT, 0, 0);
        say(&r, problem);
    }
    if (!r.failed && options->auto_scale) {
        run(&r, in);
        if (!r.failed)
            check_capacity(&r);
        if (!r.failed && !choose_scale(r.extent, TARGET, &scale)) {
            too_large(&r, "a coordinate of ", r.extent, r.extent_line, r.extent_column);
        } else if (!r.failed && !choose_scale(r.reach, REACH_TARGET, &reach_scale)) {
            too_large(&r, "a light or lens reaching ", r.reach, r.reach_line, r.reach_column);
        } else if (!r.failed) {
            /* the token that set the scale: the one that keeps it from the next
             * larger, the lengths of directives only when they do */
            if (reach_scale < scale) {
                scale = reach_scale;
                scale_line = r.reach_line;
                scale_column = r.reach_column;
            } else if (scale < FXRT_NFF_SCALE_MAX) {
                scale_line = r.extent_line;
                scale_column = r.extent_column;
            }
        }
        if (!r.failed && in->source && in->source->rewind(in->source->context) != 0) {
            fail(&r, FXRT_NFF_READ_FAILED, 0, 0);
            say(&r, "the byte source cannot start again");
        }
    } else {
        scale = options->scale_log2;
    }
    if (!r.failed) {
        reader_init(&r, options, arrays, 0, scale);
        r.scale_line = scale_line;
        r.scale_column = scale_column;
        run(&r, in);
        if (!r.failed)
            check_capacity(&r);
        if (!r.failed)
            check_geometry(&r);
        if (!r.failed)
            build_scene(&r, scene);
    }
    status = status_of(r.failed ? r.error.code : FXRT_NFF_OK);
    if (r.failed && scene)
        empty_scene(scene, arrays);
    if (info) {
        info->scale_log2 = r.failed ? 0 : r.scale;
        info->scale_line = r.failed ? 0 : r.scale_line;
        info->scale_column = r.failed ? 0 : r.scale_column;
        info->width = r.failed ? 0 : r.width;
        info->height = r.failed ? 0 : r.height;
        info->has_view = r.failed ? 0 : r.has_view;
        info->needed = r.needed;
        info->dropped = r.failed ? 0 : r.dropped;
        info->lines = r.column > 1 ? r.line : r.line - 1;
        info->warning_count = r.failed ? 0 : r.warning_count;
        for (i = 0; i < FXRT_NFF_WARNINGS; i++) {
            fxrt_nff_warning none = {0, 0, 0, 0, 0};
            info->warnings[i] = !r.failed && i < r.warning_count ? r.warnings[i] : none;
        }
        info->error = r.error;
        if (!r.failed) {
            info->error.code = FXRT_NFF_OK;
            info->error.line = info->error.column = 0;
            info->error.message[0] = 0;
        }
    }
    return status;
}

void fxrt_nff_defaults(fxrt_nff_options *options)
{
    options->auto_scale = 1;
    options->scale_log2 = 0;
    options->two_sided = 1;
    options->drop_degenerate = 0;
    options->small_is_error = 0;
    options->lighting = FXRT_NFF_LIGHTING_SPD;
}

fxrt_status fxrt_nff_load(const fxrt_nff_source *source, const fxrt_nff_options *options,
                          const fxrt_nff_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info)
{
    input in;
    in.source = source;
    in.text = NULL;
    in.length = 0;
    if (!source) {
        static const fxrt_nff_source none = {NULL, NULL, NULL};
        in.source = &none;
    }
    return load(&in, options, arrays, scene, info);
}

fxrt_status fxrt_nff_load_buffer(const char *text, size_t length, const fxrt_nff_options *options,
                                 const fxrt_nff_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info)
{
    input in;
    in.source = NULL;
    in.text = text;
    in.length = length;
    return load(&in, options, arrays, scene, info);
}

const char *fxrt_nff_error_name(uint32_t code)
{
    static const char *const names[] = {
        "ok", "unknown keyword", "missing numbers", "extra numbers", "malformed number",
        "value out of range", "capacity exceeded", "degenerate geometry", "zero-length normal",
        "end of file inside an entity", "read failed", "bad argument", "empty scene"};
    return code < sizeof names / sizeof names[0] ? names[code] : "unknown error";
}
