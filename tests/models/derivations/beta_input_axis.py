"""Geometry 2: the seed's DTG channel with its input axis turned by a constant angle beta
about the spin axis (models: tests/models/dtg-input-axis-beta.yaml).

Stand and frames exactly as dtg-horizontal-stand-kinematic.yaml: ENU, Omega_L = [0, U_N, U_L],
g_L = [0, 0, -1]; outer axis o = [sin A, cos A, 0] at azimuth A (free fixed angle), u up,
v = o x u; P = rot(v, er3) rot(o, er1) rot(o, alpha2) rot(v, gP) rot(u, alpha1) [o | u | v]
rot(X, PsiX) rot(Z, PsiZ). The DTG's spin axis is the instrument's X axis; its input axes
lie in the Y-Z plane, which holds the inner axis Y. The channel's input axis makes the
constant angle beta with the inner axis in that plane:
    i = P [0, cos(beta), sin(beta)]
(beta = 0: the seed's channel I_Y; beta = 90 deg: the second channel I_Z of
dtg-two-channel.yaml). Drift model of the seed: w0 + wX gX + wY gY + wZ gZ + wYZ gY gZ.

Expected (derived below): for generic beta and A all 10 parameters are identifiable (rank 10):
the sin(beta) part of the input axis sees er3 and gP through sin(alpha1) and separates the
seed's pairs w0/gP and wY/er3. Conditions (each with the rank on it):
    sin(beta) = 0 (beta = 0, 180 deg; the seed's channel): rank 8 (v_beta, 1/v_beta)
    cos(beta) = 0 (beta = 90, 270 deg): rank 9
    U_N = 0: rank 8;  U_L = 0: rank 7
    cos(A) = 0 (A = 90, 270 deg): rank 9;  sin(A) = 0 (A = 0, 180 deg): rank 9
Joint: U_N & U_L: 5; U_N & sin(beta): 6; U_L & cos(beta): 6; cos(beta) & sin(A): 8.
Grid: 3 values of alpha1, 4 of alpha2.
At A = 90 deg (fixed): rank 9, hidden direction wX : gP : PsiZ =
1 : -U_N/(sin(beta)(U_N^2 + U_L^2)) : -U_L/(cos(beta)(U_N^2 + U_L^2)); conditions there
U_N (8), U_L (7), sin(beta) (8; beta = 0 and 180 deg); cos(beta) = 0 is none; grid 3 x 3.
"""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report, invariance

a1, a2, A, beta = sp.symbols('alpha1 alpha2 A beta', real=True)
U_N, U_L = sp.symbols('U_N U_L', real=True)
params = sp.symbols('w0 wX wY wZ wYZ er1 er3 gP PsiX PsiZ', real=True)
w0, wX, wY, wZ, wYZ, er1, er3, gP, PsiX, PsiZ = params

Om = vec(0, U_N, U_L)
g_L = vec(0, 0, -1)
o = vec(sp.sin(A), sp.cos(A), 0)
u = vec(0, 0, 1)
v = o.cross(u)
P = (rot(v, er3) * rot(o, er1) * rot(o, a2) * rot(v, gP) * rot(u, a1) * o.row_join(u).row_join(v)
     * rot(vec(1, 0, 0), PsiX) * rot(vec(0, 0, 1), PsiZ))
g = P.T * g_L
i = P * vec(0, sp.cos(beta), sp.sin(beta))
y = i.dot(Om) + w0 + wX * g[0] + wY * g[1] + wZ * g[2] + wYZ * g[1] * g[2]
regs, known = linearize(y, params)
Omega, phi = sp.Rational('15.041067'), sp.Rational('55.75') * sp.pi / 180
m = Model(params, [('I', regs)], [a1, a2], [U_N, U_L, beta], angle_constants=[beta], fixed=[A],
          values={U_N: Omega * sp.cos(phi), U_L: Omega * sp.sin(phi), beta: 30 * sp.pi / 180})

# A fixed at 90 deg: sin(A) = 1, cos(A) = 0
m90 = Model(params, [(c, [sp.expand(x.subs({sp.sin(A): 1, sp.cos(A): 0})) for x in regs])
                     for c, regs in m.channels],
            [a1, a2], [U_N, U_L, beta], angle_constants=[beta])


def check():
    r, conds = report(m, '2: DTG channel with its input axis at beta')
    assert r == 10
    vb, vA = m.half[beta], m.half[A]
    got = {sp.expand(f): rz for f, rz in conds}
    assert got == {vb: 8, 1 / vb: 8, vb - 1: 9, vb + 1: 9, U_N: 8, U_L: 7,
                   vA - 1: 9, vA + 1: 9, vA: 9, 1 / vA: 9}, got
    full, mins = m.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'alpha1': 3, 'alpha2': 4}
    assert m.joint_grid([3, 4])
    # one channel: 2 x 4 and 3 x 3 give 8 and 9 rows for 10 parameters
    grids = m.minimal_grids(5)
    print('  minimal grids:', grids)
    assert grids == [(3, 4)], grids
    # at beta = 0 the seed comes back: rank 8, the seed's hidden directions
    seed = m.substituted({vb: 0})
    assert seed.rank() == 8
    print('  beta = 0:', m.null_space(seed))
    # at A = 90 deg (the seed's invariance value) the rank is 9: wX merges with gP and PsiZ
    at90 = m.substituted({vA: 1})
    assert at90.rank() == 9
    (ns,) = m.null_space(at90)
    assert [p for p, x in zip(params, ns) if x != 0] == [wX, gP, PsiZ]
    W2 = U_N**2 + U_L**2
    sb, cb = 2 * vb / (1 + vb**2), (1 - vb**2) / (1 + vb**2)
    assert sp.cancel(ns[7] + U_N / (sb * W2)) == 0 and sp.cancel(ns[9] + U_L / (cb * W2)) == 0
    print('  A = 90 deg:', dict(zip(params, ns)))
    r90, conds90 = report(m90, '2 at A = 90 deg')
    assert r90 == 9
    assert {sp.expand(f): rz for f, rz in conds90} == {U_N: 8, U_L: 7, vb: 8, 1 / vb: 8}
    assert m90.grid_minima()[1] == {'alpha1': 3, 'alpha2': 3}


if __name__ == '__main__':
    check()
