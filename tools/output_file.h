/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* output_file.h - writing a file so that a failed run leaves nothing that looks
 * valid: into a temporary file beside it, renamed into place only when every
 * byte was written.  "-" is standard output; a target that exists and is not a
 * regular file (a device, a FIFO) is written directly, never replaced.
 *
 * A symbolic link stays a link: the file at the end of its chain of links is
 * the one written (the temporary file goes in that file's folder and is renamed
 * onto it), and a dangling link gets its target created.  While the temporary
 * file exists, SIGINT, SIGTERM and SIGHUP remove it before they end the program
 * (by their default action, so a shell sees the signal); one that was ignored
 * when the file was opened stays ignored.  One file is open at a time. */
#ifndef OUTPUT_FILE_H
#define OUTPUT_FILE_H

#include <stdio.h>

typedef struct output_file {
    FILE *stream;
    const char *path; /* as the caller named it */
    char *target;     /* the file written: path, or the end of path's links; NULL for "-" */
    char *temporary;  /* NULL when writing directly */
} output_file;

/* 0 and out->stream ready, or 1 with a message on stderr (prefixed by program). */
int output_file_open(output_file *out, const char *program, const char *path);

/* Closes the stream and, unless `failed` or the close fails, renames the
 * temporary file into place; on failure removes it and prints why.  Returns 0
 * when the file is complete. */
int output_file_close(output_file *out, const char *program, int failed);

/* 1 when `output` would replace the existing regular file `input` (the same
 * file by device and inode, whatever links or other paths lead to it), so that
 * a program can refuse before it reads anything; 0 for "-" or another file. */
int output_file_is(const char *output, const char *input);

#endif
