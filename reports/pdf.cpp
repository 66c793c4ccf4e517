#include "reports/pdf.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "symbolic/errors.h"

namespace harmonid::reports {

namespace fs = std::filesystem;

namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The lines of a TeX log that say what went wrong: each "!" line and the two after it.
std::string log_excerpt(const std::string& log) {
  std::istringstream in(log);
  std::string line, out;
  int after = 0, shown = 0;
  while (std::getline(in, line) && shown < 12) {
    if (!line.empty() && line[0] == '!') after = 3;
    if (after > 0) {
      out += (out.empty() ? "" : " | ") + line;
      --after;
      ++shown;
    }
  }
  return out.empty() ? "see the TeX log" : out;
}

// Runs argv in dir with the environment restricted for TeX; returns the exit status.
int run(const std::vector<std::string>& argv, const fs::path& dir, int seconds) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    ::setenv("openin_any", "p", 1);
    ::setenv("openout_any", "p", 1);
    ::setenv("shell_escape", "f", 1);
    ::alarm(static_cast<unsigned>(seconds));  // SIGALRM ends a runaway run
    const std::string log = (dir / "run.log").string();
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) ::_exit(127);
    if (!std::freopen("/dev/null", "r", stdin)) ::_exit(127);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool tex_available() { return on_path("pdflatex"); }

std::string compile_pdf(const std::string& latex, const std::string& target) {
  const Place place{target, "", 0, 0};
  if (!tex_available())
    throw InputError(place, "no TeX engine: install texlive (pdflatex) for PDF output, or write .tex");
  std::string tmpl = (fs::temp_directory_path() / "harmonid-tex-XXXXXX").string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  if (!::mkdtemp(name.data())) throw InputError(place, "cannot make a temporary directory for TeX");
  const fs::path dir(name.data());
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  } cleanup{dir};
  {
    std::ofstream out(dir / "report.tex", std::ios::binary);
    out << latex;
    if (!out) throw InputError(place, "cannot write the LaTeX source for TeX");
  }
  const std::vector<std::string> pdflatex = {"pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                                             "-no-shell-escape", "report.tex"};
  int status;
  if (on_path("latexmk")) {
    status = run({"latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                  "-quiet", "report.tex"},
                 dir, 300);
  } else {
    status = run(pdflatex, dir, 120);
    if (status == 0) status = run(pdflatex, dir, 120);  // references and long tables settle
  }
  const fs::path pdf = dir / "report.pdf";
  if (status != 0 || !fs::exists(pdf)) {
    std::string log = read_file(dir / "report.log");
    if (log.empty()) log = read_file(dir / "run.log");
    throw InputError(place, "TeX failed: " + log_excerpt(log));
  }
  return read_file(pdf);
}

}  // namespace harmonid::reports
