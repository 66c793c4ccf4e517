# The seed's instrument (one DTG channel, input axis the instrument's Y axis) on a
# two-axis stand whose outer axis is vertical.
#
# Geometry. ENU local frame, Omega_L = [0, U_N, U_L], g_L = [0, 0, -1] in g. The outer axis
# is vertical: alpha2 turns the stand in azimuth (so a separate azimuth angle would only
# shift alpha2 and is left out). The inner axis is horizontal, along east at alpha2 = 0;
# alpha1 turns the instrument about it. At zero angles the instrument's X axis lies along
# the inner axis, Y is up, Z = X x Y (south): P0 = [e | u | -n].
#   P = rot(e, e1) rot(n, e2)      levelling errors of the base, about east and north
#       rot(u, alpha2)             the outer (vertical) rotation
#       rot(n, gP)                 non-orthogonality: the inner axis tilted out of the
#                                  horizontal plane (about the stand's own north axis)
#       rot(e, alpha1)             the inner rotation
#       P0 rot(X, PsiX) rot(Z, PsiZ)   mounting misalignment
# The channel is the seed's: I_Y = dot(col(P, 2), Omega_L) + w0 + wX gX + wY gY + wZ gZ
# + wYZ gY gZ with g_B = P^T g_L, linearized in all parameters.
#
# What harmonid finds (tests/models/stand_library.test.cpp records it): rank 9 of 10. The
# instrument's X axis lies along the inner axis, which stays horizontal, so gX = 0 in
# every position and wX does not enter the measurement: a stand with a vertical outer axis
# cannot calibrate it, whatever the program (the seed's horizontal stand can). The other
# nine parameters, the levelling errors included, are identifiable unless U_L = 0 or
# U_N = 0. The blocks by alpha1 are [w0, PsiZ] (constant), [wY, wZ, e1, e2, gP, PsiX]
# (sin, cos alpha1) and [wYZ] alone (through sin(2*alpha1), since gY*gZ =
# -sin(2*alpha1)/2); grid programs need 4 values of alpha1 (for that second harmonic) and
# 3 of alpha2.
name: dtg-vertical-stand
title: {en: DTG channel Y on a two-axis stand with a vertical outer axis, ru: 'Канал Y ДНГ на двухосном стенде с вертикальной внешней осью'}
source: {en: 'stand kinematics, the seed''s drift model (Yegorov & Al-Hussein, 2005)', ru: 'кинематика стенда, модель ухода исходной модели (Yegorov, Al-Hussein, 2005)'}

angles:
  alpha1: {latex: '\alpha_1', description: {en: rotation about the inner (horizontal) axis, ru: 'поворот вокруг внутренней (горизонтальной) оси стенда'}}
  alpha2: {latex: '\alpha_2', description: {en: rotation about the outer (vertical) axis, ru: 'поворот вокруг внешней (вертикальной) оси стенда'}}

constants:
  Omega: {value: 15.041067, latex: '\Omega', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: Earth rate, ru: 'угловая скорость вращения Земли'}}
  phi:   {value: 55.75*deg, latex: '\varphi', description: {en: latitude, ru: 'широта места'}}
  U_N:   {value: Omega*cos(phi), latex: 'U_N', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: horizontal (north) component of the Earth rate, ru: 'горизонтальная (северная) составляющая угловой скорости вращения Земли'}}
  U_L:   {value: Omega*sin(phi), latex: 'U_L', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: vertical component of the Earth rate, ru: 'вертикальная составляющая угловой скорости вращения Земли'}}

parameters:
  w:     [w0, wX, wY, wZ, wYZ]
  gamma: [e1, e2, gP, PsiX, PsiZ]
interest: [w]

latex:
  w0: '\omega_0'
  wX: '\omega_X'
  wY: '\omega_Y'
  wZ: '\omega_Z'
  wYZ: '\omega_{YZ}'
  e1: '\varepsilon_1'
  e2: '\varepsilon_2'
  gP: '\gamma_P'
  PsiX: '\Psi_X'
  PsiZ: '\Psi_Z'

linearize: true
typical: {w: 0.5, gamma: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  e: [1, 0, 0]
  n: [0, 1, 0]
  u: [0, 0, 1]
  P: rot(e, e1) * rot(n, e2) * rot(u, alpha2) * rot(n, gP) * rot(e, alpha1) * hcat(e, u, -n) * rot([1, 0, 0], PsiX) * rot([0, 0, 1], PsiZ)
  g_B: transpose(P) * g_L
  gX: entry(g_B, 1)
  gY: entry(g_B, 2)
  gZ: entry(g_B, 3)

measurements:
  I_Y: dot(col(P, 2), Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ + wYZ*gY*gZ

noise:
  I_Y: 0.01

descriptions:
  w:
    en: 'drift coefficients of the DTG'
    ru: 'коэффициенты модели ухода ДНГ'
  gamma:
    en: 'stand errors: levelling of the base, non-orthogonality of the axes, mounting misalignment of the instrument'
    ru: 'погрешности стенда: ошибки горизонтирования основания, неперпендикулярность осей стенда, перекос осей прибора при установке'
  # each parameter's own description, for the report's glossary
  w0: {en: 'drift independent of acceleration (bias)', ru: 'уход ДНГ, не зависящий от ускорения (постоянная составляющая)'}
  wX: {en: 'g-sensitive drift coefficient along X', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси X'}
  wY: {en: 'g-sensitive drift coefficient along Y', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Y'}
  wZ: {en: 'g-sensitive drift coefficient along Z', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Z'}
  wYZ: {en: 'g²-sensitive (anisoelastic) drift coefficient, of gY gZ', ru: 'коэффициент ухода ДНГ, пропорционального квадрату ускорения (анизоэластичного), при gY gZ'}
  e1: {en: 'levelling error of the stand base about east', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг оси, направленной на восток'}
  e2: {en: 'levelling error of the stand base about north', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг оси, направленной на север'}
  gP: {en: 'non-orthogonality of the stand axes: the inner axis tilted out of the horizontal plane', ru: 'погрешность стенда: неортогональность осей стенда (наклон внутренней оси к горизонтальной плоскости)'}
  PsiX: {en: 'mounting misalignment of the instrument on the stand about its X axis', ru: 'перекос ДНГ при установке на стенде вокруг оси X'}
  PsiZ: {en: 'mounting misalignment of the instrument on the stand about its Z axis', ru: 'перекос ДНГ при установке на стенде вокруг оси Z'}

units:
  w: {en: 'deg/h/g', ru: '°/ч/g'}
  w0: {en: 'deg/h', ru: '°/ч'}
  wYZ: {en: 'deg/h/g²', ru: '°/ч/g²'}
  gamma: {en: 'rad', ru: 'рад'}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'Yu. G. Yegorov, G. Mahmoud Al-Hussein', ru: 'Ю. Г. Егоров, Г. Махмуд Аль-Хусейн'}
    title:
      en: 'Identifiability conditions of instrumental errors of a strapdown inertial navigation system on dynamically tuned gyroscopes'
      ru: 'Условия идентифицируемости инструментальных погрешностей бесплатформенной инерциальной навигационной системы на динамически настраиваемых гироскопах'
    where: {en: 'Vestnik MGTU im. N. E. Baumana, Ser. Priborostroenie (Herald of the Bauman Moscow State Technical University, Instrument Engineering)', ru: 'Вестник МГТУ им. Н. Э. Баумана. Сер. Приборостроение'}
    year: 2005
