"""Geometry 1: a single-axis gyro on a two-axis stand whose outer axis is tilted from the
horizontal by a constant theta (models: tests/models/gyro-tilted-stand.yaml).

Frames: ENU, Earth rate Omega_L = [0, U_N, U_L], gravity g_L = [0, 0, -1] (in g, as the
seed). The outer axis lies in the meridian plane, pointing north and raised by theta from
the horizontal:
    o = [0, cos(theta), sin(theta)];
the inner axis at alpha2 = 0 is n = [0, -sin(theta), cos(theta)] (vertical at theta = 0),
and o x n = [1, 0, 0] (east). At zero angles the instrument's axes are X = o, Y = n,
Z = X x Y = east; theta = 0 is the seed's stand at A = 0.
    P = rot(o, alpha2) rot(o x n, gP) rot(n, alpha1) [o | n | o x n] rot(X, PsiX) rot(Y, PsiY)
(outer rotation, non-orthogonality gP of the inner axis to the outer one, inner rotation,
mounting errors of the instrument about X and Y, which tilt the input axis). The gyro's
input axis is the instrument's Z axis, perpendicular to both stand axes at zero angles, so
both rotations turn it. Error model: bias and g-sensitive drift w0 + wX gX + wY gY + wZ gZ
(g_B = P^T g_L), scale-factor error k:
    I = (1 + k) Omega_L . col(P, 3) + w0 + wX gX + wY gY + wZ gZ,
linearized in all eight parameters.

Physics. Omega_L splits into Omega.o = U_N cos(theta) + U_L sin(theta) along the outer axis
and Omega.n = U_L cos(theta) - U_N sin(theta) across it (the Earth rate has no east part).
The regressors of wY (-cos(theta) cos(alpha2)) and PsiX ((Omega.n) cos(alpha2) up to sign)
have the same shape: the generic rank is 7 of 8; hidden direction wY : PsiX =
1 : -cos(theta)/(Omega.n); identifiable combination wY + (Omega.n / cos(theta)) PsiX. Omega.n = 0 is the polar configuration: the outer axis
parallel to the Earth's axis (theta = phi = 55.75 deg for theta counted from the horizontal);
then PsiX and gP (both through Omega.n) vanish and the rank is 6. U_N = 0 (a pole) gives rank 5.
Both together: two components, U_N = U_L = 0 (no Earth rate: rank 4) and U_N = 0 with
cos(theta) = 0 (the pole with the outer axis vertical: rank 3). cos(theta) = 0 alone (outer
axis vertical) does not lower the rank.
"""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report

a1, a2, theta = sp.symbols('alpha1 alpha2 theta', real=True)
U_N, U_L = sp.symbols('U_N U_L', real=True)
params = sp.symbols('w0 wX wY wZ k PsiX PsiY gP', real=True)
w0, wX, wY, wZ, k, PsiX, PsiY, gP = params

Om = vec(0, U_N, U_L)
g_L = vec(0, 0, -1)
o = vec(0, sp.cos(theta), sp.sin(theta))
n = vec(0, -sp.sin(theta), sp.cos(theta))
v = o.cross(n)
P = (rot(o, a2) * rot(v, gP) * rot(n, a1) * o.row_join(n).row_join(v)
     * rot(vec(1, 0, 0), PsiX) * rot(vec(0, 1, 0), PsiY))
g = P.T * g_L
y = (1 + k) * P[:, 2].dot(Om) + w0 + wX * g[0] + wY * g[1] + wZ * g[2]
regs, known = linearize(y, params)
Omega, phi = sp.Rational('15.041067'), sp.Rational('55.75') * sp.pi / 180
m = Model(params, [('I', regs)], [a1, a2], [U_N, U_L, theta], angle_constants=[theta],
          values={U_N: Omega * sp.cos(phi), U_L: Omega * sp.sin(phi),
                  theta: sp.Rational('34.25') * sp.pi / 180})


def check():
    for p, r in zip(params, regs):
        print('  ', p, ':', sp.simplify(r))
    r, conds = report(m, '1: gyro on a stand with a tilted outer axis')
    assert r == 7
    vt = m.half[theta]
    polar = -(U_L * (1 - vt**2) - U_N * 2 * vt)     # (1 + v^2) (U_L cos(theta) - U_N sin(theta))
    got = {sp.expand(f): rz for f, rz in conds}
    assert got == {U_N: 5, sp.expand(polar): 6}, got
    joint = m.joint_conditions(conds)
    assert [rz for *_, rz in joint] == [4]     # U_N = 0 and U_L = 0: no Earth rate
    # the other component of U_N = 0 and the polar factor: the pole, outer axis vertical
    # (v_theta = 1); the input axis never sees the Earth rate, PsiY sees U_L as a constant
    # (merges with w0), wY's regressor -cos(theta) cos(alpha2) vanishes: rank 3
    assert m.substituted({U_N: 0, vt: 1}).rank() == 3
    ns = m.null_space()
    assert len(ns) == 1 and [p for p, x in zip(params, ns[0]) if x != 0] == [wY, PsiX]
    # wY : PsiX = 1 : -cos(theta) / (U_L cos(theta) - U_N sin(theta))
    ratio = sp.cancel(ns[0][5] / ns[0][2])
    expect = -((1 - vt**2) / (1 + vt**2)) / ((U_L * (1 - vt**2) - 2 * U_N * vt) / (1 + vt**2))
    assert sp.cancel(ratio - expect) == 0, ratio
    full, mins = m.grid_minima()
    print('  grid minima:', mins)
    assert mins == {'alpha1': 3, 'alpha2': 3}
    assert m.joint_grid([3, 3])
    # one channel: 2 x 3 and 3 x 2 give 6 rows for rank 7
    grids = m.minimal_grids(5)
    print('  minimal grids:', grids)
    assert grids == [(3, 3)], grids
    # theta = 34.25 deg is off the polar condition; theta = phi is on it
    print('  polar factor at theta = 34.25 deg:', m.value_of(polar))
    at_phi = polar.subs({U_N: sp.cos(phi), U_L: sp.sin(phi), vt: sp.tan(phi / 2)})
    assert abs(sp.N(at_phi, 30)) < 1e-25


if __name__ == '__main__':
    check()
