#include "numeric/program.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fixtures/models.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

const std::string kFile = "prog.csv";

numeric::Program parse(const std::string& text,
                       numeric::DataColumns data = numeric::DataColumns::Forbidden) {
  return numeric::parse_program_csv(text, kFile, seed_model(), data);
}

// The InputError that parsing `text` throws (fails the test when none is thrown).
InputError error_of(const std::string& text, const symbolic::Model& m = seed_model(),
                    numeric::DataColumns data = numeric::DataColumns::Forbidden) {
  try {
    numeric::parse_program_csv(text, kFile, m, data);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for:\n" << text);
  return InputError(Place{}, "");
}

void check_place(const InputError& e, int line, int column, const std::string& words) {
  INFO(e.what());
  CHECK(e.place().file == kFile);
  CHECK(e.place().line == line);
  CHECK(e.place().column == column);
  CHECK(std::string(e.what()).find(kFile + ":" + std::to_string(line)) == 0);
  CHECK(std::string(e.what()).find(words) != std::string::npos);
}

}  // namespace

TEST_CASE("program: a plain table of positions", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2\n0,0\n120,60\n240,300.5\n");
  CHECK(p.angles == std::vector<std::string>{"alpha1", "alpha2"});
  REQUIRE(p.rows.size() == 3);
  CHECK(p.rows[2].angles_deg == std::vector<double>{240, 300.5});
  CHECK(p.rows[2].line == 4);
  CHECK(p.measurements() == 3);
  CHECK(p.fixed_deg.empty());
  const auto pos = p.positions();
  REQUIRE(pos.size() == 3);
  CHECK(pos[1][1] == Approx(numeric::radians(60)));
}

TEST_CASE("program: columns in any order", "[numeric][program]") {
  const auto p = parse("alpha2,alpha1\n10,20\n");
  CHECK(p.rows[0].angles_deg == std::vector<double>{20, 10});
}

TEST_CASE("program: a UTF-8 byte-order mark", "[numeric][program]") {
  const auto p = parse(
      "\xEF\xBB\xBF"
      "alpha1,alpha2\n0,90\n");
  REQUIRE(p.rows.size() == 1);
  CHECK(p.rows[0].angles_deg == std::vector<double>{0, 90});
  check_place(error_of("\xEF\xBB\xBF"
                       "alpha1,alpha2\n0,x\n"),
              2, 3, "not a number");
}

TEST_CASE("program: CRLF line ends", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2\r\n0,90\r\n120,180\r\n");
  REQUIRE(p.rows.size() == 2);
  CHECK(p.rows[1].angles_deg == std::vector<double>{120, 180});
  check_place(error_of("alpha1,alpha2\r\n0,90\r\n120,1a\r\n"), 3, 5, "not a number: '1a'");
}

TEST_CASE("program: comments and blank lines", "[numeric][program]") {
  const auto p = parse("# a program\n\nalpha1,alpha2\n# between\n  \n0,90\n\n# end\n");
  REQUIRE(p.rows.size() == 1);
  CHECK(p.rows[0].line == 6);
  // Lines keep their numbers in messages.
  check_place(error_of("# a program\nalpha1,alpha2\n\n0,?\n"), 4, 3, "not a number");
}

TEST_CASE("program: missing cells", "[numeric][program]") {
  check_place(error_of("alpha1,alpha2\n0,0\n120\n"), 3, 4, "1 cell, but the header has 2");
  check_place(error_of("alpha1,alpha2\n0,\n"), 2, 3, "a missing value");
  check_place(error_of("alpha1,alpha2\n,0\n"), 2, 1, "a missing value");
}

TEST_CASE("program: extra cells", "[numeric][program]") {
  check_place(error_of("alpha1,alpha2\n0,0,5\n"), 2, 5, "3 cells, but the header has 2");
}

TEST_CASE("program: non-numeric cells", "[numeric][program]") {
  check_place(error_of("alpha1,alpha2\n0,abc\n"), 2, 3, "not a number: 'abc'");
  check_place(error_of("alpha1,alpha2\n0,nan\n"), 2, 3, "not a number");
  check_place(error_of("alpha1,alpha2\n0,inf\n"), 2, 3, "not a number");
  check_place(error_of("alpha1,alpha2\n0x10,0\n"), 2, 1, "not a number");
  check_place(error_of("alpha1,alpha2\n0,1e999\n"), 2, 3, "not a number");
  check_place(error_of("alpha1,alpha2\n0,12 deg\n"), 2, 3, "not a number");
}

TEST_CASE("program: unknown, duplicate and empty columns", "[numeric][program]") {
  check_place(error_of("alpha1,alpha2,beta\n0,0,0\n"), 1, 15, "unknown column 'beta'");
  check_place(error_of("alpha1,alpha2,alpha1\n"), 1, 15, "appears twice");
  check_place(error_of("alpha1,,alpha2\n"), 1, 8, "empty column name");
  // A measurement channel is data, not a position.
  check_place(error_of("alpha1,alpha2,I_Y\n0,0,1\n"), 1, 15, "measurement channel");
}

TEST_CASE("program: a missing angle column", "[numeric][program]") {
  const InputError e = error_of("alpha1\n0\n");
  check_place(e, 1, 0, "no column for the program angle 'alpha2'");
}

TEST_CASE("program: empty programs", "[numeric][program]") {
  check_place(error_of(""), 1, 0, "empty");
  check_place(error_of("# nothing but a comment\n\n"), 2, 0, "empty");
  check_place(error_of("alpha1,alpha2\n"), 1, 0, "no positions");
  check_place(error_of("alpha1,alpha2\n# no rows\n"), 2, 0, "no positions");
}

TEST_CASE("program: an angle outside the model's range", "[numeric][program]") {
  check_place(error_of("alpha1,alpha2\n0,400\n"), 2, 3, "outside the stand's range [0, 360]");
  check_place(error_of("alpha1,alpha2\n-10,0\n"), 2, 1, "outside the stand's range");
  const symbolic::Model m = symbolic::load_model_text(
      "name: tilt\nangles:\n  t: {range: [-30, 30]}\nparameters:\n  p: [a, b]\n"
      "measurements:\n  y: a + b*sin(t)\n",
      "tilt.yaml");
  CHECK(numeric::parse_program_csv("t\n-30\n30\n", kFile, m).rows.size() == 2);
  check_place(error_of("t\n0\n45\n", m), 3, 1, "t = 45 deg is outside the stand's range [-30, 30]");
}

TEST_CASE("program: a fixed angle column", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2,A\n0,0,90\n120,0,90.0\n");
  CHECK(p.fixed_deg == std::map<std::string, double>{{"A", 90}});
  CHECK(p.rows.size() == 2);
  check_place(error_of("alpha1,alpha2,A\n0,0,90\n120,0,45\n"), 3, 7,
              "the fixed angle A changes from 90 (line 2) to 45");
  check_place(error_of("alpha1,alpha2,A\n0,0,400\n"), 2, 5, "outside the stand's range");
}

TEST_CASE("program: the repeat column", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2,repeat\n0,0,3\n120,0,1\n0,0,2\n");
  CHECK(p.rows[0].repeat == 3);
  CHECK(p.measurements() == 6);
  CHECK(p.positions().size() == 6);
  std::vector<double> w;
  const auto d = p.distinct_positions(&w);
  CHECK(d.size() == 2);
  CHECK(w == std::vector<double>{5, 1});
  for (const std::string bad : {"0", "-1", "2.5", "x", "9999999"})
    check_place(error_of("alpha1,alpha2,repeat\n0,0," + bad + "\n"), 2, 5,
                "repeat must be a positive integer");
}

TEST_CASE("program: quoted cells", "[numeric][program]") {
  const auto p = parse("\"alpha1\",alpha2\n\"120\",0\n");
  CHECK(p.rows[0].angles_deg == std::vector<double>{120, 0});
  check_place(error_of("alpha1,alpha2\n0,\"90\n"), 2, 3, "unterminated");
}

TEST_CASE("program: data columns", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2,I_Y\n0,0,1.5\n", numeric::DataColumns::Optional);
  CHECK(p.channels == std::vector<std::string>{"I_Y"});
  CHECK(p.rows[0].data == std::vector<double>{1.5});
  check_place(error_of("alpha1,alpha2\n0,0\n", seed_model(), numeric::DataColumns::Required), 1, 0,
              "no column for the channel 'I_Y'");
}

TEST_CASE("program: written and read back", "[numeric][program]") {
  const auto p = parse("alpha1,alpha2,A,repeat\n0,45.25,90,2\n120,0,90,1\n");
  const auto q = numeric::parse_program_csv(numeric::program_csv(p), kFile, seed_model());
  REQUIRE(q.rows.size() == 2);
  CHECK(q.rows[0].angles_deg == p.rows[0].angles_deg);
  CHECK(q.rows[0].repeat == 2);
  CHECK(q.fixed_deg == p.fixed_deg);
}

TEST_CASE("program: files", "[numeric][program]") {
  const std::string shipped = std::string(HARMONID_TEST_MODELS) + "/programs/dtg-3x6.csv";
  const auto p = numeric::read_program_csv(shipped, seed_model());
  CHECK(p.rows.size() == 18);
  CHECK(p.file == shipped);
  try {
    numeric::read_program_csv("/nonexistent/p.csv", seed_model());
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.place().file == "/nonexistent/p.csv");
    CHECK(std::string(e.what()).find("cannot open") != std::string::npos);
  }
}

}  // namespace HARMONID_TEST_UNIT
