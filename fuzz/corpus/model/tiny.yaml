name: tiny
angles:
  t: {}
parameters:
  p: [a]
measurements:
  y: a*sin(t)
