#include "reports/language.h"

#include <cctype>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "symbolic/errors.h"
#include "symbolic/plural.h"

namespace harmonid::reports {

namespace {

using Table = std::map<std::string, std::pair<std::string, std::string>>;

const Table& table() {
  static const Table t = {
      {"title", {"Identifiability analysis", "Анализ идентифицируемости"}},
      {"generated", {"Derived by harmonid from the model file \\texttt{{{}}}.",
                     "Получено программой harmonid из файла модели \\texttt{{{}}}."}},
      {"source", {"Source of the model: {}{}.", "Источник модели: {}{}."}},
      {"summary", {"Summary", "Основные результаты"}},
      {"s.model", {"The measurement model", "Уравнение измерений"}},
      {"s.regressors", {"Regressors in harmonic normal form", "Регрессоры в гармонической нормальной форме"}},
      {"s.modulation", {"Modulation", "Модуляция"}},
      {"s.blocks", {"Block decomposition by frequency separation",
                    "Декомпозиция задачи по критерию частотного разделения"}},
      {"s.identifiability", {"Identifiability", "Идентифицируемость"}},
      {"s.invariance", {"Invariance", "Инвариантность"}},
      {"s.grid", {"Sufficient conditions for discrete programs",
                  "Достаточные условия для дискретных программ"}},
      {"s.programs", {"Optimal programs", "Оптимальные программы идентификации"}},
      {"s.checks", {"Numeric verification", "Численная проверка"}},
      {"program_angles", {"program angles", "углы программы"}},
      {"fixed_angles", {"fixed angles", "фиксированные углы"}},
      {"angle", {"Angle", "Угол"}},
      {"meaning", {"Meaning", "Смысл"}},
      {"vector", {"Vector", "Вектор"}},
      {"constant", {"Constant", "Константа"}},
      {"value", {"Value", "Значение"}},
      {"parameter", {"Parameter", "Параметр"}},
      {"group", {"group", "группа"}},
      {"interest", {"of interest", "целевые"}},
      {"nuisance", {"nuisance", "мешающие"}},
      {"regressor", {"Regressor (harmonic normal form)", "Регрессор (гармоническая нормальная форма)"}},
      {"known_term", {"Known term", "Известная составляющая"}},
      {"model.intro",
       {"The model has the program angles {}{}. Angles enter in radians. The unknowns are the "
        "parameter vectors below; the known constants are treated symbolically, as independent "
        "quantities that are generically non-zero.",
        "Модель содержит {2} {0}{1}. Углы входят в выражения в радианах. Неизвестные "
        "объединены в векторы параметров, приведённые ниже; известные константы "
        "рассматриваются символьно, как независимые величины, в общем случае отличные от "
        "нуля."}},
      {"model.fixed", {" and the fixed angles {}", " и {1} {0}"}},
      {"model.fixed_at", {"The fixed angle {} is set to {}.", "Фиксированный угол {} принят равным {}."}},
      {"model.equation", {"The measurement equation of channel {}, as written in the model:",
                          "Уравнение измерений канала {} в записи модели:"}},
      {"model.where", {"where", "где"}},
      {"model.notation", {"Here {}.", "Здесь {}."}},
      {"notation.rot", {"$\\mathbf{R}_{\\mathbf{n}}(t)$ is the right-handed rotation by the angle $t$ about the axis $\\mathbf{n}$",
                        "$\\mathbf{R}_{\\mathbf{n}}(t)$ --- матрица правого поворота на угол $t$ вокруг оси $\\mathbf{n}$"}},
      {"notation.col", {"$\\mathbf{M}_{\\cdot k}$ the $k$-th column of a matrix $\\mathbf{M}$",
                        "$\\mathbf{M}_{\\cdot k}$ --- $k$-й столбец матрицы $\\mathbf{M}$"}},
      {"notation.row", {"$\\mathbf{M}_{i\\cdot}$ its $i$-th row", "$\\mathbf{M}_{i\\cdot}$ --- её $i$-я строка"}},
      {"notation.entry", {"$(\\mathbf{v})_{i}$ the $i$-th entry of a vector $\\mathbf{v}$",
                          "$(\\mathbf{v})_{i}$ --- $i$-я компонента вектора $\\mathbf{v}$"}},
      {"stand.intro",
       {"Figure~\\ref{{fig:stand}} shows the kinematic chain of the stand as the model's matrix {} gives it: from "
        "the base through each rotation of the stand to the instrument and the input axes of its channels.",
        "На рис.~\\ref{{fig:stand}} приведена кинематическая схема стенда, построенная по матрице {} модели: от "
        "основания через повороты стенда к прибору и осям чувствительности его каналов."}},
      {"stand.caption",
       {"Kinematic chain of the stand, derived from the matrix {0}: the rotations of the stand from the outer to "
        "the inner (circles with their angles, each axis as it lies at zero angles; a double circle is a mounting "
        "of the instrument), the small rotations of the errors (dashed), the instrument's axes $X$, $Y$, $Z$ (the "
        "columns of {0} at zero angles) and the channels' input axes.",
        "Кинематическая схема стенда, построенная по матрице {0}: повороты стенда от внешнего к внутреннему "
        "(окружности с углами поворота; каждая ось указана в положении при нулевых углах; двойная окружность --- "
        "положение установки прибора), малые повороты погрешностей (штриховые), оси прибора $X$, $Y$, $Z$ "
        "(столбцы матрицы {0} при нулевых углах) и оси чувствительности каналов."}},
      {"stand.none",
       {"The model is written directly in its regressors, without the kinematics of the stand (no definition is "
        "a product of rotations by the stand's angles), so the report has no figure of the stand.",
        "Модель записана непосредственно через регрессоры, без кинематики стенда (ни одно из определений не "
        "является произведением поворотов на углы стенда), поэтому кинематическая схема стенда не приводится."}},
      {"stand.base", {"\\textbf{base}: the local frame", "\\textbf{основание}: местная система координат"}},
      {"stand.turn", {"rotation by {} about {}", "поворот на угол {} вокруг оси {}"}},
      {"stand.about", {"{} (at zero angles along {})", "{} (при нулевых углах направленной по {})"}},
      {"stand.fixed", {"(a fixed angle)", "(фиксированный угол)"}},
      {"stand.mounting", {"mounting of the instrument", "положение установки прибора"}},
      {"stand.small", {"small rotations (errors)", "малые повороты (погрешности)"}},
      {"stand.small.one", {"{} about {}", "{} вокруг {}"}},
      {"stand.fixedfactor", {"constant factor", "постоянный сомножитель"}},
      {"stand.instrument", {"instrument", "прибор"}},
      {"stand.axes", {"axes at zero angles", "оси при нулевых углах"}},
      {"stand.inputs", {"input axes (the measured vector in brackets)", "оси чувствительности (в скобках --- измеряемый вектор)"}},
      {"stand.axis.only", {"stand axis", "ось стенда"}},
      {"stand.axis.outer", {"outer axis", "внешняя ось"}},
      {"stand.axis.middle", {"middle axis", "средняя ось"}},
      {"stand.axis.inner", {"inner axis", "внутренняя ось"}},
      {"stand.axis.k", {"axis {}", "ось {}"}},
      {"model.vectors", {"The parameter vectors:", "Векторы параметров:"}},
      {"glossary.intro", {"The parameters, one by one:", "Параметры модели:"}},
      {"glossary.symbol", {"Symbol", "Обозначение"}},
      {"glossary.description", {"Description", "Описание"}},
      {"glossary.unit", {"Unit", "Единица"}},
      {"glossary.group", {"Group", "Группа"}},
      {"glossary.role", {"Role", "Роль"}},
      {"glossary.interest", {"of interest", "целевой"}},
      {"glossary.nuisance", {"nuisance", "мешающий"}},
      {"model.linearized",
       {"These equations are the exact measurements. The model asks for linearization: "
        "harmonid replaces each of them by its first-order Taylor expansion in all parameters "
        "about zero, dropping the products of two or more parameters, as the measurement "
        "equation arises from the kinematics of the stand. The regressors below are those of "
        "the expansion; the numeric checks compare them with central differences of the exact "
        "measurements.",
        "Эти уравнения описывают измерения точно. Модель требует линеаризации: программа "
        "заменяет каждое из них разложением Тейлора первого порядка по всем параметрам в "
        "окрестности нуля и отбрасывает произведения двух и более параметров: так уравнение "
        "измерений получают из кинематики стенда. Приведённые ниже регрессоры относятся к "
        "этому разложению; численная проверка сравнивает их с центральными разностями точных "
        "измерений."}},
      {"model.dropped",
       {"With every parameter at $\\pm$ its typical magnitude (random signs, {}), the terms "
        "dropped by the linearization are at most:",
        "При параметрах, равных по модулю своим типичным значениям (знаки случайные, {}), "
        "отброшенные при линеаризации слагаемые не превосходят:"}},
      {"dropped.channel", {"Channel", "Канал"}},
      {"dropped.dropped", {"Dropped terms", "Отброшенные слагаемые"}},
      {"dropped.linear", {"First-order part", "Линейная часть"}},
      {"dropped.noise", {"Noise", "Шум"}},
      {"model.constants", {"The constants:", "Константы:"}},
      {"model.units", {"Units of the parameters: {}.", "Единицы измерения параметров: {}."}},
      {"model.set", {"given with --set", "задано в --set"}},
      {"regressors.intro",
       {"Multiplying out the measurement equation {1} gives each parameter's coefficient, its "
        "regressor, written here exactly as a sum of products of $1$, $\\cos k t$ and $\\sin k t$ "
        "of the program angles (the harmonic normal form); the coefficients depend only on the "
        "constants{0}.",
        "Раскрывая уравнение измерений {1}, получаем коэффициент при каждом параметре (регрессор), "
        "записанный точно как сумма произведений $1$, $\\cos k t$ и $\\sin k t$ углов программы "
        "(гармоническая нормальная форма); коэффициенты зависят только от констант{0}."}},
      {"regressors.fixed", {" and the fixed angles", " и фиксированных углов"}},
      {"modulation.intro",
       {"An angle modulates a parameter when a non-constant harmonic of the angle occurs in the "
        "parameter's regressor.",
        "Параметр модулируется углом, если в его регрессор входит непостоянная гармоника этого "
        "угла."}},
      {"mod.none", {"${}$ is not modulated.", "${}$ не модулируется."}},
      {"mod.zero", {"${}$ does not enter the measurements.", "${}$ не входит в измерения."}},
      {"mod.only", {"${}$ is modulated only by ${}$.", "${}$ модулируется только углом ${}$."}},
      {"mod.many", {"${}$ is modulated by {}.", "${}$ модулируется углами {}."}},
      {"and", {"and", "и"}},
      {"blocks.intro",
       {"Group the terms of the measurement equation {3} by the harmonics of the first program angle "
        "${0}$. Parameters that share a harmonic (in the same channel) are coupled; the connected "
        "groups are the blocks. The harmonics of different blocks are different functions of "
        "${1}$, so with enough distinct values of ${2}$ the measurements separate, and each block "
        "is identified independently of the others.",
        "Сгруппируем слагаемые уравнения измерений {3} по гармоникам первого угла программы ${0}$. "
        "Параметры, входящие с одной и той же гармоникой (в одном канале), связаны; связные "
        "группы образуют блоки. Гармоники разных блоков~--- разные функции угла ${1}$, поэтому "
        "при достаточном числе различных значений ${2}$ измерения разделяются и каждый блок "
        "идентифицируется независимо от остальных."}},
      {"blocks.equation", {"In block form, with the parameters permuted block by block:",
                           "В блочной форме, после перестановки параметров по блокам:"}},
      {"blocks.table",
       {"Each table lists, for one block, the coefficient of every harmonic of the first angle "
        "(rows) at each parameter (columns); it is a function of the remaining angles.",
        "Каждая таблица содержит для одного блока коэффициенты при гармониках первого угла "
        "(строки) для каждого параметра (столбцы); это функции остальных углов."}},
      {"blocks.count", {"The model decomposes into {}:", "Задача распадается на {}:"}},
      {"blocks.single", {"The model forms a single block:", "Задача образует один блок:"}},
      {"blocks.one", {"Block {} couples ${}$ through {}.", "Блок {0} объединяет параметры ${1}$, входящие в измерения с {3} {2}."}},
      {"blocks.source_name", {" The name is the source's ({}).", " Обозначение~--- как в источнике ({})."}},
      {"blocks.alone", {"Block {} holds ${}$ alone, through {}.", "Блок {0} содержит единственный параметр ${1}$, входящий в измерения с {3} {2}."}},
      {"id.intro",
       {"Over the continuum of positions, the measurements determine exactly the parameter "
        "combinations $\\mathbf{{C}} x$, where $\\mathbf{{C}}$ is the matrix of the coefficients of "
        "the harmonic normal form (rows: channel and harmonic; columns: parameters), since the "
        "products of harmonics are linearly independent functions. Its rank over the field of the "
        "constants is the generic rank of the model (frequency separation criterion).",
        "На континууме положений измерения точно определяют комбинации параметров "
        "$\\mathbf{{C}} x$, где $\\mathbf{{C}}$~--- матрица коэффициентов гармонической "
        "нормальной формы (строки: канал и гармоника; столбцы: параметры), поскольку "
        "произведения гармоник~--- линейно независимые функции. Её ранг над полем констант "
        "равен рангу модели в общем положении (критерий частотного разделения)."}},
      {"id.rank", {"The rank is ${}$ of ${}$.", "Ранг равен ${}$ из ${}$."}},
      {"id.identifiable", {"Identifiable: {}.", "Идентифицируемы: {}."}},
      {"id.unidentifiable", {"Not identifiable: {}.", "Не идентифицируемы: {}."}},
      {"id.all", {"Every parameter is identifiable.", "Все параметры идентифицируемы."}},
      {"id.none", {"none", "нет"}},
      {"id.null", {"The hidden directions (a basis of the null space of $\\mathbf{{C}}$), which no "
                   "measurement can see:",
                   "Ненаблюдаемые направления (базис ядра $\\mathbf{{C}}$), которые не видит ни "
                   "одно измерение:"}},
      {"id.null.one", {"The hidden direction (a basis of the null space of $\\mathbf{{C}}$), which no "
                       "measurement can see:",
                       "Ненаблюдаемое направление (базис ядра $\\mathbf{{C}}$), которое не видит ни "
                       "одно измерение:"}},
      {"id.combinations", {"The identifiable combinations of the parameters that are not "
                           "identifiable themselves:",
                           "Идентифицируемые комбинации параметров, которые сами по себе не "
                           "идентифицируемы:"}},
      {"id.combinations.one", {"The identifiable combination of the parameters that are not "
                               "identifiable themselves:",
                               "Идентифицируемая комбинация параметров, которые сами по себе не "
                               "идентифицируемы:"}},
      {"id.conditions", {"These conclusions hold unless one of the following factors of the "
                         "constants vanishes; each lowers the rank, as shown:",
                         "Эти выводы справедливы, если не обращается в нуль ни один из следующих "
                         "множителей; каждый из них понижает ранг, как указано:"}},
      {"id.conditions.one", {"These conclusions hold unless the following factor of the constants "
                             "vanishes; it lowers the rank, as shown:",
                             "Эти выводы справедливы, если не обращается в нуль следующий "
                             "множитель; он понижает ранг, как указано:"}},
      {"id.no_conditions", {"No factor of the constants lowers the rank.",
                            "Ни один множитель констант не понижает ранг."}},
      {"id.factor", {"Factor", "Множитель"}},
      {"id.rank_when_zero", {"Rank when zero", "Ранг при равенстве нулю"}},
      {"id.interest_yes", {"Every parameter of interest is identifiable.",
                           "Все целевые параметры идентифицируемы."}},
      {"id.interest_no", {"Not every parameter of interest is identifiable.",
                          "Не все целевые параметры идентифицируемы."}},
      {"id.gramian",
       {"The integral criterion (the Gramian $\\mathbf{{G}} = (2\\pi)^{{-m}}\\int "
        "\\sum_c h_c h_c^{{\\mathsf T}}\\,dt$ over full turns of the program angles, computed "
        "exactly from the normal form as $\\mathbf{{C}}^{{\\mathsf T}}\\mathbf{{W}}\\mathbf{{C}}$) has rank "
        "${}$: {}.",
        "Интегральный критерий (грамиан $\\mathbf{{G}} = (2\\pi)^{{-m}}\\int "
        "\\sum_c h_c h_c^{{\\mathsf T}}\\,dt$ по полным оборотам углов программы, вычисленный "
        "точно по нормальной форме как $\\mathbf{{C}}^{{\\mathsf T}}\\mathbf{{W}}\\mathbf{{C}}$) имеет ранг "
        "${}$: {}."}},
      {"id.agrees", {"it agrees with frequency separation", "он совпадает с результатом частотного разделения"}},
      {"id.disagrees", {"it DISAGREES with frequency separation", "он \\textbf{не совпадает} с результатом частотного разделения"}},
      {"inv.values", {"Every parameter of interest becomes identifiable at ${} = {}$ (degrees): "
                      "the estimates are then invariant to the stand errors that share their "
                      "regressors elsewhere.",
                      "Все целевые параметры становятся идентифицируемыми при ${} = {}$ "
                      "(в градусах): их оценки тогда инвариантны к тем погрешностям стенда, "
                      "регрессоры которых при других значениях с ними совпадают."}},
      {"inv.at", {"At ${}$.", "При ${}$."}},
      {"inv.vanish", {"The regressors of {} vanish at every position: these parameters do not "
                      "enter the measurements there, and the estimates are free of them.",
                      "Регрессоры {} обращаются в нуль во всех положениях: эти параметры не "
                      "входят в измерения, и оценки от них не зависят."}},
      {"inv.setting",
       {"Both halves of the invariance follow from the derivatives in ${0}$. An error $\\delta {0}$ "
        "in setting ${0}$ changes a channel's measurement $y$ by "
        "\\[\\delta y = \\frac{{\\partial u}}{{\\partial {0}}}\\,\\delta {0} + \\sum_p "
        "\\frac{{\\partial h_p}}{{\\partial {0}}}\\,x_p\\,\\delta {0} + \\frac12\\,"
        "\\frac{{\\partial^2 u}}{{\\partial {0}^2}}\\,\\delta {0}^2 + \\dots,\\] where $u$ is "
        "the known term and $h_p$ are the regressors (the derivatives below are computed from "
        "the normal form).",
        "Обе стороны инвариантности следуют из производных по ${0}$. Ошибка $\\delta {0}$ "
        "установки ${0}$ изменяет измерение $y$ канала на "
        "\\[\\delta y = \\frac{{\\partial u}}{{\\partial {0}}}\\,\\delta {0} + \\sum_p "
        "\\frac{{\\partial h_p}}{{\\partial {0}}}\\,x_p\\,\\delta {0} + \\frac12\\,"
        "\\frac{{\\partial^2 u}}{{\\partial {0}^2}}\\,\\delta {0}^2 + \\dots,\\] где $u$~--- "
        "известная составляющая, $h_p$~--- регрессоры (производные ниже вычислены по нормальной "
        "форме)."}},
      {"inv.second_order",
       {"In channel ${0}$ the derivative of the known term, $\\partial u/\\partial {1} = {2}$, "
        "vanishes at ${3}$ at every position, so the setting error enters only at second order: "
        "through its products with the parameters, which are small, and through its square:",
        "В канале ${0}$ производная известной составляющей $\\partial u/\\partial {1} = {2}$ "
        "обращается в нуль при ${3}$ во всех положениях, поэтому ошибка установки входит в "
        "измерение лишь во втором порядке малости: через произведения с параметрами, которые "
        "малы, и через свой квадрат:"}},
      {"inv.no_slope",
       {"In channel ${0}$ the known term does not depend on ${1}$; the setting error enters "
        "through the regressors only:",
        "В канале ${0}$ известная составляющая не зависит от ${1}$; ошибка установки входит "
        "только через регрессоры:"}},
      {"inv.first_order",
       {"In channel ${0}$ the derivative of the known term, $\\partial u/\\partial {1} = {2}$, "
        "does not vanish at ${3}$ (it is ${4}$ there): the setting error enters at first order,",
        "В канале ${0}$ производная известной составляющей $\\partial u/\\partial {1} = {2}$ "
        "не обращается в нуль при ${3}$ (там она равна ${4}$): ошибка установки входит в "
        "измерение в первом порядке,"}},
      {"s.positions", {"Positions of the program", "Положения программы"}},
      {"pos.grid", {"the {}-optimal grid {}", "{}-оптимальной сетки {}"}},
      {"pos.free", {"the best {}-optimal free program of {} positions", "наилучшей {}-оптимальной свободной программы из {} положений"}},
      {"pos.intro",
       {"The positions of {} above, one row each, with what a calibration table gives for "
        "them: the physics of each position, and the errors it excites.",
        "Положения {} (см. выше), по одному в строке, с тем, что даёт для них таблица "
        "калибровки: физика каждого положения и возбуждаемые им погрешности."}},
      {"pos.quantities", {"At each position: {}.", "В каждом положении: {}."}},
      {"pos.known", {"The known term $u$ of the measurement at each position.",
                     "Известная составляющая $u$ измерения в каждом положении."}},
      {"pos.marks",
       {"A mark shows that the parameter's regressor is non-zero at the position: the position "
        "excites that error, and only the positions that excite it carry information on it. "
        "The last row ($\\Sigma$) counts the measurements that excite each parameter.",
        "Отметка означает, что регрессор параметра в этом положении отличен от нуля: положение "
        "возбуждает эту погрешность, и информацию о ней несут только такие положения. Последняя "
        "строка ($\\Sigma$)~--- число измерений, возбуждающих каждый параметр."}},
      {"pos.never", {"No position of the program excites {}: the program carries no information on them.",
                     "Ни одно положение программы не возбуждает {}: программа не несёт о них информации."}},
      {"inv.none", {"No value of ${}$ makes every parameter of interest identifiable.",
                    "Не существует значения ${}$, при котором идентифицируемы все целевые параметры."}},
      {"inv.undecided", {"No value of ${}$ was found that makes every parameter of interest "
                         "identifiable; some candidates could not be decided (see below).",
                         "Значение ${}$, при котором идентифицируемы все целевые параметры, "
                         "не найдено; часть кандидатов проверить не удалось (см. ниже)."}},
      {"inv.condition", {"Every parameter of interest becomes identifiable where ${} = 0$, a "
                         "condition that depends on the constants (confirmed exactly on its zero "
                         "set){}.",
                         "Все целевые параметры становятся идентифицируемыми при ${} = 0$; "
                         "это условие зависит от констант (проверено точно на множестве его "
                         "нулей){}."}},
      {"inv.at_values", {"{}; at the constants' values ${} = {}$ (degrees)",
                         "{}; при значениях констант ${} = {}$ (в градусах)"}},
      {"inv.no_real_at_values", {"{}; at the constants' values no real ${}$ satisfies it",
                                 "{}; при значениях констант вещественных значений ${}$ нет"}},
      {"id.joint", {"Jointly (two factors at once)", "Совместно (два множителя сразу)"}},
      // The notes of what the exact analysis could not decide (symbolic/note.h).
      {"note.joint_undecided",
       {"not decided whether {} = 0 and {} = 0 together lower the rank further",
        "не установлено, понижают ли ранг дальше условия {} = 0 и {} = 0, выполненные одновременно"}},
      {"note.condition_undecided",
       {"not decided whether {} = 0 lowers the rank", "не установлено, понижает ли ранг условие {} = 0"}},
      {"note.no_real_solutions",
       {"{} = 0 has no real solutions of codimension one (it does not change sign), so it is no "
        "condition by itself",
        "уравнение {} = 0 не имеет вещественных решений коразмерности один (множитель не меняет "
        "знака), поэтому условием само по себе не является"}},
      {"note.rank_at_values",
       {"the rank {} of the block of {} is not certified at the angles' values: {} vanishes there "
        "to 40 digits",
        "ранг {} блока, содержащего {}, при заданных значениях углов не гарантирован: {} "
        "обращается при них в нуль с точностью до 40 знаков"}},
      {"note.opaque_quantity",
       {"{} is treated as a quantity independent of the constants: the rank may be overestimated",
        "величина {} рассматривается как не зависящая от констант: ранг может быть завышен"}},
      {"note.interest_undecided",
       {"not decided whether the parameters of interest are identifiable where {} = 0",
        "не установлено, идентифицируемы ли целевые параметры при {} = 0"}},
      {"inv.generic", {"The parameters of interest are identifiable for generic ${}$.",
                       "Целевые параметры идентифицируемы при ${}$ общего положения."}},
      {"inv.method",
       {"Method: if $x_p$ is hidden for generic ${0}$, it becomes identifiable at ${0}_0$ only if "
        "the rank of $\\mathbf{{C}}$ without column $p$ drops there; the candidates are the roots "
        "in $u = \\tan({0}/2)$ of a maximal minor of that matrix, and each candidate was confirmed "
        "by an exact analysis at ${0}_0$.",
        "Метод: если $x_p$ не идентифицируем при ${0}$ общего положения, он становится "
        "идентифицируемым при ${0}_0$, только если там понижается ранг матрицы $\\mathbf{{C}}$ без "
        "столбца $p$; кандидаты~--- корни по $u = \\tan({0}/2)$ её максимального минора, и каждый "
        "кандидат подтверждён точным анализом при ${0}_0$."}},
      {"grid.intro",
       {"A grid program measures every combination of a set of values of each program angle. "
        "The fewest distinct values that identify everything identifiable over the continuum:",
        "Сеточная программа содержит все сочетания заданных наборов значений углов программы. "
        "Наименьшее число различных значений, при котором идентифицируемо всё, что "
        "идентифицируемо на континууме:"}},
      {"grid.minimum", {"${}$: at least ${}$ {}{}.", "${0}$: не менее {4}{3}."}},
      {"grid.proved", {" (proved minimal)", " (минимальность доказана)"}},
      {"grid.reason",
       {"Why no fewer: in channel {}, the terms{} carry ${}$ {} of ${}$ alone (${}$; {} {}); "
        "values fewer than the functions cannot separate them, whatever the values.",
        "Почему не меньше: в канале {0} слагаемые{1} содержат {8} только угла ${4}$ "
        "(${5}$; {6} {7}); меньшее число значений не позволяет их разделить, как бы ни были "
        "выбраны значения."}},
      {"grid.constant_in", {"constant in ${}$", "не зависящие от {}"}},
      {"grid.in", {"in ${}$", "при ${}$"}},
      {"grid.witness", {"Enough: the exact rank is ${}$ with ${} \\in \\{{{}\\}}$ (degrees).",
                        "Достаточно: точный ранг равен ${}$ при ${} \\in \\{{{}\\}}$ (в градусах)."}},
      {"grid.joint", {"The grid of these counts together has full rank (exact, at a witness grid).",
                      "Сетка из этих чисел значений вместе имеет полный ранг (точно, на "
                      "проверочной сетке)."}},
      {"grid.joint_no", {"The grid of these counts together was NOT shown to have full rank.",
                         "Полный ранг сетки с этими числами значений не установлен."}},
      {"grid.joint_short", {"The grid of these counts together (${}$) is not enough: {}.",
                            "Сетки из этих чисел значений вместе (${}$) недостаточно: {}."}},
      {"grid.exact_bound",
       {"Why no fewer: with ${}$ values of ${}$ as indeterminates (the other angles over their "
        "continuum), the exact rank is below ${}$, whatever the values.",
        "Почему не меньше: при {3} ${1}$, рассматриваемых как независимые переменные "
        "(остальные углы пробегают континуум), точный ранг меньше ${2}$ при любых значениях."}},
      {"grid.pareto",
       {"All program angles together: the minimal grid sizes ({}), those with no smaller grid that "
        "identifies everything identifiable, are {}.",
        "Все углы программы вместе: минимальные размеры сетки ({}), при которых никакая меньшая "
        "сетка не идентифицирует всё идентифицируемое,~--- {}."}},
      {"grid.pareto_witness", {"${}$ (${}$ positions): the exact rank is ${}$ with {}",
                               "${}$ (положений: ${}$): точный ранг равен ${}$ при {}"}},
      {"grid.spaced", {" (equally spaced values)", " (равноотстоящие значения)"}},
      {"grid.well_conditioned",
       {"A well-conditioned choice: the minimal grid ${0}$ with {1}{3}, of full exact rank, condition "
        "number ${2}$.",
        "Хорошо обусловленный выбор: минимальная сетка ${0}$ при {1}{3}, точный ранг полный, число "
        "обусловленности ${2}$."}},
      {"grid.condition", {"; condition number ${}$", "; число обусловленности ${}$"}},
      {"grid.minimal_proved",
       {". Minimal: with one value fewer of any angle no grid has full rank (proved).",
        ". Минимальна: при уменьшении числа значений любого угла на одно полного ранга нет ни "
        "при каких значениях (доказано)."}},
      {"grid.minimal_unproved", {". Its minimality is NOT proved.", ". Её минимальность не доказана."}},
      {"grid.minimal_trivial", {".", "."}},
      {"grid.smaller_intro", {"Why no smaller grid:", "Почему не меньше:"}},
      {"grid.not_enough", {"${}$ is not enough: {}.", "${}$ недостаточно: {}."}},
      {"grid.falls_short", {"${}$ falls short at random grids: {}.",
                            "${}$ не даёт полного ранга на случайных сетках: {}."}},
      {"grid.why.positions", {"${}$ positions $\\times$ ${}$ channels give at most ${}$ of the ${}$ directions",
                              "положений ${}$, каналов ${}$: не более ${}$ из ${}$ направлений"}},
      {"grid.why.fewer", {", some channels spanning fewer", ", причём некоторые каналы дают меньше"}},
      {"grid.why.block", {" (channels {})", " (каналы {})"}},
      {"grid.why.combinations",
       {"with ${0}$ combinations of the values of {1} (the other angles over their continuum), the "
        "${2}$ pairs of a channel and a harmonic of {3} give at most ${4}$ of the ${5}$ directions",
        "сочетаний значений {1}: ${0}$ (остальные углы на континууме), пар «канал, гармоника {3}»: "
        "${2}$~--- не более ${4}$ из ${5}$ направлений"}},
      {"grid.why.per_angle", {"{} has ${}$ values, fewer than the ${}$ it needs whatever the other angles",
                              "у {} значений ${}$, меньше необходимых ${}$ при любых значениях остальных углов"}},
      {"grid.why.exact",
       {"the exact rank of every such grid (its values as indeterminates) is at most ${}$ of ${}$",
        "точный ранг любой такой сетки (значения~--- независимые переменные) не больше ${}$ из ${}$"}},
      {"grid.why.exact_some",
       {"with the values of {} as indeterminates and the other angles over their continuum, the exact "
        "rank is ${}$ of ${}$",
        "при значениях {} как независимых переменных (остальные углы на континууме) точный ранг "
        "равен ${}$ из ${}$"}},
      {"grid.why.values",
       {"every choice of ${0}$ of the values of {1} (${2}$ choices, the other angles over their continuum) has "
        "exact rank at most ${3}$ of ${4}$",
        "любой выбор ${0}$ значений {1} (вариантов: ${2}$; остальные углы на континууме) даёт точный ранг "
        "не больше ${3}$ из ${4}$"}},
      {"grid.why.values_grid",
       {"for each of the ${0}$ choices of ${1}$ values of {2}, this grid is proved short on the copies of the "
        "channels (by the proofs of its own grid search)",
        "для каждого из вариантов выбора ${1}$ значений {2} (их ${0}$) такая сетка на копиях каналов заведомо "
        "недостаточна (по доказательствам её собственного перебора сеток)"}},
      {"grid.why.values_rest",
       {", or the choice alone has exact rank at most ${}$ of ${}$",
        " либо сам выбор даёт точный ранг не больше ${}$ из ${}$"}},
      {"grid.values_bound",
       {"Every choice of ${}$ of its ${}$ values (the other angles over their continuum) has exact rank at "
        "most ${}$, below ${}$.",
        "Любой выбор ${}$ из ${}$ его значений (остальные углы на континууме) даёт точный ранг не больше "
        "${}$, меньше ${}$."}},
      {"model.discrete",
       {"The angle {} takes only the values {} (mountings of the instrument block): a position gives it one "
        "of them, and the channels below are measured at that value; the analysis holds one copy of each "
        "channel per value, the value substituted exactly.",
        "Угол {} принимает лишь значения {} (положения установки блока приборов): в каждой позиции он "
        "равен одному из них, и каналы ниже измеряются при этом значении; анализ содержит по копии каждого "
        "канала на значение, с точной подстановкой значения."}},
      {"grid.why.none", {"the rank is ${}$ of ${}$ at random grids of this size, not proved for every grid",
                         "ранг ${}$ из ${}$ на случайных сетках этого размера; для всех сеток не доказано"}},
      {"grid.summary", {"Minimal grids ({}): {}.", "Минимальные сетки ({}): {}."}},
      {"grid.search_incomplete",
       {"The search of grid sizes is incomplete: larger sizes were not decided.",
        "Перебор размеров сеток не завершён: более крупные размеры не исследованы."}},
      {"or", {"or", "или"}},
      {"checks.intro",
       {"Every symbolic conclusion above was tested in floating point at the constants' values{} "
        "(seed {}): ranks by singular value decomposition after scaling each column to unit "
        "norm, for each independent block of the matrix, with the tolerance "
        "$\\max(m,n)\\,\\varepsilon\\,\\sigma_{{\\max}}$ or the bound of the entries' rounding, "
        "whichever is larger; a check whose singular values lie too near the tolerance to decide "
        "is undecided, not failed.",
        "Каждый символьный вывод проверен в арифметике с плавающей запятой при значениях "
        "констант{} (начальное значение генератора псевдослучайных чисел {}). Ранги найдены "
        "по сингулярному разложению после нормировки столбцов, отдельно для каждого "
        "независимого блока матрицы, с допуском $\\max(m,n)\\,\\varepsilon\\,\\sigma_{{\\max}}$ "
        "или оценкой погрешности округления элементов, если она больше. Проверка, сингулярные "
        "числа которой слишком близки к допуску, считается не решённой, а не проваленной."}},
      {"checks.fixed", {" and {}", " и {}"}},
      {"check", {"Check", "Проверка"}},
      {"result", {"Result", "Результат"}},
      {"passed", {"passed", "пройдена"}},
      {"failed", {"FAILED", "не пройдена"}},
      {"undecided", {"undecided", "не решена"}},
      {"figures", {"Figures", "Данные"}},
      {"checks.all", {"All checks passed.", "Все проверки пройдены."}},
      {"checks.undecided", {"No check failed; some could not be decided in floating point.",
                            "Ни одна проверка не провалена; часть проверок в арифметике "
                            "с плавающей запятой не решена."}},
      {"checks.some", {"SOME CHECKS FAILED: the symbolic and numeric results disagree.",
                       "Часть проверок не пройдена: символьные и численные результаты расходятся."}},
      {"verdict.yes", {"Verdict: {0} of {1} {2} {3} identifiable; every parameter of interest is.",
                       "Вывод: {3} {0} из {1} {2}, в том числе все целевые."}},
      {"verdict.no", {"Verdict: {0} of {1} {2} {3} identifiable; not every parameter of interest is.",
                      "Вывод: {3} {0} из {1} {2}; не все целевые параметры идентифицируемы."}},
      {"prog.intro",
       {"The programs are computed for {}. They determine the {} {}{}. "
        "The measurement noise is {}; every standard deviation below is that of the "
        "least-squares estimate from one measurement per position.",
        "Программы рассчитаны при {0}. Они определяют {5}: {2}{3}. "
        "Шум измерений: {4}; все приведённые ниже СКО~--- это СКО оценок метода наименьших "
        "квадратов при одном измерении в каждом положении."}},
      {"prog.need_fix",
       {"No optimal programs were computed: a program is designed at one value of each fixed angle, "
        "and for {0} the analysis singles out none (no invariance value, see the section Invariance), "
        "nor was one given. Give the value the stand will be set to: {1}.",
        "Оптимальные программы не рассчитаны: программа строится при одном значении каждого "
        "фиксированного угла, а для {0} анализ не выделяет значения (значения инвариантности нет, "
        "см. раздел «Инвариантность»), и значение не задано. Задайте значение, на которое будет "
        "выставлен стенд: {1}."}},
      {"prog.need_fix_at",
       {"No optimal programs were computed: a program is designed at one value of each fixed angle, "
        "and the values of {0} at which every parameter of interest is identifiable depend on the "
        "constants (see the section Invariance): {1} at their values. Give the value the stand will "
        "be set to: {2}.",
        "Оптимальные программы не рассчитаны: программа строится при одном значении каждого "
        "фиксированного угла, а значения {0}, при которых все целевые параметры идентифицируемы, "
        "зависят от постоянных (см. раздел «Инвариантность»): {1} при их значениях. Задайте "
        "значение, на которое будет выставлен стенд: {2}."}},
      {"prog.need_fix_none",
       {"No optimal programs were computed: at no value of {0} is every parameter of interest "
        "identifiable (see the section Invariance), so no program identifies them.",
        "Оптимальные программы не рассчитаны: ни при каком значении {0} не все целевые параметры "
        "идентифицируемы (см. раздел «Инвариантность»), поэтому их не идентифицирует никакая программа."}},
      {"prog.unavailable", {"No optimal programs were computed for this model: {}.",
                            "Оптимальные программы для этой модели не рассчитаны: {}."}},
      {"prog.step_chosen",
       {"The step is the report's own choice, coarse enough to keep the report quick; "
        "\\texttt{harmonid design} searches a $1^\\circ$ step by default, a superset of these candidates.",
        "Шаг выбран при построении отчёта достаточно крупным, чтобы расчёт был быстрым; "
        "команда \\texttt{harmonid design} по умолчанию использует шаг $1^\\circ$, т.\\,е. более "
        "широкое множество кандидатов."}},
      {"prog.no_fixed", {"the model as given", "модели в исходном виде"}},
      {"prog.by_invariance",
       {" (the invariance value found above, at which every parameter of interest is identifiable)",
        " (значение, найденное выше из условия инвариантности: при нём идентифицируемы все "
        "целевые параметры)"}},
      {"prog.hidden", {"; {} are not identifiable there and are not estimated",
                       "; параметры {} при этом не идентифицируемы и не оцениваются"}},
      {"prog.noise_none", {"(none given: 1)", "(не задан: 1)"}},
      {"prog.special",
       {"The candidates also hold the values where every nuisance regressor vanishes whatever the "
        "other angles, {}: there the parameters of interest are measured free of the nuisance "
        "parameters, which the criteria other than $D$ may use.",
        "Кандидаты дополнены значениями, при которых регрессоры всех мешающих параметров "
        "обращаются в нуль при любых остальных углах, {}: в этих положениях целевые параметры "
        "измеряются без влияния мешающих, чем могут воспользоваться критерии, отличные от $D$."}},
      {"prog.candidates",
       {"Candidate positions: every combination of the values of {} on a ${}^\\circ$ step "
        "({} {}). The approximate optimum on them is found by a randomized vertex "
        "exchange and certified by the equivalence theorem; the exact programs by exchange "
        "algorithms from deterministic starts and {} {} (seed {}). The efficiency "
        "bound of a program is a certified lower bound on its efficiency against every program "
        "of as many measurements, grid or free, at any angles of the stand: the largest value of "
        "the variance function over the continuum of positions, not only on the candidates, is "
        "bounded by Bernstein's inequality for trigonometric polynomials.",
        "Кандидаты~--- все сочетания значений углов {0} с шагом ${1}^\\circ$ ({2} {3}). "
        "Приближённый оптимальный план на них найден рандомизированным обменом вершин и "
        "подтверждён теоремой эквивалентности; точные программы~--- алгоритмами обмена из "
        "детерминированных и {7} (начальное значение генератора "
        "псевдослучайных чисел {6}). Граница эффективности программы~--- гарантированная "
        "нижняя оценка её эффективности относительно любой программы из того же числа "
        "измерений, сеточной или свободной, при любых углах стенда: наибольшее значение функции "
        "дисперсии на всём континууме положений, а не только на кандидатах, оценено сверху "
        "неравенством Бернштейна для тригонометрических многочленов."}},
      {"prog.refined",
       {"The programs found were then refined off the candidates, every position's angles (a "
        "grid's values) climbing the criterion along its exact gradient, and rounded to "
        "${}^\\circ$, what the stand sets; a refined program replaces the one on the candidates "
        "only where it is no worse.",
        "Затем найденные программы уточнены вне кандидатов: углы каждого положения (для "
        "сетки~--- её значения) смещены в сторону роста критерия по его точному градиенту и "
        "округлены до ${}^\\circ$, с точностью установки стенда; уточнённая программа заменяет "
        "найденную на кандидатах, только если она не хуже."}},
      {"prog.criteria", {"The criteria:", "Критерии:"}},
      {"prog.criterion", {"Criterion", "Критерий"}},
      {"prog.goal", {"Goal", "Цель"}},
      {"crit.D", {"maximize $\\det\\mathbf{M}$, the information on every identifiable coordinate",
                  "максимум $\\det\\mathbf{M}$~--- информации по всем идентифицируемым координатам"}},
      {"crit.Ds", {"maximize the determinant of the information on the parameters of interest, "
                   "the others estimated alongside",
                   "максимум определителя информационной матрицы целевых параметров при "
                   "одновременной оценке остальных"}},
      {"crit.A", {"minimize the sum of the scaled variances of the parameters of interest",
                  "минимум суммы масштабированных дисперсий целевых параметров"}},
      {"crit.E", {"minimize the largest eigenvalue of the scaled covariance of the parameters of interest",
                  "минимум наибольшего собственного значения масштабированной ковариационной "
                  "матрицы целевых параметров"}},
      {"crit.minimax", {"minimize the largest scaled standard deviation of a parameter of interest",
                        "минимум наибольшего масштабированного СКО целевого параметра"}},
      {"crit.minimax.name", {"minimax", "минимакс"}},
      {"prog.scaling",
       {"The $A$, $E$ and minimax criteria scale each parameter of interest by the RMS of its "
        "noise-weighted regressor over the candidates, so that parameters of different units "
        "can be compared.",
        "В критериях $A$, $E$ и минимаксном каждый целевой параметр масштабирован "
        "среднеквадратическим значением своего регрессора (с учётом шума) по кандидатам, "
        "чтобы параметры разных размерностей были сравнимы."}},
      {"prog.table_intro",
       {"The optimal programs of {} {}: the best {} grid and the best free program of "
        "as many positions (repeats allowed), with the standard deviations of the parameters "
        "of interest and the certified efficiency bounds.",
        "Оптимальные программы из {3}: лучшая сетка {2} и лучшая свободная программа "
        "из того же числа положений (повторы допускаются), СКО оценок целевых параметров и "
        "гарантированные границы эффективности."}},
      {"prog.program", {"Program", "Программа"}},
      {"prog.bound", {"Bound", "Граница"}},
      {"prog.grid", {"grid {}", "сетка {}"}},
      {"prog.free", {"free", "свободная"}},
      {"prog.values", {"The values of the optimal grids (degrees):",
                       "Значения углов оптимальных сеток (в градусах):"}},
      {"prog.free_positions",
       {"The positions of the best free programs (degrees; $\\times$: the number of measurements "
        "of a repeated position):",
        "Положения лучших свободных программ (в градусах; $\\times$~--- число измерений "
        "повторяющегося положения):"}},
      {"prog.study_title", {"Comparative study", "Сравнительный анализ программ"}},
      {"prog.study",
       {"As in the paper's comparative study, under the {} criterion: the optimal grids of {} "
        "{} ({}), the best free programs of the same sizes, and the equally spaced "
        "grids (values $360^\\circ/n$ apart from $0^\\circ$, and from half a step, $180^\\circ/n$: "
        "the two give different harmonics their chance to vanish). Figure~\\ref{{fig:study}} shows "
        "the standard deviation of each parameter of interest against the number of positions "
        "$N$; the table gives the figures, the certified bounds and the efficiency against the "
        "best free program.",
        "Как в сравнительном анализе статьи, по критерию {}: оптимальные сетки из {} "
        "{} ({}), лучшие свободные программы того же размера и равномерные сетки "
        "(значения через $360^\\circ/n$ от $0^\\circ$, а также от полушага, $180^\\circ/n$: при "
        "этих сдвигах обращаются в нуль разные гармоники). На рис.~\\ref{{fig:study}} показано СКО "
        "оценки каждого целевого параметра в зависимости от числа положений $N$; в таблице "
        "приведены числа, гарантированные границы и эффективность относительно лучшей "
        "свободной программы."}},
      {"prog.vs_free", {"vs free", "к свободной"}},
      {"prog.optimal_grid", {"optimal grid", "оптимальная сетка"}},
      {"prog.best_free", {"best free", "лучшая свободная"}},
      {"prog.equal_grid", {"equally spaced", "равномерная"}},
      {"prog.equal_half", {"from half a step", "от полушага"}},
      {"prog.equal_half_vs_grid", {"From half a step vs optimal", "От полушага к оптимальной"}},
      {"prog.optimal_grids", {"optimal grids", "оптимальные сетки"}},
      {"prog.best_frees", {"best free programs", "лучшие свободные программы"}},
      {"prog.equal_grids", {"equally spaced grids", "равномерные сетки"}},
      {"prog.equal_halves", {"equally spaced from half a step", "равномерные от полушага"}},
      {"prog.rank_lost", {"rank lost (aliasing)", "ранг потерян (наложение частот)"}},
      {"prog.std_axis", {"standard deviation", "СКО"}},
      {"prog.figure",
       {"Standard deviations of the parameters of interest against the number of positions "
        "({}-optimal programs).\\label{{fig:study}}",
        "СКО оценок целевых параметров в зависимости от числа положений "
        "(программы, оптимальные по критерию {}).\\label{{fig:study}}"}},
      {"prog.study_notes",
       {"Efficiencies compare the criterion's information function per measurement ($D$: "
        "$(\\det\\mathbf{M})^{1/r}$, $D_s$: $(\\det\\mathbf{M}_s)^{1/s}$); an equally spaced grid that "
        "loses rank is left out of the plot. The values of the optimal grids, and the "
        "efficiency of each equally spaced grid against the optimal grid of its size:",
        "Эффективности сравнивают информационную функцию критерия на одно измерение ($D$: "
        "$(\\det\\mathbf{M})^{1/r}$, $D_s$: $(\\det\\mathbf{M}_s)^{1/s}$); равномерная сетка, "
        "теряющая ранг, на графике не показана. Значения углов оптимальных сеток и "
        "эффективность каждой равномерной сетки относительно оптимальной сетки того же "
        "размера:"}},
      {"prog.grid_values", {"Values of the optimal grid (degrees)", "Значения оптимальной сетки (в градусах)"}},
      {"prog.equal_vs_grid", {"Equally spaced vs optimal", "Равномерная к оптимальной"}},
      {"prog.approximate",
       {"The approximate optimum that certifies the bounds has {1} {2} and is "
        "itself certified to efficiency {0}.",
        "Приближённый оптимум, по которому получены границы, содержит {3}; его собственная "
        "эффективность подтверждена не ниже {0}."}},
      {"explain.programs",
       {"\\paragraph{{What an efficiency bound certifies.}} Identifiability says what a program "
        "can estimate; the criteria say how precisely. A program of $N$ measurements at positions "
        "$x_i$ has the information $\\mathbf{{M}} = \\sum_i h(x_i) h(x_i)^{{\\mathsf T}}/\\sigma^2$, the "
        "inverse of the covariance of the least-squares estimates, and the information per "
        "measurement $\\bar{{\\mathbf{{M}}}} = \\mathbf{{M}}/N$. Allowing weights on the candidate "
        "positions (an approximate design) makes the choice of a program a concave problem. Take "
        "the variance function $d(x) = h(x)^{{\\mathsf T}}\\bar{{\\mathbf{{M}}}}^{{-1}}h(x)/\\sigma^2$ of a "
        "design with $r$ coordinates: for any other design $\\xi$, "
        "$\\det(\\bar{{\\mathbf{{M}}}}^{{-1}}\\bar{{\\mathbf{{M}}}}_\\xi)^{{1/r}} \\le "
        "\\operatorname{{tr}}(\\bar{{\\mathbf{{M}}}}^{{-1}}\\bar{{\\mathbf{{M}}}}_\\xi)/r \\le \\max_x d(x)/r$ "
        "(the mean of the eigenvalues bounds their geometric mean, and the trace is the mean of "
        "$d$ over $\\xi$). So the $D$-efficiency of the design is at least $r/\\max_x d(x)$, and by "
        "the equivalence theorem of Kiefer and Wolfowitz the optimum is where $\\max_x d(x) = r$. "
        "A program's efficiency bound is therefore proved, not estimated: no program of as many "
        "measurements, however found, is better by more than that factor. The Gramian of the "
        "identifiability section is the information per measurement of the uniform continuous "
        "program (every position of full turns equally weighted): the limit of equally spaced "
        "grids fine enough to separate every harmonic.",
        "\\paragraph{{Что гарантирует граница эффективности.}} Идентифицируемость говорит о "
        "том, что программа может оценить, критерии~--- о том, насколько точно. Программа из $N$ "
        "измерений в положениях $x_i$ имеет информационную матрицу $\\mathbf{{M}} = \\sum_i h(x_i) "
        "h(x_i)^{{\\mathsf T}}/\\sigma^2$, обратную ковариационной матрице оценок метода наименьших "
        "квадратов, и информацию на одно измерение $\\bar{{\\mathbf{{M}}}} = \\mathbf{{M}}/N$. Если "
        "допустить веса положений-кандидатов (непрерывный план), выбор программы становится "
        "вогнутой задачей. Возьмём функцию дисперсии $d(x) = h(x)^{{\\mathsf "
        "T}}\\bar{{\\mathbf{{M}}}}^{{-1}}h(x)/\\sigma^2$ плана с $r$ координатами: для любого другого "
        "плана $\\xi$ выполнено $\\det(\\bar{{\\mathbf{{M}}}}^{{-1}}\\bar{{\\mathbf{{M}}}}_\\xi)^{{1/r}} \\le "
        "\\operatorname{{tr}}(\\bar{{\\mathbf{{M}}}}^{{-1}}\\bar{{\\mathbf{{M}}}}_\\xi)/r \\le \\max_x d(x)/r$ "
        "(среднее арифметическое собственных значений не меньше среднего геометрического, а след "
        "есть среднее $d$ по плану $\\xi$). Поэтому $D$-эффективность плана не ниже $r/\\max_x "
        "d(x)$, а по теореме эквивалентности Кифера--Вольфовица оптимум достигается там, где "
        "$\\max_x d(x) = r$. Граница эффективности программы, таким образом, доказана, а не "
        "оценена: никакая программа из того же числа измерений не лучше более чем в это число "
        "раз. Грамиан из раздела об идентифицируемости есть информация на одно измерение "
        "равномерной непрерывной программы (все положения полных оборотов с равными весами)~--- "
        "предел равноотстоящих сеток, достаточно частых, чтобы разделить все гармоники."}},
      {"spacing.title", {"Aliasing of equally spaced values.", "Наложение частот на равномерных значениях."}},
      {"spacing.rule",
       {"On $n$ values $t_i = t_0 + i\\cdot 360^\\circ/n$ only the harmonic numbers modulo $n$ "
        "are seen: $\\cos kt$ and $\\sin kt$ coincide there with $\\cos k't$ and $\\pm\\sin k't$ "
        "for $k' \\equiv \\pm k \\pmod n$, and when $n$ divides $2k$ they are proportional, "
        "$\\cos kt_i = (-1)^{{2ki/n}} \\cos kt_0$, $\\sin kt_i = (-1)^{{2ki/n}} \\sin kt_0$. So from "
        "$t_0 = 0$ the sine vanishes; from half a step, $t_0 = 180^\\circ/n$, the cosine vanishes "
        "when $2k/n$ is odd and the sine when it is even. A relation between the harmonics of "
        "the model merges the parameters whose regressors it confuses. The table applies the "
        "rule to the model's harmonics, for $n$ from the proved minimum until $n > 2k_{{\\max}}$, "
        "where no two harmonics coincide any more; the hidden directions are in the parameters' "
        "own units.",
        "На $n$ значениях $t_i = t_0 + i\\cdot 360^\\circ/n$ различимы лишь номера гармоник по "
        "модулю $n$: $\\cos kt$ и $\\sin kt$ совпадают там с $\\cos k't$ и $\\pm\\sin k't$ при "
        "$k' \\equiv \\pm k \\pmod n$, а если $2k$ делится на $n$, они пропорциональны: "
        "$\\cos kt_i = (-1)^{{2ki/n}} \\cos kt_0$, $\\sin kt_i = (-1)^{{2ki/n}} \\sin kt_0$. "
        "Поэтому от $t_0 = 0$ синус обращается в нуль; от половины шага, $t_0 = 180^\\circ/n$, "
        "обращается в нуль косинус при нечётном $2k/n$ и синус при чётном. Соотношение между "
        "гармониками модели объединяет параметры, регрессоры которых оно смешивает. В таблице "
        "правило применено к гармоникам модели для $n$ от доказанного минимума до "
        "$n > 2k_{{\\max}}$, когда гармоники уже не совпадают; ненаблюдаемые направления "
        "даны в собственных единицах параметров."}},
      {"spacing.at", {"The figures are for {}.", "Данные приведены для {}."}},
      {"spacing.values", {"Values (degrees)", "Значения (в градусах)"}},
      {"spacing.relations", {"Harmonics that coincide or vanish", "Совпадающие или исчезающие гармоники"}},
      {"spacing.hidden", {"Consequence", "Следствие"}},
      {"spacing.none", {"none", "нет"}},
      {"spacing.nothing", {"full rank", "полный ранг"}},
      {"spacing.lost", {"rank {}; hidden: {}", "ранг {}; ненаблюдаемы: {}"}},
      {"spacing.jointly", {"only jointly", "только совместно"}},
      {"s.worked", {"Worked calibration", "Модельный пример калибровки"}},
      {"worked.intro",
       {"A calibration simulated on the true values of the model's truth file {0}, every stand "
        "error among them: the program is {1}, {2}{3}: {4}, measured once each, in the "
        "lexicographic order of {5}, with the model's noise {6}, drawn by harmonid's own generator "
        "(SplitMix64, Box--Muller) from the seed {7}. The parameters are then estimated from these "
        "measurements alone, as from measured data.",
        "Калибровка промоделирована при истинных значениях параметров из файла {0}, в том числе "
        "при ненулевых погрешностях стенда. Программа~--- {1}, {2}{3}: {4}, каждое "
        "измеряется один раз, в лексикографическом порядке {5}; шум измерений задан моделью, {6}, и "
        "получен собственным генератором harmonid (SplitMix64, преобразование Бокса--Мюллера) с "
        "начальным значением {7}. Затем параметры оцениваются только по этим измерениям, как по "
        "реальным данным."}},
      {"worked.at", {", at {}", ", при {}"}},  // the fixed angles' values, when there are any
      {"worked.equal", {"the equally spaced {} grid of the comparative study",
                        "равномерная сетка {} из сравнительного анализа программ"}},
      {"worked.optimal", {"the optimal {} grid of the first criterion above (the equally spaced one loses rank)",
                          "оптимальная сетка {} по первому из критериев выше (равномерная теряет ранг)"}},
      {"worked.commands", {"The same figures come from the commands", "Те же результаты дают команды"}},
      {"worked.files",
       {"with \\texttt{P.csv} the program above (in that order) and \\texttt{T.yaml} the truth file.",
        "где \\texttt{P.csv}~--- приведённая программа (в том же порядке), \\texttt{T.yaml}~--- файл "
        "истинных значений."}},
      {"worked.table",
       {"The true values, the least-squares estimates with their standard deviations $\\hat\\sigma$ "
        "(from the residuals) and the error in units of the standard deviation:",
        "Истинные значения, оценки метода наименьших квадратов с их СКО $\\hat\\sigma$ (по остаткам) "
        "и ошибки оценок в долях СКО:"}},
      {"worked.true", {"True value", "Истинное значение"}},
      {"worked.estimate", {"Estimate", "Оценка"}},
      {"worked.not_estimated", {"not identifiable here", "не идентифицируем"}},
      {"worked.fit",
       {"Rank {0}, {1} degrees of freedom; the noise estimated from the residuals is {2} (the "
        "model's: {3}). The largest error is {4} standard deviations ({5}); the residuals, in units of "
        "the model's noise, are in Figure~\\ref{{fig:residuals}}.",
        "Ранг {0}, число степеней свободы {1}; СКО шума, оценённое по остаткам, равно {2} (в модели "
        "{3}). Наибольшая ошибка составляет {4} СКО (параметр {5}); остатки в долях СКО шума "
        "модели показаны на рис.~\\ref{{fig:residuals}}."}},
      {"prog.figure_continued",
       {"Standard deviations of the parameters of interest against the number of positions (continued).",
        "СКО оценок целевых параметров в зависимости от числа положений (продолжение)."}},
      {"worked.figure",
       {"Residuals of the worked calibration in units of the model's noise, $e_i/\\sigma$, against "
        "the number $i$ of the position.\\label{{fig:residuals}}",
        "Остатки модельной калибровки в долях СКО шума модели, $e_i/\\sigma$, в зависимости от "
        "номера положения $i$.\\label{{fig:residuals}}"}},
      {"worked.bias_title", {"The bias that the invariance avoids.",
                             "Смещение, которого позволяет избежать инвариантность."}},
      {"worked.bias",
       {"At {0} the regressors of {1} vanish identically (every coefficient of their normal form "
        "is zero at that value): these parameters are not seen there and may be left out of the "
        "model. At other values they are seen. The same program at {2}, simulated with the true "
        "stand errors present and estimated with {3} left out, biases the estimates of the "
        "parameters of interest as the table shows: $b$ is the exact bias of an estimate for the "
        "true values, $\\bar e$ the mean error over {4} simulated runs (seed {5}), $\\sigma$ the "
        "standard deviation of one estimate. At {0} the same omission biases nothing.",
        "При {0} регрессоры {1} тождественно равны нулю (все коэффициенты их нормальной формы "
        "при этом значении нулевые): эти параметры здесь не проявляются, и их можно исключить "
        "из модели. При других значениях они проявляются. Та же программа при {2}, "
        "промоделированная при истинных погрешностях стенда и обработанная без {3}, даёт "
        "смещённые оценки целевых параметров (см. таблицу): $b$~--- точное смещение оценки при "
        "истинных значениях, $\\bar e$~--- средняя ошибка по {4} модельным реализациям "
        "(начальное значение генератора {5}), $\\sigma$~--- СКО одной оценки. При {0} такое же "
        "исключение параметров смещения не вносит."}},
      {"worked.bias_max",
       {"The largest bias at {0} is {1} standard deviations ({2}); at {3} it is {4}.",
        "Наибольшее смещение при {0} составляет {1} СКО (параметр {2}), при {3}~--- {4} СКО."}},
      {"s.exercises", {"Exercises", "Упражнения"}},
      {"ex.intro",
       {"The answers are computed by harmonid from the model, as are the results of the sections above.",
        "Ответы вычислены программой harmonid по модели, как и результаты предыдущих разделов."}},
      {"ex.answers", {"Answers", "Ответы"}},
      {"ex.invariance.q",
       {"Find the values of the fixed angle ${}$ at which every parameter of interest is identifiable.",
        "Найдите значения фиксированного угла ${}$, при которых идентифицируемы все целевые параметры."}},
      {"ex.invariance.q2",
       {"What becomes of the regressors there?", "Что происходит при этом с регрессорами?"}},
      {"ex.invariance.a", {"${} = {}$.", "${} = {}$."}},
      {"ex.invariance.vanish",
       {"At ${0} = {1}^\\circ$ the regressors of {2} vanish identically, so the parameters of "
        "interest no longer share their directions.",
        "При ${0} = {1}^\\circ$ регрессоры {2} тождественно равны нулю, и целевые параметры больше "
        "с ними не смешиваются."}},
      {"ex.spacing.q",
       {"Show that {0} of ${1}$ from $0^\\circ$, ${1} \\in \\{{{2}\\}}$, whatever the other angles, "
        "do not determine every identifiable parameter, although the proved minimum number of "
        "values of ${1}$ is {3}. Which direction is hidden?",
        "Покажите, что {0} угла ${1}$ от $0^\\circ$, ${1} \\in \\{{{2}\\}}$, при любых значениях "
        "остальных углов не определяют всех идентифицируемых параметров, хотя доказанное "
        "минимальное число значений ${1}$ равно {3}. Какое направление ненаблюдаемо?"}},
      {"ex.spacing.a",
       {"On these values {0}: the rank falls from {2} to {1}, and {3} is hidden.",
        "На этих значениях {0}: ранг снижается с {2} до {1}, ненаблюдаемо направление {3}."}},
      {"ex.constants.q", {"Compute {} for {}.", "Вычислите {} при {}."}},
      {"ex.constants.a", {"{}.", "{}."}},
      {"ex.minimum.q",
       {"How many distinct values of each program angle does a grid program need at least to "
        "determine every identifiable parameter?",
        "Какое наименьшее число различных значений каждого угла программы необходимо сеточной "
        "программе, чтобы определить все идентифицируемые параметры?"}},
      {"ex.minimum.item", {"${}$: {}", "${}$~--- {}"}},
      {"ex.minimum.a",
       {"{}. Each minimum is proved (with one value fewer the rank falls short whatever the "
        "values, and the section on sufficient conditions gives values that reach it).",
        "{}. Каждый минимум доказан (при меньшем числе значений ранг недостаточен при любых "
        "значениях, а значения, при которых он достигается, приведены в разделе о достаточных "
        "условиях)."}},
      {"explain.identifiability",
       {"\\paragraph{{What identifiability means.}} A parameter is identifiable when no two "
        "different values of it (whatever the other parameters) produce the same measurements. "
        "For a model linear in the parameters, the measurements of a program are $y = "
        "\\mathbf{{A}} \\theta$, one row $h(x_i)^{{\\mathsf T}}$ of regressors per measurement; this "
        "holds for $\\theta_p$ exactly when the unit vector $e_p$ lies in the row space of "
        "$\\mathbf{{A}}$. A direction $v$ with $\\mathbf{{A}} v = 0$ is hidden, and only combinations "
        "orthogonal to every hidden direction can be estimated.",
        "\\paragraph{{Что такое идентифицируемость.}} Параметр идентифицируем, если никакие два "
        "различных его значения (при любых остальных параметрах) не дают одинаковых измерений. "
        "Для модели, линейной по параметрам, измерения программы имеют вид $y = \\mathbf{{A}} "
        "\\theta$, по одной строке регрессоров $h(x_i)^{{\\mathsf T}}$ на измерение; это выполнено "
        "для $\\theta_p$ тогда и только тогда, когда единичный вектор $e_p$ лежит в пространстве "
        "строк $\\mathbf{{A}}$. Направление $v$ с $\\mathbf{{A}} v = 0$ ненаблюдаемо, и оценить "
        "можно лишь комбинации, ортогональные всем ненаблюдаемым направлениям."}},
      {"explain.separation",
       {"\\paragraph{{Why frequency separation works.}} The functions $1, \\cos t, \\sin t, "
        "\\cos 2t, \\ldots$ are linearly independent, and so are their products over several "
        "angles. Regressors that are linearly independent as functions can therefore always be "
        "separated by some set of positions, and a regressor that is a linear combination of "
        "others never can, however different it looks from each of them: the rank of the "
        "coefficient matrix of the normal form is the rank of the model over all positions, and "
        "no integral needs to be evaluated.",
        "\\paragraph{{Почему работает частотное разделение.}} Функции $1, \\cos t, \\sin t, "
        "\\cos 2t, \\ldots$ линейно независимы, как и их произведения по нескольким углам. "
        "Поэтому регрессоры, линейно независимые как функции, всегда можно разделить на "
        "некотором наборе положений, а регрессор, являющийся линейной комбинацией других,~--- "
        "никогда, как бы он ни отличался от каждого из них: ранг матрицы коэффициентов "
        "нормальной формы равен рангу модели по всем положениям, и вычислять интегралы не "
        "нужно."}},
      {"explain.grid",
       {"\\paragraph{{Why a minimum number of values.}} Measured at $n$ values, $k$ linearly "
        "independent functions of one angle give an $n \\times k$ matrix, whose rank is at most "
        "$n$: with $n < k$ some combination of them vanishes at every value, and the parameters "
        "behind it cannot be separated. Equally spaced values can also fail with $n \\ge k$, when "
        "two harmonics coincide on the grid (aliasing).",
        "\\paragraph{{Почему нужно минимальное число значений.}} В $n$ точках $k$ линейно "
        "независимых функций одного угла дают матрицу $n \\times k$ ранга не более $n$: при "
        "$n < k$ некоторая их комбинация обращается в нуль во всех точках, и стоящие за ней "
        "параметры не разделяются. Равноотстоящие значения могут не подойти и при $n \\ge k$, "
        "если две гармоники совпадают на сетке (наложение частот)."}},
      {"explain.checks",
       {"\\paragraph{{Why check numerically.}} Exact algebra proves the results for generic "
        "constants; evaluating the same conclusions in floating point at the real constants "
        "guards against errors in the model file and in the software alike.",
        "\\paragraph{{Зачем численная проверка.}} Точная алгебра доказывает результаты для "
        "констант общего положения; проверка тех же выводов в арифметике с плавающей запятой "
        "при реальных значениях констант защищает от ошибок как в файле модели, так и в "
        "программе."}},
  };
  return t;
}

// A noun's forms: English one, other; Russian one, few, many (symbolic/plural.h), and the
// Russian gender for numbers in words ('m', 'f', 'n').
struct Noun {
  std::string en_one, en_other;
  std::string ru_one, ru_few, ru_many;
  char gender;
};

const std::map<std::string, Noun>& nouns() {
  static const std::map<std::string, Noun> t = {
      {"block", {"block", "blocks", "блок", "блока", "блоков", 'm'}},
      {"parameter", {"parameter", "parameters", "параметр", "параметра", "параметров", 'm'}},
      {"parameter.gen", {"parameter", "parameters", "параметра", "параметров", "параметров", 'm'}},
      {"parameters", {"parameter", "parameters", "параметр", "параметры", "параметры", 'm'}},  // list label
      {"is identifiable", {"is", "are", "идентифицируем", "идентифицируемы", "идентифицируемы", 'm'}},
      {"position", {"position", "positions", "положение", "положения", "положений", 'n'}},
      {"position.prep", {"position", "positions", "положении", "положениях", "положениях", 'n'}},
      {"position.gen", {"position", "positions", "положения", "положений", "положений", 'n'}},
      {"random position", {"random position", "random positions", "случайное положение",
                           "случайных положения", "случайных положений", 'n'}},
      {"random position.prep", {"random position", "random positions", "случайном положении",
                                "случайных положениях", "случайных положениях", 'n'}},
      {"distinct value.gen", {"distinct value", "distinct values", "различного значения",
                              "различных значений", "различных значений", 'n'}},
      {"value.prep", {"value", "values", "значении", "значениях", "значениях", 'n'}},
      {"value", {"value", "values", "значение", "значения", "значений", 'n'}},
      {"value.gen", {"value", "values", "значения", "значений", "значений", 'n'}},
      {"distinct value", {"distinct value", "distinct values", "различное значение", "различных значения",
                          "различных значений", 'n'}},
      {"chosen value.gen", {"well-chosen value", "well-chosen values", "удачно выбранного значения",
                            "удачно выбранных значений", "удачно выбранных значений", 'n'}},
      {"equally spaced value", {"equally spaced value", "equally spaced values", "равноотстоящее значение",
                                "равноотстоящих значения", "равноотстоящих значений", 'n'}},
      {"function.acc", {"linearly independent function", "linearly independent functions",
                        "линейно независимую функцию", "линейно независимые функции",
                        "линейно независимых функций", 'f'}},
      {"identifiable coordinate.acc", {"identifiable coordinate", "identifiable coordinates",
                                       "идентифицируемую координату", "идентифицируемые координаты",
                                       "идентифицируемых координат", 'f'}},
      {"random start.gen", {"random one", "random ones", "случайной начальной программы",
                            "случайных начальных программ", "случайных начальных программ", 'f'}},
      {"support point.acc", {"support point", "support points", "точку спектра плана",
                             "точки спектра плана", "точек спектра плана", 'f'}},
      {"harmonic.ins", {"harmonic", "harmonics", "гармоникой", "гармониками", "гармониками", 'f'}},  // list label
      {"direction", {"direction", "directions", "направление", "направления", "направлений", 'n'}},
      {"program angle", {"program angle", "program angles", "угол программы", "углы программы",
                         "углы программы", 'm'}},  // list label
      {"fixed angle", {"fixed angle", "fixed angles", "фиксированный угол", "фиксированные углы",
                       "фиксированные углы", 'm'}},  // list label
      {"combination", {"combination", "combinations", "комбинация", "комбинации", "комбинаций", 'f'}},
  };
  return t;
}

const Noun& noun_entry(const std::string& key) {
  auto it = nouns().find(key);
  if (it == nouns().end()) throw std::logic_error("no noun '" + key + "'");
  return it->second;
}

const std::string& form(const Noun& w, Lang lang, Plural p) {
  if (lang == Lang::En) return p == Plural::One ? w.en_one : w.en_other;
  return p == Plural::One ? w.ru_one : p == Plural::Few ? w.ru_few : w.ru_many;
}

// The case a numeral takes before the noun `key`: the key's suffix names it (".gen",
// ".prep", ".ins", ".acc"); a key without one is in the nominative.
RussianCase case_of(const std::string& key) {
  const auto ends = [&key](const std::string& x) {
    return key.size() > x.size() && key.compare(key.size() - x.size(), x.size(), x) == 0;
  };
  if (ends(".gen")) return RussianCase::Genitive;
  if (ends(".prep")) return RussianCase::Prepositional;
  if (ends(".ins")) return RussianCase::Instrumental;
  if (ends(".acc")) return RussianCase::Accusative;
  return RussianCase::Nominative;
}

// English writes one to nine in words, Russian one to ten (symbolic/plural.h).
std::string number_word(Lang lang, unsigned long long n, const std::string& key, char gender) {
  static const char* en[] = {"", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
  if (lang == Lang::En) return n == 0 || n > 9 ? std::to_string(n) : en[n];
  return russian_number(n, case_of(key),
                        gender == 'f'   ? RussianGender::Feminine
                        : gender == 'n' ? RussianGender::Neuter
                                        : RussianGender::Masculine);
}

}  // namespace

const std::string& noun(Lang lang, const std::string& key, unsigned long long n) {
  return form(noun_entry(key), lang, lang == Lang::En ? english_plural(n) : russian_plural(n));
}

std::string count(Lang lang, const std::string& key, unsigned long long n, bool words) {
  const Noun& w = noun_entry(key);
  return (words ? number_word(lang, n, key, w.gender) : std::to_string(n)) + " " + noun(lang, key, n);
}

const std::string& label(Lang lang, const std::string& key, std::size_t items) {
  return form(noun_entry(key), lang, items == 1 ? Plural::One : Plural::Many);
}

namespace {

bool identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '\\';
}
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The digits from `at` on: the end of the run.
std::size_t digits_end(const std::string& s, std::size_t at) {
  while (at < s.size() && digit(s[at])) ++at;
  return at;
}

}  // namespace

std::string decimal_comma(Lang lang, const std::string& tex) {
  if (lang == Lang::En) return tex;
  // A number starts with a digit after no letter, digit, '_', '.' or backslash.
  std::string out;
  for (std::size_t i = 0; i < tex.size();) {
    if (!digit(tex[i]) || (i > 0 && identifier_char(tex[i - 1]))) {
      out += tex[i++];
      continue;
    }
    const std::size_t e = digits_end(tex, i);
    out.append(tex, i, e - i);
    if (e + 1 < tex.size() && tex[e] == '.' && digit(tex[e + 1])) {
      const std::size_t f = digits_end(tex, e + 1);
      out += "{,}";
      out.append(tex, e + 1, f - e - 1);
      i = f;
    } else {
      i = e;
    }
  }
  return out;
}

std::string numbers_tex(Lang lang, const std::string& tex, bool math) {
  if (lang == Lang::En) return tex;
  // "1.5e-07" -> "1.5\cdot 10^{-7}", a number as decimal_comma finds them.
  std::string out;
  for (std::size_t i = 0; i < tex.size();) {
    if (!digit(tex[i]) || (i > 0 && identifier_char(tex[i - 1]))) {
      out += tex[i++];
      continue;
    }
    std::size_t e = digits_end(tex, i);
    if (e + 1 < tex.size() && tex[e] == '.' && digit(tex[e + 1])) e = digits_end(tex, e + 1);
    std::size_t x = e;
    if (x < tex.size() && tex[x] == 'e') {
      ++x;
      if (x < tex.size() && tex[x] == '+') ++x;
      const bool minus = x < tex.size() && tex[x] == '-';
      if (minus) ++x;
      const std::size_t end = digits_end(tex, x);
      if (end > x) {
        std::size_t first = x;
        while (first + 1 < end && tex[first] == '0') ++first;  // 07 -> 7, 00 -> 0
        const std::string dollar = math ? "" : "$";
        out += dollar + tex.substr(i, e - i) + "\\cdot 10^{" + (minus ? "-" : "") + tex.substr(first, end - first) +
               "}" + dollar;
        i = end;
        continue;
      }
    }
    out.append(tex, i, e - i);
    i = e;
  }
  return decimal_comma(lang, out);
}

const char* number_separator(Lang lang) { return lang == Lang::En ? ",\\allowbreak\\ " : ";\\allowbreak\\ "; }

Lang parse_lang(const std::string& s) {
  if (s == "en") return Lang::En;
  if (s == "ru") return Lang::Ru;
  throw InputError(Place{"", "--lang " + s, 0, 0}, "the language must be en or ru");
}

const std::string& tr(Lang lang, const std::string& key) {
  auto it = table().find(key);
  if (it == table().end()) throw std::logic_error("no phrase '" + key + "'");
  return lang == Lang::En ? it->second.first : it->second.second;
}

}  // namespace harmonid::reports
