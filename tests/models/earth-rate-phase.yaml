# c is seen through U_N cos(T) - U_L sin(T) = cos(phi + T): zero at T = 90 deg - phi =
# 34.25 deg (derivation: derivations/small_cases.py).
name: earth-rate-phase
title: A regressor that vanishes at the constants' values for one value of a fixed angle

angles:
  t: {description: program angle}
  T: {description: fixed angle, fixed: true}

constants:
  phi: {value: 55.75*deg}
  U_N: {value: cos(phi)}
  U_L: {value: sin(phi)}

parameters:
  x: [a, c]
interest: [x]

measurements:
  y: a*cos(t) + c*(U_N*cos(T) - U_L*sin(T))*sin(t)
