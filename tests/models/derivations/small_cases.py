"""Geometries 6 and 7 of tests/models/new_geometries.test.cpp: small exact cases.

constant-invariance.yaml (6):
    y = a + b cos(alpha1) + n (K1 cos(B) - K2 sin(B)) cos(alpha1),  B fixed (free), K1 = 1, K2 = 2
  Regressors a: 1, b: cos(alpha1), n: (K1 cos B - K2 sin B) cos(alpha1): rank 2 of 3, b and n
  merge (b + (K1 cos B - K2 sin B) n identifiable), a identifiable. The rank cannot drop
  (1 and cos(alpha1) are independent): no condition. The interest (a, b) becomes
  identifiable where the regressor of n vanishes: K1 cos(B) - K2 sin(B) = 0, tan(B) = K1/K2,
  B = atan(1/2) = 26.565051 deg and 206.565051 deg. A condition on the angle AND the
  constants: its factor in v = tan(B/2) is K1 (1 - v^2) - 2 K2 v, not a polynomial in v alone.

pythagoras.yaml (7a):
    y = a + c (1 + (cos(eps)^2 + sin(eps)^2 - 1) cos(t)),  eps a constant
  cos^2 + sin^2 - 1 = 0 identically, so y = a + c: rank 1 of 2, a - c hidden, a + c the
  identifiable combination, no condition, 1 value of t suffices.

earth-rate-phase.yaml (7b):
    y = a cos(t) + c (U_N cos(T) - U_L sin(T)) sin(t),  T fixed, U_N = cos(phi), U_L = sin(phi)
  T free: rank 2 of 2; the condition U_N cos(T) - U_L sin(T) = 0 (rank 1 there: c hidden).
  At T = 34.25 deg and phi = 55.75 deg the factor is cos(phi + T) = cos(90 deg) = 0: the
  constants' values lie on the condition, c is not identifiable there (numeric rank 1).
"""
import sympy as sp
from harmonic_rank import Model, report, invariance

t, a1, B, T, eps = sp.symbols('t alpha1 B T eps', real=True)
K1, K2, U_N, U_L = sp.symbols('K1 K2 U_N U_L', real=True)

# 6
a, b, n = sp.symbols('a b n', real=True)
y6 = a + b * sp.cos(a1) + n * (K1 * sp.cos(B) - K2 * sp.sin(B)) * sp.cos(a1)
m6 = Model([a, b, n], [('y', [sp.diff(y6, x) for x in (a, b, n)])], [a1], [K1, K2], fixed=[B],
           values={K1: 1, K2: 2})

# 7a
c = sp.Symbol('c', real=True)
y7a = a + c * (1 + (sp.cos(eps)**2 + sp.sin(eps)**2 - 1) * sp.cos(t))
m7a = Model([a, c], [('y', [sp.diff(y7a, x) for x in (a, c)])], [t], [eps], angle_constants=[eps],
            values={eps: sp.Rational(1, 3)})

# 7b
phi = sp.Rational('55.75') * sp.pi / 180
y7b = a * sp.cos(t) + c * (U_N * sp.cos(T) - U_L * sp.sin(T)) * sp.sin(t)
m7b = Model([a, c], [('y', [sp.diff(y7b, x) for x in (a, c)])], [t], [U_N, U_L], fixed=[T],
            values={U_N: sp.cos(phi), U_L: sp.sin(phi)})


def check():
    r, conds = report(m6, '6: constant-dependent invariance')
    assert r == 2 and conds == []
    assert m6.identifiable() == [True, False, False]
    inv = invariance(m6, B, [0, 1])
    print('  invariance:', inv)
    (f, deg), = inv
    vB = m6.half[B]
    assert sp.expand(f - (K1 * (1 - vB**2) - 2 * K2 * vB)) == 0 or \
        sp.expand(f + (K1 * (1 - vB**2) - 2 * K2 * vB)) == 0
    assert [round(d, 4) for d in deg] == [26.5651, 206.5651], deg
    full, mins = m6.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'alpha1': 2}

    r, conds = report(m7a, '7a: cos^2 + sin^2 - 1 = 0')
    assert r == 1 and conds == []
    assert m7a.null_space() == [[1, -1]]
    assert m7a.grid_minima()[1] == {'t': 1}

    r, conds = report(m7b, '7b: U_N cos(T) - U_L sin(T)')
    assert r == 2 and len(conds) == 1 and conds[0][1] == 1
    # at T = 34.25 deg the factor vanishes at the constants' values
    vT = m7b.half[T]
    f = conds[0][0]
    at = sp.N(f.subs({U_N: sp.cos(phi), U_L: sp.sin(phi), vT: sp.tan(sp.Rational('34.25') * sp.pi / 360)}), 30)
    print('  factor at T = 34.25 deg and the constants\' values:', at)
    assert abs(at) < 1e-25
    assert m7b.grid_minima()[1] == {'t': 2}


if __name__ == '__main__':
    check()
