/* status.c - human-readable names of fxrt_status values. */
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
    default: return "unknown status";
    }
}
