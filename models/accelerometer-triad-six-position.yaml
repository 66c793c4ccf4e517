# An accelerometer triad on a two-axis stand (the seed's stand: outer axis horizontal,
# inner axis up at zero angles), with the classic six-position program
# (models/programs/accelerometer-six-position.csv: each axis up, then down).
#
# Geometry. ENU local frame; the specific force at rest is f_L = [0, 0, 1] in g (up). The
# outer axis o is horizontal (its azimuth does not matter to gravity: o = [0, 1, 0]),
# u = [0, 0, 1] is up, v = o x u; P = rot(o, alpha2) rot(u, alpha1) [o | u | v] turns the
# instrument axes; f_B = P^T f_L = (sin a1 sin a2, cos a2, -cos a1 sin a2). The stand is
# taken as perfect here (the strapdown model adds its errors).
#
# Error model of accelerometer i (i = X, Y, Z), in g:
#     a_i = b_i + (1 + s_i) f_i + sum_{j != i} m_ij f_j + q_i f_i^2 + c_i f_i^3
# bias b_i, scale-factor error s_i, misalignments m_ij (the six off-diagonal entries of the
# triad's axis matrix), and the square-law and cubic coefficients q_i, c_i of the usual
# accelerometer model equation (as in IEEE Std 1293).
#
# What harmonid finds (tests/models/stand_library.test.cpp records it). Over the continuum
# of positions all 18 parameters are identifiable: f_i, f_i^2 and f_i^3 are independent
# trigonometric polynomials in the angles. The six-position program measures f_B = +-e_j
# only. In channel i the positions +-e_i read b_i + q_i +- (1 + s_i + c_i) and the four
# others b_i +- m_ij: so b_i, q_i and the misalignments are identified, but s_i and c_i
# only as the sum s_i + c_i, since f^3 = f at +-1 g. This is the reason why tests that
# estimate the nonlinearity of an accelerometer (the multi-position tumble tests of the
# literature, e.g. IEEE Std 1293) use more orientations than the six of the classic static
# test, which gives bias, scale factor and misalignments of a linear model.
name: accelerometer-triad-six-position
title: {en: Accelerometer triad on a two-axis stand (six-position test), ru: 'Блок акселерометров на двухосном стенде (метод шести положений)'}
source: {en: 'stand kinematics; the six-position test (Titterton & Weston, 2004)', ru: 'кинематика стенда; метод шести положений (Titterton, Weston, 2004)'}

angles:
  alpha1: {latex: '\alpha_1', description: {en: rotation about the inner axis, ru: 'поворот вокруг внутренней оси стенда'}}
  alpha2: {latex: '\alpha_2', description: {en: rotation about the outer (horizontal) axis, ru: 'поворот вокруг внешней (горизонтальной) оси стенда'}}

parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  q: [qX, qY, qZ]
  c: [cX, cY, cZ]
interest: [b, s, m]

latex:
  bX: 'b_X'
  bY: 'b_Y'
  bZ: 'b_Z'
  sX: 's_X'
  sY: 's_Y'
  sZ: 's_Z'
  mXY: 'm_{XY}'
  mXZ: 'm_{XZ}'
  mYX: 'm_{YX}'
  mYZ: 'm_{YZ}'
  mZX: 'm_{ZX}'
  mZY: 'm_{ZY}'
  qX: 'q_X'
  qY: 'q_Y'
  qZ: 'q_Z'
  cX: 'c_X'
  cY: 'c_Y'
  cZ: 'c_Z'

definitions:
  f_L: [0, 0, 1]
  o: [0, 1, 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P: rot(o, alpha2) * rot(u, alpha1) * hcat(o, u, v)
  f: transpose(P) * f_L
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  a: N * f + b

measurements:
  a_X: entry(a, 1) + qX*entry(f, 1)^2 + cX*entry(f, 1)^3
  a_Y: entry(a, 2) + qY*entry(f, 2)^2 + cY*entry(f, 2)^3
  a_Z: entry(a, 3) + qZ*entry(f, 3)^2 + cZ*entry(f, 3)^3

noise:
  a_X: 0.0001
  a_Y: 0.0001
  a_Z: 0.0001

descriptions:
  b:
    en: 'biases of the accelerometers'
    ru: 'смещения нуля акселерометров'
  s:
    en: 'scale-factor errors of the accelerometers'
    ru: 'погрешности масштабных коэффициентов акселерометров'
  m:
    en: 'misalignments of the accelerometers'' axes'
    ru: 'перекосы осей чувствительности акселерометров'
  q:
    en: 'square-law coefficients'
    ru: 'коэффициенты квадратичной нелинейности'
  c:
    en: 'cubic coefficients'
    ru: 'коэффициенты кубической нелинейности'
  # each parameter's own description, for the report's glossary
  bX: {en: 'bias of accelerometer X', ru: 'смещение нуля акселерометра X'}
  bY: {en: 'bias of accelerometer Y', ru: 'смещение нуля акселерометра Y'}
  bZ: {en: 'bias of accelerometer Z', ru: 'смещение нуля акселерометра Z'}
  sX: {en: 'scale-factor error of accelerometer X', ru: 'погрешность масштабного коэффициента акселерометра X'}
  sY: {en: 'scale-factor error of accelerometer Y', ru: 'погрешность масштабного коэффициента акселерометра Y'}
  sZ: {en: 'scale-factor error of accelerometer Z', ru: 'погрешность масштабного коэффициента акселерометра Z'}
  mXY: {en: 'misalignment of accelerometer X towards Y (its sensitivity to the specific force along Y)', ru: 'перекос оси чувствительности акселерометра X к оси Y (чувствительность к кажущемуся ускорению по оси Y)'}
  mXZ: {en: 'misalignment of accelerometer X towards Z (its sensitivity to the specific force along Z)', ru: 'перекос оси чувствительности акселерометра X к оси Z (чувствительность к кажущемуся ускорению по оси Z)'}
  mYX: {en: 'misalignment of accelerometer Y towards X (its sensitivity to the specific force along X)', ru: 'перекос оси чувствительности акселерометра Y к оси X (чувствительность к кажущемуся ускорению по оси X)'}
  mYZ: {en: 'misalignment of accelerometer Y towards Z (its sensitivity to the specific force along Z)', ru: 'перекос оси чувствительности акселерометра Y к оси Z (чувствительность к кажущемуся ускорению по оси Z)'}
  mZX: {en: 'misalignment of accelerometer Z towards X (its sensitivity to the specific force along X)', ru: 'перекос оси чувствительности акселерометра Z к оси X (чувствительность к кажущемуся ускорению по оси X)'}
  mZY: {en: 'misalignment of accelerometer Z towards Y (its sensitivity to the specific force along Y)', ru: 'перекос оси чувствительности акселерометра Z к оси Y (чувствительность к кажущемуся ускорению по оси Y)'}
  qX: {en: 'square-law coefficient of accelerometer X', ru: 'коэффициент квадратичной нелинейности акселерометра X'}
  qY: {en: 'square-law coefficient of accelerometer Y', ru: 'коэффициент квадратичной нелинейности акселерометра Y'}
  qZ: {en: 'square-law coefficient of accelerometer Z', ru: 'коэффициент квадратичной нелинейности акселерометра Z'}
  cX: {en: 'cubic coefficient of accelerometer X', ru: 'коэффициент кубической нелинейности акселерометра X'}
  cY: {en: 'cubic coefficient of accelerometer Y', ru: 'коэффициент кубической нелинейности акселерометра Y'}
  cZ: {en: 'cubic coefficient of accelerometer Z', ru: 'коэффициент кубической нелинейности акселерометра Z'}

units:
  b: {en: 'g', ru: 'g'}
  s: {en: 'dimensionless', ru: 'безразмерная'}
  m: {en: 'rad', ru: 'рад'}
  q: {en: '1/g', ru: '1/g'}
  c: {en: '1/g²', ru: '1/g²'}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'D. H. Titterton, J. L. Weston', ru: 'D. H. Titterton, J. L. Weston'}
    title: Strapdown Inertial Navigation Technology
    where: {en: '2nd ed. The Institution of Electrical Engineers, Stevenage, UK', ru: '2-е изд. The Institution of Electrical Engineers, Stevenage, UK'}
    year: 2004
  - authors: IEEE Aerospace and Electronic Systems Society
    title: 'IEEE Std 1293-1998: IEEE Standard Specification Format Guide and Test Procedure for Linear, Single-Axis, Nongyroscopic Accelerometers'
    where: {en: 'IEEE, New York', ru: 'IEEE, Нью-Йорк'}
    year: 1999
