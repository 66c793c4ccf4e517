# The seed model (dtg-horizontal-stand.yaml, Yegorov & Al-Hussein (2005), eq. (1)) derived
# by harmonid from the geometry of the stand instead of written out by hand.
#
# Frames. The local frame L is ENU (east, north, up): the Earth rate is
# Omega_L = [0, U_N, U_L], gravity g_L = [0, 0, -1] in units of g. The outer axis of the
# stand is horizontal at azimuth A (counted from north towards east): o = [sin(A), cos(A), 0];
# u = [0, 0, 1] is up and v = o x u completes the triad. (v is the requirement's w; here w
# names the drift group.) At zero angles the platform axes are P0 = [o | u | v]: X along the
# outer axis, Y up, Z = X x Y.
#
# Orientation. The columns of P are the instrument's axes in L:
#   P = rot(v, er3) rot(o, er1)        levelling errors of the base (about v and about o)
#       rot(o, alpha2)                 the outer rotation
#       rot(v, gP)                     the non-orthogonality of the inner to the outer axis
#       rot(u, alpha1)                 the inner rotation
#       P0 rot(X, PsiX) rot(Z, PsiZ)   the instrument's mounting misalignment (body frame)
# The channel's input axis is the instrument's Y axis, the second column of P; the specific
# force in the instrument's axes is g_B = P^T g_L, and the drift model is the seed's
# w0 + wX gX + wY gY + wZ gZ + wYZ gY gZ. `linearize: true` keeps the first order in all
# parameters (drifts and stand errors alike), which reproduces eq. (1) term by term; the
# tests check that every regressor and the known term equal the seed's exactly.
name: dtg-horizontal-stand-kinematic
title: {en: 'DTG channel Y on a horizontally oriented two-axis stand, derived from the geometry', ru: 'Канал Y ДНГ БИНС на двухосном стенде с горизонтальной внешней осью, выведенный из кинематики стенда'}
source: {en: 'Yegorov & Al-Hussein (2005), eq. (1), derived from the stand kinematics', ru: 'Yegorov, Al-Hussein (2005), ур. (1), выведено из кинематики стенда'}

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
  gamma: [er1, er3, gP, PsiX, PsiZ]
interest: [w]

latex:
  w0: '\omega_0'
  wX: '\omega_X'
  wY: '\omega_Y'
  wZ: '\omega_Z'
  wYZ: '\omega_{YZ}'
  er1: '\varepsilon_{r1}'
  er3: '\varepsilon_{r3}'
  gP: '\gamma_P'
  PsiX: '\Psi_X'
  PsiZ: '\Psi_Z'

linearize: true
typical:          # deg/h for the drifts, radians (about 3.4 arcmin) for the stand errors
  w: 0.5
  gamma: 0.001

definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  o: [sin(A), cos(A), 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P0: hcat(o, u, v)
  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(u, alpha1) * P0 * rot([1, 0, 0], PsiX) * rot([0, 0, 1], PsiZ)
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
  er1: {en: 'levelling error of the stand base about the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг внешней оси'}
  er3: {en: 'levelling error of the stand base about the horizontal axis normal to the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг горизонтальной оси, перпендикулярной внешней'}
  gP: {en: 'non-orthogonality of the stand axes (the inner axis to the outer)', ru: 'погрешность стенда: неортогональность осей стенда (перекос внутренней оси относительно внешней)'}
  PsiX: {en: 'mounting misalignment of the instrument on the stand about its X axis', ru: 'перекос ДНГ при установке на стенде вокруг оси X'}
  PsiZ: {en: 'mounting misalignment of the instrument on the stand about its Z axis', ru: 'перекос ДНГ при установке на стенде вокруг оси Z'}

units:
  w: {en: 'deg/h/g', ru: '°/ч/g'}
  w0: {en: 'deg/h', ru: '°/ч'}
  wYZ: {en: 'deg/h/g²', ru: '°/ч/g²'}
  gamma: {en: 'rad', ru: 'рад'}

# What the report's position table shows at each position besides the errors it excites
# (docs/model-format.md, "Quantities"), taken at the nominal geometry (parameters zero).
quantities:
  e_Y: {value: 'col(P, 2)', latex: '\mathbf{e}_Y', description: {en: 'the input axis (east, north, up)', ru: 'ось чувствительности (восток, север, вверх)'}}
  U_Y: {value: 'dot(col(P, 2), Omega_L)', latex: 'U_Y', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: the Earth rate along the input axis, ru: 'проекция угловой скорости вращения Земли на ось чувствительности'}}
  g_Y: {value: gY, latex: 'g_Y', unit: {en: g, ru: g}, description: {en: gravity along the input axis, ru: 'проекция ускорения силы тяжести на ось чувствительности'}}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'Yu. G. Yegorov, G. Mahmoud Al-Hussein', ru: 'Ю. Г. Егоров, Г. Махмуд Аль-Хусейн'}
    title:
      en: 'Identifiability conditions of instrumental errors of a strapdown inertial navigation system on dynamically tuned gyroscopes'
      ru: 'Условия идентифицируемости инструментальных погрешностей бесплатформенной инерциальной навигационной системы на динамически настраиваемых гироскопах'
    where: {en: 'Vestnik MGTU im. N. E. Baumana, Ser. Priborostroenie (Herald of the Bauman Moscow State Technical University, Instrument Engineering)', ru: 'Вестник МГТУ им. Н. Э. Баумана. Сер. Приборостроение'}
    year: 2005
