/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_status.h - errors are values: every fallible call returns an fxrt_status. */
#ifndef FXRT_STATUS_H
#define FXRT_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fxrt_status {
    FXRT_OK = 0,
    FXRT_ERR_ARGUMENT = -1, /* a null pointer or an argument outside its contract */
    FXRT_ERR_SYNTAX = -2,   /* text that is not what was expected, e.g. not a number */
    FXRT_ERR_RANGE = -3,    /* a value that the number type cannot represent */
    FXRT_ERR_OUTPUT = -4,   /* the output could not be written (a sink said stop) */
    FXRT_ERR_CAPACITY = -5, /* an array of the caller's is too small */
    FXRT_ERR_SCENE = -6,    /* a scene with a degenerate primitive, view or normal */
    FXRT_ERR_INPUT = -7,    /* the input could not be read (a source failed) */
    FXRT_ERR_FEATURE = -8   /* the scene needs a part of the tracer this build leaves out
                             * (a feature switch of fxrt_options.h at 0) */
} fxrt_status;

/* A short constant English name for a status, e.g. "value out of range". */
const char *fxrt_status_text(fxrt_status status);
/* The status whose fxrt_status_text is `text`, in *status: FXRT_OK;
 * FXRT_ERR_SYNTAX for a text of none (*status untouched), FXRT_ERR_ARGUMENT for
 * a null pointer. */
fxrt_status fxrt_status_from_text(const char *text, fxrt_status *status);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_STATUS_H */
