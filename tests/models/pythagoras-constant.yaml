# cos(eps)^2 + sin(eps)^2 - 1 is zero for every value of the constant eps, so the
# measurement is a + c and the rank is 1 (derivation: derivations/small_cases.py).
name: pythagoras-constant
title: A regressor that vanishes by cos^2 + sin^2 = 1 of a constant angle

angles:
  t: {description: program angle}

constants:
  eps: {value: 0.3, description: a constant angle (radians)}

parameters:
  x: [a, c]
interest: [x]

measurements:
  y: a + c*(1 + (cos(eps)^2 + sin(eps)^2 - 1)*cos(t))
