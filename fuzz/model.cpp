// libFuzzer target: the model loader, YAML and expressions together. Any input must load
// or be refused with an InputError of one line naming the file; nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "symbolic/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  harmonid::symbolic::Limits limits;  // the defaults: what a user gets
  try {
    const harmonid::symbolic::Model m =
        harmonid::symbolic::load_model_text(text, "fuzz.yaml", limits);
    if (m.channels.empty() || m.parameters.empty() || m.angles.empty()) std::abort();
  } catch (const harmonid::InputError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.yaml", 0) != 0 || what.find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
