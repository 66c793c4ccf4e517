"""Geometry 4: an accelerometer triad on the seed's two-axis stand with levelling errors of
the base (models: tests/models/accelerometer-triad-levelling.yaml).

Frames: ENU; the specific force at rest is f_L = [0, 0, 1] (in g, up). Accelerometers do not
see the Earth rate and gravity is vertical, so the stand's azimuth does not matter: the
outer axis points north, o = [0, 1, 0], the inner axis is vertical at zero angles, u = [0, 0, 1],
and v = o x u = [1, 0, 0] (east). The base is levelled with two small tilts, lE about east
and lN about north (the outer axis):
    P = rot(e, lE) rot(n, lN) rot(o, alpha2) rot(u, alpha1) [o | u | v].
The triad's axes are the block's axes (a mounting error of the block is part of the
misalignments). Error model F = b + (I + N) f_B, f_B = P^T f_L, with biases b, scale-factor
errors s (diagonal of N) and six misalignments m (off-diagonal). Linearized (products of
the tilts with s and m dropped).

Physics: lN is about the outer axis, so rot(n, lN) rot(o, alpha2) = rot(o, alpha2 + lN): an
offset of the outer angle; f_B(alpha2 + lN) = f_B + lN df_B/dalpha2, and df_B/dalpha2 =
[f_B]x w with w = P^T o the outer axis in the block's axes, which turns with alpha1: not a
constant linear map of f_B, so not a misalignment. lE tilts the outer axis out of the
horizontal; it enters F_X as cos(alpha1) and F_Z as sin(alpha1), shapes that only
the biases' constants and the misalignments' products of alpha1 and alpha2 harmonics
could share, and they do not.
Expected (derived below): rank 14 of 14, no condition (there are no constants), every
parameter identifiable over the continuum; grid minima 2 values of alpha1 (alpha2 over
its continuum) and 2 of alpha2; the joint 2 x 2 grid cannot have full rank (12 rows),
2 x 3 and 3 x 2 grids have.
"""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report

a1, a2 = sp.symbols('alpha1 alpha2', real=True)
b = sp.symbols('bX bY bZ', real=True)
s = sp.symbols('sX sY sZ', real=True)
mXY, mXZ, mYX, mYZ, mZX, mZY = mm = sp.symbols('mXY mXZ mYX mYZ mZX mZY', real=True)
lE, lN = sp.symbols('lE lN', real=True)
params = list(b) + list(s) + list(mm) + [lE, lN]

f_L = vec(0, 0, 1)
e, n, u = vec(1, 0, 0), vec(0, 1, 0), vec(0, 0, 1)
o = n
v = o.cross(u)
P = rot(e, lE) * rot(n, lN) * rot(o, a2) * rot(u, a1) * o.row_join(u).row_join(v)
f_B = P.T * f_L
N = sp.Matrix([[1 + s[0], mXY, mXZ], [mYX, 1 + s[1], mYZ], [mZX, mZY, 1 + s[2]]])
F = N * f_B + vec(*b)
chans = []
for name, fi in zip(('F_X', 'F_Y', 'F_Z'), F):
    regs, known = linearize(fi, params)
    chans.append((name, regs))
m = Model(params, chans, [a1, a2], [])


def check():
    for name, regs in chans:
        print(' ', name, {p: sp.simplify(r) for p, r in zip(params, regs) if r != 0})
    r, conds = report(m, '4: accelerometer triad with levelling errors')
    assert r == 14 and conds == []
    full, mins = m.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'alpha1': 2, 'alpha2': 2}
    # 2 x 2 grid: 4 positions x 3 channels = 12 rows < 14
    assert not m.joint_grid([2, 2])
    # 2 x 3 and 3 x 2 grids (18 rows) do
    assert m.joint_grid([2, 3]) and m.joint_grid([3, 2])
    # so the minimal grids are 2 x 3 and 3 x 2 (one value of alpha1 never suffices: its
    # own minimum is 2)
    grids = m.minimal_grids(5)
    print('  minimal grids:', grids)
    assert grids == [(2, 3), (3, 2)], grids


if __name__ == '__main__':
    check()
