#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Fails when Cortex-M0 objects of the fixed build need any floating-point helper
# (soft-float ABI: __aeabi_f*, __aeabi_d*, __addsf3, ...) or math function, or
# the heap.  NM names another CPU's nm (the libgcc helpers' names are the same).
# Usage: [NM=xtensa-lx106-elf-nm] check_fixed_objects.sh OBJ...
set -eu
nm=${NM:-arm-none-eabi-nm}
bad=$("$nm" -u "$@" | awk '{print $2}' | sort -u | grep -E \
  '^__aeabi_(f|d|[ui]?[lu]?2f|[ui]?[lu]?2d|cf|cd)|^__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord|fix|float|extend|trunc)[a-z]*[sdt]f|^(sqrtf?|powf?|expf?|logf?|sinf?|cosf?|tanf?|floorf?|ceilf?|fabsf?|malloc|free|calloc|realloc|_?sbrk)$' || true)
if [ -n "$bad" ]; then
    echo "check_fixed_objects: the fixed build needs: $bad" >&2
    exit 1
fi
echo "check_fixed_objects: fixed build ($nm): no floating-point or heap symbols in $# objects"
