# gyro-triad-table-two-mountings.yaml with the mounting as a discrete program angle: the
# block is turned about its X axis by M, 0 or 90 deg, on a fixture on the table. The
# analysis must equal that of the two channel sets.
name: gyro-triad-table-discrete
title: Gyro triad on a single-axis table in two mountings (discrete angle)
source: stand kinematics

angles:
  t: {description: rotation of the table about its vertical axis}
  M: {values: [0, 90], description: turn of the block about its X axis on the fixture}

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
  P: rot([1, 0, 0], l1) * rot([0, 1, 0], l2) * rot([0, 0, 1], t) * rot([1, 0, 0], M)
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  W: N * transpose(P) * Omega_L + b

measurements:
  W_X: entry(W, 1)
  W_Y: entry(W, 2)
  W_Z: entry(W, 3)
