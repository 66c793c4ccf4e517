#include "reports/pdf.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// TeX's passes. Most of a report's TeX time is its pictures (TikZ), and
// the first of the two passes a report needs only writes report.aux: the numbers of the
// references (equations, figures, citations) and the long tables' column widths, none of which
// depends on a picture. So the first pass typesets a skeleton, the source with its pictures
// left out, in draft mode (no PDF); the second the whole source with the skeleton's aux. The
// skeleton's pages differ, and with them the page of each label, which no report prints
// (no \pageref, no contents list: such a source gets full passes). When the full pass writes a
// reference number or a column width that the skeleton did not, another full pass follows.

// The skeleton: the source without its tikzpicture environments, and without loading TikZ
// and pgfplots (0.2 s of each pass) where the preamble loads them as a report's does, one
// command a line; xcolor stays, which the text's \\textcolor needs. A source that uses TikZ
// elsewhere fails as a skeleton, and gets full passes.
std::string skeleton_of(const std::string& latex) {
  static const std::string open = "\\begin{tikzpicture}", close = "\\end{tikzpicture}";
  const std::size_t body = latex.find("\\begin{document}");
  std::string out;
  std::istringstream preamble(latex.substr(0, body));
  std::string line;
  while (std::getline(preamble, line)) {
    if (line == "\\usepackage{pgfplots}" || line == "\\usepackage{tikz}") line = "\\usepackage{xcolor}";
    for (const char* drop : {"\\usepgfplotslibrary{", "\\usetikzlibrary{", "\\pgfplotsset{", "\\tikzset{"})
      if (line.rfind(drop, 0) == 0) line.clear();
    out += line + "\n";
  }
  std::size_t at = body == std::string::npos ? latex.size() : body;
  while (true) {
    const auto b = latex.find(open, at);
    if (b == std::string::npos) break;
    const auto e = latex.find(close, b);
    if (e == std::string::npos) break;
    out.append(latex, at, b - at);
    at = e + close.size();
  }
  out.append(latex, at, std::string::npos);
  return out;
}

// Whether the skeleton can stand in for the first pass: nothing in the source reads pages.
bool skeleton_will_do(const std::string& latex) {
  for (const char* needs_pages : {"\\pageref", "\\tableofcontents", "\\listoffigures", "\\listoftables"})
    if (latex.find(needs_pages) != std::string::npos) return false;
  return latex.find("\\begin{tikzpicture}") != std::string::npos;
}

// The text of a brace group starting at `at` (which holds '{'), braces included.
std::string group_at(const std::string& s, std::size_t at) {
  int depth = 0;
  for (std::size_t i = at; i < s.size(); ++i) {
    if (s[i] == '{') ++depth;
    else if (s[i] == '}' && --depth == 0) return s.substr(at, i - at + 1);
  }
  return s.substr(at);
}

// What of an aux file the next pass reads to lay out the text: each label's number (not its
// page), each citation's number, each long table's column widths.
std::vector<std::string> layout_of(const std::string& aux) {
  std::vector<std::string> out;
  std::istringstream in(aux);
  std::string line;
  std::size_t offset = 0;
  while (std::getline(in, line)) {
    if (line.rfind("\\newlabel{", 0) == 0) {
      const auto name = group_at(line, 9);
      const auto value = 9 + name.size();
      const auto number = value + 1 < line.size() ? group_at(line, value + 1) : std::string();
      out.push_back("label" + name + number);
    } else if (line.rfind("\\bibcite{", 0) == 0) {
      out.push_back(line);
    } else if (line.rfind("\\gdef \\LT@", 0) == 0) {
      const auto brace = aux.find('{', offset);
      out.push_back(line.substr(0, line.find('{')) + (brace == std::string::npos ? "" : group_at(aux, brace)));
    }
    offset += line.size() + 1;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Whether a TeX log asks for another pass; `layout_known`: not for the references' and long
// tables' changes, which the caller has compared itself.
bool asks_rerun(const std::string& log, bool layout_known) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("Rerun") == std::string::npos && line.find("undefined references") == std::string::npos)
      continue;
    if (layout_known && (line.find("Label(s) may have changed") != std::string::npos ||
                         line.find("Table widths have changed") != std::string::npos))
      continue;
    return true;
  }
  return false;
}

// Whether the full pass, having read the skeleton's aux, wrote the same layout.
bool settled(const std::string& skeleton_aux, const std::string& aux, const std::string& log) {
  return layout_of(skeleton_aux) == layout_of(aux) && !asks_rerun(log, true);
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
  int status = -1;
  std::string first_aux;
  if (skeleton_will_do(latex)) {
    {
      std::ofstream out(dir / "skeleton.tex", std::ios::binary);
      out << skeleton_of(latex);
    }
    // The skeleton's job name is report too, so that its report.aux is the one the full pass reads.
    if (run({"pdflatex", "-draftmode", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
             "-jobname=report", "skeleton.tex"},
            dir, 120) == 0)
      first_aux = read_file(dir / "report.aux");
    else {
      std::error_code ec;  // a failed pass may have left its aux half written
      fs::remove(dir / "report.aux", ec);
    }
  }
  status = run(pdflatex, dir, 120);
  // Without the skeleton (or when it missed something), as many full passes as TeX asks for.
  for (int pass = 0; status == 0 && pass < 2; ++pass) {
    const std::string aux = read_file(dir / "report.aux");
    const std::string log = read_file(dir / "report.log");
    if (!first_aux.empty() ? settled(first_aux, aux, log) : !asks_rerun(log, false)) break;
    first_aux.clear();
    status = run(pdflatex, dir, 120);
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
