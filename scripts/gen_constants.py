#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""Print the fixed-point constants of src/fx_exp.c and src/fx_trig.c.

The kernels keep their constants as integer literals (the fixed build contains no
floating point, not even in the compiler's folding).  This script derives every one of
them from its formula with 60-digit arithmetic, so they can be checked or regenerated:
    python3 scripts/gen_constants.py
"""
from mpmath import mp, mpf, log, exp, pi, atan, factorial, nint, floor

mp.dps = 60


def q(value, bits):
    """value * 2^bits rounded to the nearest integer."""
    return int(nint(value * mpf(2) ** bits))


def signed32(v):
    assert -2**31 <= v < 2**31, v
    return str(v)


print("/* exp2: 2^(-j/8), j = 0..7, Q31 */")
print(", ".join("0x%08Xu" % q(mpf(2) ** (-mpf(j) / 8), 31) for j in range(8)))
print("/* exp2: (-ln 2)^n / n!, n = 1..6, Q31 */")
print(", ".join(signed32(q((-log(2)) ** n / factorial(n), 31)) for n in range(1, 7)))
print("/* log2(e), Q40 */")
print("%d" % q(1 / log(2), 40))

print("/* log2: R_j = 1/(1 + j/16) in Q31, j = 0..15 */")
recips = [q(1 / (1 + mpf(j) / 16), 31) for j in range(16)]
print(", ".join("0x%08Xu" % r for r in recips))
print("/* log2: -log2(R_j / 2^31), Q32 (exact for the stored R_j) */")
print(", ".join("0x%08Xu" % q(-log(mpf(r) / mpf(2) ** 31, 2), 32) for r in recips))
print("/* log2(1+u) = u (a1 + u (a2 + ...)), a_n = (-1)^(n+1) / (n ln 2), n = 1..7, Q30 */")
print(", ".join(signed32(q((-1) ** (n + 1) / (n * log(2)), 30)) for n in range(1, 8)))

h = pi / 2
print("/* sin(pi/2 t): (-1)^k (pi/2)^(2k+1) / (2k+1)!, k = 0..5, Q30 */")
print(", ".join(signed32(q((-1) ** k * h ** (2 * k + 1) / factorial(2 * k + 1), 30)) for k in range(6)))
print("/* cos(pi/2 t): (-1)^k (pi/2)^(2k) / (2k)!, k = 0..6, Q30 */")
print(", ".join(signed32(q((-1) ** k * h ** (2 * k) / factorial(2 * k), 30)) for k in range(7)))
c = int(floor(2 / pi * mpf(2) ** 64))
print("/* 2/pi, Q64 (truncated), hi and lo words */")
print("0x%08Xu, 0x%08Xu" % (c >> 32, c & 0xFFFFFFFF))
print("/* atan(j/8), j = 0..8, Q32 */")
print(", ".join("0x%08Xu" % q(atan(mpf(j) / 8), 32) for j in range(9)))
print("/* atan(u) = u (1 + u^2 (-1/3 + u^2 (1/5 + ...))), (-1)^k/(2k+1), k = 0..4, Q30 */")
print(", ".join(signed32(q(mpf(-1) ** k / (2 * k + 1), 30)) for k in range(5)))
print("/* pi and pi/2, Q32 */")
print("%d, %d" % (q(pi, 32), q(pi / 2, 32)))
