#!/usr/bin/env python3
"""The peer baseline: the symbolic core of an identifiability analysis written in Python
with sympy, the way a careful user would, on harmonid's own model files.

For each channel c and parameter p: the regressor h_cp = d I_c / d x_p (the model is affine
in the parameters); its harmonic normal form by exponential rewriting (sin t, cos t ->
exp(+-i t), then z_j = exp(i t_j), expanded to a Laurent polynomial in the z_j of the program
angles, whose coefficients are polynomials in the constants, i and w = exp(i A) of each
fixed angle A); the coefficient matrix C[(c, monomial), p]; its rank over the field of the
constants, exactly (sympy's DomainMatrix over the fraction field its entries need); and the
blocks by the first program angle's harmonics: rows grouped by (channel, harmonic) with cos kt
and sin kt apart (from the pair z^k, z^-k: c_k + c_-k and i (c_k - c_-k)), two parameters
linked when they share a group, the blocks the connected components.

Usage: sympy_peer.py MODEL.yaml [--fix A=90] [--json OUT|-]
Prints {"model", "rank", "blocks": [[names]], "seconds", "cpu_seconds"} (wall and CPU time
of the work after the imports, loading the model included). Needs python3-sympy and python3-yaml.
"""
import json
import sys
import time

import sympy as sp
import yaml
from sympy.parsing.sympy_parser import (convert_xor, parse_expr, rationalize,
                                        standard_transformations)
from sympy.polys.matrices import DomainMatrix

TRANSFORMS = standard_transformations + (convert_xor, rationalize)


class Mat(sp.MutableDenseMatrix):
    """A matrix whose 1 x 1 products are scalars, as in harmonid's model language."""

    def __mul__(self, other):
        return scalar(sp.MutableDenseMatrix.__mul__(self, other))

    def __rmul__(self, other):
        return scalar(sp.MutableDenseMatrix.__rmul__(self, other))

    def __add__(self, other):
        if self.shape == (1, 1) and not isinstance(other, sp.MatrixBase):
            return self[0, 0] + other
        return sp.MutableDenseMatrix.__add__(self, other)

    __radd__ = __add__

    def __sub__(self, other):
        return self + (-1) * other

    def __rsub__(self, other):
        return other + (-1) * self

    def __neg__(self):
        return (-1) * self


def scalar(m):
    if isinstance(m, sp.MatrixBase):
        if m.shape == (1, 1):
            return m[0, 0]
        return Mat(m)
    return m


def hcat(*ms):
    return scalar(Mat(sp.Matrix.hstack(*[as_matrix(m) for m in ms])))


def vcat(*ms):
    return scalar(Mat(sp.Matrix.vstack(*[as_matrix(m) for m in ms])))


def as_matrix(m):
    return m if isinstance(m, sp.MatrixBase) else sp.Matrix([[m]])


class Model:
    def __init__(self, path, fix):
        with open(path) as f:
            doc = yaml.safe_load(f)
        self.name = doc["name"]
        self.scope = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "sqrt": sp.sqrt,
                      "exp": sp.exp, "pi": sp.pi, "deg": sp.pi / 180, "hcat": hcat, "vcat": vcat}
        self.program, self.fixed = [], []
        for name, spec in (doc.get("angles") or {}).items():
            s = sp.Symbol(name, real=True)
            spec = spec or {}
            if spec.get("fixed"):
                if name in fix:
                    self.scope[name] = sp.Rational(str(fix[name])) * sp.pi / 180
                else:
                    self.scope[name] = s
                    self.fixed.append(s)
            else:
                self.scope[name] = s
                self.program.append(s)
        for name in (doc.get("constants") or {}):
            self.scope[name] = sp.Symbol(name, real=True)
        self.parameters = []
        for group, names in (doc.get("parameters") or {}).items():
            syms = [sp.Symbol(n, real=True) for n in names]
            self.parameters += syms
            for n, s in zip(names, syms):
                self.scope[n] = s
            self.scope[group] = Mat(syms)
        for name, value in (doc.get("definitions") or {}).items():
            self.scope[name] = self.value(value)
        self.channels = [self.value(v) for v in doc["measurements"].values()]

    def expr(self, text):
        return parse_expr(str(text), local_dict=self.scope, transformations=TRANSFORMS)

    def value(self, v):
        if isinstance(v, list):
            if v and isinstance(v[0], list):
                return scalar(Mat([[self.expr(x) for x in row] for row in v]))
            return scalar(Mat([self.expr(x) for x in v]))
        return self.expr(v)


def normal_form(h, model, zs, ws):
    """h as {exponents over the program angles: coefficient} by exponential rewriting."""
    sub = {t: -sp.I * sp.log(z) for t, z in list(zip(model.program, zs)) + list(zip(model.fixed, ws))}
    e = sp.expand(h.rewrite(sp.exp).subs(sub))
    terms = {}
    for term in sp.Add.make_args(e):
        if term == 0:
            continue
        powers = term.as_powers_dict()
        key = tuple(int(powers.get(z, 0)) for z in zs)
        mono = sp.Mul(*[z**k for z, k in zip(zs, key)])
        terms[key] = terms.get(key, 0) + sp.expand(term / mono)
    return {k: c for k, c in terms.items() if c != 0}


def analyze(model):
    zs = [sp.Symbol("z_" + str(t)) for t in model.program]
    ws = [sp.Symbol("w_" + str(a)) for a in model.fixed]
    forms = []  # per channel, per parameter
    for ch in model.channels:
        forms.append([normal_form(sp.diff(ch, p), model, zs, ws) for p in model.parameters])
    rows, index = [], {}
    for c, per in enumerate(forms):
        for q, form in enumerate(per):
            for key in form:
                if (c, key) not in index:
                    index[(c, key)] = len(rows)
                    rows.append((c, key))
    np_ = len(model.parameters)
    m = sp.zeros(len(rows), np_)
    for c, per in enumerate(forms):
        for q, form in enumerate(per):
            for key, coef in form.items():
                m[index[(c, key)], q] = coef
    rank = 0
    if rows:
        rank = DomainMatrix.from_Matrix(m).to_field().rank()

    # Blocks: groups (channel, harmonic of the first program angle), cos and sin apart.
    parent = list(range(np_))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    first, used = {}, [False] * np_
    for c, per in enumerate(forms):
        for q, form in enumerate(per):
            groups = set()
            for key in form:
                k = key[0] if key else 0
                if k == 0:
                    groups.add(0)
                    continue
                rest = key[1:]
                a = form.get((k,) + rest, 0)
                b = form.get((-k,) + rest, 0)
                if sp.expand(a + b) != 0:
                    groups.add(abs(k))    # cos(|k| t1)
                if sp.expand(a - b) != 0:
                    groups.add(-abs(k))   # sin(|k| t1)
            for g in groups:
                used[q] = True
                if (c, g) in first:
                    parent[find(q)] = find(first[(c, g)])
                else:
                    first[(c, g)] = q
    blocks, by_root = [], {}
    for q in range(np_):
        if not used[q]:
            continue
        r = find(q)
        if r not in by_root:
            by_root[r] = len(blocks)
            blocks.append([])
        blocks[by_root[r]].append(str(model.parameters[q]))
    return rank, blocks


def main(argv):
    args = argv[1:]
    fix, out, path = {}, None, None
    i = 0
    while i < len(args):
        if args[i] == "--fix":
            name, value = args[i + 1].split("=")
            fix[name] = value
            i += 2
        elif args[i] == "--json":
            out = args[i + 1]
            i += 2
        else:
            path = args[i]
            i += 1
    if path is None:
        sys.stderr.write(__doc__)
        return 2
    start, cpu = time.perf_counter(), time.process_time()
    model = Model(path, fix)
    rank, blocks = analyze(model)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    text = json.dumps({"model": model.name, "rank": rank, "blocks": blocks, "seconds": seconds,
                       "cpu_seconds": cpu})
    if out and out != "-":
        with open(out, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
