/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_lexer.c - the NFF reader's bytes: line and column, comments and
 * #fxrt lines, tokens, a byte-order mark at the start, chunks from a source. */
#include "nff_internal.h"

static void end_token(reader *r)
{
    r->lex.in_token = 0;
    r->lex.text[r->lex.text_length] = 0;
    if (!r->lex.token_is_number) {
        if (IN_DIRECTIVE(r))
            fxrt__nff_directive_word(r);
        else
            fxrt__nff_on_word(r);
    } else if (!fx__decimal_end(&r->lex.number)) {
        fxrt__nff_token_error(r, FAILURE(FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_MALFORMED_NUMBER), "malformed number ");
        fxrt__nff_say_token(r);
    } else if (IN_DIRECTIVE(r)) {
        fxrt__nff_directive_number(r);
    } else {
        fxrt__nff_on_number(r);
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
        r->lex.line++;
        r->lex.column = 1;
        r->lex.line_blank = 1;
    } else {
        r->lex.column++;
    }
}

/* One byte of the text. */
static void feed_char(reader *r, char c)
{
    if (r->lex.in_comment) {
        if (r->lex.hash_match == DIRECTIVE_LENGTH && (blank(c) || c == '\n')) {
            fxrt__nff_begin_directive(r); /* c separates its first word */
        } else {
            uint8_t match = r->lex.hash_match;
            r->lex.hash_match = (uint8_t)(match > 0 && match < DIRECTIVE_LENGTH && c == DIRECTIVE_WORD[match]
                                              ? match + 1
                                              : 0);
            if (c == '\n')
                r->lex.in_comment = 0;
            advance(r, c);
            return;
        }
    }
    if (blank(c) || c == '\n' || c == '#') {
        if (r->lex.in_token)
            end_token(r);
        if (c == '#') {
            if (IN_DIRECTIVE(r))
                fxrt__nff_end_directive(r); /* the rest of its line is a comment */
            r->lex.in_comment = 1;
            r->lex.hash_match = r->lex.line_blank; /* a directive is the first word of its line */
            r->lex.line_blank = 0;
            r->lex.hash_line = r->lex.line;
            r->lex.hash_column = r->lex.column;
        }
        if (c == '\n' && IN_DIRECTIVE(r))
            fxrt__nff_end_directive(r);
        advance(r, c);
        return;
    }
    r->lex.line_blank = 0;
    if (!r->lex.in_token) {
        r->lex.in_token = 1;
        r->lex.token_line = r->lex.line;
        r->lex.token_column = r->lex.column;
        r->lex.text_length = 0;
        r->lex.text_cut = 0;
        r->lex.token_is_number = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
        if (r->lex.token_is_number)
            fx__decimal_reset(&r->lex.number);
    }
    if (r->lex.text_length < KEEP)
        r->lex.text[r->lex.text_length++] = c;
    else
        r->lex.text_cut = 1;
    if (r->lex.token_is_number)
        (void)fx__decimal_char(&r->lex.number, c);
    r->lex.column++;
}

/* A UTF-8 byte-order mark, which editors may put at the start of a text file:
 * skipped there (it takes no column); its bytes anywhere else are text. */
static const unsigned char byte_order_mark[3] = {0xEFu, 0xBBu, 0xBFu};
#define MARK_DONE 3

/* The text did not start with the whole mark: the bytes of it seen are text. */
static void no_mark(reader *r)
{
    uint8_t i, seen = r->lex.mark;
    r->lex.mark = MARK_DONE;
    for (i = 0; i < seen && !r->failed; i++)
        feed_char(r, (char)byte_order_mark[i]);
}

static void feed(reader *r, const char *bytes, size_t n)
{
    size_t i;
    for (i = 0; i < n && !r->failed; i++) {
        if (r->lex.mark < MARK_DONE) {
            if ((unsigned char)bytes[i] == byte_order_mark[r->lex.mark]) {
                r->lex.mark++;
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
    if (r->lex.mark < MARK_DONE)
        no_mark(r); /* a text of fewer bytes than the mark, or of its first ones */
    if (r->failed)
        return;
    if (r->lex.in_comment && r->lex.hash_match == DIRECTIVE_LENGTH)
        fxrt__nff_begin_directive(r); /* "#fxrt" at the very end: a directive without a word */
    if (r->lex.in_token && !r->failed)
        end_token(r);
    if (IN_DIRECTIVE(r))
        fxrt__nff_end_directive(r);
    if (r->failed)
        return;
    if (r->entity != K_NONE) {
        if (r->group != G_NONE && !r->can_end) {
            fxrt__nff_entity_error(r, F_END, "the file ends inside ");
            fxrt__nff_say_keyword(r, fxrt__nff_group_keyword(r));
            fxrt__nff_say_progress(r);
            return;
        }
        fxrt__nff_end_entity(r);
        if (r->failed)
            return;
    }
    fxrt__nff_end_directives(r);
}

void fxrt__nff_run(reader *r, const input *in)
{
    if (in->source) {
        char chunk[FXRT_NFF_CHUNK];
        for (;;) {
            long n = in->source->read(in->source->context, chunk, sizeof chunk);
            if (n < 0 || (unsigned long)n > sizeof chunk) {
                fxrt__nff_fail_at(r, FAILURE(FXRT_ERR_INPUT, FXRT_NFF_PROBLEM_NONE), r->lex.line, r->lex.column);
                fxrt__nff_say(r, "the byte source reported an error");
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
