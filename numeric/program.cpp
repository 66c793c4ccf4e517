#include "numeric/program.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <set>
#include <sstream>

#include "symbolic/errors.h"
#include "symbolic/plural.h"

namespace harmonid::numeric {

namespace {

constexpr std::size_t kMaxProgramBytes = 64u << 20;
constexpr std::size_t kMaxRows = 1000000;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

// Splits one CSV line; double-quoted fields may hold commas. Records the 1-based column
// (character position) of each field for messages.
std::vector<std::string> split(const std::string& line, std::vector<int>& columns, const Place& at) {
  std::vector<std::string> out;
  columns.clear();
  std::string cur;
  bool quoted = false;
  int start = 1;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cur));
      columns.push_back(start);
      cur.clear();
      start = static_cast<int>(i) + 2;
    } else {
      cur += c;
    }
  }
  if (quoted) {
    Place p = at;
    p.column = start;
    throw InputError(p, "unterminated quoted field");
  }
  out.push_back(trim(cur));
  columns.push_back(start);
  return out;
}

bool parse_double(const std::string& s, double& v) {
  // Decimal numbers only: strtod would also take hexadecimal ("0x1p3"), "nan" and "inf".
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && errno == 0 && std::isfinite(v);
}

}  // namespace

std::size_t Program::measurements() const {
  std::size_t n = 0;
  for (const auto& r : rows) n += static_cast<std::size_t>(r.repeat);
  return n;
}

std::vector<Position> Program::positions() const {
  std::vector<Position> out;
  for (const auto& r : rows) {
    Position p;
    for (double d : r.angles_deg) p.push_back(radians(d));
    for (int k = 0; k < r.repeat; ++k) out.push_back(p);
  }
  return out;
}

std::vector<Position> Program::distinct_positions(std::vector<double>* weights) const {
  std::vector<Position> out;
  std::map<std::vector<double>, std::size_t> index;
  if (weights) weights->clear();
  for (const auto& r : rows) {
    auto it = index.find(r.angles_deg);
    if (it == index.end()) {
      index.emplace(r.angles_deg, out.size());
      Position p;
      for (double d : r.angles_deg) p.push_back(radians(d));
      out.push_back(p);
      if (weights) weights->push_back(r.repeat);
    } else if (weights) {
      (*weights)[it->second] += r.repeat;
    }
  }
  return out;
}

Program parse_program_csv(const std::string& text_in, const std::string& file,
                          const symbolic::Model& model, DataColumns data) {
  Program prog;
  prog.file = file;
  std::string text = text_in;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF)
    text = text.substr(3);
  const auto program_angles = model.program_angles();
  for (std::size_t j : program_angles) prog.angles.push_back(model.angles[j].name);
  const std::vector<std::string> channels = model.written_channels();
  std::vector<std::size_t> data_slot(channels.size());  // channel -> index into row.data

  enum Kind { kAngle, kFixed, kRepeat, kChannel };
  struct Column {
    Kind kind;
    std::size_t index;
  };
  std::vector<Column> header;
  std::vector<int> header_columns;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool have_header = false;
  std::map<std::string, std::pair<double, int>> fixed_seen;  // value, line
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    Place at{file, "", lineno, 0};
    std::vector<int> cols;
    const std::vector<std::string> cells = split(line, cols, at);
    if (!have_header) {
      have_header = true;
      header_columns = cols;
      std::set<std::string> seen;
      std::set<std::size_t> angles_present;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        Place p = at;
        p.column = cols[i];
        const std::string& name = cells[i];
        if (name.empty()) throw InputError(p, "an empty column name in the header");
        if (!seen.insert(name).second) throw InputError(p, "the column '" + name + "' appears twice");
        if (name == "repeat") {
          header.push_back({kRepeat, 0});
          continue;
        }
        bool found = false;
        for (std::size_t k = 0; k < program_angles.size(); ++k)
          if (model.angles[program_angles[k]].name == name) {
            header.push_back({kAngle, k});
            angles_present.insert(k);
            found = true;
          }
        if (auto a = model.find_angle(name); a && model.angles[*a].fixed) {
          header.push_back({kFixed, *a});
          found = true;
        }
        if (!found) {
          for (std::size_t c = 0; c < channels.size(); ++c)
            if (channels[c] == name) {
              if (data == DataColumns::Forbidden)
                throw InputError(p, "'" + name + "' is a measurement channel: a program holds positions only");
              header.push_back({kChannel, c});
              found = true;
            }
        }
        if (!found) {
          std::string expected;
          for (const auto& a : model.angles) expected += (expected.empty() ? "" : ", ") + a.name;
          std::string written;
          if (data != DataColumns::Forbidden)
            for (const auto& c : channels) written += (written.empty() ? "" : ", ") + c;
          throw InputError(p, "unknown column '" + name + "' (angles of " + model.name + ": " +
                                  expected + "; or repeat" +
                                  (data == DataColumns::Forbidden ? "" : ", or a channel: " + written) + ")");
        }
      }
      // The data in the order of the model's channels, whatever the file's.
      for (std::size_t c = 0; c < channels.size(); ++c)
        for (const Column& col : header)
          if (col.kind == kChannel && col.index == c) {
            data_slot[c] = prog.channels.size();
            prog.channels.push_back(channels[c]);
          }
      for (std::size_t k = 0; k < program_angles.size(); ++k)
        if (!angles_present.count(k))
          throw InputError(at, "the header has no column for the program angle '" +
                                   model.angles[program_angles[k]].name + "'");
      if (data == DataColumns::Required)
        for (const auto& ch : channels)
          if (std::find(prog.channels.begin(), prog.channels.end(), ch) == prog.channels.end())
            throw InputError(at, "the header has no column for the channel '" + ch + "'");
      continue;
    }
    if (cells.size() != header.size()) {
      // Point at the first extra cell, or just past the end of a short line.
      Place p = at;
      p.column = cells.size() > header.size() ? cols[header.size()]
                                              : static_cast<int>(line.size()) + 1;
      throw InputError(p, fmt::format("{}, but the header has {}", count_en(cells.size(), "cell", "cells"),
                                      count_en(header.size(), "column", "columns")));
    }
    if (prog.rows.size() >= kMaxRows) throw InputError(at, "more than 1000000 rows");
    ProgramRow row;
    row.line = lineno;
    row.angles_deg.assign(program_angles.size(), 0.0);
    row.data.assign(prog.channels.size(), 0.0);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      Place p = at;
      p.column = cols[i];
      const Column& c = header[i];
      if (cells[i].empty()) throw InputError(p, "a missing value");
      if (c.kind == kRepeat) {
        char* end = nullptr;
        errno = 0;
        const long r = std::strtol(cells[i].c_str(), &end, 10);
        if (!end || *end != '\0' || errno != 0 || r < 1 || r > 1000000)
          throw InputError(p, "repeat must be a positive integer, not '" + cells[i] + "'");
        row.repeat = static_cast<int>(r);
        continue;
      }
      double v;
      if (!parse_double(cells[i], v)) throw InputError(p, "not a number: '" + cells[i] + "'");
      if (c.kind == kAngle) {
        const auto& a = model.angles[program_angles[c.index]];
        if (v < a.min_deg - 1e-9 || v > a.max_deg + 1e-9)
          throw InputError(p, fmt::format("{} = {} deg is outside the stand's range [{}, {}]", a.name,
                                          cells[i], a.min_deg, a.max_deg));
        if (a.discrete() && !a.value_index(v)) {
          std::string allowed;
          for (double d : a.values_deg) allowed += fmt::format("{}{:g}", allowed.empty() ? "" : ", ", d);
          throw InputError(p, fmt::format("{} = {} deg is not one of its values ({})", a.name, cells[i], allowed));
        }
        row.angles_deg[c.index] = v;
      } else if (c.kind == kFixed) {
        const auto& a = model.angles[c.index];
        const std::string& name = a.name;
        if (v < a.min_deg - 1e-9 || v > a.max_deg + 1e-9)
          throw InputError(p, fmt::format("{} = {} deg is outside the stand's range [{}, {}]", name,
                                          cells[i], a.min_deg, a.max_deg));
        auto it = fixed_seen.find(name);
        if (it == fixed_seen.end())
          fixed_seen[name] = {v, lineno};
        else if (it->second.first != v)
          throw InputError(p, fmt::format("the fixed angle {} changes from {} (line {}) to {}", name,
                                          it->second.first, it->second.second, cells[i]));
      } else {
        row.data[data_slot[c.index]] = v;
      }
    }
    prog.rows.push_back(std::move(row));
  }
  // An empty file is reported at its line 1; a file without positions at its last line.
  if (!have_header)
    throw InputError(Place{file, "", std::max(lineno, 1), 0}, "the program is empty (no header)");
  if (prog.rows.empty())
    throw InputError(Place{file, "", std::max(lineno, 1), 0}, "the program has no positions");
  for (const auto& [name, v] : fixed_seen) prog.fixed_deg[name] = v.first;
  (void)header_columns;
  return prog;
}

Program read_program_csv(const std::string& path, const symbolic::Model& model, DataColumns data) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Place{path, "", 0, 0}, "cannot open the program file");
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxProgramBytes) throw InputError(Place{path, "", 0, 0}, "the program file is larger than 64 MiB");
  }
  return parse_program_csv(text, path, model, data);
}

std::string program_csv(const Program& p, bool with_data) {
  bool repeats = false;
  for (const auto& r : p.rows) repeats = repeats || r.repeat != 1;
  std::string out;
  for (std::size_t j = 0; j < p.angles.size(); ++j) out += (j ? "," : "") + p.angles[j];
  for (const auto& [name, v] : p.fixed_deg) out += "," + name;
  if (repeats) out += ",repeat";
  if (with_data)
    for (const auto& c : p.channels) out += "," + c;
  out += "\n";
  for (const auto& r : p.rows) {
    std::string line;
    for (std::size_t j = 0; j < r.angles_deg.size(); ++j)
      line += (j ? "," : "") + fmt::format("{:.10g}", r.angles_deg[j] == 0 ? 0.0 : r.angles_deg[j]);
    for (const auto& [name, v] : p.fixed_deg) line += fmt::format(",{:.10g}", v);
    if (repeats) line += fmt::format(",{}", r.repeat);
    if (with_data)
      for (double d : r.data) line += fmt::format(",{:.17g}", d);
    out += line + "\n";
  }
  return out;
}

}  // namespace harmonid::numeric
