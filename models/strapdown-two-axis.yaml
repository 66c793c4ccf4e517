# A full strapdown block on the seed's two-axis stand: a gyro triad and an accelerometer
# triad with their error models and the stand's errors, as one model with six channels.
#
# Geometry (as in dtg-horizontal-stand-kinematic.yaml). ENU local frame; Earth rate
# Omega_L = [0, U_N, U_L] (deg/h); specific force at rest f_L = [0, 0, 1] (g, up). The
# outer axis is horizontal at azimuth A: o = [sin(A), cos(A), 0], u = up, v = o x u;
#   P = rot(v, er3) rot(o, er1)    levelling errors of the base
#       rot(o, alpha2) rot(v, gP) rot(u, alpha1) [o | u | v]
# (outer rotation, non-orthogonality of the axes, inner rotation). w_B = P^T Omega_L and
# f_B = P^T f_L are the rate and the specific force in the block's axes.
#
# Error models (both triads referenced to the block's axes, so that a mounting error of
# the block on the stand is part of the misalignments and not a separate parameter):
#   gyros          W_i = bg_i + (e_i + Ng_i) . w_B   (bias, scale factors, misalignments)
#   accelerometers F_i = ba_i + (e_i + Na_i) . f_B   (the same for the accelerometers)
# Linearized in all 27 parameters.
#
# What harmonid finds (tests/models/stand_library.test.cpp records it): all 27 parameters
# are identifiable for every azimuth A and, unlike the single DTG channel, for all values
# of the constants (no single factor such as U_L lowers the rank; only the Earth rate
# vanishing altogether, U_N = U_L = 0, would hide the gyros' scale factors and
# misalignments, a condition of codimension two): the accelerometers see the levelling
# errors er1, er3 and the non-orthogonality gP through gravity, so the gyros' Earth-rate
# terms no longer have to separate them. By alpha1 the parameters fall into 8 blocks;
# grid programs need only 2 distinct values of each angle over the continuum of the
# other (the per-angle bound of harmonid analyze). At typical magnitudes (1e-3 for the
# errors, 0.5 deg/h for the gyro biases) the linearization drops less than 1e-4 deg/h and
# 1e-5 g, well below the noise.
name: strapdown-two-axis
title: {en: Strapdown block (gyro and accelerometer triads) on a two-axis stand, ru: 'Блок чувствительных элементов БИНС (гироскопы и акселерометры) на двухосном стенде'}
source: {en: 'the seed''s stand kinematics (Yegorov & Al-Hussein, 2005); the error models of the triads of Titterton & Weston (2004)', ru: 'кинематика стенда исходной модели (Yegorov, Al-Hussein, 2005); модели погрешностей триад по Titterton, Weston (2004)'}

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
  bg: [bgX, bgY, bgZ]
  sg: [sgX, sgY, sgZ]
  mg: [mgXY, mgXZ, mgYX, mgYZ, mgZX, mgZY]
  ba: [baX, baY, baZ]
  sa: [saX, saY, saZ]
  ma: [maXY, maXZ, maYX, maYZ, maZX, maZY]
  stand: [er1, er3, gP]
interest: [bg, sg, mg, ba, sa, ma]

linearize: true
typical: {bg: 0.5, sg: 0.001, mg: 0.001, ba: 0.001, sa: 0.001, ma: 0.001, stand: 0.001}

definitions:
  Omega_L: [0, U_N, U_L]
  f_L: [0, 0, 1]
  o: [sin(A), cos(A), 0]
  u: [0, 0, 1]
  v: cross(o, u)
  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(u, alpha1) * hcat(o, u, v)
  w_B: transpose(P) * Omega_L
  f_B: transpose(P) * f_L
  Ng: [[1 + sgX, mgXY, mgXZ],
       [mgYX, 1 + sgY, mgYZ],
       [mgZX, mgZY, 1 + sgZ]]
  Na: [[1 + saX, maXY, maXZ],
       [maYX, 1 + saY, maYZ],
       [maZX, maZY, 1 + saZ]]
  W: Ng * w_B + bg
  F: Na * f_B + ba

measurements:
  W_X: entry(W, 1)
  W_Y: entry(W, 2)
  W_Z: entry(W, 3)
  F_X: entry(F, 1)
  F_Y: entry(F, 2)
  F_Z: entry(F, 3)

noise:
  W_X: 0.01
  W_Y: 0.01
  W_Z: 0.01
  F_X: 0.0001
  F_Y: 0.0001
  F_Z: 0.0001

descriptions:
  bg:
    en: 'biases (constant drifts) of the gyros'
    ru: 'смещения нуля (постоянные составляющие ухода) гироскопов'
  sg:
    en: 'scale-factor errors of the gyros'
    ru: 'погрешности масштабных коэффициентов гироскопов'
  mg:
    en: 'misalignments of the gyros'' axes'
    ru: 'перекосы осей чувствительности гироскопов'
  ba:
    en: 'biases of the accelerometers'
    ru: 'смещения нуля акселерометров'
  sa:
    en: 'scale-factor errors of the accelerometers'
    ru: 'погрешности масштабных коэффициентов акселерометров'
  ma:
    en: 'misalignments of the accelerometers'' axes'
    ru: 'перекосы осей чувствительности акселерометров'
  stand:
    en: 'stand errors: levelling of the base, non-orthogonality of the axes'
    ru: 'погрешности стенда: ошибки горизонтирования основания, неперпендикулярность осей стенда'
  # each parameter's own description, for the report's glossary
  bgX: {en: 'bias (constant drift) of gyro X', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа X'}
  bgY: {en: 'bias (constant drift) of gyro Y', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа Y'}
  bgZ: {en: 'bias (constant drift) of gyro Z', ru: 'смещение нуля (постоянная составляющая ухода) гироскопа Z'}
  sgX: {en: 'scale-factor error of gyro X', ru: 'погрешность масштабного коэффициента гироскопа X'}
  sgY: {en: 'scale-factor error of gyro Y', ru: 'погрешность масштабного коэффициента гироскопа Y'}
  sgZ: {en: 'scale-factor error of gyro Z', ru: 'погрешность масштабного коэффициента гироскопа Z'}
  mgXY: {en: 'misalignment of gyro X towards Y (its sensitivity to the rate about Y)', ru: 'перекос оси чувствительности гироскопа X к оси Y (чувствительность к угловой скорости вокруг оси Y)'}
  mgXZ: {en: 'misalignment of gyro X towards Z (its sensitivity to the rate about Z)', ru: 'перекос оси чувствительности гироскопа X к оси Z (чувствительность к угловой скорости вокруг оси Z)'}
  mgYX: {en: 'misalignment of gyro Y towards X (its sensitivity to the rate about X)', ru: 'перекос оси чувствительности гироскопа Y к оси X (чувствительность к угловой скорости вокруг оси X)'}
  mgYZ: {en: 'misalignment of gyro Y towards Z (its sensitivity to the rate about Z)', ru: 'перекос оси чувствительности гироскопа Y к оси Z (чувствительность к угловой скорости вокруг оси Z)'}
  mgZX: {en: 'misalignment of gyro Z towards X (its sensitivity to the rate about X)', ru: 'перекос оси чувствительности гироскопа Z к оси X (чувствительность к угловой скорости вокруг оси X)'}
  mgZY: {en: 'misalignment of gyro Z towards Y (its sensitivity to the rate about Y)', ru: 'перекос оси чувствительности гироскопа Z к оси Y (чувствительность к угловой скорости вокруг оси Y)'}
  baX: {en: 'bias of accelerometer X', ru: 'смещение нуля акселерометра X'}
  baY: {en: 'bias of accelerometer Y', ru: 'смещение нуля акселерометра Y'}
  baZ: {en: 'bias of accelerometer Z', ru: 'смещение нуля акселерометра Z'}
  saX: {en: 'scale-factor error of accelerometer X', ru: 'погрешность масштабного коэффициента акселерометра X'}
  saY: {en: 'scale-factor error of accelerometer Y', ru: 'погрешность масштабного коэффициента акселерометра Y'}
  saZ: {en: 'scale-factor error of accelerometer Z', ru: 'погрешность масштабного коэффициента акселерометра Z'}
  maXY: {en: 'misalignment of accelerometer X towards Y (its sensitivity to the specific force along Y)', ru: 'перекос оси чувствительности акселерометра X к оси Y (чувствительность к кажущемуся ускорению по оси Y)'}
  maXZ: {en: 'misalignment of accelerometer X towards Z (its sensitivity to the specific force along Z)', ru: 'перекос оси чувствительности акселерометра X к оси Z (чувствительность к кажущемуся ускорению по оси Z)'}
  maYX: {en: 'misalignment of accelerometer Y towards X (its sensitivity to the specific force along X)', ru: 'перекос оси чувствительности акселерометра Y к оси X (чувствительность к кажущемуся ускорению по оси X)'}
  maYZ: {en: 'misalignment of accelerometer Y towards Z (its sensitivity to the specific force along Z)', ru: 'перекос оси чувствительности акселерометра Y к оси Z (чувствительность к кажущемуся ускорению по оси Z)'}
  maZX: {en: 'misalignment of accelerometer Z towards X (its sensitivity to the specific force along X)', ru: 'перекос оси чувствительности акселерометра Z к оси X (чувствительность к кажущемуся ускорению по оси X)'}
  maZY: {en: 'misalignment of accelerometer Z towards Y (its sensitivity to the specific force along Y)', ru: 'перекос оси чувствительности акселерометра Z к оси Y (чувствительность к кажущемуся ускорению по оси Y)'}
  er1: {en: 'levelling error of the stand base about the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг внешней оси'}
  er3: {en: 'levelling error of the stand base about the horizontal axis normal to the outer axis', ru: 'погрешность стенда: ошибка выставки основания по горизонтали вокруг горизонтальной оси, перпендикулярной внешней'}
  gP: {en: 'non-orthogonality of the stand axes (the inner axis to the outer)', ru: 'погрешность стенда: неортогональность осей стенда (перекос внутренней оси относительно внешней)'}

units:
  bg: {en: 'deg/h', ru: '°/ч'}
  sg: {en: 'dimensionless', ru: 'безразмерная'}
  mg: {en: 'rad', ru: 'рад'}
  ba: {en: 'g', ru: 'g'}
  sa: {en: 'dimensionless', ru: 'безразмерная'}
  ma: {en: 'rad', ru: 'рад'}
  stand: {en: 'rad', ru: 'рад'}

# The works the model comes from, the source first: the report's reference list, which
# cites the first as [1] (docs/model-format.md, "References").
references:
  - authors: {en: 'Yu. G. Yegorov, G. Mahmoud Al-Hussein', ru: 'Ю. Г. Егоров, Г. Махмуд Аль-Хусейн'}
    title:
      en: 'Identifiability conditions of instrumental errors of a strapdown inertial navigation system on dynamically tuned gyroscopes'
      ru: 'Условия идентифицируемости инструментальных погрешностей бесплатформенной инерциальной навигационной системы на динамически настраиваемых гироскопах'
    where: {en: 'Vestnik MGTU im. N. E. Baumana, Ser. Priborostroenie (Herald of the Bauman Moscow State Technical University, Instrument Engineering)', ru: 'Вестник МГТУ им. Н. Э. Баумана. Сер. Приборостроение'}
    year: 2005
  - authors: {en: 'D. H. Titterton, J. L. Weston', ru: 'D. H. Titterton, J. L. Weston'}
    title: Strapdown Inertial Navigation Technology
    where: {en: '2nd ed. The Institution of Electrical Engineers, Stevenage, UK', ru: '2-е изд. The Institution of Electrical Engineers, Stevenage, UK'}
    year: 2004
