/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* output_file.c - a file written completely or not at all. */
#define _POSIX_C_SOURCE 200809L
#include "output_file.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

/* ---- the signals that end a program while its temporary file exists ---- */

#define CAUGHT 3
static const int caught[CAUGHT] = {SIGINT, SIGTERM, SIGHUP};
static struct sigaction previous[CAUGHT]; /* their dispositions before arm() */
static int installed[CAUGHT];             /* whether arm() set the handler */
/* The temporary file's name for the handler.  Both are set and cleared with
 * the signals blocked, so the handler sees either no file or a whole name. */
static const char *volatile pending;
static volatile sig_atomic_t have_pending;

/* Removes the temporary file, then ends the program by the signal's default
 * action: raised here, it is delivered as the handler returns (the signal is
 * blocked while its handler runs).  Only async-signal-safe calls. */
static void remove_and_die(int sig)
{
    int saved = errno;
    if (have_pending)
        (void)unlink(pending);
    (void)signal(sig, SIG_DFL);
    (void)raise(sig);
    errno = saved;
}

static void caught_set(sigset_t *set)
{
    int k;
    sigemptyset(set);
    for (k = 0; k < CAUGHT; k++)
        sigaddset(set, caught[k]);
}

/* Blocks the caught signals in this thread, the mask before in *old. */
static void block_caught(sigset_t *old)
{
    sigset_t set;
    caught_set(&set);
    (void)pthread_sigmask(SIG_BLOCK, &set, old);
}

static void restore_mask(const sigset_t *old)
{
    (void)pthread_sigmask(SIG_SETMASK, old, NULL);
}

/* With the signals blocked: from now on they remove `temporary`.  Only one at
 * its default action is caught: an ignored one stays ignored (a background
 * job of a non-interactive shell starts with SIGINT ignored, as it should). */
static void arm(const char *temporary)
{
    struct sigaction action;
    int k;
    memset(&action, 0, sizeof action);
    action.sa_handler = remove_and_die;
    caught_set(&action.sa_mask); /* one handler at a time */
    pending = temporary;
    have_pending = 1;
    for (k = 0; k < CAUGHT; k++)
        installed[k] = sigaction(caught[k], NULL, &previous[k]) == 0 && previous[k].sa_handler == SIG_DFL &&
                       sigaction(caught[k], &action, NULL) == 0;
}

/* With the signals blocked, once the temporary file is renamed or removed. */
static void disarm(void)
{
    int k;
    have_pending = 0;
    pending = NULL;
    for (k = 0; k < CAUGHT; k++) {
        if (installed[k])
            (void)sigaction(caught[k], &previous[k], NULL);
        installed[k] = 0;
    }
}

/* ---- the file a path names ---- */

/* The text of the symbolic link `path`, or NULL with errno. */
static char *read_link(const char *path)
{
    size_t size = 256;
    for (;;) { /* st_size of a link may be 0 (some file systems) or out of date */
        char *text = malloc(size);
        ssize_t got;
        if (!text)
            return NULL;
        got = readlink(path, text, size);
        if (got >= 0 && (size_t)got < size) {
            text[got] = '\0';
            return text;
        }
        free(text);
        if (got < 0 || size > ((size_t)-1) / 2) {
            if (got >= 0)
                errno = ENAMETOOLONG;
            return NULL;
        }
        size *= 2;
    }
}

/* The file that writing `path` replaces: path itself, or for a symbolic link
 * the file at the end of its chain of links, each relative link taken from the
 * folder of the link; it need not exist (a dangling link: it is created).  A
 * heap string, or NULL with errno: ELOOP after 40 links (Linux's limit too),
 * ENOMEM. */
static char *link_target(const char *path)
{
    char *current = malloc(strlen(path) + 1);
    int links;
    if (!current)
        return NULL;
    strcpy(current, path);
    for (links = 0;; links++) {
        struct stat st;
        const char *slash;
        char *text, *next;
        if (lstat(current, &st) != 0 || !S_ISLNK(st.st_mode))
            return current; /* not a link, or nothing there yet */
        if (links == 40) {
            free(current);
            errno = ELOOP;
            return NULL;
        }
        text = read_link(current);
        if (!text) {
            free(current);
            return NULL;
        }
        slash = strrchr(current, '/');
        if (text[0] == '/' || !slash) {
            next = text; /* absolute, or relative to the folder we are in */
        } else {
            size_t folder = (size_t)(slash - current) + 1, length = strlen(text);
            next = malloc(folder + length + 1);
            if (next) {
                memcpy(next, current, folder);
                memcpy(next + folder, text, length + 1);
            }
            free(text);
        }
        free(current);
        if (!next)
            return NULL;
        current = next;
    }
}

/* "cannot VERB PATH: why", naming the link's target when it is another file. */
static void cannot(const output_file *out, const char *program, const char *verb, int error)
{
    if (out->target && strcmp(out->target, out->path) != 0)
        fprintf(stderr, "%s: cannot %s %s (the file its link leads to, %s): %s\n", program, verb, out->path,
                out->target, strerror(error));
    else
        fprintf(stderr, "%s: cannot %s %s: %s\n", program, verb, out->path, strerror(error));
}

/* ---- writing ---- */

int output_file_open(output_file *out, const char *program, const char *path)
{
    struct stat st;
    sigset_t mask;
    int fd, existing, error;
    out->path = path;
    out->target = NULL;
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
    out->target = link_target(path);
    if (!out->target) {
        cannot(out, program, "write", errno);
        return 1;
    }
    existing = stat(out->target, &st) == 0;
    if (existing && !S_ISREG(st.st_mode)) { /* a device or FIFO: as it is */
        out->stream = fopen(out->target, "wb");
        if (!out->stream) {
            cannot(out, program, "write", errno);
            free(out->target);
            out->target = NULL;
            return 1;
        }
        return 0;
    }
    out->temporary = malloc(strlen(out->target) + 16);
    if (!out->temporary) {
        fprintf(stderr, "%s: out of memory\n", program);
        free(out->target);
        out->target = NULL;
        return 1;
    }
    sprintf(out->temporary, "%s.tmp.XXXXXX", out->target);
    block_caught(&mask); /* the handler knows the file as soon as it exists */
    fd = mkstemp(out->temporary);
    error = errno;
    if (fd >= 0)
        arm(out->temporary);
    restore_mask(&mask);
    if (fd >= 0) {
        /* mkstemp makes the file 0600: give it the mode of the file it replaces,
         * or what the umask gives a new one, as fopen would */
        mode_t mask_bits = umask(0);
        umask(mask_bits);
        (void)fchmod(fd, existing ? st.st_mode & 07777 : 0666 & ~mask_bits);
        if (!(out->stream = fdopen(fd, "wb")))
            error = errno;
    }
    if (!out->stream) {
        cannot(out, program, "create", error);
        if (fd >= 0) {
            close(fd);
            block_caught(&mask);
            unlink(out->temporary);
            disarm();
            restore_mask(&mask);
        }
        free(out->temporary);
        free(out->target);
        out->temporary = out->target = NULL;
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
    /* renamed onto the link's target, so the link stays a link */
    if (!failed && out->temporary && rename(out->temporary, out->target) != 0)
        failed = 1;
    if (failed) {
        int error = cause ? cause : errno ? errno : EIO;
        if (out->stream == stdout)
            fprintf(stderr, "%s: cannot write standard output: %s\n", program, strerror(error));
        else
            cannot(out, program, "write", error);
        if (out->temporary)
            unlink(out->temporary);
    }
    if (out->temporary) {
        sigset_t mask;
        block_caught(&mask);
        disarm();
        restore_mask(&mask);
    }
    free(out->temporary);
    free(out->target);
    out->temporary = out->target = NULL;
    out->stream = NULL;
    return failed;
}

int output_file_is(const char *output, const char *input)
{
    struct stat a, b;
    return strcmp(output, "-") != 0 && stat(output, &a) == 0 && S_ISREG(a.st_mode) && stat(input, &b) == 0 &&
           a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}
