# A gyro triad on a single-axis table, the block set on the table on three faces in turn,
# calibrated by the Earth rate alone.
#
# Geometry. ENU local frame, Omega_L = [0, U_N, U_L]. The table turns about its vertical
# axis by t, with levelling errors l1 (about east) and l2 (about north). The block is a cube
# on the table; its mountings are the three faces it stands on: Z up, then Y up, then X up.
# They are the turns of the cube by M = 0, 120, 240 deg about its diagonal [1, 1, 1], which
# carries X to Y, Y to Z and Z to X: a discrete angle, since no program turns the block
# between those orientations.
#   P = rot(e, l1) rot(n, l2) rot(u, t) rot([1, 1, 1], M)
# Error model of gyro i (deg/h): W = b + (I + N) P^T Omega_L, N with the scale-factor
# errors s (diagonal) and misalignments m (off-diagonal). Linearized.
#
# What harmonid finds (tests/models/stand_library.test.cpp): with one mounting the vertical
# gyro sees U_L, constant, and its bias and scale factor merge (rank 9 of 14, as for the
# block Z up in tests/models/derivations/triad_mountings.py); the three mountings together
# identify all 14 parameters, the levelling errors included, unless U_L = 0 (the equator,
# rank 13) or U_N = 0 (a pole, rank 11), as the same stand with the faces written out as
# channel sets does. Two mountings over the continuum of t identify everything too, but a
# grid needs more: the minimal grids are 2 values of t in all three mountings, or 3 values
# of t in two of them (2 x 2 is proved short for every choice of two mountings).
name: gyro-triad-single-axis-mountings
title: {en: Gyro triad on a single-axis table in three mountings (Earth rate), ru: 'Блок гироскопов на одноосном поворотном столе в трёх положениях установки (калибровка по угловой скорости вращения Земли)'}
source: {en: 'stand kinematics; the gyro error model of Titterton & Weston (2004)', ru: 'кинематика стенда; модель погрешностей гироскопов по Titterton, Weston (2004)'}

angles:
  t: {latex: 't', description: {en: rotation of the table about its vertical axis, ru: 'поворот стола вокруг вертикальной оси'}}
  M: {latex: 'M', values: [0, 120, 240], description: {en: 'mounting: turn of the cube about its diagonal (Z, Y, X up)', ru: 'положение установки: поворот куба вокруг его диагонали (вверх оси Z, Y, X)'}}

constants:
  Omega: {value: 15.041067, latex: '\Omega', description: {en: 'Earth rate, deg/h', ru: 'угловая скорость вращения Земли, °/ч'}}
  phi:   {value: 55.75*deg, latex: '\varphi', description: {en: latitude, ru: 'широта места'}}
  U_N:   {value: Omega*cos(phi), latex: 'U_N', description: {en: horizontal (north) component of the Earth rate, ru: 'горизонтальная (северная) составляющая угловой скорости вращения Земли'}}
  U_L:   {value: Omega*sin(phi), latex: 'U_L', description: {en: vertical component of the Earth rate, ru: 'вертикальная составляющая угловой скорости вращения Земли'}}

parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  lev: [l1, l2]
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
  l1: '\lambda_1'
  l2: '\lambda_2'

linearize: true
typical: {b: 0.5, s: 0.001, m: 0.001, lev: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  P: rot([1, 0, 0], l1) * rot([0, 1, 0], l2) * rot([0, 0, 1], t) * rot([1, 1, 1], M)
  N: [[1 + sX, mXY, mXZ],
      [mYX, 1 + sY, mYZ],
      [mZX, mZY, 1 + sZ]]
  W: N * transpose(P) * Omega_L + b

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
    en: 'stand errors: levelling of the table'
    ru: 'погрешности стенда: ошибки горизонтирования стола'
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
  l1: {en: 'levelling error of the table about east', ru: 'погрешность стенда: ошибка выставки стола по горизонтали вокруг оси, направленной на восток'}
  l2: {en: 'levelling error of the table about north', ru: 'погрешность стенда: ошибка выставки стола по горизонтали вокруг оси, направленной на север'}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'D. H. Titterton, J. L. Weston', ru: 'D. H. Titterton, J. L. Weston'}
    title: Strapdown Inertial Navigation Technology
    where: {en: '2nd ed. The Institution of Electrical Engineers, Stevenage, UK', ru: '2-е изд. The Institution of Electrical Engineers, Stevenage, UK'}
    year: 2004
