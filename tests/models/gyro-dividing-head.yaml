# A single-axis gyro on a dividing head whose axis is raised by a constant elevation eps and
# points at the azimuth A (derivation: derivations/dividing_head.py).
#
# ENU, Omega_L = [0, U_N, U_L]. D = rot(up, -A) rot(east, eps) carries north to the head's
# axis d = [sin(A) cos(eps), cos(A) cos(eps), sin(eps)]; the head turns the gyro by t about
# it. The input axis is the instrument's X axis, perpendicular to the head's axis; the
# mounting error delta (about the instrument's Z axis) tilts it towards the head's axis.
# Bias b, scale-factor error k. delta sees only Omega.d, a constant: it merges with b,
# unless U_N cos(A) cos(eps) + U_L sin(eps) = 0.
name: gyro-dividing-head
title: Single-axis gyro on a tilted dividing head
source: stand kinematics

angles:
  t: {description: rotation of the dividing head}
  A: {description: azimuth of the head's axis, fixed: true}

constants:
  Omega: {value: 15.041067, description: 'Earth rate, deg/h'}
  phi:   {value: 55.75*deg, description: latitude}
  U_N:   {value: Omega*cos(phi), description: horizontal (north) component of the Earth rate}
  U_L:   {value: Omega*sin(phi), description: vertical component of the Earth rate}
  eps:   {value: 10*deg, description: elevation of the head's axis}

parameters:
  gyro: [b, k]
  mount: [delta]
interest: [gyro]

linearize: true
typical: {b: 0.5, k: 0.001, mount: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  D: rot([0, 0, 1], -A) * rot([1, 0, 0], eps)
  P: D * rot([0, 1, 0], t) * rot([0, 0, 1], delta)

measurements:
  I: b + (1 + k)*dot(col(P, 1), Omega_L)

noise:
  I: 0.01
