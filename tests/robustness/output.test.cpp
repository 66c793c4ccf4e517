// No lost output: a run that fails, for bad input, a TeX failure, a target that cannot be
// written or a full disk, leaves the previous file as it was and no temporary file behind.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "fixtures/command.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::testing;
namespace fs = std::filesystem;

namespace {

const std::string kOld = "the previous output, to be kept\n";

// The target holds the previous output, and the directory nothing else but `keep`.
void expect_intact(const TempDir& dir, const std::string& target, const std::string& keep = "") {
  CHECK(read_file(target) == kOld);
  for (const auto& e : fs::directory_iterator(dir.path())) {
    INFO(e.path());
    CHECK((e.path() == fs::path(target) || (!keep.empty() && e.path().filename() == keep)));
  }
}

}  // namespace

TEST_CASE("no lost output: bad input leaves the previous file", "[robustness][output]") {
  const TempDir dir;
  const std::string json = dir.write("out.json", kOld);
  expect_bad_input(run_harmonid("analyze no-such-model --json " + quoted(json)), "no-such-model");
  expect_intact(dir, json);
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix B=1 --json " + quoted(json)),
                   "dtg-horizontal-stand.yaml: --fix B", "not an angle");
  expect_intact(dir, json);
  expect_bad_input(run_harmonid("report dtg-horizontal-stand --lang xx -o " + quoted(json + ".tex")),
                   "xx");
  expect_intact(dir, json);
}

TEST_CASE("no lost output: a TeX failure leaves the previous PDF", "[robustness][output]") {
  const TempDir dir;
  const std::string pdf = dir.write("report.pdf", kOld);
  // TeX programs that fail as a broken installation does: an error in the log, status 1.
  fs::create_directory(dir.path() / "bin");
  const std::string p = dir.write("bin/pdflatex", "#!/bin/sh\nprintf '! Emergency stop.\\nl.1 broken\\n' > report.log\n"
                                                  "exit 1\n");
  ::chmod(p.c_str(), 0755);
  const std::string path = "PATH=" + quoted((dir.path() / "bin").string()) + ":\"$PATH\" ";
  // Without the optimal programs: the report's content is beside the point here.
  expect_bad_input(run_harmonid("report dtg-horizontal-stand --no-programs -o " + quoted(pdf), 120, path),
                   pdf + ": TeX failed: ! Emergency stop.");
  expect_intact(dir, pdf, "bin");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --pdf " + quoted(pdf), 120, path),
                   "TeX failed");
  expect_intact(dir, pdf, "bin");
}

TEST_CASE("no lost output: a target that cannot be replaced", "[robustness][output]") {
  const TempDir dir;
  const std::string json = dir.write("out.json", kOld);
  // The temporary file is written, then the rename onto a directory fails: it is removed.
  fs::create_directory(dir.path() / "taken");
  const std::string taken = dir.file("taken");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --json " + quoted(taken)), taken,
                   "cannot write");
  CHECK(fs::is_empty(taken));
  expect_intact(dir, json, "taken");
  // A directory that is a file.
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --json " + quoted(json + "/x.json")),
                   json + "/x.json", "cannot write");
  expect_intact(dir, json, "taken");
}

TEST_CASE("no lost output: a full disk leaves the previous file", "[robustness][output]") {
  const TempDir dir;
  const std::string json = dir.write("out.json", kOld);
  // A file size limit of 1 KiB fails the write as a full disk does (EFBIG for ENOSPC) once
  // the analysis (several KiB of JSON) is being written.
  const Run r = run_harmonid("analyze dtg-horizontal-stand --no-checks --json " + quoted(json), 120,
                             "trap '' XFSZ; ulimit -f 1; ");
  expect_bad_input(r, json, "cannot write: File too large");
  expect_intact(dir, json);
}

}  // namespace HARMONID_TEST_UNIT
