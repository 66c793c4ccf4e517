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

// One line of at most kMaxMessage bytes (a hostile expression quoted whole could be
// megabytes), not cut inside a UTF-8 character.
static std::string one_line(std::string s) {
  constexpr std::size_t kMaxMessage = 4096;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.size() > kMaxMessage) {
    std::size_t cut = kMaxMessage - 4;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s = s.substr(0, cut) + " ...";
  }
  return s;
}

InputError::InputError(Place place, const std::string& what)
    : std::runtime_error(one_line(place.str().empty() ? what : place.str() + ": " + what)),
      place_(std::move(place)),
      detail_(what) {}

}  // namespace harmonid
