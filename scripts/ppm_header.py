# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""The header of a binary PPM (P6), for the board scripts' Python parts
(scripts/board_test.sh, scripts/mega2560_run.sh), which import it with
PYTHONPATH set to this folder."""


def header(data):
    """(width, height, offset of the first pixel byte) of the PPM bytes `data`:
    P6, the width, the height and the maximum value, each after white space,
    then one white-space byte."""
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    return int(fields[1]), int(fields[2]), i + 1
