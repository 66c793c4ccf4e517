// harmonid report MODEL [--fix ...] [--set ...] [--lang en|ru] [--explain] [--exercises]
//                 -o REPORT.pdf|REPORT.tex
//
// The derivation report: the whole chain from the measurement model to the conclusions,
// typeset, every conclusion checked numerically.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct ReportOptions {
  std::string model;
  std::vector<std::string> fix;
  std::vector<std::string> set;
  std::string lang = "en";
  bool explain = false;
  unsigned seed = 1;
  std::string output;  ///< .pdf or .tex
  /// The optimal-programs section: the criteria of its program tables, the criterion of the
  /// comparative study, the candidates' step (degrees) and the random starts.
  std::vector<std::string> criteria = {"D", "Ds"};
  std::string compare = "Ds";
  /// 0: a modest step, 2 degrees or coarser when the candidates would be too many (design's
  /// default is 1), to keep the report quick.
  double step = 0;
  int starts = 8;
  /// The programs refined off the candidates and rounded to this many degrees; 0: as found
  /// on the candidates.
  double resolution = 0.01;
  bool programs = true;
  /// The appendix of exercises with their answers, computed from the model.
  bool exercises = false;
};


void setup_report(CLI::App& app, ReportOptions& options);
int run_report(const ReportOptions& options, std::ostream& out);

}  // namespace harmonid::cli
