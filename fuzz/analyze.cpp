// libFuzzer target: the whole analysis on small models generated from the input bytes.
// The bytes choose the angles (one or two program angles, perhaps a fixed one), the
// parameters and each regressor (sums of products of sin/cos of small multiples of the
// angles, phase shifts, powers, constants); the model is analyzed exactly and every
// conclusion confirmed numerically. A disagreement between the symbolic and the numeric
// results, or anything escaping but an InputError, is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "numeric/checks.h"
#include "reports/checks.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  unsigned next(unsigned range) { return i_ < n_ ? d_[i_++] % range : 0; }
  bool done() const { return i_ >= n_; }

 private:
  const uint8_t* d_;
  size_t n_;
  size_t i_ = 0;
};

std::string factor(Bytes& b, const std::vector<std::string>& angles) {
  const std::string a = angles[b.next(static_cast<unsigned>(angles.size()))];
  const std::string k = std::to_string(1 + b.next(3));
  switch (b.next(8)) {
    case 0: return "sin(" + k + "*" + a + ")";
    case 1: return "cos(" + k + "*" + a + ")";
    case 2: return "sin(" + a + " - pi/" + std::to_string(2 + b.next(4)) + ")";
    case 3: return "cos(" + a + ")^" + std::to_string(2 + b.next(2));
    case 4: return "sin(" + a + " + " + angles[b.next(static_cast<unsigned>(angles.size()))] + ")";
    case 5: return "K";
    case 6: return "L";
    default: return "(1 + K*cos(" + a + "))";
  }
}

std::string model_text(Bytes& b) {
  std::vector<std::string> angles = {"t"};
  if (b.next(2)) angles.push_back("u");
  const bool fixed = b.next(3) == 0;
  std::string text = "name: fuzz\nangles:\n  t: {}\n";
  if (angles.size() > 1) text += "  u: {}\n";
  if (fixed) {
    text += "  A: {fixed: true}\n";
    angles.push_back("A");
  }
  text += "constants:\n  K: " + std::to_string(1 + b.next(3)) + "\n  L: 1/" +
          std::to_string(2 + b.next(5)) + "\n";
  const unsigned np = 1 + b.next(5), nc = 1 + b.next(2);
  text += "parameters:\n  p: [";
  for (unsigned p = 0; p < np; ++p) text += (p ? ", p" : "p") + std::to_string(p);
  text += "]\nmeasurements:\n";
  for (unsigned c = 0; c < nc; ++c) {
    text += "  y" + std::to_string(c) + ": '0";
    for (unsigned p = 0; p < np; ++p) {
      const unsigned terms = b.next(3);
      for (unsigned t = 0; t < terms; ++t) {
        text += " + p" + std::to_string(p);
        const unsigned factors = b.next(3);
        for (unsigned f = 0; f < factors; ++f) text += "*" + factor(b, angles);
      }
    }
    text += "'\n";
  }
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace harmonid;
  if (size > 64) return 0;  // small models: the search is over structure, not size
  Bytes b(data, size);
  const std::string text = model_text(b);
  // To read a finding: HARMONID_FUZZ_PRINT=1 harmonid_fuzz_analyze CRASH-FILE
  if (std::getenv("HARMONID_FUZZ_PRINT")) std::fprintf(stderr, "%s\n", text.c_str());
  try {
    const symbolic::Model m = symbolic::load_model_text(text, "fuzz.yaml");
    symbolic::AnalysisOptions o;
    o.seed = 1 + b.next(1000);
    const symbolic::Analysis a = symbolic::analyze(m, o);
    const numeric::NumericChecks c = numeric::check_analysis(a, m.constant_values(), o.seed);
    if (!c.all_passed()) {
      std::fprintf(stderr, "symbolic and numeric results disagree on\n%s\n", text.c_str());
      for (const auto& k : c.checks)
        if (!k.passed) std::fprintf(stderr, "  %s: %s\n", k.name.c_str(), reports::check_detail(k).c_str());
      std::abort();
    }
  } catch (const InputError& e) {
    // Generated models are well formed except for a measurement with no parameter left.
    const std::string what = e.what();
    if (what.find("fuzz.yaml") != 0) std::abort();
  }
  return 0;
}
