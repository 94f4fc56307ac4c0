/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* cli.h - reading the command line of the desktop programs (fxrt, nff2c): an
 * option's value follows it as the next argument or after '=' in the same one
 * (--size 64x48, --size=64x48), for every option that takes a value; an option
 * that takes none refuses "=...".  Errors go to the program's usage error,
 * which prints the message and exits. */
#ifndef CLI_H
#define CLI_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

typedef void (*cli_fail)(const char *format, ...);

/* What a program's cli_fail does: prints "PROGRAM: " and the message to
 * standard error with a hint at PROGRAM --help, and exits with status 2. */
void cli_usage_exit(const char *program, const char *format, va_list args);

typedef struct cli {
    int argc;
    char **argv;
    int i;                /* the argument being read, argv[i] */
    const char *option;   /* argv[i] up to its '=' (the whole of it when none) */
    const char *attached; /* after the '=' of a "--name=value", NULL when none */
    cli_fail fail;        /* does not return */
    char name[48];        /* the option's copy when it has an '=' */
} cli;

void cli_init(cli *c, int argc, char **argv, cli_fail fail);
/* The next argument into option and attached; 0 when there are no more. */
int cli_next(cli *c);
/* Whether the argument is the option `name`, which takes no value. */
int cli_flag(cli *c, const char *name);
/* When the argument is the option `name`: its value (attached, or the next
 * argument, which is then taken); NULL when it is another option.  An option
 * without its value is a usage error. */
const char *cli_value(cli *c, const char *name);

/* "a, b or c": the names of the values 0..count-1 of an enum (name_of, e.g.
 * fxrt_camera_kind_name), for messages and help; cut to size - 1 bytes. */
void cli_names(char *text, size_t size, const char *(*name_of)(uint8_t), uint8_t count);

#endif
