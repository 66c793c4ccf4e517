#include "numeric/truth.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "symbolic/errors.h"
#include "symbolic/expression.h"

namespace harmonid::numeric {

namespace {

constexpr std::size_t kMaxTruthBytes = 16u << 20;

Place at(const std::string& file, const YAML::Node& n, const std::string& key) {
  const YAML::Mark mk = n.Mark();
  const bool known = mk.line >= 0 && !mk.is_null();
  return Place{file, key, known ? mk.line + 1 : 0, known ? mk.column + 1 : 0};
}

// `owner` is the node to point at when `n` is empty (yaml-cpp places an empty value after it).
double number(const std::string& file, const YAML::Node& n, const YAML::Node& owner,
              const std::string& key) {
  if (!n.IsDefined() || n.IsNull())
    throw InputError(at(file, owner, key), "expected a number, found none");
  if (!n.IsScalar()) throw InputError(at(file, n, key), "expected a number, not a list or mapping");
  const std::string text = n.Scalar();
  double v = NAN;
  try {
    const symbolic::Value val = symbolic::evaluate_expression(text, {});
    if (val.is_scalar()) {
      const GiNaC::ex e = GiNaC::evalf(val.entries[0]);
      if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real())
        v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    }
  } catch (const ExpressionError& e) {
    throw InputError(at(file, n, key), "'" + text + "' is not a number: " + e.what());
  }
  if (!std::isfinite(v))
    throw InputError(at(file, n, key), "'" + text + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<std::string> Truth::defaulted(const symbolic::Model& m) const {
  std::vector<std::string> out;
  for (std::size_t q = 0; q < given.size(); ++q)
    if (!given[q]) out.push_back(m.parameters[q].name);
  return out;
}

Truth parse_truth(const std::string& text, const std::string& file, const symbolic::Model& model) {
  Truth t;
  t.file = file;
  t.values.assign(model.parameters.size(), 0.0);
  t.given.assign(model.parameters.size(), false);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    const bool known = !e.mark.is_null();
    throw InputError(Place{file, "", known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0},
                     "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(Place{file, "", 0, 0}, std::string("cannot read YAML: ") + e.what());
  }
  if (!root.IsMap())
    throw InputError(at(file, root, ""),
                     "a truth file is a YAML mapping of parameter names to true values");
  std::vector<std::string> where(model.parameters.size());  // key that gave each value
  auto assign = [&](std::size_t q, double v, const YAML::Node& n, const std::string& key) {
    if (t.given[q])
      throw InputError(at(file, n, key), "'" + model.parameters[q].name +
                                             "' is given twice (also by '" + where[q] + "')");
    t.values[q] = v;
    t.given[q] = true;
    where[q] = key;
  };
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!it->first.IsScalar())
      throw InputError(at(file, it->first, ""), "a key must be a parameter name");
    const std::string key = it->first.Scalar();
    if (const auto q = model.find_parameter(key)) {
      assign(*q, number(file, it->second, it->first, key), it->first, key);
      continue;
    }
    const symbolic::Group* group = nullptr;
    for (const auto& g : model.groups)
      if (g.name == key) group = &g;
    if (!group) {
      std::string names;
      for (const auto& p : model.parameters) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError(at(file, it->first, key), "'" + key + "' is not a parameter or group of " +
                                                     model.name + " (parameters: " + names + ")");
    }
    const YAML::Node list = it->second;
    if (!list.IsSequence() || list.size() != group->members.size())
      throw InputError(at(file, list, key), "the group '" + key + "' takes a list of " +
                                                std::to_string(group->members.size()) +
                                                " values, one per member");
    for (std::size_t i = 0; i < group->members.size(); ++i) {
      const std::string path = key + "[" + std::to_string(i) + "]";
      assign(group->members[i], number(file, list[i], list[i], path), list[i], path);
    }
  }
  return t;
}

std::string truth_file_beside(const std::string& model_file) {
  namespace fs = std::filesystem;
  if (model_file.empty()) return "";
  const fs::path p(model_file);
  const fs::path truth = p.parent_path() / "truth" / (p.stem().string() + ".yaml");
  std::error_code ec;
  return fs::is_regular_file(truth, ec) ? truth.string() : std::string();
}

Truth read_truth_file(const std::string& path, const symbolic::Model& model) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(Place{path, "", 0, 0}, "is a directory, not a truth file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Place{path, "", 0, 0}, "cannot open the truth file");
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxTruthBytes)
      throw InputError(Place{path, "", 0, 0}, "the truth file is larger than 16 MiB");
  }
  if (in.bad()) throw InputError(Place{path, "", 0, 0}, "cannot read the truth file");
  return parse_truth(text, path, model);
}

}  // namespace harmonid::numeric
