/* output_file.h - writing a file so that a failed run leaves nothing that looks
 * valid: into a temporary file beside it, renamed into place only when every
 * byte was written.  "-" is standard output; a target that exists and is not a
 * regular file (a device, a FIFO) is written directly, never replaced. */
#ifndef OUTPUT_FILE_H
#define OUTPUT_FILE_H

#include <stdio.h>

typedef struct output_file {
    FILE *stream;
    const char *path;
    char *temporary; /* NULL when writing directly */
} output_file;

/* 0 and out->stream ready, or 1 with a message on stderr (prefixed by program). */
int output_file_open(output_file *out, const char *program, const char *path);

/* Closes the stream and, unless `failed` or the close fails, renames the
 * temporary file into place; on failure removes it and prints why.  Returns 0
 * when the file is complete. */
int output_file_close(output_file *out, const char *program, int failed);

#endif
