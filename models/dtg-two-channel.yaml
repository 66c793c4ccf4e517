# Both channels of a dynamically tuned gyroscope (DTG) on the seed's stand: outer axis
# horizontal at azimuth A, inner axis vertical at zero angles (see
# dtg-horizontal-stand-kinematic.yaml for the frames and the rotations, which are the same).
#
# A DTG has two input axes perpendicular to its spin axis. This model takes the spin axis
# along the instrument's X axis (the seed names only channel Y's input axis): channel I_Y
# senses the rate about Y (the seed's channel, the inner axis), channel I_Z the rate about
# Z. Each channel has its own drift model of the seed's form (bias, g-sensitive terms, one
# anisoelastic term in gY*gZ), and both see the same stand errors: levelling er1, er3,
# non-orthogonality gP, mounting PsiX, PsiZ.
#
# What harmonid finds (tests/models/stand_library.test.cpp records it): all 15 parameters
# are identifiable for every azimuth A (rank 15; the seed's single channel has rank 8 of
# 10). Channel I_Z sees er3 and gP through sin(alpha1) (U_L*sin(alpha1) and
# U_L*sin(alpha1)*cos(alpha2)), which channel I_Y lacks: that pins them and separates the
# seed's pairs w0/gP and wY/er3. The rank holds unless U_L = 0 or U_N = 0; grid programs
# need 3 distinct values of each angle. By alpha1 the parameters split into two blocks,
# four at A = 90 deg.
name: dtg-two-channel
title: {en: Both channels of a DTG on a horizontally oriented two-axis stand, ru: 'Оба канала ДНГ на двухосном стенде с горизонтальной внешней осью'}
source: {en: 'the seed''s stand kinematics (Yegorov & Al-Hussein, 2005), two channels', ru: 'кинематика стенда исходной модели (Yegorov, Al-Hussein, 2005), два канала'}

angles:
  alpha1: {latex: '\alpha_1', description: {en: rotation about the inner axis, ru: 'поворот вокруг внутренней оси стенда'}}
  alpha2: {latex: '\alpha_2', description: {en: rotation about the outer (horizontal) axis, ru: 'поворот вокруг внешней (горизонтальной) оси стенда'}}
  A:      {latex: 'A', description: {en: azimuth of the outer axis, ru: 'азимут внешней оси (азимутальная выставка стенда)'}, fixed: true}

constants:
  Omega: {value: 15.041067, latex: '\Omega', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: Earth rate, ru: 'угловая скорость вращения Земли'}}
  phi:   {value: 55.75*deg, latex: '\varphi', description: {en: latitude, ru: 'широта места'}}
  U_N:   {value: Omega*cos(phi), latex: 'U_N', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: horizontal (north) component of the Earth rate, ru: 'горизонтальная (северная) составляющая угловой скорости вращения Земли'}}
  U_L:   {value: Omega*sin(phi), latex: 'U_L', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: vertical component of the Earth rate, ru: 'вертикальная составляющая угловой скорости вращения Земли'}}

parameters:
  w:     [w0, wX, wY, wZ, wYZ]
  d:     [d0, dX, dY, dZ, dYZ]
  gamma: [er1, er3, gP, PsiX, PsiZ]
interest: [w, d]

latex:
  w0: '\omega_0'
  wX: '\omega_X'
  wY: '\omega_Y'
  wZ: '\omega_Z'
  wYZ: '\omega_{YZ}'
  d0: '\delta_0'
  dX: '\delta_X'
  dY: '\delta_Y'
  dZ: '\delta_Z'
  dYZ: '\delta_{YZ}'
  er1: '\varepsilon_{r1}'
  er3: '\varepsilon_{r3}'
  gP: '\gamma_P'
  PsiX: '\Psi_X'
  PsiZ: '\Psi_Z'

linearize: true
typical: {w: 0.5, d: 0.5, gamma: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  o: [sin(A), cos(A), 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(u, alpha1) * hcat(o, u, v) * rot([1, 0, 0], PsiX) * rot([0, 0, 1], PsiZ)
  g_B: transpose(P) * g_L
  gX: entry(g_B, 1)
  gY: entry(g_B, 2)
  gZ: entry(g_B, 3)

measurements:
  I_Y: dot(col(P, 2), Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ + wYZ*gY*gZ
  I_Z: dot(col(P, 3), Omega_L) + d0 + dX*gX + dY*gY + dZ*gZ + dYZ*gY*gZ

noise:
  I_Y: 0.01
  I_Z: 0.01

descriptions:
  w:
    en: 'drift coefficients of the DTG, channel Y'
    ru: 'коэффициенты модели ухода ДНГ по каналу Y'
  d:
    en: 'drift coefficients of the DTG, channel Z'
    ru: 'коэффициенты модели ухода ДНГ по каналу Z'
  gamma:
    en: 'stand errors: levelling of the base, non-orthogonality of the axes, mounting misalignment of the instrument'
    ru: 'погрешности стенда: ошибки горизонтирования основания, неперпендикулярность осей стенда, перекос осей прибора при установке'
  # each parameter's own description, for the report's glossary
  w0: {en: 'drift independent of acceleration (bias), channel Y', ru: 'уход ДНГ, не зависящий от ускорения (постоянная составляющая) по каналу Y'}
  wX: {en: 'g-sensitive drift coefficient along X, channel Y', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси X по каналу Y'}
  wY: {en: 'g-sensitive drift coefficient along Y, channel Y', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Y по каналу Y'}
  wZ: {en: 'g-sensitive drift coefficient along Z, channel Y', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Z по каналу Y'}
  wYZ: {en: 'g²-sensitive (anisoelastic) drift coefficient, of gY gZ, channel Y', ru: 'коэффициент ухода ДНГ, пропорционального квадрату ускорения (анизоэластичного), при gY gZ по каналу Y'}
  d0: {en: 'drift independent of acceleration (bias), channel Z', ru: 'уход ДНГ, не зависящий от ускорения (постоянная составляющая) по каналу Z'}
  dX: {en: 'g-sensitive drift coefficient along X, channel Z', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси X по каналу Z'}
  dY: {en: 'g-sensitive drift coefficient along Y, channel Z', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Y по каналу Z'}
  dZ: {en: 'g-sensitive drift coefficient along Z, channel Z', ru: 'коэффициент ухода ДНГ, пропорционального ускорению по оси Z по каналу Z'}
  dYZ: {en: 'g²-sensitive (anisoelastic) drift coefficient, of gY gZ, channel Z', ru: 'коэффициент ухода ДНГ, пропорционального квадрату ускорения (анизоэластичного), при gY gZ по каналу Z'}
  er1: {en: 'levelling error of the stand base about the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг внешней оси'}
  er3: {en: 'levelling error of the stand base about the horizontal axis normal to the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг горизонтальной оси, перпендикулярной внешней'}
  gP: {en: 'non-orthogonality of the stand axes (the inner axis to the outer)', ru: 'погрешность стенда: неортогональность осей стенда (перекос внутренней оси относительно внешней)'}
  PsiX: {en: 'mounting misalignment of the instrument on the stand about its X axis', ru: 'перекос ДНГ при установке на стенде вокруг оси X'}
  PsiZ: {en: 'mounting misalignment of the instrument on the stand about its Z axis', ru: 'перекос ДНГ при установке на стенде вокруг оси Z'}

units:
  w: {en: 'deg/h/g', ru: '°/ч/g'}
  w0: {en: 'deg/h', ru: '°/ч'}
  wYZ: {en: 'deg/h/g²', ru: '°/ч/g²'}
  d: {en: 'deg/h/g', ru: '°/ч/g'}
  d0: {en: 'deg/h', ru: '°/ч'}
  dYZ: {en: 'deg/h/g²', ru: '°/ч/g²'}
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
