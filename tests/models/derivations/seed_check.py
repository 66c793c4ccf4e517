"""Self-check of harmonic_rank.py on the seed (dtg-horizontal-stand-kinematic.yaml): the
facts of shared/docs/seed-model.md must come out: rank 8 of 10 with A free, w0 - U_N cos(A) gP
and wY + U_N cos(A) er3 identifiable, conditions U_L and U_N, 3 values of each angle."""
import sympy as sp
from harmonic_rank import Model, rot, vec, linearize, report, invariance

a1, a2, A = sp.symbols('alpha1 alpha2 A', real=True)
U_N, U_L = sp.symbols('U_N U_L', real=True)
w0, wX, wY, wZ, wYZ, er1, er3, gP, PsiX, PsiZ = params = sp.symbols(
    'w0 wX wY wZ wYZ er1 er3 gP PsiX PsiZ', real=True)

Om = vec(0, U_N, U_L)
g_L = vec(0, 0, -1)
o = vec(sp.sin(A), sp.cos(A), 0)
u = vec(0, 0, 1)
v = o.cross(u)
P = (rot(v, er3) * rot(o, er1) * rot(o, a2) * rot(v, gP) * rot(u, a1) * o.row_join(u).row_join(v)
     * rot(vec(1, 0, 0), PsiX) * rot(vec(0, 0, 1), PsiZ))
g = P.T * g_L
f = P[:, 1].dot(Om) + w0 + wX * g[0] + wY * g[1] + wZ * g[2] + wYZ * g[1] * g[2]
regs, known = linearize(f, params)
m = Model(params, [('I_Y', regs)], [a1, a2], [U_N, U_L], fixed=[A])

def check():
    r, conds = report(m, 'seed, A free')
    assert r == 8
    assert {f: rz for f, rz in conds} == {U_L: 7, U_N: 6}
    assert m.identifiable() == [False, True, False, True, True, True, False, False, True, True]
    assert m.grid_minima()[1] == {'alpha1': 3, 'alpha2': 3}
    vA = m.half[A]
    inv = invariance(m, A, range(5))
    assert sorted(d for _, ds in inv for d in ds) == [90.0, 270.0], inv


if __name__ == '__main__':
    check()
