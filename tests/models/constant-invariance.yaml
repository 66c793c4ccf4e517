# An invariance value that depends on the constants (derivation: derivations/small_cases.py).
# b and n share cos(alpha1) for generic B; the regressor of n vanishes, and the interest
# (a, b) becomes identifiable, where K1 cos(B) - K2 sin(B) = 0: tan(B) = K1/K2,
# B = 26.565051 and 206.565051 deg at K1 = 1, K2 = 2.
name: constant-invariance
title: Invariance at a value of a fixed angle that depends on the constants

angles:
  alpha1: {description: program angle}
  B: {description: fixed angle, fixed: true}

constants:
  K1: {value: 1}
  K2: {value: 2}

parameters:
  x: [a, b]
  nuisance: [n]
interest: [x]

measurements:
  y: a + b*cos(alpha1) + n*(K1*cos(B) - K2*sin(B))*cos(alpha1)
