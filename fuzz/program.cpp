// libFuzzer target: the program and data CSV reader, on the seed model. Any input must
// give a program whose angles lie in the stand's range, or an InputError naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "numeric/program.h"
#include "symbolic/model_file.h"

namespace {

const harmonid::symbolic::Model& seed() {
  static const harmonid::symbolic::Model m =
      harmonid::symbolic::load_model_file(HARMONID_FUZZ_MODELS "/dtg-horizontal-stand.yaml");
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace harmonid::numeric;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const DataColumns d : {DataColumns::Forbidden, DataColumns::Optional, DataColumns::Required}) {
    try {
      const Program p = parse_program_csv(text, "fuzz.csv", seed(), d);
      if (p.rows.empty()) std::abort();
      for (const Position& x : p.positions())
        for (double v : x)
          if (!std::isfinite(v)) std::abort();
      // What is written reads back the same.
      const Program q = parse_program_csv(program_csv(p, d != DataColumns::Forbidden), "again.csv",
                                          seed(), d);
      if (q.rows.size() != p.rows.size() || q.measurements() != p.measurements()) std::abort();
    } catch (const harmonid::InputError& e) {
      const std::string what = e.what();
      if (what.rfind("fuzz.csv", 0) != 0 || what.find('\n') != std::string::npos) std::abort();
    }
  }
  return 0;
}
