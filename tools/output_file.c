/* output_file.c - a file written completely or not at all. */
#define _POSIX_C_SOURCE 200809L
#include "output_file.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int output_file_open(output_file *out, const char *program, const char *path)
{
    struct stat st;
    int fd, existing;
    out->path = path;
    out->temporary = NULL;
    out->stream = NULL;
    /* a reader that goes away (fxrt ... -o - | head) or a file size limit
     * (ulimit -f) is a write error to report with exit status 1, not a signal
     * that ends the program without a word and leaves the temporary file */
    signal(SIGPIPE, SIG_IGN);
#ifdef SIGXFSZ
    signal(SIGXFSZ, SIG_IGN);
#endif
    if (strcmp(path, "-") == 0) {
        out->stream = stdout;
        return 0;
    }
    existing = stat(path, &st) == 0;
    if (existing && !S_ISREG(st.st_mode)) { /* a device or FIFO: as it is */
        out->stream = fopen(path, "wb");
        if (!out->stream) {
            fprintf(stderr, "%s: cannot write %s: %s\n", program, path, strerror(errno));
            return 1;
        }
        return 0;
    }
    out->temporary = malloc(strlen(path) + 16);
    if (!out->temporary) {
        fprintf(stderr, "%s: out of memory\n", program);
        return 1;
    }
    sprintf(out->temporary, "%s.tmp.XXXXXX", path);
    fd = mkstemp(out->temporary);
    if (fd >= 0) {
        /* mkstemp makes the file 0600: give it the mode of the file it replaces,
         * or what the umask gives a new one, as fopen would */
        mode_t mask = umask(0);
        umask(mask);
        (void)fchmod(fd, existing ? st.st_mode & 07777 : 0666 & ~mask);
    }
    if (fd < 0 || !(out->stream = fdopen(fd, "wb"))) {
        fprintf(stderr, "%s: cannot create %s: %s\n", program, path, strerror(errno));
        if (fd >= 0)
            close(fd), unlink(out->temporary);
        free(out->temporary);
        out->temporary = NULL;
        return 1;
    }
    return 0;
}

int output_file_close(output_file *out, const char *program, int failed)
{
    int cause = failed ? errno : 0; /* why the writing failed (ENOSPC, EPIPE, ...) */
    errno = 0;
    if (out->stream == stdout)
        failed |= fflush(stdout) != 0 || ferror(stdout);
    else
        failed |= ferror(out->stream) | (fclose(out->stream) != 0);
    if (!failed && out->temporary && rename(out->temporary, out->path) != 0)
        failed = 1;
    if (failed) {
        fprintf(stderr, "%s: cannot write %s: %s\n", program,
                out->stream == stdout ? "standard output" : out->path,
                strerror(cause ? cause : errno ? errno : EIO));
        if (out->temporary)
            unlink(out->temporary);
    }
    free(out->temporary);
    out->temporary = NULL;
    out->stream = NULL;
    return failed;
}
