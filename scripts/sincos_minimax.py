#!/usr/bin/env python3
"""The polynomial of the generated header's sine (templates/cpp_header.hpp.in,
detail::sincos_constants): sin r ~ r + r z P(z), z = r^2, |r| <= pi/4, P of degree 5,
the minimax polynomial for the relative error, by Remez exchange in 60-digit decimal
arithmetic (the standard library only). Prints the coefficients of P, from z^5 down to
z^0, as the header writes them, and the error they leave (about 3.6e-18, 2^-58).

    python3 scripts/sincos_minimax.py
"""
from decimal import Decimal as D, getcontext
import math

getcontext().prec = 60
PI = D("3.14159265358979323846264338327950288419716939937510582097494")
Z = (PI / 4) ** 2  # the end of the interval, in z = r^2
DEGREE = 5


def sin_d(r):
    """sin r by its Taylor series, to 1e-58."""
    s, t, k, r2 = D(0), r, 1, r * r
    while abs(t) > D(10) ** -58:
        s += t
        t = -t * r2 / ((k + 1) * (k + 2))
        k += 2
    return s


def solve(a, b):
    """a x = b by Gaussian elimination with partial pivoting."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                for k in range(c, n + 1):
                    m[r][k] -= f * m[c][k]
    return [m[i][n] / m[i][i] for i in range(n)]


def polynomial(c, z):
    v = D(0)
    for ck in reversed(c):
        v = v * z + ck
    return v


def relative_error(c, z):
    r = z.sqrt()
    s = sin_d(r)
    return (r + r * z * polynomial(c, z) - s) / s


def remez(n=DEGREE + 1, grid=3000, rounds=10):
    # Reference points: Chebyshev nodes on (0, Z], the end included.
    points = [Z * (1 - D(math.cos(math.pi * (i + 0.5) / (n + 1)))) / 2 for i in range(n + 1)]
    points[-1] = Z
    for _ in range(rounds):
        # r + r z P(z) - sin r = (-1)^i E sin r at each point: linear in P's coefficients and E.
        a, b = [], []
        for i, z in enumerate(points):
            r = z.sqrt()
            s = sin_d(r)
            a.append([r * z * z**k for k in range(n)] + [(-1) ** (i + 1) * s])
            b.append(s - r)
        solution = solve(a, b)
        c, level = solution[:n], abs(solution[n])
        zs = [Z * D(i) / grid for i in range(1, grid + 1)]
        es = [relative_error(c, z) for z in zs]
        extrema = []  # the local maxima of |error|, one per run of one sign
        for i, e in enumerate(es):
            left = es[i - 1] if i > 0 else None
            right = es[i + 1] if i + 1 < len(es) else None
            if (left is None or abs(e) >= abs(left)) and (right is None or abs(e) >= abs(right)) and abs(e) > level / 10:
                if extrema and (extrema[-1][1] > 0) == (e > 0):
                    if abs(e) > abs(extrema[-1][1]):
                        extrema[-1] = (zs[i], e)
                else:
                    extrema.append((zs[i], e))
        if len(extrema) >= n + 1:
            points = [z for z, _ in extrema[-(n + 1):]]
    return c, max(abs(e) for e in es)


if __name__ == "__main__":
    coefficients, error = remez()
    for ck in reversed(coefficients):
        print(repr(float(ck)))
    rounded = [D(repr(float(ck))) for ck in coefficients]
    worst = max(abs(relative_error(rounded, Z * D(i) / 3000)) for i in range(1, 3001))
    print(f"relative error {float(error):.3g} (coefficients rounded to double: {float(worst):.3g})")
