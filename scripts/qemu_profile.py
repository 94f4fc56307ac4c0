#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""Per-function executed-instruction profile of a board program under QEMU.

usage: scripts/qemu_profile.py BOARD [ARGS...]
  e.g. scripts/qemu_profile.py mps2-an385 --builtin whitted --size 48x36

Runs build/board/BOARD/demo-fixed.elf with `-d in_asm,exec,nochain` (every
translated block's instructions once, then every execution of a block), and
sums, per function, the instructions of the blocks it executed.  Counts include
the program's start-up (main, memset); keep the image small, the log grows by
~100 bytes per executed block.  Needs the board programs (make boards).
"""
import collections
import os
import re
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    board, args = sys.argv[1], " ".join(sys.argv[2:])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    qemu = subprocess.run(["make", "--no-print-directory", "-s", "-C", root, "print-qemu-" + board],
                          capture_output=True, text=True, check=True).stdout.split()
    log = tempfile.NamedTemporaryFile(suffix=".log", delete=False).name
    out = tempfile.NamedTemporaryFile(suffix=".ppm", delete=False).name
    run = qemu + ["-nographic", "-monitor", "none", "-icount", "shift=0", "-semihosting-config",
                  "enable=on,target=native", "-kernel",
                  os.path.join(root, "build/board", board, "demo-fixed.elf"),
                  "-append", (args + " -o " + out).strip(), "-d", "in_asm,exec,nochain", "-D", log]
    subprocess.run(["timeout", "300"] + run, stdin=subprocess.DEVNULL, check=True)
    # A block is keyed by its pc and QEMU's flags: under -icount QEMU may
    # translate the same pc again (with other cflags, or after a flush), and
    # each translation's size goes with its own executions, counted once.
    size, names, execs = {}, {}, collections.Counter()
    start, count, name = None, 0, "?"
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("IN: "):
                start, count, name = None, 0, line[4:].strip()
                continue
            m = re.match(r"0x([0-9a-f]+):\s", line)
            if m:
                if start is None:
                    start = int(m.group(1), 16)
                count += 1
                continue
            m = re.match(r"Trace \d+: \S+ \[[0-9a-f]+/([0-9a-f]+)/([0-9a-f]+)/([0-9a-f]+)\]", line)
            if m:
                key = (int(m.group(1), 16), m.group(2), m.group(3))
                if start is not None and key[0] == start: # the block just translated
                    size[key], names[key] = count, name
                execs[key] += 1
                start = None
    os.unlink(log)
    os.unlink(out)
    per = collections.Counter()
    for key, runs in execs.items():
        per[names.get(key, "?")] += runs * size.get(key, 0)
    total = sum(per.values())
    print("%12s %6s  %s" % ("instructions", "share", "function"))
    for fn, count in per.most_common(30):
        print("%12d %5.1f%%  %s" % (count, 100.0 * count / total, fn))
    print("%12d  total" % total)


if __name__ == "__main__":
    main()
