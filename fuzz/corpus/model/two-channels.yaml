name: two
title: two channels
source: test
angles:
  alpha1: {}
  alpha2: {}
constants:
  Omega: {value: 15.041067}
  phi: {value: 55.75*deg}
  U_N: {value: Omega*cos(phi)}
parameters:
  w: [w0, wX]
  e: [e1]
definitions:
  H: [[1, sin(alpha1), cos(alpha1)]]
  c: [w0, wX, e1]
measurements:
  I_X: H*c + U_N*sin(alpha2)
  I_Y: w0*cos(alpha2) + e1*sin(alpha1 + alpha2)
