# A gyro triad on a three-axis stand, calibrated by the Earth rate alone.
#
# Geometry. ENU local frame, Omega_L = [0, U_N, U_L]. The stand's outer axis is vertical
# (alpha3, azimuth), its middle axis horizontal (alpha2, about the stand's x axis, east at
# alpha3 = 0), its inner axis perpendicular to both (alpha1, about the platform's y axis);
# at zero angles the triad's axes X, Y, Z are east, north, up:
#   P = rot(e, e1) rot(n, e2)                  levelling errors of the base
#       rot(u, alpha3) rot(e, alpha2) rot(n, alpha1)
# The rate in the triad's axes is w_B = P^T Omega_L.
#
# Error model of gyro i (deg/h): W_i = b_i + (e_i + N_i) . w_B, with N = the matrix of
# scale-factor errors s_i (diagonal) and misalignments m_ij (off-diagonal), so that the six
# misalignments also absorb a mounting error of the triad on the platform (a small
# rotation is an antisymmetric N, indistinguishable from it, so it is not a separate
# parameter). Linearized in all parameters (the products of the levelling errors with the
# scale factors and misalignments are dropped).
#
# What harmonid finds (tests/models/stand_library.test.cpp): over the continuum of the
# three angles all 14 parameters, the levelling errors included, are identifiable: the
# entries of P^T v for different fixed vectors v are independent functions of the angles,
# and the levelling errors turn the Earth rate by a small fixed rotation that the triad's
# errors, fixed in the body, cannot mimic. The one condition is U_L != 0: at the equator
# the Earth rate points north, and the levelling error e2 about north does not turn it
# (rank 13). The block decomposition by alpha1 separates [bX, mXY], [bZ, mZY] and
# [mYX, mYZ] from the rest.
name: gyro-triad-three-axis
title: {en: Gyro triad on a three-axis stand (Earth rate), ru: 'Блок гироскопов на трёхосном стенде (калибровка по угловой скорости вращения Земли)'}
source: {en: 'stand kinematics; the gyro error model of Titterton & Weston (2004)', ru: 'кинематика стенда; модель погрешностей гироскопов по Titterton, Weston (2004)'}

angles:
  alpha1: {latex: '\alpha_1', description: {en: rotation about the inner axis, ru: 'поворот вокруг внутренней оси стенда'}}
  alpha2: {latex: '\alpha_2', description: {en: rotation about the middle (horizontal) axis, ru: 'поворот вокруг средней (горизонтальной) оси стенда'}}
  alpha3: {latex: '\alpha_3', description: {en: rotation about the outer (vertical) axis, ru: 'поворот вокруг внешней (вертикальной) оси стенда'}}

constants:
  Omega: {value: 15.041067, latex: '\Omega', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: Earth rate, ru: 'угловая скорость вращения Земли'}}
  phi:   {value: 55.75*deg, latex: '\varphi', description: {en: latitude, ru: 'широта места'}}
  U_N:   {value: Omega*cos(phi), latex: 'U_N', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: horizontal (north) component of the Earth rate, ru: 'горизонтальная (северная) составляющая угловой скорости вращения Земли'}}
  U_L:   {value: Omega*sin(phi), latex: 'U_L', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: vertical component of the Earth rate, ru: 'вертикальная составляющая угловой скорости вращения Земли'}}

parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  lev: [e1, e2]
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
  e1: '\varepsilon_1'
  e2: '\varepsilon_2'

linearize: true
typical: {b: 0.5, s: 0.001, m: 0.001, lev: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  e: [1, 0, 0]
  n: [0, 1, 0]
  u: [0, 0, 1]
  P: rot(e, e1) * rot(n, e2) * rot(u, alpha3) * rot(e, alpha2) * rot(n, alpha1)
  w_B: transpose(P) * Omega_L
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  W: N * w_B + b

measurements:
  W_X: entry(W, 1)
  W_Y: entry(W, 2)
  W_Z: entry(W, 3)

noise:
  W_X: 0.01
  W_Y: 0.01
  W_Z: 0.01

descriptions:
  b:
    en: 'biases (constant drifts) of the gyros'
    ru: 'смещения нуля (постоянные составляющие ухода) гироскопов'
  s:
    en: 'scale-factor errors of the gyros'
    ru: 'погрешности масштабных коэффициентов гироскопов'
  m:
    en: 'misalignments of the gyros'' axes'
    ru: 'перекосы осей чувствительности гироскопов'
  lev:
    en: 'stand errors: levelling of the base'
    ru: 'погрешности стенда: ошибки горизонтирования основания'
  # each parameter's own description, for the report's glossary
  bX: {en: 'bias (constant drift) of gyro X', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа X'}
  bY: {en: 'bias (constant drift) of gyro Y', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа Y'}
  bZ: {en: 'bias (constant drift) of gyro Z', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа Z'}
  sX: {en: 'scale-factor error of gyro X', ru: 'погрешность масштабного коэффициента гироскопа X'}
  sY: {en: 'scale-factor error of gyro Y', ru: 'погрешность масштабного коэффициента гироскопа Y'}
  sZ: {en: 'scale-factor error of gyro Z', ru: 'погрешность масштабного коэффициента гироскопа Z'}
  mXY: {en: 'misalignment of gyro X towards Y (its sensitivity to the rate about Y)', ru: 'перекос оси чувствительности гироскопа X к оси Y (чувствительность к угловой скорости вокруг оси Y)'}
  mXZ: {en: 'misalignment of gyro X towards Z (its sensitivity to the rate about Z)', ru: 'перекос оси чувствительности гироскопа X к оси Z (чувствительность к угловой скорости вокруг оси Z)'}
  mYX: {en: 'misalignment of gyro Y towards X (its sensitivity to the rate about X)', ru: 'перекос оси чувствительности гироскопа Y к оси X (чувствительность к угловой скорости вокруг оси X)'}
  mYZ: {en: 'misalignment of gyro Y towards Z (its sensitivity to the rate about Z)', ru: 'перекос оси чувствительности гироскопа Y к оси Z (чувствительность к угловой скорости вокруг оси Z)'}
  mZX: {en: 'misalignment of gyro Z towards X (its sensitivity to the rate about X)', ru: 'перекос оси чувствительности гироскопа Z к оси X (чувствительность к угловой скорости вокруг оси X)'}
  mZY: {en: 'misalignment of gyro Z towards Y (its sensitivity to the rate about Y)', ru: 'перекос оси чувствительности гироскопа Z к оси Y (чувствительность к угловой скорости вокруг оси Y)'}
  e1: {en: 'levelling error of the stand base about east', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг оси, направленной на восток'}
  e2: {en: 'levelling error of the stand base about north', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг оси, направленной на север'}

units:
  b: {en: 'deg/h', ru: '°/ч'}
  s: {en: 'dimensionless', ru: 'безразмерная'}
  m: {en: 'rad', ru: 'рад'}
  lev: {en: 'rad', ru: 'рад'}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'D. H. Titterton, J. L. Weston', ru: 'D. H. Titterton, J. L. Weston'}
    title: Strapdown Inertial Navigation Technology
    where: {en: '2nd ed. The Institution of Electrical Engineers, Stevenage, UK', ru: '2-е изд. The Institution of Electrical Engineers, Stevenage, UK'}
    year: 2004
