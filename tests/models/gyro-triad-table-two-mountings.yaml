# The reference for gyro-triad-table-discrete.yaml: a gyro triad on a single-axis table with
# a vertical axis, the block mounted in two orientations written out as two channel sets
# (derivation: derivations/triad_mountings.py, which treats the three-mounting case).
#
# ENU, Omega_L = [0, U_N, U_L]. P_j = rot(east, l1) rot(north, l2) rot(up, t) M_j:
#   M_1 = I                 block Z up (X east, Y north at t = 0)
#   M_2 = rot(east, 90)     block Y up (turned a quarter about its X axis)
# W = b + (I + N) P_j^T Omega_L (biases, scale-factor errors, misalignments).
name: gyro-triad-table-two-mountings
title: Gyro triad on a single-axis table in two mountings (channel sets)
source: stand kinematics

angles:
  t: {description: rotation of the table about its vertical axis}

constants:
  Omega: {value: 15.041067, description: 'Earth rate, deg/h'}
  phi:   {value: 55.75*deg, description: latitude}
  U_N:   {value: Omega*cos(phi), description: horizontal (north) component of the Earth rate}
  U_L:   {value: Omega*sin(phi), description: vertical component of the Earth rate}

parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  lev: [l1, l2]
interest: [b, s, m]

linearize: true
typical: {b: 0.5, s: 0.001, m: 0.001, lev: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  T: rot([1, 0, 0], l1) * rot([0, 1, 0], l2) * rot([0, 0, 1], t)
  M1: eye(3)
  M2: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  W1: N * transpose(T * M1) * Omega_L + b
  W2: N * transpose(T * M2) * Omega_L + b

measurements:
  W1_X: entry(W1, 1)
  W1_Y: entry(W1, 2)
  W1_Z: entry(W1, 3)
  W2_X: entry(W2, 1)
  W2_Y: entry(W2, 2)
  W2_Z: entry(W2, 3)
