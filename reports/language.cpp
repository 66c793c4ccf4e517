#include "reports/language.h"

#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "symbolic/errors.h"

namespace harmonid::reports {

namespace {

using Table = std::map<std::string, std::pair<std::string, std::string>>;

const Table& table() {
  static const Table t = {
      {"title", {"Identifiability analysis", "Анализ идентифицируемости"}},
      {"generated", {"Derived by harmonid from the model file \\texttt{{{}}}.",
                     "Получено программой harmonid из файла модели \\texttt{{{}}}."}},
      {"source", {"Source of the model: {}.", "Источник модели: {}."}},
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
      {"constant", {"Constant", "Константа"}},
      {"value", {"Value", "Значение"}},
      {"parameter", {"Parameter", "Параметр"}},
      {"group", {"group", "группа"}},
      {"interest", {"of interest", "оцениваемые"}},
      {"nuisance", {"nuisance", "мешающие"}},
      {"regressor", {"Regressor (harmonic normal form)", "Регрессор (гармоническая нормальная форма)"}},
      {"known_term", {"Known term", "Известное слагаемое"}},
      {"model.intro",
       {"The model has the program angles {}{}. Angles enter in radians. The unknowns are the "
        "parameter vectors below; the known constants are treated symbolically, as independent "
        "quantities that are generically non-zero.",
        "Модель содержит углы программы {}{}. Углы входят в радианах. Неизвестные "
        "составляют векторы параметров, приведённые ниже; известные константы рассматриваются "
        "символьно, как независимые величины, в общем случае отличные от нуля."}},
      {"model.fixed", {" and the fixed angles {}", " и фиксированные углы {}"}},
      {"model.fixed_at", {"The fixed angle {} is set to {}.", "Фиксированный угол {} принят равным {}."}},
      {"model.equation", {"The measurement equation of channel {}, as written in the model:",
                          "Уравнение измерений канала {} в записи модели:"}},
      {"model.where", {"where", "где"}},
      {"model.vectors", {"The parameter vectors:", "Векторы параметров:"}},
      {"model.linearized",
       {"These equations are the exact measurements. The model asks for linearization: "
        "harmonid replaces each of them by its first-order Taylor expansion in all parameters "
        "about zero, dropping the products of two or more parameters, as the measurement "
        "equation arises from the kinematics of the stand. The regressors below are those of "
        "the expansion; the numeric checks compare them with central differences of the exact "
        "measurements.",
        "Эти уравнения описывают измерения точно. Модель требует линеаризации: harmonid "
        "заменяет каждое из них разложением Тейлора первого порядка по всем параметрам в "
        "окрестности нуля, отбрасывая произведения двух и более параметров, --- так уравнение "
        "измерений получается из кинематики стенда. Приведённые ниже регрессоры относятся к "
        "этому разложению; численная проверка сравнивает их с центральными разностями точных "
        "измерений."}},
      {"model.dropped",
       {"With every parameter at $\\pm$ its typical magnitude (random signs, {} random "
        "positions), the terms dropped by the linearization are at most:",
        "При параметрах, равных по модулю типичным значениям (случайные знаки, {} случайных "
        "положений), отброшенные линеаризацией слагаемые не превосходят:"}},
      {"dropped.channel", {"Channel", "Канал"}},
      {"dropped.dropped", {"Dropped terms", "Отброшенные слагаемые"}},
      {"dropped.linear", {"First-order part", "Слагаемые первого порядка"}},
      {"dropped.noise", {"Noise", "Шум"}},
      {"model.constants", {"The constants:", "Константы:"}},
      {"regressors.intro",
       {"Multiplying out the measurement equation gives each parameter's coefficient, its "
        "regressor, written here exactly as a sum of products of $1$, $\\cos k t$ and $\\sin k t$ "
        "of the program angles (the harmonic normal form); the coefficients depend only on the "
        "constants{}.",
        "Раскрывая уравнение измерений, получаем коэффициент при каждом параметре (регрессор), "
        "записанный точно как сумма произведений $1$, $\\cos k t$ и $\\sin k t$ углов программы "
        "(гармоническая нормальная форма); коэффициенты зависят только от констант{}."}},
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
       {"Group the terms of the measurement equation by the harmonics of the first program angle "
        "${}$. Parameters that share a harmonic (in the same channel) are coupled; the connected "
        "groups are the blocks. The harmonics of different blocks are different functions of "
        "${}$, so with enough distinct values of ${}$ the measurements separate, and each block "
        "is identified independently of the others.",
        "Сгруппируем слагаемые уравнения измерений по гармоникам первого угла программы ${}$. "
        "Параметры, входящие с одной и той же гармоникой (в одном канале), связаны; связные "
        "группы образуют блоки. Гармоники разных блоков --- разные функции угла ${}$, поэтому "
        "при достаточном числе различных значений ${}$ измерения разделяются и каждый блок "
        "идентифицируется независимо от остальных."}},
      {"blocks.equation", {"In block form, with the parameters permuted block by block:",
                           "В блочной форме, после перестановки параметров по блокам:"}},
      {"blocks.table",
       {"Each table lists, for one block, the coefficient of every harmonic of the first angle "
        "(rows) at each parameter (columns); it is a function of the remaining angles.",
        "Каждая таблица содержит для одного блока коэффициенты при гармониках первого угла "
        "(строки) для каждого параметра (столбцы); это функции остальных углов."}},
      {"blocks.count", {"The model decomposes into {} blocks:", "Задача распадается на {} блок(а/ов):"}},
      {"blocks.one", {"Block {} couples ${}$ through {}.", "Блок {} связывает ${}$ через {}."}},
      {"id.intro",
       {"Over the continuum of positions, the measurements determine exactly the parameter "
        "combinations $\\mathbf{{C}} x$, where $\\mathbf{{C}}$ is the matrix of the coefficients of "
        "the harmonic normal form (rows: channel and harmonic; columns: parameters), since the "
        "products of harmonics are linearly independent functions. Its rank over the field of the "
        "constants is the generic rank of the model (frequency separation criterion).",
        "На континууме положений измерения точно определяют комбинации параметров "
        "$\\mathbf{{C}} x$, где $\\mathbf{{C}}$ --- матрица коэффициентов гармонической "
        "нормальной формы (строки: канал и гармоника; столбцы: параметры), поскольку "
        "произведения гармоник --- линейно независимые функции. Её ранг над полем констант "
        "есть ранг модели в общем положении (критерий частотного разделения)."}},
      {"id.rank", {"The rank is ${}$ of ${}$.", "Ранг равен ${}$ из ${}$."}},
      {"id.identifiable", {"Identifiable: {}.", "Идентифицируемы: {}."}},
      {"id.unidentifiable", {"Not identifiable: {}.", "Не идентифицируемы: {}."}},
      {"id.all", {"Every parameter is identifiable.", "Все параметры идентифицируемы."}},
      {"id.none", {"none", "нет"}},
      {"id.null", {"The hidden directions (a basis of the null space of $\\mathbf{{C}}$), which no "
                   "measurement can see:",
                   "Ненаблюдаемые направления (базис ядра $\\mathbf{{C}}$), которые не видит ни "
                   "одно измерение:"}},
      {"id.combinations", {"The identifiable combinations of the parameters that are not "
                           "identifiable themselves:",
                           "Идентифицируемые комбинации параметров, которые сами по себе не "
                           "идентифицируемы:"}},
      {"id.conditions", {"These conclusions hold unless one of the following factors of the "
                         "constants vanishes; each lowers the rank, as shown:",
                         "Эти выводы справедливы, если не обращается в нуль ни один из следующих "
                         "множителей; каждый из них понижает ранг, как указано:"}},
      {"id.no_conditions", {"No factor of the constants lowers the rank.",
                            "Ни один множитель констант не понижает ранг."}},
      {"id.factor", {"Factor", "Множитель"}},
      {"id.rank_when_zero", {"Rank when zero", "Ранг при обращении в нуль"}},
      {"id.interest_yes", {"Every parameter of interest is identifiable.",
                           "Все оцениваемые параметры идентифицируемы."}},
      {"id.interest_no", {"Not every parameter of interest is identifiable.",
                          "Не все оцениваемые параметры идентифицируемы."}},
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
      {"id.disagrees", {"it DISAGREES with frequency separation", "он НЕ СОВПАДАЕТ с результатом частотного разделения"}},
      {"inv.values", {"Every parameter of interest becomes identifiable at ${} = {}$ (degrees): "
                      "the estimates are then invariant to the stand errors that share their "
                      "regressors elsewhere.",
                      "Все оцениваемые параметры становятся идентифицируемыми при ${} = {}$ "
                      "(в градусах): оценки тогда инвариантны относительно погрешностей стенда, "
                      "регрессоры которых в остальных случаях с ними совпадают."}},
      {"inv.none", {"No value of ${}$ makes every parameter of interest identifiable.",
                    "Ни при каком значении ${}$ не все оцениваемые параметры идентифицируемы."}},
      {"inv.generic", {"The parameters of interest are identifiable for generic ${}$.",
                       "Оцениваемые параметры идентифицируемы при ${}$ общего положения."}},
      {"inv.method",
       {"Method: if $x_p$ is hidden for generic ${0}$, it becomes identifiable at ${0}_0$ only if "
        "the rank of $\\mathbf{{C}}$ without column $p$ drops there; the candidates are the roots "
        "in $u = \\tan({0}/2)$ of a maximal minor of that matrix, and each candidate was confirmed "
        "by an exact analysis at ${0}_0$.",
        "Метод: если $x_p$ не идентифицируем при ${0}$ общего положения, он становится "
        "идентифицируемым при ${0}_0$, только если там понижается ранг матрицы $\\mathbf{{C}}$ без "
        "столбца $p$; кандидаты --- корни по $u = \\tan({0}/2)$ её максимального минора, и каждый "
        "кандидат подтверждён точным анализом при ${0}_0$."}},
      {"grid.intro",
       {"A grid program measures every combination of a set of values of each program angle. "
        "The fewest distinct values that identify everything identifiable over the continuum:",
        "Сеточная программа содержит все сочетания заданных наборов значений углов программы. "
        "Наименьшее число различных значений, при котором идентифицируемо всё, что "
        "идентифицируемо на континууме:"}},
      {"grid.minimum", {"${}$: at least ${}$ distinct values{}.", "${}$: не менее ${}$ различных значений{}."}},
      {"grid.proved", {" (proved minimal)", " (минимальность доказана)"}},
      {"grid.reason",
       {"Why no fewer: in channel {}, the terms {} carry ${}$ linearly independent functions of "
        "${}$ alone (${}$; parameters {}); values fewer than the functions cannot separate them, "
        "whatever the values.",
        "Почему не меньше: в канале {} слагаемые {} несут ${}$ линейно независимых функций "
        "только угла ${}$ (${}$; параметры {}); меньшее число значений не может их разделить "
        "ни при каком выборе значений."}},
      {"grid.constant_in", {"constant in ${}$", "не зависящие от ${}$"}},
      {"grid.in", {"in ${}$", "при ${}$"}},
      {"grid.witness", {"Enough: the exact rank is ${}$ with ${} \\in \\{{{}\\}}$ (degrees).",
                        "Достаточно: точный ранг равен ${}$ при ${} \\in \\{{{}\\}}$ (в градусах)."}},
      {"grid.joint", {"The grid of these counts together has full rank (exact, at a witness grid).",
                      "Сетка из этих чисел значений вместе имеет полный ранг (точно, на "
                      "проверочной сетке)."}},
      {"grid.joint_no", {"The grid of these counts together was NOT shown to have full rank.",
                         "Для сетки из этих чисел значений полный ранг НЕ показан."}},
      {"checks.intro",
       {"Every symbolic conclusion above was tested in floating point at the constants' values{} "
        "(seed {}): ranks by singular value decomposition after scaling each column to unit "
        "norm, with the tolerance $\\max(m,n)\\,\\varepsilon\\,\\sigma_{{\\max}}$.",
        "Каждый символьный вывод выше проверен в арифметике с плавающей точкой при значениях "
        "констант{} (зерно {}): ранги --- по сингулярному разложению после нормировки столбцов, "
        "с допуском $\\max(m,n)\\,\\varepsilon\\,\\sigma_{{\\max}}$."}},
      {"checks.fixed", {" and {}", " и {}"}},
      {"check", {"Check", "Проверка"}},
      {"result", {"Result", "Результат"}},
      {"passed", {"passed", "пройдена"}},
      {"failed", {"FAILED", "НЕ ПРОЙДЕНА"}},
      {"figures", {"Figures", "Данные"}},
      {"checks.all", {"All checks passed.", "Все проверки пройдены."}},
      {"checks.some", {"SOME CHECKS FAILED: the symbolic and numeric results disagree.",
                       "НЕКОТОРЫЕ ПРОВЕРКИ НЕ ПРОЙДЕНЫ: символьные и численные результаты расходятся."}},
      {"verdict.yes", {"Verdict: {} of {} parameters are identifiable; every parameter of interest is.",
                       "Вывод: идентифицируемы {} из {} параметров, в том числе все оцениваемые."}},
      {"verdict.no", {"Verdict: {} of {} parameters are identifiable; not every parameter of interest is.",
                      "Вывод: идентифицируемы {} из {} параметров; не все оцениваемые параметры идентифицируемы."}},
      {"explain.identifiability",
       {"\\paragraph{{What identifiability means.}} A parameter is identifiable when no two "
        "different values of it (whatever the other parameters) produce the same measurements. "
        "For a model linear in the parameters, $I = \\mathbf{{H}} x$, this holds for $x_p$ exactly "
        "when the unit vector $e_p$ lies in the row space of $\\mathbf{{H}}$; a direction $v$ with "
        "$\\mathbf{{H}} v = 0$ is hidden, and only combinations orthogonal to every hidden "
        "direction can be estimated.",
        "\\paragraph{{Что такое идентифицируемость.}} Параметр идентифицируем, если никакие два "
        "различных его значения (при любых остальных параметрах) не дают одинаковых измерений. "
        "Для модели, линейной по параметрам, $I = \\mathbf{{H}} x$, это выполнено для $x_p$ "
        "тогда и только тогда, когда единичный вектор $e_p$ лежит в пространстве строк "
        "$\\mathbf{{H}}$; направление $v$ с $\\mathbf{{H}} v = 0$ ненаблюдаемо, и оценить можно "
        "лишь комбинации, ортогональные всем ненаблюдаемым направлениям."}},
      {"explain.separation",
       {"\\paragraph{{Why frequency separation works.}} The functions $1, \\cos t, \\sin t, "
        "\\cos 2t, \\ldots$ are linearly independent, and so are their products over several "
        "angles. Two regressors that differ as functions can therefore always be told apart by "
        "some set of positions, and a regressor that is a combination of others never can: the "
        "rank of the coefficient matrix of the normal form is the rank of the model over all "
        "positions, and no integral needs to be evaluated.",
        "\\paragraph{{Почему работает частотное разделение.}} Функции $1, \\cos t, \\sin t, "
        "\\cos 2t, \\ldots$ линейно независимы, как и их произведения по нескольким углам. "
        "Поэтому регрессоры, различные как функции, всегда можно различить на некотором наборе "
        "положений, а регрессор, являющийся комбинацией других, --- никогда: ранг матрицы "
        "коэффициентов нормальной формы равен рангу модели по всем положениям, и вычислять "
        "интегралы не нужно."}},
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
        "констант общего положения; проверка тех же выводов в плавающей точке при реальных "
        "значениях констант защищает от ошибок и в файле модели, и в программе."}},
  };
  return t;
}

}  // namespace

std::string check_name(Lang lang, const std::string& name) {
  if (lang == Lang::En) return name;
  static const std::vector<std::pair<std::string, std::string>> prefixes = {
      {"generic rank", "ранг в общем положении"},
      {"identifiable parameters", "идентифицируемые параметры"},
      {"null space", "ядро"},
      {"identifiable combinations", "идентифицируемые комбинации"},
      {"condition", "условие"},
      {"invariance", "инвариантность"},
      {"grid witness", "проверочная сетка"},
      {"grid minimum", "минимум значений"},
      {"Gramian", "грамиан"},
      {"linearization", "линеаризация"}};
  for (const auto& [en, ru] : prefixes)
    if (name.compare(0, en.size(), en) == 0) return ru + name.substr(en.size());
  return name;
}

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
