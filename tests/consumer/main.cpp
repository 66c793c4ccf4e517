// The exact analysis of a model through harmonid's installed headers and libraries, with
// its numeric confirmation:
//   harmonid_consumer MODEL.yaml [RANK PARAMETERS]
// prints "rank R of P parameters" and, given the expected figures, fails unless they match
// and every numeric check passed.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include <numeric/checks.h>
#include <symbolic/analysis.h>
#include <symbolic/errors.h>
#include <symbolic/model_file.h>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: harmonid_consumer MODEL.yaml [RANK PARAMETERS]\n";
    return 2;
  }
  try {
    namespace symbolic = harmonid::symbolic;
    const symbolic::Model model = symbolic::load_model_file(argv[1]);
    const symbolic::Analysis a = symbolic::analyze(model);
    const std::size_t rank = a.identifiability.rank;
    const std::size_t parameters = model.parameters.size();
    std::cout << model.name << ": rank " << rank << " of " << parameters << " parameters\n";

    const harmonid::numeric::NumericChecks checks =
        harmonid::numeric::check_analysis(a, model.constant_values());
    std::cout << "numeric checks: " << (checks.all_passed() ? "passed" : "FAILED") << "\n";

    if (argc == 4) {
      const std::size_t want_rank = std::stoul(argv[2]);
      const std::size_t want_parameters = std::stoul(argv[3]);
      if (rank != want_rank || parameters != want_parameters) {
        std::cerr << "expected rank " << want_rank << " of " << want_parameters << "\n";
        return 1;
      }
      if (!checks.all_passed()) return 1;
    }
    return 0;
  } catch (const harmonid::InputError& e) {
    std::cerr << "input error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}
