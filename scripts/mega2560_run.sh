#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Runs a Mega 2560 demo (ports/mega2560/demo.c) under qemu-system-avr and splits
# what it wrote on USART0: the PPM file into OUT.ppm, the lines after it (the
# counts, without the end marker) on stdout.  QEMU never exits by itself (the
# demo sleeps when done): this waits for the marker line, then stops it.
# Usage: mega2560_run.sh [--no-icount] [--text] DEMO.elf OUT.ppm [SECONDS]   (default 120)
# --no-icount runs QEMU without -icount shift=0, for an Arduino sketch's image
# (scripts/check_arduino.sh): Arduino's init() sets Timer1's clock, which
# qemu-system-avr 7.2 cannot do under -icount ("Bad icount read"); without it
# the timers follow the host's clock, and neither the sketch nor the PPM's
# bytes depend on them.  --text: the program writes text, not a PPM file
# (the Arduino library's sketch hello_sphere): all before the marker line goes
# into OUT.
# Exit 0 when the demo ended without a message, 1 otherwise (it prints why).
set -u
icount=(-icount shift=0) text=0
while [ $# -gt 0 ]; do
    case $1 in
    --no-icount) icount=() ;;
    --text) text=1 ;;
    *) break ;;
    esac
    shift
done
elf=$1 ppm=$2 limit=${3:-120}
marker='fxrt-board: end'
serial=$(mktemp)
trap 'rm -f "$serial"' EXIT
qemu-system-avr -M mega2560 -nographic -monitor none "${icount[@]}" -bios "$elf" \
    -serial "file:$serial" </dev/null >/dev/null 2>&1 &
qemu=$!
deadline=$((SECONDS + limit))
until tail -c 64 "$serial" | grep -qa "^$marker\$"; do
    if ! kill -0 "$qemu" 2>/dev/null; then
        echo "mega2560_run.sh: qemu-system-avr ended before the marker line"; exit 1
    fi
    if [ $SECONDS -ge $deadline ]; then
        kill "$qemu"; wait "$qemu" 2>/dev/null
        echo "mega2560_run.sh: no marker line within $limit s"; exit 1
    fi
    sleep 0.2
done
kill "$qemu"
wait "$qemu" 2>/dev/null
# The PPM's length is in its header; the lines follow it.
PYTHONPATH="$(dirname "$0")" python3 - "$serial" "$ppm" "$marker" "$text" <<'PY'
import sys
from ppm_header import header
data, out, marker = open(sys.argv[1], 'rb').read(), sys.argv[2], sys.argv[3].encode()
end = len(data) - len(marker) - 1
if sys.argv[4] == '1':  # text: all of it, and any message in it
    open(out, 'wb').write(data[:end])
    sys.exit(1 if b'fxrt-board: ' in data[:end] else 0)
if data.startswith(b'fxrt-board: '):  # failed before the file
    sys.stdout.write(data[:end].decode(errors='replace')); sys.exit(1)
width, height, start = header(data)
length = start + width * height * 3
open(out, 'wb').write(data[:length])
text = data[length:end].decode(errors='replace')
sys.stdout.write(text)
sys.exit(1 if 'fxrt-board: ' in text else 0)
PY
