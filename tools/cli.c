/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* cli.c - the command line of the desktop programs: options and their values. */
#include "cli.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cli_usage_exit(const char *program, const char *format, va_list args)
{
    fprintf(stderr, "%s: ", program);
    vfprintf(stderr, format, args);
    fprintf(stderr, "\n(try '%s --help')\n", program);
    exit(2);
}

void cli_init(cli *c, int argc, char **argv, cli_fail fail)
{
    c->argc = argc;
    c->argv = argv;
    c->i = 0;
    c->option = NULL;
    c->attached = NULL;
    c->fail = fail;
    c->name[0] = '\0';
}

int cli_next(cli *c)
{
    const char *a, *equals;
    if (++c->i >= c->argc)
        return 0;
    a = c->argv[c->i];
    c->option = a;
    c->attached = NULL;
    /* only a long option has a value after '=' (-o FILE keeps its '=', so
     * does a file name); an option name longer than any the programs know is
     * kept whole, and unknown */
    equals = strncmp(a, "--", 2) == 0 ? strchr(a, '=') : NULL;
    if (equals && (size_t)(equals - a) < sizeof c->name) {
        memcpy(c->name, a, (size_t)(equals - a));
        c->name[equals - a] = '\0';
        c->option = c->name;
        c->attached = equals + 1;
    }
    return 1;
}

int cli_flag(cli *c, const char *name)
{
    if (strcmp(c->option, name) != 0)
        return 0;
    if (c->attached) {
        c->fail("%s takes no value, not '%s'", name, c->argv[c->i]);
        return 0;
    }
    return 1;
}

const char *cli_value(cli *c, const char *name)
{
    if (strcmp(c->option, name) != 0)
        return NULL;
    if (c->attached)
        return c->attached;
    if (c->i + 1 >= c->argc) {
        c->fail("%s needs a value", name);
        return NULL;
    }
    return c->argv[++c->i];
}

void cli_names(char *text, size_t size, const char *(*name_of)(uint8_t), uint8_t count)
{
    size_t used = 0;
    uint8_t k;
    text[0] = '\0';
    for (k = 0; k < count; k++) {
        const char *join = k == 0 ? "" : k + 1 == count ? " or " : ", ";
        int n = snprintf(text + used, size - used, "%s%s", join, name_of(k));
        if (n < 0 || (size_t)n >= size - used)
            break;
        used += (size_t)n;
    }
}
