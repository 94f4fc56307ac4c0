/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* ray_tree.c - the recorded ray tree of a pixel: keeping records within the
 * caller's array, and each record as one line of text with aligned columns (the
 * library prints nothing; the caller writes the lines where it likes). */
#include "fxrt_ray_tree.h"
#include "shade.h"

void fxrt_ray_tree_init(fxrt_ray_tree *tree, fxrt_ray_record *records, uint32_t capacity)
{
    tree->records = records;
    tree->capacity = records ? capacity : 0;
    tree->count = 0;
    tree->needed = 0;
    tree->sample = 0;
}

fxrt_ray_record *fxrt__ray_tree_add(fxrt_ray_tree *tree, uint32_t *number)
{
    fxrt_ray_record *rec = 0;
    *number = tree->needed;
    if (tree->count < tree->capacity && tree->count == tree->needed) {
        rec = &tree->records[tree->count++];
        rec->sample = tree->sample;
    }
    if (tree->needed < UINT32_MAX)
        tree->needed++;
    return rec;
}

/* ---- text ---- */

#if FXRT_RAY_TREE

/* Appends to a line of `size` bytes, always NUL-terminated; what does not fit is
 * left out. */
typedef struct text_line {
    char *text;
    size_t size, length;
} text_line;

/* An empty line over text[size]; 0 when there is no room even for its end. */
static int line_start(text_line *l, char *text, size_t size)
{
    l->text = text;
    l->size = size;
    l->length = 0;
    if (size == 0)
        return 0;
    text[0] = '\0';
    return 1;
}

static void put_char(text_line *l, char c)
{
    if (l->length + 1 < l->size) {
        l->text[l->length++] = c;
        l->text[l->length] = '\0';
    }
}

static void put_text(text_line *l, const char *s)
{
    while (*s)
        put_char(l, *s++);
}

/* spaces up to column `column` (at least one, unless at the start) */
static void pad_to(text_line *l, size_t column)
{
    if (l->length > 0)
        put_char(l, ' ');
    while (l->length < column && l->length + 1 < l->size)
        put_char(l, ' ');
}

static void put_uint(text_line *l, uint32_t v)
{
    char digits[10];
    int n = 0;
    do {
        digits[n++] = (char)('0' + v % 10);
        v /= 10;
    } while (v > 0);
    while (n > 0)
        put_char(l, digits[--n]);
}

/* v with three decimals, right-aligned in `width` characters.  In the fixed build
 * from the integer (v / 2^16, rounded to the nearest thousandth), no floating
 * point; in the float builds the value is clamped to what 32 bits of thousandths
 * hold. */
static void put_real(text_line *l, fx_real v, size_t width)
{
    char digits[16];
    int n = 0, negative;
    uint64_t thousandths;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    uint64_t m = v < 0 ? (uint64_t)0 - (uint64_t)(int64_t)v : (uint64_t)v;
    negative = v < 0;
    thousandths = (m * 1000u + 0x8000u) >> 16;
#else
    fx_real m = v < 0 ? -v : v;
    negative = v < 0;
    if (!(m < FX_CONST(4.0e6)))
        m = FX_CONST(4.0e6); /* also NaN */
    thousandths = (uint64_t)(m * FX_CONST(1000.0) + FX_CONST(0.5));
#endif
    if (thousandths == 0)
        negative = 0;
    do {
        digits[n++] = (char)('0' + thousandths % 10);
        thousandths /= 10;
        if (n == 3)
            digits[n++] = '.';
    } while (thousandths > 0 || n < 5);
    if (negative)
        digits[n++] = '-';
    while ((size_t)n < width--)
        put_char(l, ' ');
    while (n > 0)
        put_char(l, digits[--n]);
}

static void put_vec(text_line *l, fx_vec3 v, size_t width)
{
    put_real(l, v.x, width);
    put_real(l, v.y, width + 1);
    put_real(l, v.z, width + 1);
}

/* The columns: where each starts. */
enum { COL_TREE = 6, COL_T = 32, COL_HIT = 43, COL_WEIGHT = 64, COL_COLOR = 84, COL_ORIGIN = 104,
       COL_DIRECTION = 135 };

size_t fxrt_ray_tree_heading(char *text, size_t size)
{
    text_line l;
    if (!line_start(&l, text, size))
        return 0;
    put_text(&l, "    #");
    pad_to(&l, COL_TREE);
    put_text(&l, "ray");
    pad_to(&l, COL_T + 9 - 1);
    put_char(&l, 't');
    pad_to(&l, COL_HIT);
    put_text(&l, "hit");
    pad_to(&l, COL_WEIGHT);
    put_text(&l, "weight (r g b)");
    pad_to(&l, COL_COLOR);
    put_text(&l, "colour (r g b)");
    pad_to(&l, COL_ORIGIN);
    put_text(&l, "origin (x y z)");
    pad_to(&l, COL_DIRECTION);
    put_text(&l, "direction (x y z)");
    return l.length;
}

size_t fxrt_ray_tree_line(const fxrt_ray_tree *tree, uint32_t i, char *text, size_t size)
{
    const fxrt_ray_record *r;
    text_line l;
    unsigned indent;
    if (!line_start(&l, text, size) || !tree || i >= tree->count)
        return 0;
    r = &tree->records[i];
    /* the number, right-aligned, then the kind indented by level */
    {
        uint32_t digits = 1, v = i;
        while (v >= 10) {
            v /= 10;
            digits++;
        }
        while (l.length + digits < 5)
            put_char(&l, ' ');
    }
    put_uint(&l, i);
    pad_to(&l, COL_TREE);
    indent = 2u * (r->depth > 0 ? r->depth - 1u : 0u) + (r->kind == FXRT_RAY_SHADOW ? 2u : 0u);
    while (indent-- > 0)
        put_char(&l, ' ');
    put_text(&l, fxrt_ray_kind_name(r->kind));
    if (r->kind == FXRT_RAY_SHADOW) {
        put_text(&l, " light ");
        put_uint(&l, r->light);
    } else if (r->band > 0) { /* a band of dispersed light */
        put_text(&l, " band ");
        put_uint(&l, r->band);
    }
    pad_to(&l, COL_T);
    if (r->t == FX_MAX)
        put_text(&l, "        -");
    else
        put_real(&l, r->t, 9);
    pad_to(&l, COL_HIT);
    if (r->kind == FXRT_RAY_SHADOW) {
        put_text(&l, r->hit ? "blocked" : "lit");
        if (r->hit && r->primitive != FXRT_RECORD_NONE) {
            put_text(&l, ": ");
            put_text(&l, fxrt_kind_name(r->hit_kind));
            put_char(&l, ' ');
            put_uint(&l, r->primitive);
        }
    } else if (!r->hit) {
        put_text(&l, "miss");
    } else {
        put_text(&l, fxrt_kind_name(r->hit_kind));
        put_char(&l, ' ');
        put_uint(&l, r->primitive);
        put_text(&l, " m");
        put_uint(&l, r->material);
    }
    pad_to(&l, COL_WEIGHT);
    put_vec(&l, r->weight, 5);
    pad_to(&l, COL_COLOR);
    put_vec(&l, r->color, 5);
    pad_to(&l, COL_ORIGIN);
    put_vec(&l, r->ray.origin, 9);
    pad_to(&l, COL_DIRECTION);
    put_vec(&l, r->ray.direction, 6);
    return l.length;
}

#else /* FXRT_RAY_TREE 0: no tree is recorded, and no text is made of one */

size_t fxrt_ray_tree_heading(char *text, size_t size)
{
    if (text && size > 0)
        text[0] = '\0';
    return 0;
}

size_t fxrt_ray_tree_line(const fxrt_ray_tree *tree, uint32_t i, char *text, size_t size)
{
    (void)tree;
    (void)i;
    return fxrt_ray_tree_heading(text, size);
}

#endif
