#include "cli/common.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "symbolic/errors.h"
#include "symbolic/expression.h"
#include "symbolic/model_file.h"

#ifndef HARMONID_MODELS_DIR
#define HARMONID_MODELS_DIR "models"
#endif

namespace harmonid::cli {

namespace fs = std::filesystem;

std::string models_directory() {
  if (const char* env = std::getenv("HARMONID_MODELS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "harmonid" / "models";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return HARMONID_MODELS_DIR;
}

std::string resolve_model(const std::string& model) {
  return symbolic::resolve_model_file(model, models_directory());
}

symbolic::Limits& model_limits() {
  static symbolic::Limits limits;
  return limits;
}

void add_limit_options(CLI::App& app) {
  symbolic::Limits& l = model_limits();
  const auto positive = CLI::PositiveNumber;
  app.fallthrough();
  app.add_option("--max-exponent", l.max_exponent, "Largest |n| of a power x^n in a model")
      ->check(positive)->capture_default_str();
  app.add_option("--max-harmonic", l.max_harmonic, "Largest harmonic k of cos(k t) a regressor may reach")
      ->check(positive)->capture_default_str();
  app.add_option("--max-terms", l.max_terms, "Most terms of a measurement multiplied out")
      ->check(positive)->capture_default_str();
  app.add_option("--max-parameters", l.max_parameters, "Most parameters of a model")
      ->check(positive)->capture_default_str();
  app.add_option("--max-depth", l.max_depth, "Deepest nesting of an expression")
      ->check(positive)->capture_default_str();
  app.add_option("--max-length", l.max_length, "Most characters of an expression")
      ->check(positive)->capture_default_str();
}

symbolic::Model load_model(const std::string& model) {
  return symbolic::load_model_file(resolve_model(model), model_limits());
}

std::map<std::string, double> parse_assignments(const std::vector<std::string>& items,
                                                const std::string& option) {
  std::map<std::string, double> out;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    const Place place{"", option + " " + item, 0, 0};
    if (eq == std::string::npos || eq == 0)
      throw InputError(place, "expected NAME=VALUE");
    const std::string name = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    double v = NAN;
    try {
      const symbolic::Value val = symbolic::evaluate_expression(text, {});
      const GiNaC::ex e = GiNaC::evalf(val.entries[0]);
      if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real())
        v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    } catch (const ExpressionError& e) {
      throw InputError(place, std::string("the value is not a number: ") + e.what());
    }
    if (!std::isfinite(v)) throw InputError(place, "the value is not a finite number");
    if (out.count(name)) throw InputError(place, "'" + name + "' is given twice");
    out[name] = v;
  }
  return out;
}

void add_model_options(CLI::App* cmd, std::vector<std::string>& fix, std::vector<std::string>& set,
                       unsigned& seed) {
  cmd->add_option("--fix", fix, "Give a fixed angle a value in degrees: NAME=DEG")->allow_extra_args(false);
  cmd->add_option("--set", set, "Override a constant's value: NAME=VALUE")->allow_extra_args(false);
  cmd->add_option("--seed", seed, "Seed of the random witness points and numeric checks");
}

}  // namespace harmonid::cli
