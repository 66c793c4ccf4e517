"""Geometry 3: a single-axis gyro on a tilted dividing head (gyro-dividing-head.yaml).

Frames: ENU, Earth rate Omega_L = [0, U_N, U_L]. The dividing head's axis is raised by the
elevation eps from the horizontal and points at azimuth A (from north towards east):
    D = rot(up, -A) rot(east, eps),   d = D [0, 1, 0] = [sin A cos eps, cos A cos eps, sin eps].
The head turns the gyro by the program angle t about its axis: P = D rot([0,1,0], t)
rot([0,0,1], delta). The gyro's input axis is the instrument's X axis, perpendicular to the
head's axis; the mounting error delta (about the instrument's Z axis) tilts it towards
the head's axis: i = P [1, 0, 0] = cos(delta) x(t) + sin(delta) d.
Measurement: y = b + (1 + k) Omega_L . i (bias b, scale-factor error k), linearized:
    y = Omega.x(t) + b + k Omega.x(t) + delta Omega.d.
Omega.x(t) is a first harmonic of t; Omega.d = U_N cos(A) cos(eps) + U_L sin(eps) does not
depend on t, so delta's regressor is a multiple of b's: b and delta merge.

Expected: rank 2 of 3; hidden direction b : delta = -(Omega.d) : 1; b + (Omega.d) delta and
k identifiable. Invariance (interest: b, k): where Omega.d = 0,
    U_N cos(A) cos(eps) + U_L sin(eps) = 0,
i.e. cos A = -tan(phi) tan(eps): at phi = 55.75 deg, eps = 10 deg, A = 105.009 and 254.991 deg.
No single factor lowers the rank: k's regressor vanishes only when the Earth rate is
parallel to the head's axis (two equations). Grid: 2 values of t.
"""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report, invariance

t, A, eps = sp.symbols('t A eps', real=True)
U_N, U_L = sp.symbols('U_N U_L', real=True)
b, k, delta = params = sp.symbols('b k delta', real=True)

Om = vec(0, U_N, U_L)
D = rot(vec(0, 0, 1), -A) * rot(vec(1, 0, 0), eps)
P = D * rot(vec(0, 1, 0), t) * rot(vec(0, 0, 1), delta)
i = P[:, 0]
y = b + (1 + k) * i.dot(Om)
regs, known = linearize(y, params)
Omega, phi = sp.Rational('15.041067'), sp.Rational('55.75') * sp.pi / 180
m = Model(params, [('I', regs)], [t], [U_N, U_L, eps], angle_constants=[eps], fixed=[A],
          values={U_N: Omega * sp.cos(phi), U_L: Omega * sp.sin(phi), eps: 10 * sp.pi / 180})


def check():
    r, conds = report(m, '3: gyro on a tilted dividing head')
    assert r == 2 and conds == []
    assert m.identifiable() == [False, True, False]
    inv = invariance(m, A, [0, 1])
    print('  invariance:', inv)
    (f, deg), = inv
    # the factor is (1 + v_A^2)(1 + v_eps^2) Omega.d, Omega.d written in half-angle tangents
    vA, ve = m.half[A], m.half[eps]
    od = U_N * (1 - vA**2) * (1 - ve**2) + U_L * 2 * ve * (1 + vA**2)
    assert sp.cancel(f / od).is_number
    assert [round(x, 3) for x in deg] == [105.009, 254.991], deg
    full, mins = m.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'t': 2}
    print('  regressors:', dict(zip(params, [sp.simplify(x) for x in regs])))


if __name__ == '__main__':
    check()
