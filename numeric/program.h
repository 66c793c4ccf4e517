// Measurement programs (docs/cli.md, "Program CSV files"): a CSV table with a header; columns
// named after program angles hold degrees, a column named after a fixed angle may hold its
// (constant) value, an optional `repeat` column (a positive integer, default 1) says how
// many times a position is measured, and for measured data one more column per channel.
//
// Readers accept a UTF-8 byte-order mark, CRLF line ends, blank lines and comment lines
// starting with '#'; every other irregularity (unknown or duplicate column, missing or
// extra cell, non-numeric cell, an angle outside the model's range, a fixed angle that
// changes between rows) is an InputError naming the file, line and column.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numeric/evaluator.h"
#include "symbolic/model.h"

namespace harmonid::numeric {

struct ProgramRow {
  std::vector<double> angles_deg;        ///< per program angle, in Model::program_angles order
  int repeat = 1;
  std::vector<double> data;              ///< per data column of the file (Program::channels)
  int line = 0;                          ///< where it was written
};

struct Program {
  std::string file;
  std::vector<std::string> angles;       ///< program angle names, model order
  std::map<std::string, double> fixed_deg;  ///< fixed angles given in the file
  std::vector<ProgramRow> rows;
  std::vector<std::string> channels;     ///< data columns present, in the order of
                                         ///< Model::written_channels (whatever the file's)

  /// Number of measurements: the sum of the repeats.
  std::size_t measurements() const;
  /// The positions in radians, one per measurement (repeats expanded).
  std::vector<Position> positions() const;
  /// The distinct positions in radians with their repeat counts as weights.
  std::vector<Position> distinct_positions(std::vector<double>* weights = nullptr) const;
};

enum class DataColumns { Forbidden, Optional, Required };

/// Reads a program CSV for `model`. Data columns are named after the channels a position
/// measures (Model::written_channels: for a model with mountings W_X, whose value at a row
/// is that of its mounting's copy). With DataColumns::Required every such channel must have
/// a column (for `estimate`).
Program read_program_csv(const std::string& path, const symbolic::Model& model,
                         DataColumns data = DataColumns::Forbidden);
Program parse_program_csv(const std::string& text, const std::string& file,
                          const symbolic::Model& model, DataColumns data = DataColumns::Forbidden);

/// The CSV text of a program (angles in degrees, %.10g; `repeat` only when some row repeats).
std::string program_csv(const Program& p, bool with_data = false);

}  // namespace harmonid::numeric
