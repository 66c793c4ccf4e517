#include "symbolic/model.h"

#include <cmath>
#include <stdexcept>

namespace harmonid::symbolic {

namespace {
template <class T>
std::optional<std::size_t> find_by_name(const std::vector<T>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].name == name) return i;
  return std::nullopt;
}
}  // namespace

std::optional<std::size_t> Model::find_angle(const std::string& n) const {
  return find_by_name(angles, n);
}
std::optional<std::size_t> Model::find_constant(const std::string& n) const {
  return find_by_name(constants, n);
}
std::optional<std::size_t> Model::find_parameter(const std::string& n) const {
  return find_by_name(parameters, n);
}

std::vector<std::size_t> Model::program_angles() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < angles.size(); ++i)
    if (!angles[i].fixed) out.push_back(i);
  return out;
}

std::optional<std::size_t> Angle::value_index(double degrees) const {
  for (std::size_t i = 0; i < values_deg.size(); ++i) {
    const double d = std::remainder(degrees - values_deg[i], 360.0);
    if (std::fabs(d) < 1e-9) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Model::discrete_angle() const {
  for (std::size_t i = 0; i < angles.size(); ++i)
    if (angles[i].discrete()) return i;
  return std::nullopt;
}

std::size_t Model::channels_per_position() const {
  const auto d = discrete_angle();
  return d ? channels.size() / angles[*d].values_deg.size() : channels.size();
}

bool Model::measures_at(std::size_t c, double degrees) const {
  const auto& m = channels[c].mounting;
  if (!m) return true;
  const auto i = angles[m->angle].value_index(degrees);
  return i && *i == m->value;
}

std::vector<std::string> Model::written_channels() const {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < channels_per_position(); ++c)
    out.push_back(channels[c].mounting ? channels[c].base : channels[c].name);
  return out;
}

std::size_t Model::channel_copy(std::size_t w, double degrees) const {
  const std::size_t n = channels_per_position();
  if (w >= n) throw std::invalid_argument("no written channel " + std::to_string(w));
  const auto d = discrete_angle();
  if (!d) return w;
  const auto i = angles[*d].value_index(degrees);
  if (!i)
    throw std::invalid_argument(angles[*d].name + " = " + std::to_string(degrees) + " deg is not one of its values");
  // The copies come value by value, each value's in the order written (the loader's
  // expand_mountings).
  const std::size_t c = *i * n + w;
  if (!channels[c].mounting || channels[c].mounting->value != *i || channels[c].base != channels[w].base)
    throw std::logic_error("the mounting copies of " + name + " are not value by value");
  return c;
}

void Model::check_overrides(const std::map<std::string, double>& overrides) const {
  for (const auto& [n, v] : overrides)
    if (!find_constant(n))
      throw InputError(Place{file, "--set " + n, 0, 0}, "'" + n + "' is not a constant of the model " + name);
}

std::map<std::string, double> Model::constant_values(
    const std::map<std::string, double>& overrides) const {
  // Substitute until no constant symbol is left; the loader rejected cycles, so at most
  // constants.size() rounds are needed.
  GiNaC::exmap known;
  for (const auto& c : constants) {
    auto o = overrides.find(c.name);
    if (o != overrides.end()) known[c.symbol] = GiNaC::numeric(o->second);
  }
  std::map<std::string, double> out;
  for (const auto& c : constants) {
    if (known.count(c.symbol)) continue;
    if (c.value_text.empty())
      throw InputError(Place{file, "constants." + c.name, 0, 0},
                       "the constant '" + c.name + "' has no value (give one, or --set " + c.name +
                           "=...)");
  }
  for (const auto& c : constants) {
    GiNaC::ex v = known.count(c.symbol) ? known[c.symbol] : c.value;
    for (std::size_t round = 0; round <= constants.size(); ++round) {
      GiNaC::ex next = v;
      for (const auto& d : constants)
        if (next.has(d.symbol)) next = next.subs(d.symbol == (known.count(d.symbol) ? known[d.symbol] : d.value));
      if (next.is_equal(v)) break;
      v = next;
    }
    GiNaC::ex num;
    try {
      num = GiNaC::evalf(v);
    } catch (const std::exception& e) {
      throw InputError(Place{file, "constants." + c.name, 0, 0},
                       std::string("cannot evaluate the value: ") + e.what());
    }
    double d = NAN;
    if (GiNaC::is_a<GiNaC::numeric>(num) && GiNaC::ex_to<GiNaC::numeric>(num).is_real())
      d = GiNaC::ex_to<GiNaC::numeric>(num).to_double();
    if (!std::isfinite(d))
      throw InputError(Place{file, "constants." + c.name, 0, 0},
                       "the value of '" + c.name + "' is not a finite real number");
    out[c.name] = d;
  }
  return out;
}

}  // namespace harmonid::symbolic
