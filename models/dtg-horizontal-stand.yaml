# One channel of a dynamically tuned gyroscope (DTG) of a strapdown INS, calibrated on a
# two-axis test stand whose outer axis is horizontal and points at azimuth A.
# The stand turns the instrument by alpha2 about the outer axis and by alpha1 about the
# inner axis; the channel's input axis lies along the inner axis (vertical at alpha2 = 0).
# Yu. G. Yegorov, G. Mahmoud Al-Hussein (2005), equation (1).
name: dtg-horizontal-stand
title: {en: DTG channel Y on a horizontally oriented two-axis stand, ru: 'Канал Y ДНГ БИНС на двухосном стенде с горизонтальной внешней осью'}
source: {en: 'Yegorov & Al-Hussein (2005), eq. (1)', ru: 'Yegorov, Al-Hussein (2005), ур. (1)'}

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

definitions:
  H:  [[1, sin(alpha1), cos(alpha1)]]
  Hw: [[1, 0, -cos(alpha2), 0, 0],
       [0, -sin(alpha2), 0, 0, 0],
       [0, 0, 0, sin(alpha2), -sin(2*alpha2)/2]]
  F:  U_L*sin(alpha2) + U_N*cos(alpha2)*sin(A)
  Hg: [[-F, -U_N*cos(alpha2)*cos(A), -U_N*cos(A), 0, 0],
       [0, 0, 0, U_N*cos(A), -F],
       [0, 0, 0, -F, -U_N*cos(A)]]
  UB: -U_N*sin(alpha2)*sin(A) + U_L*cos(alpha2)

measurements:
  I_Y: H*hcat(Hw, Hg)*vcat(w, gamma) + UB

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
# (docs/model-format.md, "Quantities"): the input axis in the local frame and the Earth rate
# and gravity along it.
quantities:
  e_Y: {value: ['sin(alpha2)*cos(A)', '-sin(alpha2)*sin(A)', 'cos(alpha2)'], latex: '\mathbf{e}_Y', description: {en: 'the input axis (east, north, up)', ru: 'ось чувствительности (восток, север, вверх)'}}
  U_Y: {value: UB, latex: 'U_Y', unit: {en: 'deg/h', ru: '°/ч'}, description: {en: the Earth rate along the input axis, ru: 'проекция угловой скорости вращения Земли на ось чувствительности'}}
  g_Y: {value: -cos(alpha2), latex: 'g_Y', unit: {en: g, ru: g}, description: {en: gravity along the input axis, ru: 'проекция ускорения силы тяжести на ось чувствительности'}}

# The paper's statements, each checked by `harmonid analyze` against harmonid's own results
# (docs/model-format.md, "Claims"). The modulation statements and the invariance follow
# eq. (3) in the text; the sufficient conditions and the program sizes are the conclusions.
claims:
  - {kind: modulation, parameters: [w0], by: [], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: modulation, parameters: [wY], by: [alpha2], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: modulation, parameters: [gP], by: [A], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: modulation, parameters: [er1, er3], by: [alpha2, A], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: modulation, parameters: [wX, wZ, wYZ], by: [alpha1, alpha2], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: modulation, parameters: [PsiX, PsiZ], by: [alpha1, alpha2, A], where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}}
  - {kind: block, name: X2, parameters: [w0, wY, er1, er3, gP], where: {en: 'eq. (3)', ru: 'ур. (3)'}}
  - {kind: block, name: X3, parameters: [wX, PsiX, PsiZ, wZ, wYZ], where: {en: 'eq. (3)', ru: 'ур. (3)'}}
  - kind: invariance
    angle: A
    value: 90
    to: [A, er3, gP]
    where: {en: 'text after eq. (3)', ru: 'текст после ур. (3)'}
  - kind: values
    angle: alpha1
    count: 3
    at: {A: 90}
    where: {en: conclusions, ru: выводы}
  - kind: values
    angle: alpha2
    count: 6
    at: {A: 90}
    note: {en: the information of the measurement matrices used fully, ru: 'при полном учёте информационных свойств матриц измерений'}
    where: {en: conclusions, ru: выводы}
  - kind: values
    angle: alpha2
    counts: [3, 4, 5]
    at: {A: 90}
    note: {en: suboptimal programs, ru: субоптимальные программы}
    where: {en: conclusions, ru: выводы}
  - {kind: program, positions: 18, at: {A: 90}, where: {en: conclusions, ru: выводы}}
  - {kind: program, positions: 12, at: {A: 90}, where: {en: conclusions, ru: выводы}}
  - {kind: program, positions: 9, at: {A: 90}, where: {en: conclusions, ru: выводы}}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'Yu. G. Yegorov, G. Mahmoud Al-Hussein', ru: 'Ю. Г. Егоров, Г. Махмуд Аль-Хусейн'}
    title:
      en: 'Identifiability conditions of instrumental errors of a strapdown inertial navigation system on dynamically tuned gyroscopes'
      ru: 'Условия идентифицируемости инструментальных погрешностей бесплатформенной инерциальной навигационной системы на динамически настраиваемых гироскопах'
    where: {en: 'Vestnik MGTU im. N. E. Baumana, Ser. Priborostroenie (Herald of the Bauman Moscow State Technical University, Instrument Engineering)', ru: 'Вестник МГТУ им. Н. Э. Баумана. Сер. Приборостроение'}
    year: 2005
