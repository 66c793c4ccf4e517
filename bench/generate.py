#!/usr/bin/env python3
"""Writes the scaling family of benchmark models, as ordinary harmonid model files.

  seed-xK.yaml  K independent copies of the seed channel (models/dtg-horizontal-stand.yaml):
                channel I_Y_k with its own ten parameters w0_k .. PsiZ_k, the angles and
                constants shared.
  strapdown.yaml  a full strapdown block on a three-axis stand: three gyro channels (bias,
                scale, two misalignments, three g-sensitive drifts, two second-order
                g-sensitive drifts) and three accelerometer channels (bias, scale, two
                misalignments, second-order non-linearity, two cross-couplings), and the
                stand's errors (zero offsets of the three angles, two non-orthogonalities (two
                angles each) of the axes, two levelling errors and the azimuth error of the base), to first
                order in the small errors; 58 parameters, three program angles.

Usage: generate.py OUTDIR [K ...]   (default K = 1 2 4 8 16 32)
Python 3 standard library only.
"""
import os
import sys

SEED_HEADER = """\
# {k} independent copies of the seed channel (bench/generate.py): channel I_Y_i of copy i
# has the ten parameters of models/dtg-horizontal-stand.yaml, renamed with the suffix _i.
name: seed-x{k}
title: {k} copies of the DTG channel Y on a horizontally oriented two-axis stand

angles:
  alpha1: {{description: rotation about the inner axis}}
  alpha2: {{description: rotation about the outer (horizontal) axis}}
  A:      {{description: azimuth of the outer axis, fixed: true}}

constants:
  Omega: {{value: 15.041067, description: 'Earth rate, deg/h'}}
  phi:   {{value: 55.75*deg, description: latitude}}
  U_N:   {{value: Omega*cos(phi)}}
  U_L:   {{value: Omega*sin(phi)}}

"""

SEED_W = ["w0", "wX", "wY", "wZ", "wYZ"]
SEED_G = ["er1", "er3", "gP", "PsiX", "PsiZ"]


def seed_copies(k):
    out = [SEED_HEADER.format(k=k), "parameters:\n"]
    for i in range(1, k + 1):
        out.append("  w_%d: [%s]\n" % (i, ", ".join("%s_%d" % (n, i) for n in SEED_W)))
        out.append("  gamma_%d: [%s]\n" % (i, ", ".join("%s_%d" % (n, i) for n in SEED_G)))
    out.append("interest: [%s]\n\n" % ", ".join("w_%d" % i for i in range(1, k + 1)))
    out.append("""definitions:
  H:  [[1, sin(alpha1), cos(alpha1)]]
  Hw: [[1, 0, -cos(alpha2), 0, 0],
       [0, -sin(alpha2), 0, 0, 0],
       [0, 0, 0, sin(alpha2), -sin(2*alpha2)/2]]
  F:  U_L*sin(alpha2) + U_N*cos(alpha2)*sin(A)
  Hg: [[-F, -U_N*cos(alpha2)*cos(A), -U_N*cos(A), 0, 0],
       [0, 0, 0, U_N*cos(A), -F],
       [0, 0, 0, -F, -U_N*cos(A)]]
  UB: -U_N*sin(alpha2)*sin(A) + U_L*cos(alpha2)
  M:  H*hcat(Hw, Hg)

measurements:
""")
    for i in range(1, k + 1):
        out.append("  I_Y_%d: M*vcat(w_%d, gamma_%d) + UB\n" % (i, i, i))
    out.append("\nnoise:\n")
    for i in range(1, k + 1):
        out.append("  I_Y_%d: 0.01\n" % i)
    return "".join(out)


STRAPDOWN = """\
# A strapdown block (three gyros, three accelerometers) on a three-axis test stand
# (bench/generate.py). The local level frame is east, north, up; the Earth rate is
# u = (0, U_N, U_L), the specific force at rest f = (0, 0, g). The stand turns the block by
# alpha3 about the vertical outer axis, then alpha2 about the middle axis, then alpha1 about
# the inner axis: the body frame sees v_b = C v, C = R1(alpha1) R2(alpha2) R3(alpha3), with
# R1, R2, R3 the elementary frame rotations about x, y, z.
#
# Stand errors, each a small angle, to first order: zero offsets d1, d2, d3 of the angle
# readouts (C gains dC/dalpha_j d_j), non-orthogonalities n12, n23 of the axes (a small
# rotation S(n) between the stages) and the base's levelling errors bE, bN and azimuth
# error bU (a small rotation after R3). Instrument errors of gyro channel i: bias, scale,
# misalignments towards the two other axes, g-sensitive drift along the three axes and
# second-order g-sensitive drift; of accelerometer channel i: bias, scale, misalignments,
# second-order non-linearity and cross-coupling with the two other axes. Products of small
# errors are neglected.
name: strapdown-three-axis
title: Strapdown block (three gyros, three accelerometers) on a three-axis stand

angles:
  alpha1: {description: rotation about the inner axis}
  alpha2: {description: rotation about the middle axis}
  alpha3: {description: rotation about the outer (vertical) axis}

constants:
  Omega: {value: 15.041067, description: 'Earth rate, deg/h'}
  phi:   {value: 55.75*deg, description: latitude}
  U_N:   {value: Omega*cos(phi)}
  U_L:   {value: Omega*sin(phi)}
  g:     {value: 9.81, description: 'gravity, m/s^2'}

parameters:
  gx: [bgx, sgx, mgxy, mgxz, dgxx, dgxy, dgxz, qgxx, qgxyz]
  gy: [bgy, sgy, mgyx, mgyz, dgyx, dgyy, dgyz, qgyy, qgyxz]
  gz: [bgz, sgz, mgzx, mgzy, dgzx, dgzy, dgzz, qgzz, qgzxy]
  ax: [bax, sax, maxy, maxz, kax, caxy, caxz]
  ay: [bay, say, mayx, mayz, kay, cayx, cayz]
  az: [baz, saz, mazx, mazy, kaz, cazx, cazy]
  stand: [d1, d2, d3, n12a, n12b, n23a, n23b, bE, bN, bU]
interest: [gx, gy, gz, ax, ay, az]

definitions:
  R1: [[1, 0, 0], [0, cos(alpha1), sin(alpha1)], [0, -sin(alpha1), cos(alpha1)]]
  R2: [[cos(alpha2), 0, -sin(alpha2)], [0, 1, 0], [sin(alpha2), 0, cos(alpha2)]]
  R3: [[cos(alpha3), sin(alpha3), 0], [-sin(alpha3), cos(alpha3), 0], [0, 0, 1]]
  D1: [[0, 0, 0], [0, -sin(alpha1), cos(alpha1)], [0, -cos(alpha1), -sin(alpha1)]]
  D2: [[-sin(alpha2), 0, -cos(alpha2)], [0, 0, 0], [cos(alpha2), 0, -sin(alpha2)]]
  D3: [[-sin(alpha3), cos(alpha3), 0], [-cos(alpha3), -sin(alpha3), 0], [0, 0, 0]]
  S12: [[0, 0, -n12b], [0, 0, n12a], [n12b, -n12a, 0]]
  S23: [[0, 0, -n23b], [0, 0, n23a], [n23b, -n23a, 0]]
  SB: [[0, bU, -bN], [-bU, 0, bE], [bN, -bE, 0]]
  C: R1*R2*R3
  dC: d1*D1*R2*R3 + d2*R1*D2*R3 + d3*R1*R2*D3 + R1*S12*R2*R3 + R1*R2*S23*R3 + R1*R2*R3*SB
  ex: [[1, 0, 0]]
  ey: [[0, 1, 0]]
  ez: [[0, 0, 1]]
  u: [0, U_N, U_L]
  f: [0, 0, g]
  w: C*u
  a: C*f
  wx: ex*w
  wy: ey*w
  wz: ez*w
  ax0: ex*a
  ay0: ey*a
  az0: ez*a
  dw: dC*u
  da: dC*f

measurements:
  I_gx: wx + ex*dw + bgx + sgx*wx + mgxy*wy + mgxz*wz + dgxx*ax0 + dgxy*ay0 + dgxz*az0 + qgxx*ax0^2 + qgxyz*ay0*az0
  I_gy: wy + ey*dw + bgy + sgy*wy + mgyx*wx + mgyz*wz + dgyx*ax0 + dgyy*ay0 + dgyz*az0 + qgyy*ay0^2 + qgyxz*ax0*az0
  I_gz: wz + ez*dw + bgz + sgz*wz + mgzx*wx + mgzy*wy + dgzx*ax0 + dgzy*ay0 + dgzz*az0 + qgzz*az0^2 + qgzxy*ax0*ay0
  I_ax: ax0 + ex*da + bax + sax*ax0 + maxy*ay0 + maxz*az0 + kax*ax0^2 + caxy*ax0*ay0 + caxz*ax0*az0
  I_ay: ay0 + ey*da + bay + say*ay0 + mayx*ax0 + mayz*az0 + kay*ay0^2 + cayx*ay0*ax0 + cayz*ay0*az0
  I_az: az0 + ez*da + baz + saz*az0 + mazx*ax0 + mazy*ay0 + kaz*az0^2 + cazx*az0*ax0 + cazy*az0*ay0

noise:
  I_gx: 0.01
  I_gy: 0.01
  I_gz: 0.01
  I_ax: 0.0001
  I_ay: 0.0001
  I_az: 0.0001
"""


def main(argv):
    if len(argv) >= 2 and argv[1] in ("-h", "--help"):
        sys.stdout.write(__doc__)
        return 0
    if len(argv) < 2 or argv[1].startswith("-") or not all(k.isdigit() and int(k) > 0 for k in argv[2:]):
        sys.stderr.write(__doc__)
        return 2
    outdir = argv[1]
    ks = [int(k) for k in argv[2:]] or [1, 2, 4, 8, 16, 32]
    os.makedirs(outdir, exist_ok=True)
    for k in ks:
        with open(os.path.join(outdir, "seed-x%d.yaml" % k), "w") as f:
            f.write(seed_copies(k))
    with open(os.path.join(outdir, "strapdown.yaml"), "w") as f:
        f.write(STRAPDOWN)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
