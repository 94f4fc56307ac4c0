/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* status.c - human-readable names of fxrt_status values. */
#include <string.h>

#include "fxrt_options.h"
#include "fxrt_status.h"

const char *fxrt_status_text(fxrt_status status)
{
    switch (status) {
    case FXRT_OK: return "ok";
    case FXRT_ERR_ARGUMENT: return "invalid argument";
    case FXRT_ERR_SYNTAX: return "syntax error";
    case FXRT_ERR_RANGE: return "value out of range";
    case FXRT_ERR_OUTPUT: return "output failed";
    case FXRT_ERR_CAPACITY: return "capacity exceeded";
    case FXRT_ERR_SCENE: return "degenerate scene";
    case FXRT_ERR_INPUT: return "input failed";
    case FXRT_ERR_FEATURE: return "feature left out of this build";
    default: return "unknown status";
    }
}

fxrt_status fxrt_status_from_text(const char *text, fxrt_status *status)
{
#if FXRT_TEXT
    int value;
    if (!text || !status)
        return FXRT_ERR_ARGUMENT;
    for (value = FXRT_OK; value >= FXRT_ERR_FEATURE; value--) /* every status, down to the last */
        if (strcmp(text, fxrt_status_text((fxrt_status)value)) == 0) {
            *status = (fxrt_status)value;
            return FXRT_OK;
        }
    return FXRT_ERR_SYNTAX;
#else
    (void)text; /* FXRT_TEXT 0: no text is read (fxrt_options.h) */
    (void)status;
    return FXRT_ERR_FEATURE;
#endif
}
