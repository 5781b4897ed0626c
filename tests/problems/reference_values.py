#!/usr/bin/python3
"""Independent reference values for tests/problems/functions_test.cpp.

Written from the textbook formulas with numpy, not from the C++ code. Run with Debian's
/usr/bin/python3 (python3-numpy) and paste the printed values into the test:

    /usr/bin/python3 tests/problems/reference_values.py
"""
import numpy as np

POINT = np.array([0.5, -1.25, 2.0, 3.1])  # inside every box but Schwefel's optimum region
SCHWEFEL_POINT = np.array([100.0, -250.0, 420.0, 7.5])


def sphere(x):
    return np.sum(x**2)


def ellipsoid(x):
    d = len(x)
    return np.sum(10.0 ** (6.0 * np.arange(d) / (d - 1)) * x**2)


def rosenbrock(x):
    return np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2)


def rastrigin(x):
    return 10.0 * len(x) + np.sum(x**2 - 10.0 * np.cos(2.0 * np.pi * x))


def ackley(x):
    d = len(x)
    return (-20.0 * np.exp(-0.2 * np.sqrt(np.sum(x**2) / d))
            - np.exp(np.sum(np.cos(2.0 * np.pi * x)) / d) + 20.0 + np.e)


def griewank(x):
    i = np.arange(1, len(x) + 1)
    return 1.0 + np.sum(x**2) / 4000.0 - np.prod(np.cos(x / np.sqrt(i)))


def schwefel(x):
    return 418.9829 * len(x) - np.sum(x * np.sin(np.sqrt(np.abs(x))))


def levy(x):
    w = 1.0 + (x - 1.0) / 4.0
    return (np.sin(np.pi * w[0]) ** 2
            + np.sum((w[:-1] - 1.0) ** 2 * (1.0 + 10.0 * np.sin(np.pi * w[:-1] + 1.0) ** 2))
            + (w[-1] - 1.0) ** 2 * (1.0 + np.sin(2.0 * np.pi * w[-1]) ** 2))


def zakharov(x):
    s = np.sum(0.5 * np.arange(1, len(x) + 1) * x)
    return np.sum(x**2) + s**2 + s**4


def styblinski_tang(x):
    return 0.5 * np.sum(x**4 - 16.0 * x**2 + 5.0 * x)


for name, f in [("sphere", sphere), ("ellipsoid", ellipsoid), ("rosenbrock", rosenbrock),
                ("rastrigin", rastrigin), ("ackley", ackley), ("griewank", griewank),
                ("levy", levy), ("zakharov", zakharov), ("styblinski-tang", styblinski_tang)]:
    print(f"{name:16s} at {POINT.tolist()}: {f(POINT):.17g}")
print(f"{'schwefel':16s} at {SCHWEFEL_POINT.tolist()}: {schwefel(SCHWEFEL_POINT):.17g}")
# Schwefel outside [-500, 500]: the coordinate counts as clamped to the box plus (excess)^2.
print(f"{'schwefel':16s} at [600.0, -420.0]: "
      f"{418.9829 * 2 - 500.0 * np.sin(np.sqrt(500.0)) - (-420.0) * np.sin(np.sqrt(420.0)) + 100.0**2:.17g}")


# --- The documented seed derivation of shift and rotation, re-implemented from the standard:
# std::mt19937_64 (C++ [rand.predef]), starling::Random's uniform and normal, FNV-1a and
# SplitMix64 as framework/include/starling/core/random.hpp documents them.
M64 = (1 << 64) - 1


class MT19937_64:
    def __init__(self, seed):
        self.mt = [seed & M64]
        for i in range(1, 312):
            prev = self.mt[-1]
            self.mt.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & M64)
        self.index = 312

    def next(self):
        if self.index >= 312:
            for i in range(312):
                y = (self.mt[i] & 0xFFFFFFFF80000000) | (self.mt[(i + 1) % 312] & 0x7FFFFFFF)
                v = self.mt[(i + 156) % 312] ^ (y >> 1)
                if y & 1:
                    v ^= 0xB5026F5AA96619E9
                self.mt[i] = v
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y

    def uniform(self):
        return (self.next() >> 11) * 2.0**-53

    def normal(self):
        u1 = 1.0 - self.uniform()
        u2 = self.uniform()
        return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)


def fnv1a64(text):
    h = 0xCBF29CE484222325
    for c in text.encode():
        h = ((h ^ c) * 0x100000001B3) & M64
    return h


def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & M64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M64
    return x ^ (x >> 31)


check = MT19937_64(5489)
for _ in range(9999):
    check.next()
assert check.next() == 9981545732273789042  # the standard's check value for mt19937_64

rng = MT19937_64(splitmix64(42 ^ fnv1a64("shift")))
shift = [-5.12 + (0.1 + 0.8 * rng.uniform()) * 10.24 for _ in range(3)]
print("random_optimum(box [-5.12, 5.12]^3, seed 42):", [f"{v:.17g}" for v in shift])

rng = MT19937_64(splitmix64(42 ^ fnv1a64("rotation")))
g = np.array([[0.0] * 3 for _ in range(3)])
for j in range(3):  # column by column
    for i in range(3):
        g[i, j] = rng.normal()
q, r = np.linalg.qr(g)
q = q * np.sign(np.diag(r))  # the sign fix: positive diagonal in R
print("random_rotation(3, seed 42) by numpy QR with sign fix, row by row:")
for row in q:
    print("   ", [f"{v:.17g}" for v in row])
