#include "symbolic/errors.h"

namespace harmonid {

std::string Place::str() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  if (!key_path.empty()) s += (s.empty() ? "" : ": ") + key_path;
  return s;
}

static std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

InputError::InputError(Place place, const std::string& what)
    : std::runtime_error(one_line(place.str().empty() ? what : place.str() + ": " + what)),
      place_(std::move(place)),
      detail_(what) {}

}  // namespace harmonid
