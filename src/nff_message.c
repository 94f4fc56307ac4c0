/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_message.c - the NFF reader's error messages and warnings. */
#include "nff_internal.h"

/* The status is what the load returns; the problem, when there is one, belongs
 * to it as fxrt_nff.h lists (FXRT_ERR_SYNTAX or FXRT_ERR_SCENE). */
FXRT__STATIC_ASSERT(FXRT_ERR_FEATURE >= -15 && FXRT_NFF_PROBLEMS <= 16, a_failure_fits_a_byte);
void fxrt__nff_fail_at(reader *r, unsigned failure, uint32_t line, uint32_t column)
{
    r->failed = 1;
    r->error.status = (fxrt_status) - (int)(failure >> 4);
    r->error.problem = failure & 15u;
    r->error.line = line;
    r->error.column = column;
    r->error.message[0] = 0;
    r->message_length = 0;
}

/* Appends to the message, within FXRT_NFF_MESSAGE_SIZE bytes with its NUL.  A
 * message that does not fit ends in "...", so a cut is never silent; the parts
 * that matter come first (the capacity message's counts end by its 81st byte). */
FXRT__STATIC_ASSERT(FXRT_NFF_MESSAGE_SIZE >= 82, messages_keep_their_counts);
void fxrt__nff_say_char(reader *r, char c)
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

void fxrt__nff_say(reader *r, const char *text)
{
    while (*text)
        fxrt__nff_say_char(r, *text++);
}

void fxrt__nff_say_u64(reader *r, uint64_t v)
{
    char digits[20];
    int n = 0;
    do {
        digits[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0 && n < 20);
    while (n > 0)
        fxrt__nff_say_char(r, digits[--n]);
}

/* " after H of its N numbers": how far an entity's or directive's numbers got */
void fxrt__nff_say_numbers_read(reader *r, uint64_t have, uint64_t all)
{
    fxrt__nff_say(r, " after ");
    fxrt__nff_say_u64(r, have);
    fxrt__nff_say(r, " of its ");
    fxrt__nff_say_u64(r, all);
    fxrt__nff_say(r, " numbers");
}

void fxrt__nff_say_int(reader *r, int32_t v)
{
    if (v < 0) {
        fxrt__nff_say_char(r, '-');
        fxrt__nff_say_u64(r, (uint64_t)(-(int64_t)v));
    } else {
        fxrt__nff_say_u64(r, (uint64_t)v);
    }
}

/* "LINE:COLUMN" */
void fxrt__nff_say_position(reader *r, uint32_t line, uint32_t column)
{
    fxrt__nff_say_u64(r, line);
    fxrt__nff_say_char(r, ':');
    fxrt__nff_say_u64(r, column);
}

/* " at the scale 2^K", and " (set by LINE:COLUMN)" when a token set the auto
 * scale: for what the scale makes of the geometry */
void fxrt__nff_say_scale(reader *r)
{
    fxrt__nff_say(r, " at the scale 2^");
    fxrt__nff_say_int(r, r->scale);
    if (r->scale_line) {
        fxrt__nff_say(r, " (set by ");
        fxrt__nff_say_position(r, r->scale_line, r->scale_column);
        fxrt__nff_say_char(r, ')');
    }
}

/* the current token in quotes, unprintable bytes as '?' */
void fxrt__nff_say_token(reader *r)
{
    uint32_t i;
    fxrt__nff_say_char(r, '\'');
    for (i = 0; i < r->lex.text_length; i++)
        fxrt__nff_say_char(r, r->lex.text[i] >= ' ' && r->lex.text[i] <= '~' ? r->lex.text[i] : '?');
    if (r->lex.text_cut)
        fxrt__nff_say(r, "...");
    fxrt__nff_say_char(r, '\'');
}

/* fails at a slot of the current group, the message starting with text */
void fxrt__nff_slot_error(reader *r, unsigned failure, uint32_t index, const char *text)
{
    fxrt__nff_fail_at(r, failure, r->values[index].line, r->values[index].column);
    fxrt__nff_say(r, text);
}

/* fails at the current entity's keyword, the message starting with text */
void fxrt__nff_entity_error(reader *r, unsigned failure, const char *text)
{
    fxrt__nff_fail_at(r, failure, r->entity_line, r->entity_column);
    fxrt__nff_say(r, text);
}

/* fails at the current token, the message starting with text */
void fxrt__nff_token_error(reader *r, unsigned failure, const char *text)
{
    fxrt__nff_fail_at(r, failure, r->lex.token_line, r->lex.token_column);
    fxrt__nff_say(r, text);
}

void fxrt__nff_out_of_range(reader *r, const char *why)
{
    fxrt__nff_token_error(r, F_RANGE, "number ");
    fxrt__nff_say_token(r);
    fxrt__nff_say(r, why);
}

/* A warning about the current entity: counted, and kept while there is room. */
void fxrt__nff_warn(reader *r, uint16_t code, uint16_t kind, uint32_t value)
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
