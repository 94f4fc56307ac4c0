/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_directives.c - the #fxrt directives: gloss, abbe and light leave
 * values for the next f or l; lens sets the camera's (FXRT_NFF_DIRECTIVES 0:
 * their refusal only). */
#include "nff_internal.h"

#if FXRT_NFF_DIRECTIVES
static const char *const directive_names[D_COUNT] = {"", "gloss", "abbe", "light", "lens"};

/* Whether the current word is `name`. */
static int word_is(const reader *r, const char *name)
{
    uint32_t i = 0;
    if (r->lex.text_cut)
        return 0;
    while (i < r->lex.text_length && name[i] && name[i] == r->lex.text[i])
        i++;
    return i == r->lex.text_length && name[i] == 0;
}

static pending *pending_of(reader *r, uint8_t directive)
{
    switch (directive) {
    case D_GLOSS: return &r->dir.gloss;
    case D_ABBE: return &r->dir.abbe;
    case D_LIGHT: return &r->dir.light;
    default: return &r->dir.lens;
    }
}

/* the numbers the directive takes: at most, and at least (lens: its focus may be left out) */
static uint32_t directive_most(const reader *r)
{
    switch (r->dir.directive) {
    case D_LIGHT: return r->dir.directive_shape == FXRT_LIGHT_RECT ? 7u : 2u;
    case D_LENS: return 2u;
    default: return 1u;
    }
}

static uint32_t directive_least(const reader *r)
{
    return r->dir.directive == D_LENS ? 1u : directive_most(r);
}

static uint8_t directive_role(const reader *r, uint32_t index)
{
    switch (r->dir.directive) {
    case D_LIGHT:
        if (index + 1 == directive_most(r))
            return R_WHOLE; /* the samples */
        return r->dir.directive_shape == FXRT_LIGHT_RECT ? R_COORD : R_RADIUS;
    case D_LENS: return index == 0 ? R_RADIUS : R_FOCUS;
    default: return R_PLAIN; /* gloss, abbe: exponents and ratios do not scale */
    }
}

/* '#fxrt gloss', '#fxrt light rect' */
static void say_directive(reader *r)
{
    fxrt__nff_say(r, "'" DIRECTIVE_WORD " ");
    fxrt__nff_say(r, directive_names[r->dir.directive < D_COUNT ? r->dir.directive : 0]);
    if (r->dir.directive == D_LIGHT && r->dir.directive_shape != FXRT_LIGHT_POINT)
        fxrt__nff_say(r, r->dir.directive_shape == FXRT_LIGHT_RECT ? " rect" : " sphere");
    fxrt__nff_say_char(r, '\'');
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
        fxrt__nff_fail_at(r, F_RANGE, s->line, s->column);
        fxrt__nff_say(r, what);
    }
    return bad;
}

/* The number `index` of the directive, converted: checked (in the second pass,
 * as the numbers of entities are) and kept for what it is for. */
static void directive_value(reader *r, const slot *s, uint32_t index)
{
    switch (r->dir.directive) {
    case D_GLOSS:
        if (r->measuring)
            return;
        if (!directive_out_of_range(r, s, s->q < 0, "the gloss must not be negative"))
            r->dir.gloss_value = checked_value(s);
        return;
    case D_ABBE:
        if (r->measuring)
            return;
        /* the fixed check of fxrt_scene_check, on the rounded value; the float
         * builds get the same answer from the same integer */
        if (!directive_out_of_range(r, s, s->q != 0 && s->q < (int64_t)4 << 16,
                                    "the Abbe number must be 0 (no dispersion) or at least 4"))
            r->dir.abbe_value = s->q == 0 ? 0 : fx_max(s->value, FXRT_MIN_ABBE);
        return;
    case D_LIGHT:
        if (index + 1 == directive_most(r)) {
            if (r->measuring)
                return;
            if (directive_out_of_range(r, s, s->q < 1 || s->q > FXRT_MAX_LIGHT_SAMPLES,
                                       "the light's samples must be from 1 to ")) {
                fxrt__nff_say_u64(r, FXRT_MAX_LIGHT_SAMPLES);
                fxrt__nff_say(r, " (per side)");
            } else {
                r->dir.light_samples = (uint8_t)s->q;
            }
            return;
        }
        r->dir.light_q[index] = s->q;
        if (index == 0) {
            r->dir.light_line = s->line;
            r->dir.light_column = s->column;
        }
        if (r->measuring)
            return;
        if (r->dir.directive_shape == FXRT_LIGHT_SPHERE) {
            if (!directive_out_of_range(r, s, s->q < 0, "the light's radius must not be negative"))
                r->dir.light_radius = checked_value(s);
        } else {
            fx_vec3 *edge = index < 3 ? &r->dir.light_u : &r->dir.light_v;
            *(index % 3 == 0 ? &edge->x : index % 3 == 1 ? &edge->y : &edge->z) = s->value;
        }
        return;
    default: /* D_LENS */
        if (index == 0) { /* its reach is measured at the end (end_directives); the focus never counts */
            r->dir.lens_q = s->q;
            r->dir.lens_line = s->line;
            r->dir.lens_column = s->column;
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
void fxrt__nff_begin_directive(reader *r)
{
    r->lex.in_comment = 0;
    r->dir.in_directive = 1;
    r->dir.directive = D_NONE;
    r->dir.directive_shape = FXRT_LIGHT_POINT;
    r->dir.directive_have = 0;
    if (r->group != G_NONE && !r->can_end) {
        /* amid an entity's numbers, whether it is for this f or l or for the
         * next would be a guess: an error, as a keyword there is */
        fxrt__nff_short_numbers(r, 1, r->lex.hash_line, r->lex.hash_column);
    }
}

/* A directive for a part this build leaves out: never dropped, refused at its
 * word with the switch named. */
static int directive_left_out(reader *r, uint8_t d)
{
    const char *what = !FXRT_DISPERSION && d == D_ABBE ? "dispersion is left out of this build (FXRT_DISPERSION 0)"
                       : !FXRT_GLOSS && d == D_GLOSS ? "glossy reflection is left out of this build (FXRT_GLOSS 0)"
                       : !FXRT_LENS && d == D_LENS   ? "the thin lens is left out of this build (FXRT_LENS 0)"
                                                     : 0;
    if (!what)
        return 0;
    fxrt__nff_token_error(r, F_FEATURE, what);
    return 1;
}

void fxrt__nff_directive_word(reader *r)
{
    uint8_t d;
    if (r->dir.directive == D_NONE) {
        for (d = D_COUNT - 1; d > D_NONE && !word_is(r, directive_names[d]); d--)
            ;
        if (d == D_NONE) {
            fxrt__nff_token_error(r, F_UNKNOWN, "unknown directive ");
            fxrt__nff_say_token(r);
            fxrt__nff_say(r, ": " DIRECTIVE_WORD " takes gloss, abbe, light or lens");
            return;
        }
        if (pending_of(r, d)->set) {
            /* the first would be lost (or, for the lens, overruled) without a word */
            fxrt__nff_token_error(r, F_UNKNOWN, "a second '" DIRECTIVE_WORD " ");
            fxrt__nff_say(r, directive_names[d]);
            fxrt__nff_say(r, d == D_LENS ? "'" : d == D_LIGHT ? "' before its 'l'" : "' before its 'f'");
            fxrt__nff_say(r, " (the first: line ");
            fxrt__nff_say_u64(r, pending_of(r, d)->line);
            fxrt__nff_say_char(r, ')');
            return;
        }
        if (directive_left_out(r, d))
            return;
        r->dir.directive = d;
        r->dir.directive_line = r->lex.token_line;
        r->dir.directive_column = r->lex.token_column;
        return;
    }
    if (r->dir.directive == D_LIGHT && r->dir.directive_shape == FXRT_LIGHT_POINT) {
        r->dir.directive_shape = word_is(r, "sphere") ? FXRT_LIGHT_SPHERE
                             : word_is(r, "rect") ? FXRT_LIGHT_RECT : FXRT_LIGHT_POINT;
        if (!FXRT_AREA_LIGHTS && r->dir.directive_shape != FXRT_LIGHT_POINT) {
            fxrt__nff_token_error(r, F_FEATURE, "area lights are left out of this build (FXRT_AREA_LIGHTS 0)");
        } else if (r->dir.directive_shape == FXRT_LIGHT_POINT) {
            fxrt__nff_token_error(r, F_UNKNOWN, "unknown light shape ");
            fxrt__nff_say_token(r);
            fxrt__nff_say(r, ": '" DIRECTIVE_WORD " light' takes sphere or rect");
        }
        return;
    }
    if (r->dir.directive_have >= directive_least(r)) {
        fxrt__nff_token_error(r, F_UNKNOWN, "");
        fxrt__nff_say_token(r);
        fxrt__nff_say(r, " after the numbers of ");
        say_directive(r);
        return;
    }
    fxrt__nff_token_error(r, F_MISSING, "");
    say_directive(r);
    fxrt__nff_say(r, " lacks numbers: found ");
    fxrt__nff_say_token(r);
    fxrt__nff_say_numbers_read(r, r->dir.directive_have, directive_most(r));
}

void fxrt__nff_directive_number(reader *r)
{
    slot s;
    uint32_t index = r->dir.directive_have;
    if (r->dir.directive == D_NONE ||
        (r->dir.directive == D_LIGHT && r->dir.directive_shape == FXRT_LIGHT_POINT)) {
        fxrt__nff_token_error(r, F_EXTRA, "number ");
        fxrt__nff_say_token(r);
        fxrt__nff_say(r, r->dir.directive == D_NONE ? " where a directive belongs: gloss, abbe, light or lens"
                                      : " where the light's shape belongs: sphere or rect");
        return;
    }
    if (index == directive_most(r)) {
        fxrt__nff_token_error(r, F_EXTRA, "number ");
        fxrt__nff_say_token(r);
        fxrt__nff_say(r, " after the numbers of ");
        say_directive(r);
        fxrt__nff_say(r, " (it takes ");
        if (r->dir.directive == D_LENS)
            fxrt__nff_say(r, "1 or 2");
        else
            fxrt__nff_say_u64(r, directive_most(r));
        fxrt__nff_say_char(r, ')');
        return;
    }
    s.q = 0; /* convert leaves it for plain values in the first pass */
    s.line = r->lex.token_line;
    s.column = r->lex.token_column;
    fxrt__nff_convert(r, &s, directive_role(r, index));
    if (r->failed)
        return;
    r->dir.directive_have++;
    directive_value(r, &s, index);
}

/* The end of the directive's line (or of the text, or a '#' after it). */
void fxrt__nff_end_directive(reader *r)
{
    r->dir.in_directive = 0;
    if (r->failed)
        return;
    if (r->dir.directive == D_NONE) {
        fxrt__nff_fail_at(r, F_UNKNOWN, r->lex.hash_line, r->lex.hash_column);
        fxrt__nff_say(r, "'" DIRECTIVE_WORD "' names no directive: gloss, abbe, light or lens");
        return;
    }
    if (r->dir.directive == D_LIGHT && r->dir.directive_shape == FXRT_LIGHT_POINT) {
        fxrt__nff_fail_at(r, F_MISSING, r->dir.directive_line, r->dir.directive_column);
        fxrt__nff_say(r, "'" DIRECTIVE_WORD " light' lacks its shape: sphere or rect");
        return;
    }
    if (r->dir.directive_have < directive_least(r)) {
        fxrt__nff_fail_at(r, F_MISSING, r->dir.directive_line, r->dir.directive_column);
        say_directive(r);
        fxrt__nff_say(r, " lacks numbers: the line ends");
        fxrt__nff_say_numbers_read(r, r->dir.directive_have, directive_most(r));
        return;
    }
    pending_of(r, r->dir.directive)->set = 1;
    pending_of(r, r->dir.directive)->line = r->dir.directive_line;
    pending_of(r, r->dir.directive)->column = r->dir.directive_column;
    if (r->dir.directive == D_LIGHT)
        r->dir.light_shape = r->dir.directive_shape;
}

/* At the end of the text: a gloss, abbe or light directive without its f or l
 * (the earliest is named); and the lens around `from` in range (the first pass
 * measures its reach, the second checks it, which only a scale given can fail). */
void fxrt__nff_end_directives(reader *r)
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
        fxrt__nff_fail_at(r, F_END, first->line, first->column);
        fxrt__nff_say(r, "'" DIRECTIVE_WORD " ");
        fxrt__nff_say(r, directive_names[which]);
        fxrt__nff_say(r, which == D_LIGHT ? "' has no 'l' after it" : "' has no 'f' after it");
        return;
    }
    if (r->dir.lens.set) {
        uint64_t m = 0;
        for (i = 0; i < 3; i++)
            if (fxrt__nff_magnitude(r->from_q[i]) > m)
                m = fxrt__nff_magnitude(r->from_q[i]);
        m = fxrt__nff_add_magnitudes(m, fxrt__nff_magnitude(r->dir.lens_q));
        fxrt__nff_reach_value(r, m, r->dir.lens_line, r->dir.lens_column);
        if (!r->measuring && m >= LIMIT) {
            fxrt__nff_fail_at(r, F_RANGE, r->dir.lens_line, r->dir.lens_column);
            fxrt__nff_say(r, "the lens reaches ");
            fxrt__nff_say_u64(r, LIMIT >> 16);
            fxrt__nff_say(r, " or more around 'from'");
            fxrt__nff_say_scale(r); /* a scale given: no token set it */
        }
    }
}
#else
/* A build without the directives (FXRT_NFF_DIRECTIVES 0) refuses a directive's
 * line at its '#', the switch named: never read as a comment.  The lexer calls
 * the others only within a directive, which none begins. */
void fxrt__nff_begin_directive(reader *r)
{
    fxrt__nff_fail_at(r, F_FEATURE, r->lex.hash_line, r->lex.hash_column);
    fxrt__nff_say(r, "'" DIRECTIVE_WORD "' directives are left out of this build (FXRT_NFF_DIRECTIVES 0)");
}

void fxrt__nff_directive_word(reader *r)
{
    (void)r;
}

void fxrt__nff_directive_number(reader *r)
{
    (void)r;
}

void fxrt__nff_end_directive(reader *r)
{
    (void)r;
}

void fxrt__nff_end_directives(reader *r)
{
    (void)r;
}
#endif
