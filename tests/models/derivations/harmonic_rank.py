"""Exact identifiability of a linearized measurement model, derived without harmonid.

The tools the derivation scripts of tests/models/derivations/ share. A model is given as
sympy expressions built from the physics (rotation matrices, Earth rate, gravity):

    I_c(t; k, x) = f_c(t; k, x),   linearized:  f_c(t; k, 0) + sum_p h_cp(t; k) x_p

with program angles t (vary over their continuum), constants k (independent symbols, as
harmonid treats them; a constant angle such as a tilt theta enters through cos and sin)
and free fixed angles A (one value per program).

Coefficient matrix of the harmonics. For each program angle t, cos t = (z + 1/z)/2 and
sin t = (z - 1/z)/(2i) turn a regressor into a Laurent polynomial in z; the coefficients
of z^k and z^-k give the real coefficients of cos(k.t) and sin(k.t):
    cos-row = c_k + c_-k,   sin-row = i (c_k - c_-k).
These functions are linearly independent over the continuum of positions, so the rank of
C[(channel, harmonic), p] is the rank of the model, and ker C are the hidden directions.

Constant angles and free fixed angles enter through their half-angle tangent v:
cos = (1 - v^2)/(1 + v^2), sin = 2v/(1 + v^2), so every entry of C is a rational function
of the constants and the v's, and ranks are exact in sympy's field QQ(k, v) (DomainMatrix).

Conditions: on f = 0 the rank drops only if every maximal minor vanishes, in particular
the minor on the pivots; so the candidates are the irreducible factors of that minor, and
each one is confirmed by substituting a point of f = 0 (f solved for a variable it has
linearly) and recomputing the exact rank.
"""

import random
from fractions import Fraction
from itertools import combinations

import sympy as sp
from sympy.polys.matrices import DomainMatrix

# ---------------------------------------------------------------------------- kinematics


def vec(*xs):
    return sp.Matrix(xs)


def rot(n, t):
    """Right-handed rotation by t about the unit axis n (Rodrigues)."""
    n = sp.Matrix(n)
    k = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return sp.cos(t) * sp.eye(3) + sp.sin(t) * k + (1 - sp.cos(t)) * (n * n.T)


def small_rot(n, e):
    """A rotation by the small angle e about n; exact (Rodrigues), linearized later."""
    return rot(n, e)


def linearize(f, params):
    """Regressors h_p = df/dx_p at x = 0 and the known term f(0)."""
    zero = {x: 0 for x in params}
    return [sp.expand(sp.diff(f, x).subs(zero)) for x in params], sp.expand(f.subs(zero))


# ---------------------------------------------------------------------- the model class


class Model:
    """channels: list of (name, [regressor per parameter]) after linearization."""

    def __init__(self, params, channels, program, constants, angle_constants=(),
                 fixed=(), values=None):
        self.params = list(params)
        self.channels = channels
        self.program = list(program)              # program angle symbols
        self.constants = list(constants)          # independent constant symbols
        self.angle_constants = list(angle_constants)  # constants that enter by cos, sin
        self.fixed = list(fixed)                  # free fixed angles
        self.values = values or {}                # numeric values of the constants
        # half-angle tangents of the constant and fixed angles
        self.half = {a: sp.Symbol('v_' + a.name) for a in self.angle_constants + self.fixed}
        self.field_symbols = [c for c in self.constants if c not in self.angle_constants] + \
            [self.half[a] for a in self.angle_constants + self.fixed]
        self.domain = sp.QQ.frac_field(*self.field_symbols)
        self._C = None

    # --- substitutions
    def half_angle_subs(self):
        s = {}
        for a, v in self.half.items():
            s[sp.cos(a)] = (1 - v**2) / (1 + v**2)
            s[sp.sin(a)] = 2 * v / (1 + v**2)
        return s

    def to_field(self, e):
        """An expression in the constants and cos/sin of the constant angles as an
        element of QQ(k, v)."""
        e = sp.expand_trig(e).subs(self.half_angle_subs())
        return sp.cancel(sp.together(e))

    # --- the coefficient matrix
    def harmonic_rows(self, exprs, program):
        """Rows of the harmonic coefficients of the expressions (one per parameter) over
        the program angles `program`: list of lists of sympy expressions (real)."""
        zs = [sp.Symbol('z_' + t.name) for t in program]
        subs = {}
        for t, z in zip(program, zs):
            subs[sp.cos(t)] = (z + 1 / z) / 2
            subs[sp.sin(t)] = (z - 1 / z) / (2 * sp.I)
        coeffs = []   # per parameter: dict exponent -> coefficient
        for e in exprs:
            e = sp.expand(sp.expand_trig(sp.expand(e)))
            e = sp.expand(e.subs(subs))
            d = {}
            for term in sp.Add.make_args(e):
                if term == 0:
                    continue
                powers = term.as_powers_dict()
                k = tuple(int(powers.get(z, 0)) for z in zs)
                c = term
                for z, kk in zip(zs, k):
                    c = c / z**kk
                d[k] = d.get(k, 0) + c
            coeffs.append(d)
        keys = set()
        for d in coeffs:
            keys.update(d)
        rows = []
        done = set()
        for k in sorted(keys):
            if k in done:
                continue
            mk = tuple(-x for x in k)
            done.add(k)
            done.add(mk)
            if k == mk:
                rows.append([sp.expand(d.get(k, 0)) for d in coeffs])
                continue
            rows.append([sp.expand(d.get(k, 0) + d.get(mk, 0)) for d in coeffs])
            rows.append([sp.expand(sp.I * (d.get(k, 0) - d.get(mk, 0))) for d in coeffs])
        return rows

    def coefficient_matrix(self):
        """C over QQ(k, v) as a DomainMatrix, rows (channel, harmonic), columns params."""
        if self._C is None:
            rows = []
            for _, regs in self.channels:
                for r in self.harmonic_rows(regs, self.program):
                    fr = [self.to_field(x) for x in r]
                    if any(x != 0 for x in fr):
                        rows.append(fr)
            self._C = DomainMatrix.from_list_sympy(len(rows), len(self.params), rows).convert_to(
                self.domain)
        return self._C

    # --- exact linear algebra
    def rank(self, subs=None):
        C = self.coefficient_matrix()
        if subs:
            C = self.substituted(subs)
        return C.rank()

    def substituted(self, subs):
        """C with some field symbols replaced (a point of a condition), over the field of
        the remaining symbols (or an algebraic field when subs brings a root)."""
        M = self.coefficient_matrix().to_Matrix()
        w = sp.Symbol('w_infinity')
        for x, val in subs.items():
            if val is sp.oo:   # v = tan(angle/2) = infinity: the angle is 180 deg
                M = M.applyfunc(lambda e: sp.cancel(sp.together(e.subs(x, 1 / w))).subs(w, 0))
        subs = {x: val for x, val in subs.items() if val is not sp.oo}
        M = M.subs(subs).applyfunc(lambda e: sp.cancel(sp.together(e)))
        rest = [s for s in self.field_symbols if s not in subs and s in M.free_symbols]
        algebraic = [x for x in M.atoms(sp.Pow) if x.exp.is_Rational and not x.exp.is_Integer
                     and not x.free_symbols]
        if algebraic:
            K = sp.QQ.algebraic_field(*sorted(set(algebraic), key=str))
        else:
            K = sp.QQ
        dom = K.frac_field(*rest) if rest else K
        return DomainMatrix.from_Matrix(M).convert_to(dom)

    def null_space(self, C=None):
        C = C if C is not None else self.coefficient_matrix()
        N = C.nullspace()   # rows: basis vectors of ker C
        out = []
        for i in range(N.shape[0]):
            v = [sp.factor(x) for x in N.to_Matrix().row(i)]
            # scale: first non-zero entry 1
            piv = next(x for x in v if x != 0)
            out.append([sp.factor(sp.cancel(x / piv)) for x in v])
        return out

    def identifiable(self, C=None):
        ns = self.null_space(C)
        return [all(v[p] == 0 for v in ns) for p in range(len(self.params))]

    def combinations(self, C=None):
        """A basis of rowspace(C) within the span of the unidentifiable parameters:
        the vectors of that span orthogonal to ker C."""
        ns = self.null_space(C)
        idf = self.identifiable(C)
        U = [p for p in range(len(self.params)) if not idf[p]]
        if not U:
            return []
        N = sp.Matrix([[v[p] for p in U] for v in ns])
        out = []
        for y in N.nullspace():
            y = [sp.cancel(x) for x in y]
            piv = next(x for x in y if x != 0)
            y = [sp.factor(sp.cancel(x / piv)) for x in y]
            out.append({self.params[U[i]]: y[i] for i in range(len(U)) if y[i] != 0})
        return out

    def pivot_minor(self, C=None):
        """The maximal minor on the pivots of the elimination, as a polynomial."""
        C = C if C is not None else self.coefficient_matrix()
        _, cols = C.rref()
        Ct = C.extract(list(range(C.shape[0])), list(cols)).transpose()
        _, rows = Ct.rref()
        M = C.extract(list(rows), list(cols))
        d = M.det()
        d = self.domain.to_sympy(d) if C.domain == self.domain else C.domain.to_sympy(d)
        return sp.numer(sp.factor(d))

    def candidate_factors(self, poly):
        """Irreducible non-constant factors, without 1 + v^2 (never zero)."""
        _, fl = sp.factor_list(poly)
        out = []
        for f, _ in fl:
            if not f.free_symbols:
                continue
            if any(sp.expand(f - (1 + v**2)) == 0 for v in self.half.values()):
                continue
            out.append(f)
        return out

    def point_of(self, factors):
        """A substitution that puts each factor to zero: each solved for a variable it
        has linearly (one not used before); None when no such variable exists."""
        subs = {}
        for f in factors:
            inf = [x for x in self.half.values() if sp.simplify(f - 1 / x) == 0]
            if inf:
                if inf[0] in subs:
                    return None
                subs[inf[0]] = sp.oo
                continue
            if any(subs.get(x) is sp.oo for x in f.free_symbols):
                return None
            f = sp.numer(sp.cancel(sp.together(f.subs(subs))))
            if not f.free_symbols:
                return None   # contradicts the factors before it (or already holds)
            for x in sorted(f.free_symbols, key=str):
                if x in subs:
                    continue
                if sp.degree(f, x) == 1:
                    sol = sp.solve(f, x)[0]
                    subs = {k: sp.cancel(v.subs(x, sol)) for k, v in subs.items()}
                    subs[x] = sol
                    break
            else:
                # a quadratic in one variable: a root with a square root
                x = sorted(f.free_symbols, key=str)[0]
                if sp.degree(f, x) == 2 and len(f.free_symbols) == 1:
                    subs[x] = sp.solve(f, x)[0]
                else:
                    return None
        return subs

    def conditions(self):
        """[(factor, rank when zero)] for every factor that lowers the rank."""
        r = self.rank()
        out = []
        # an angle of 180 deg is v = infinity: the "factor" 1/v
        cands = self.candidate_factors(self.pivot_minor()) + [1 / v for v in self.half.values()]
        for f in cands:
            if positive_definite(f):
                continue   # a sum of even powers (U_N^2 + U_L^2): no real hypersurface
            pt = self.point_of([f])
            if pt is None:
                out.append((f, None))
                continue
            rz = self.substituted(pt).rank()
            if rz < r:
                out.append((f, rz))
        return out

    def joint_conditions(self, conds):
        """Pairs of conditions that together lower the rank below each one alone. The
        point is on one component of the intersection (f1 solved first, then f2 for a
        variable left); where the intersection has several, the scripts check the others."""
        out = []
        for (f1, r1), (f2, r2) in combinations(conds, 2):
            pt = self.point_of([f1, f2])
            if pt is None:
                continue
            rz = self.substituted(pt).rank()
            if rz < min(r1, r2):
                out.append((f1, f2, rz))
        return out

    # --- numeric values of the constants
    def value_of(self, f):
        """A factor (in constants and half-angle tangents) at the constants' values."""
        s = dict(self.values)
        for a, v in self.half.items():
            if a in self.values:
                s[v] = sp.tan(self.values[a] / 2)
        return sp.N(f.subs(s), 15)

    # --- generic numeric point (random rationals), for the grid minima
    def random_point(self, rng):
        pt = {}
        for c in self.constants:
            if c not in self.angle_constants:
                pt[c] = sp.Rational(rng.randint(-97, 97) or 1, rng.randint(1, 29))
        for a in self.angle_constants + self.fixed:
            u = sp.Rational(rng.randint(-97, 97), rng.randint(1, 29))
            pt[sp.cos(a)] = (1 - u**2) / (1 + u**2)
            pt[sp.sin(a)] = 2 * u / (1 + u**2)
        return pt

    def sampled_rank(self, pt, counts, rng):
        """Exact rank at rational point pt of the constants when program angle j takes
        counts[j] distinct random rational values (None: over its continuum)."""
        cont = [t for t, n in zip(self.program, counts) if n is None]
        grids = []
        for t, n in zip(self.program, counts):
            if n is None:
                continue
            us = set()
            while len(us) < n:
                us.add(sp.Rational(rng.randint(-200, 200), rng.randint(1, 37)))
            grids.append([(t, (1 - u**2) / (1 + u**2), 2 * u / (1 + u**2)) for u in us])
        import itertools
        rows = []
        for combo in itertools.product(*grids) if grids else [()]:
            s = dict(pt)
            for t, c, si in combo:
                s[sp.cos(t)] = c
                s[sp.sin(t)] = si
            for _, regs in self.channels:
                exprs = [sp.expand(sp.expand_trig(r)).subs(s) for r in regs]
                if cont:
                    rows += self.harmonic_rows(exprs, cont)
                else:
                    rows.append(exprs)
        rows = [[sp.expand(x) for x in r] for r in rows]
        bad = [x for r in rows for x in r if not x.is_Rational]
        assert not bad, bad[:3]
        return DomainMatrix.from_list_sympy(len(rows), len(self.params), rows).convert_to(
            sp.QQ).rank()

    def grid_minima(self, seed=1, max_count=8):
        """Per program angle: the fewest distinct values (the others over their
        continuum) that give the generic rank, at random rational constants."""
        rng = random.Random(seed)
        pt = self.random_point(rng)
        full = self.sampled_rank(pt, [None] * len(self.program), rng)
        out = {}
        for j, t in enumerate(self.program):
            for n in range(1, max_count + 1):
                counts = [None] * len(self.program)
                counts[j] = n
                if max(self.sampled_rank(pt, counts, rng) for _ in range(2)) == full:
                    out[t.name] = n
                    break
        return full, out

    def joint_grid(self, counts, seed=1):
        rng = random.Random(seed)
        pt = self.random_point(rng)
        full = self.sampled_rank(pt, [None] * len(self.program), rng)
        return max(self.sampled_rank(pt, counts, rng) for _ in range(2)) == full

    def minimal_grids(self, cap, seed=1):
        """The minimal grid sizes (n1, n2) of a two-angle program, each count at most cap:
        the sizes whose grid has full rank at random rational values while neither size with
        one value fewer of one angle has (at two random grids each). More values never lose
        rank, so for each n1 the least sufficient n2 falls as n1 grows; the Pareto set holds
        the n1 at which it falls."""
        assert len(self.program) == 2
        out, best = [], cap + 1
        for n1 in range(1, cap + 1):
            n2 = best
            while n2 > 1 and self.joint_grid([n1, n2 - 1], seed):
                n2 -= 1
            if n2 == best and (n2 > cap or not self.joint_grid([n1, n2], seed)):
                continue
            if n2 < best:
                out.append((n1, n2))
                best = n2
        return out


def positive_definite(f):
    """A sum of even monomials with positive coefficients: zero only where all its
    variables are, never on a hypersurface."""
    if not f.is_polynomial(*f.free_symbols):
        return False
    p = sp.Poly(f, *sorted(f.free_symbols, key=str))
    return all(c > 0 for c in p.coeffs()) and all(all(e % 2 == 0 for e in mono)
                                                  for mono in p.monoms())


def invariance(model, angle, interest):
    """Values of the free fixed angle `angle` at which every parameter of interest is
    identifiable: [(factor in v and constants, degrees at the constants' values)].

    x_p (unidentifiable for generic values) becomes identifiable at A0 only if
    rank C_{-p}(A0) < rank C, so the pivot minor of C_{-p} vanishes at A0; its factors
    in v = tan(A/2) are the candidates (and A = 180 deg, v = infinity), each confirmed by
    an exact analysis on the factor's zero set."""
    v = model.half[angle]
    C = model.coefficient_matrix()
    idf = model.identifiable()
    hidden = [p for p in interest if not idf[p]]
    if not hidden:
        return 'generic'
    cands = None
    for p in hidden:
        cols = [q for q in range(len(model.params)) if q != p]
        Cp = C.extract(list(range(C.shape[0])), cols)
        fs = {f for f in model.candidate_factors(model.pivot_minor(Cp)) if v in f.free_symbols}
        cands = fs if cands is None else cands & fs
    out = []
    for f in sorted(cands, key=str):
        pt = model.point_of([f])
        Cz = model.substituted(pt)
        ns = model.null_space(Cz)
        if all(all(sp.simplify(w[p]) == 0 for w in ns) for p in interest):
            out.append((f, degrees_at_values(model, angle, f)))
    # A = 180 deg: v = infinity, cos = -1, sin = 0
    M = model.coefficient_matrix().to_Matrix()
    M = M.applyfunc(lambda e: sp.limit(e, v, sp.oo) if v in e.free_symbols else e)
    dom = model.domain
    Cz = DomainMatrix.from_Matrix(M).convert_to(dom)
    ns = model.null_space(Cz)
    if all(all(w[p] == 0 for w in ns) for p in interest):
        out.append(('A = 180 deg', [180.0]))
    return out


def degrees_at_values(model, angle, f):
    """The real roots in [0, 360) deg of a factor in v = tan(A/2), constants at their values."""
    v = model.half[angle]
    s = dict(model.values)
    for a, w in model.half.items():
        if a in model.values:
            s[w] = sp.tan(model.values[a] / 2)
    g = sp.Poly(sp.N(f.subs(s), 30), v)
    out = []
    for r in g.nroots(n=20):
        if abs(sp.im(r)) < 1e-12:
            out.append(float(sp.N(2 * sp.atan(sp.re(r)) * 180 / sp.pi, 15)) % 360)
    return sorted(round(d, 6) for d in out)


def report(model, title):
    print('==', title)
    C = model.coefficient_matrix()
    r = C.rank()
    print('parameters:', [p.name for p in model.params])
    print('rank', r, 'of', len(model.params))
    for v in model.null_space():
        print('  hidden:', {model.params[i].name: v[i] for i in range(len(v)) if v[i] != 0})
    idf = model.identifiable()
    print('  identifiable:', [p.name for p, k in zip(model.params, idf) if k])
    for c in model.combinations():
        print('  combination:', c)
    conds = model.conditions()
    for f, rz in conds:
        print('  condition:', f, '-> rank', rz, '| at the constants\' values:', model.value_of(f))
    for f1, f2, rz in model.joint_conditions(conds):
        print('  joint:', f1, '&', f2, '-> rank', rz)
    return r, conds
