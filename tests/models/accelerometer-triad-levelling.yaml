# An accelerometer triad on a two-axis stand whose base has two small levelling errors
# (derivation: derivations/accel_triad.py).
#
# ENU, specific force at rest f_L = [0, 0, 1] (g). Gravity is vertical and accelerometers do
# not see the Earth rate, so the azimuth does not matter: the outer axis points north,
# o = [0, 1, 0]; the inner axis is vertical at zero angles, u = [0, 0, 1]; v = o x u (east).
#   P = rot(east, lE) rot(north, lN) rot(o, alpha2) rot(u, alpha1) [o | u | v]
# F = b + (I + N) P^T f_L: biases, scale-factor errors (diagonal of N), six misalignments.
name: accelerometer-triad-levelling
title: Accelerometer triad on a two-axis stand with levelling errors
source: stand kinematics

angles:
  alpha1: {description: rotation about the inner axis}
  alpha2: {description: rotation about the outer (horizontal) axis}

parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  lev: [lE, lN]
interest: [b, s, m]

linearize: true
typical: {b: 0.001, s: 0.001, m: 0.001, lev: 0.001}

definitions:
  f_L: [0, 0, 1]
  o: [0, 1, 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P: rot([1, 0, 0], lE) * rot([0, 1, 0], lN) * rot(o, alpha2) * rot(u, alpha1) * hcat(o, u, v)
  f_B: transpose(P) * f_L
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  F: N * f_B + b

measurements:
  F_X: entry(F, 1)
  F_Y: entry(F, 2)
  F_Z: entry(F, 3)

noise:
  F_X: 0.0001
  F_Y: 0.0001
  F_Z: 0.0001
