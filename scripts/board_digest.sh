#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Runs board_digest on one QEMU board and compares its kernel digests with the
# golden ones of the host tests, line by line.  Usage: board_digest.sh BOARD
set -u
cd "$(dirname "$0")/.."
board=$1
out=$(make --no-print-directory -s board-run-"$board" PROGRAM=board_digest 2>&1)
rc=$?
if [ $rc -ne 0 ]; then
    echo "$board: exit status $rc"; echo "$out"; exit 1
fi
if ! diff <(grep '^    {' <<<"$out") host_tests/numbers/golden_digests.inc; then
    echo "$board: kernel results differ from the host's (lines above: < board, > host)"
    exit 1
fi
echo "$board: all $(grep -c '^    {' <<<"$out") kernel digests equal the host's"
