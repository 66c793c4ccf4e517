# A single-axis gyro on a two-axis stand whose outer axis is tilted from the horizontal by
# a constant angle theta (derivation: derivations/tilted_stand.py).
#
# Frames. ENU local frame: Earth rate Omega_L = [0, U_N, U_L], gravity g_L = [0, 0, -1] (g).
# The outer axis lies in the meridian plane, points north and is raised by theta:
# o = [0, cos(theta), sin(theta)]; the inner axis at alpha2 = 0 is n = [0, -sin(theta),
# cos(theta)] (vertical when theta = 0), and o x n is east. At zero angles the instrument's
# axes are X = o, Y = n, Z = east (theta = 0 is the seed's stand at A = 0).
#   P = rot(o, alpha2) rot(o x n, gP) rot(n, alpha1) [o | n | o x n] rot(X, PsiX) rot(Y, PsiY)
# The gyro's input axis is the instrument's Z axis, perpendicular to both stand axes at zero
# angles; drift w0 + wX gX + wY gY + wZ gZ, scale-factor error k.
#
# The Earth rate across the outer axis is U_L cos(theta) - U_N sin(theta); it vanishes in the
# polar configuration (outer axis parallel to the Earth's axis: theta = phi for theta counted
# from the horizontal), where the rank drops from 7 to 6.
name: gyro-tilted-stand
title: Single-axis gyro on a two-axis stand with a tilted outer axis
source: stand kinematics

angles:
  alpha1: {description: rotation about the inner axis}
  alpha2: {description: rotation about the outer (tilted) axis}

constants:
  Omega: {value: 15.041067, description: 'Earth rate, deg/h'}
  phi:   {value: 55.75*deg, description: latitude}
  U_N:   {value: Omega*cos(phi), description: horizontal (north) component of the Earth rate}
  U_L:   {value: Omega*sin(phi), description: vertical component of the Earth rate}
  theta: {value: 34.25*deg, description: tilt of the outer axis from the horizontal}

parameters:
  drift: [w0, wX, wY, wZ]
  scale: [k]
  stand: [PsiX, PsiY, gP]
interest: [drift, scale]

linearize: true
typical: {drift: 0.5, scale: 0.001, stand: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  o: [0, cos(theta), sin(theta)]
  n: [0, -sin(theta), cos(theta)]
  v: cross(o, n)
  P: rot(o, alpha2) * rot(v, gP) * rot(n, alpha1) * hcat(o, n, v) * rot([1, 0, 0], PsiX) * rot([0, 1, 0], PsiY)
  g_B: transpose(P) * g_L
  gX: entry(g_B, 1)
  gY: entry(g_B, 2)
  gZ: entry(g_B, 3)

measurements:
  I: (1 + k)*dot(col(P, 3), Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ

noise:
  I: 0.01
