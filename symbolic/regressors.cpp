#include "symbolic/regressors.h"

#include <sstream>

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

class Splitter {
 public:
  Splitter(const Model& m, const Channel& ch) : model_(m), channel_(ch) {
    for (const auto& p : m.parameters) params_.push_back(p.symbol);
  }

  // Adds one expanded term to the regressors or to the known term.
  void term(const ex& t, std::vector<ex>& coef, ex& known) {
    int found = -1;
    ex rest = 1;
    std::vector<ex> param_factors;
    const bool is_mul = GiNaC::is_a<GiNaC::mul>(t);
    const std::size_t n = is_mul ? t.nops() : 1;
    for (std::size_t i = 0; i < n; ++i) {
      const ex f = is_mul ? t.op(i) : t;
      const int p = parameter_index(f);
      if (p >= 0) {
        param_factors.push_back(f);
        if (found >= 0) nonlinear(found, GiNaC::mul(param_factors));
        found = p;
        continue;
      }
      if (has_parameter(f)) nonlinear(first_parameter(f), f);
      rest *= f;
    }
    if (found < 0)
      known += t;
    else
      coef[found] += rest;
  }

  [[noreturn]] void nonlinear(int p, const ex& offending) const {
    throw InputError(place(), model_.parameters[p].name + " enters non-linearly: " +
                                  text_of(offending));
  }

  Place place() const {
    return Place{model_.file, "measurements." + channel_.name, channel_.line, channel_.column};
  }

 private:
  const Model& model_;
  const Channel& channel_;
  std::vector<ex> params_;

  int parameter_index(const ex& f) const {
    for (std::size_t i = 0; i < params_.size(); ++i)
      if (f.is_equal(params_[i])) return static_cast<int>(i);
    return -1;
  }
  bool has_parameter(const ex& f) const { return first_parameter(f) >= 0; }
  int first_parameter(const ex& f) const {
    for (std::size_t i = 0; i < params_.size(); ++i)
      if (f.has(params_[i])) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace

Regressors extract_regressors(const Model& model, const Limits& limits) {
  Regressors out;
  for (const auto& a : model.angles) {
    out.angles.push_back(a.symbol);
    out.angle_names.push_back(a.name);
  }
  for (const auto& ch : model.channels) {
    Splitter split(model, ch);
    ChannelRegressors cr;
    cr.regressor.assign(model.parameters.size(), 0);
    cr.known = 0;
    ex e;
    try {
      e = ch.expression.expand();
    } catch (const std::exception& err) {
      throw InputError(split.place(), std::string("cannot expand the measurement: ") + err.what());
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) split.term(e.op(i), cr.regressor, cr.known);
    } else if (!e.is_zero()) {
      split.term(e, cr.regressor, cr.known);
    }
    for (std::size_t p = 0; p < model.parameters.size(); ++p) {
      try {
        cr.form.push_back(to_trig_poly(cr.regressor[p], out.angles, out.angle_names, limits));
      } catch (const NotTrigonometric& err) {
        throw InputError(split.place(),
                         "the regressor of " + model.parameters[p].name + " " + err.what());
      }
    }
    try {
      cr.known_form = to_trig_poly(cr.known, out.angles, out.angle_names, limits);
    } catch (const NotTrigonometric& err) {
      throw InputError(split.place(), std::string("the known term ") + err.what());
    }
    out.channels.push_back(std::move(cr));
  }
  return out;
}

}  // namespace harmonid::symbolic
