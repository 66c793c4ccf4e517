# The seed's DTG channel with its input axis turned by a constant angle beta about the spin
# axis (derivation: derivations/beta_input_axis.py).
#
# Stand and frames as models/dtg-horizontal-stand-kinematic.yaml: ENU, outer axis horizontal
# at azimuth A, inner axis vertical at zero angles, levelling errors er1, er3, non-orthogonality
# gP, mounting errors PsiX, PsiZ. The spin axis is the instrument's X axis; the input axes of
# a DTG lie in the Y-Z plane, which holds the inner axis Y. This channel's input axis makes
# the angle beta with the inner axis: i = P [0, cos(beta), sin(beta)] (beta = 0 is the seed's
# channel I_Y, beta = 90 deg the channel I_Z of models/dtg-two-channel.yaml).
name: dtg-input-axis-beta
title: DTG channel with its input axis at a constant angle to the inner axis
source: the seed's stand kinematics (Yegorov & Al-Hussein, 2005)

angles:
  alpha1: {description: rotation about the inner axis}
  alpha2: {description: rotation about the outer (horizontal) axis}
  A:      {description: azimuth of the outer axis, fixed: true}

constants:
  Omega: {value: 15.041067, description: 'Earth rate, deg/h'}
  phi:   {value: 55.75*deg, description: latitude}
  U_N:   {value: Omega*cos(phi), description: horizontal (north) component of the Earth rate}
  U_L:   {value: Omega*sin(phi), description: vertical component of the Earth rate}
  beta:  {value: 30*deg, description: angle of the input axis from the inner axis}

parameters:
  w:     [w0, wX, wY, wZ, wYZ]
  gamma: [er1, er3, gP, PsiX, PsiZ]
interest: [w]

linearize: true
typical: {w: 0.5, gamma: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  o: [sin(A), cos(A), 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(u, alpha1) * hcat(o, u, v) * rot([1, 0, 0], PsiX) * rot([0, 0, 1], PsiZ)
  g_B: transpose(P) * g_L
  gX: entry(g_B, 1)
  gY: entry(g_B, 2)
  gZ: entry(g_B, 3)
  i: P * [0, cos(beta), sin(beta)]

measurements:
  I: dot(i, Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ + wYZ*gY*gZ

noise:
  I: 0.01
