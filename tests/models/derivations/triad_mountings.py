"""Geometry 5: a gyro triad on a single-axis table with a vertical axis, the block mounted
in three orientations (models: tests/models/gyro-triad-table-mountings.yaml).

Frames: ENU, Omega_L = [0, U_N, U_L]. The table turns about its axis by the program angle t;
the axis is nominally vertical, with two small levelling errors l1 (about east) and l2
(about north):
    P_j = rot(e, l1) rot(n, l2) rot(u, t) M_j,
M_j the mounting of the block on the table (exact right angles):
    M_1 = I                   block Z up (X east, Y north at t = 0)
    M_2 = rot(n, -90 deg)     block X up (Z west)
    M_3 = rot(e, +90 deg)     block Y up (Z south)
The triad's error model is shared by the three mountings: W = b + (I + N) P_j^T Omega_L, N
with scale-factor errors s (diagonal) and misalignments m (off-diagonal). One channel per
gyro per mounting: W1_X .. W3_Z (9 channels, 14 parameters). Linearized.

Physics: the table's rotation modulates the horizontal Earth rate U_N (first harmonics of
t) and leaves the vertical U_L constant; a gyro whose axis is up sees U_L (with its scale
factor, merged with its bias within one mounting, separated by the other mountings where
it is horizontal and sees U_N cos/sin t). The levelling errors tilt the table axis, so the
vertical gyro sees U_N l (a constant) and the horizontal ones U_L l cos/sin t.

Expected (derived below): rank 14 of 14, every parameter identifiable. Conditions:
U_L = 0 (equator): rank 13; U_N = 0 (pole): rank 11; both (no Earth rate): rank 3, the
biases alone. (The pivot minor also has the factor U_N^2 + U_L^2, which vanishes only
where both do: no condition of its own.) Grid: 2 values of t. One mounting alone
(block Z up) has rank 9 only: the re-mountings are what identifies the triad.
"""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report

t = sp.Symbol('t', real=True)
U_N, U_L = sp.symbols('U_N U_L', real=True)
b = sp.symbols('bX bY bZ', real=True)
s = sp.symbols('sX sY sZ', real=True)
mm = sp.symbols('mXY mXZ mYX mYZ mZX mZY', real=True)
l1, l2 = sp.symbols('l1 l2', real=True)
params = list(b) + list(s) + list(mm) + [l1, l2]
mXY, mXZ, mYX, mYZ, mZX, mZY = mm

Om = vec(0, U_N, U_L)
e, n, u = vec(1, 0, 0), vec(0, 1, 0), vec(0, 0, 1)
mountings = [sp.eye(3), rot(n, -sp.pi / 2), rot(e, sp.pi / 2)]
N = sp.Matrix([[1 + s[0], mXY, mXZ], [mYX, 1 + s[1], mYZ], [mZX, mZY, 1 + s[2]]])
chans = []
for j, M in enumerate(mountings, 1):
    P = rot(e, l1) * rot(n, l2) * rot(u, t) * M
    W = N * (P.T * Om) + vec(*b)
    for axis, wi in zip('XYZ', W):
        regs, known = linearize(wi, params)
        chans.append(('W%d_%s' % (j, axis), regs))
Omega, phi = sp.Rational('15.041067'), sp.Rational('55.75') * sp.pi / 180
m = Model(params, chans, [t], [U_N, U_L], values={U_N: Omega * sp.cos(phi), U_L: Omega * sp.sin(phi)})


def check():
    for name, regs in chans:
        print(' ', name, {p: sp.simplify(r) for p, r in zip(params, regs) if r != 0})
    r, conds = report(m, '5: gyro triad on a table, three mountings')
    assert r == 14
    assert {sp.expand(f): rz for f, rz in conds} == {U_L: 13, U_N: 11}
    assert [rz for *_, rz in m.joint_conditions(conds)] == [3]
    full, mins = m.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'t': 2}
    # one mounting alone (block Z up): the vertical gyro's bias and scale factor merge
    single = Model(params, chans[:3], [t], [U_N, U_L])
    print('  one mounting: rank', single.rank())
    assert single.rank() == 9


if __name__ == '__main__':
    check()
