name: small
angles:
  t: {range: [-90, 90]}
  B: {fixed: true}
constants:
  K: {value: 2*cos(30*deg), latex: 'K'}
  L: K^2/3
parameters:
  g: [a, b, c]
  h: [d]
interest: [g]
latex:
  a: '\alpha_{1}'
definitions:
  M: [[1, sin(t)], [cos(t - B), 0]]
  v: [a, b]
measurements:
  y: hcat(1, 0)*M*v + K*c*cos(2*t - B) + L*d*sin(t)^2 + 1/2
  z: hcat(1, 1)*vcat(a, b)
noise:
  y: 0.01
