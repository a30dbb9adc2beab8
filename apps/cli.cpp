#include "cli.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "bics/util/error.hpp"
#include "parse.hpp"

namespace bics::app {

namespace {
constexpr std::size_t kWidth = 100, kColumn = 26;

// words of text wrapped to width columns, lines after the first indented by indent spaces; a
// newline in the text starts a new line
std::string wrap(const std::string& text, std::size_t width, std::size_t indent) {
  std::string out, line;
  std::stringstream paragraphs(text);
  bool first_line = true;
  auto flush = [&]() {
    if (!first_line) out += "\n" + std::string(indent, ' ');
    out += line, line.clear(), first_line = false;
  };
  for (std::string para; std::getline(paragraphs, para);) {
    std::stringstream words(para);
    for (std::string w; words >> w;) {
      if (!line.empty() && line.size() + 1 + w.size() > width) flush();
      line += (line.empty() ? "" : " ") + w;
    }
    flush();
  }
  return out;
}

// 1e6, not 1e+06
std::string shown(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  std::string s = b;
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string m = s.substr(0, e + 1), x = s.substr(e + 1);
    if (x[0] == '+') x.erase(0, 1);
    const bool neg = x[0] == '-';
    if (neg) x.erase(0, 1);
    while (x.size() > 1 && x[0] == '0') x.erase(0, 1);
    s = m + (neg ? "-" : "") + x;
  }
  return s;
}
// --help: "usage: bics CMD POSITIONALS [options]", the summary, the options with their value
// names, ranges and defaults, then the details
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::string command) : command_(std::move(command)) { column_width(kColumn); }
  std::string make_usage(const CLI::App* app, std::string) const override {
    std::string u = "usage: bics " + command_;
    for (const CLI::Option* o : app->get_options([](const CLI::Option* o) { return o->get_positional(); }))
      u += " " + o->get_name();
    if (!app->get_subcommands({}).empty()) u += " ...";
    return u + " [options] [PETSc options]\n\n" + wrap(app->get_description(), kWidth, 0) + "\n";
  }
  std::string make_description(const CLI::App*) const override { return ""; }  // in the usage
  std::string make_footer(const CLI::App* app) const override {
    return app->get_footer().empty() ? "" : wrap(app->get_footer(), kWidth, 0) + "\n";
  }
  std::string make_group(std::string, bool positional, std::vector<const CLI::Option*> opts) const override {
    return CLI::Formatter::make_group(positional ? "Arguments" : "Options", positional, std::move(opts));
  }
  std::string make_option_opts(const CLI::Option* o) const override {
    if (o->get_type_size() == 0 || o->get_positional()) return "";
    const std::string t = o->get_type_name();
    return " " + t.substr(0, t.find(':'));
  }
  std::string make_option_desc(const CLI::Option* o) const override {
    std::string d =
        o->get_required() && !o->get_positional() ? "required: " + o->get_description() : o->get_description();
    const std::string t = o->get_type_name();
    if (const auto c = t.find(':'); c != std::string::npos) d += "; " + t.substr(c + 1);
    if (std::string v = o->get_default_str(); !v.empty()) {
      std::size_t n = 0;
      try {
        const double x = std::stod(v, &n);
        if (n == v.size()) v = shown(x);
      } catch (const std::exception&) {
      }
      d += "; default " + v;
    }
    return wrap(d, kWidth - kColumn - 2, 0);  // CLI11 indents the lines after the first
  }

 private:
  std::string command_;
};

}  // namespace

CommandLine::CommandLine(const std::string& command, const std::string& summary, const std::string& details)
    : command_(command), app_(summary, "bics " + command) {
  app_.formatter(std::make_shared<Formatter>(command));
  app_.footer(details);
  app_.set_help_flag("-h,--help", "print this help and exit");
  app_.allow_extras();  // reported by parse, with the first one named
}

bool CommandLine::parse(const Args& args) {
  // PETSc's options out first: a single dash, a letter, and more (-o and -h are the command's own)
  std::vector<std::string> own;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool petsc =
        a.size() > 2 && a[0] == '-' && a[1] != '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.';
    if (petsc)
      i += petsc_option(args, i, "bics " + command_) - 1;
    else
      own.push_back(a);
  }
  std::reverse(own.begin(), own.end());  // CLI11 takes the arguments in reverse order
  try {
    app_.parse(own);
  } catch (const CLI::CallForHelp&) {
    int rank = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    if (rank == 0) std::fputs(app_.help().c_str(), stdout);
    return false;
  } catch (const CLI::ArgumentMismatch& e) {  // "--x: 1 required TYPE missing", or too many values
    const std::string m = e.what();
    if (m.size() < 8 || m.compare(m.size() - 8, 8, " missing") != 0)
      throw Error("bics " + command_ + ": " + m + "; `bics " + command_ + " --help` lists the options");
    throw Error("bics " + command_ + ": " + m.substr(0, m.find(':')) + " needs a value; `bics " + command_ +
                " --help` lists the options");
  } catch (const CLI::ParseError& e) {
    throw Error("bics " + command_ + ": " + e.what() + "; `bics " + command_ + " --help` lists the options");
  }
  const std::vector<std::string> extra = app_.remaining();
  if (!extra.empty()) {
    const std::string& a = extra.front();
    throw Error("bics " + command_ + ": " +
                (a.size() > 1 && a[0] == '-' ? "unknown option '" + a + "'" : "unexpected argument '" + a + "'") +
                "; `bics " + command_ + " --help` lists the options");
  }
  return true;
}

bool CommandLine::given(const std::string& name) const { return app_.count(name) > 0; }

CLI::Validator whole_in(long lo, long hi) {
  const std::string range = hi == std::numeric_limits<long>::max()
                                ? ">= " + std::to_string(lo)
                                : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        std::size_t n = 0;
        long x = 0;
        try {
          x = std::stol(v, &n);
        } catch (const std::exception&) {
          n = 0;
        }
        if (n == 0 || n != v.size() || x < lo || x > hi) return "takes a whole number " + range + " (got '" + v + "')";
        return "";
      },
      "a whole number " + range);
}

CLI::Validator number_in(double lo, double hi, bool lo_open, bool hi_open) {
  std::string range;
  if (std::isinf(hi))
    range = (lo_open ? "> " : ">= ") + shown(lo);
  else
    range = "in " + std::string(lo_open ? "(" : "[") + shown(lo) + ", " + shown(hi) + (hi_open ? ")" : "]");
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        std::size_t n = 0;
        double x = NAN;
        try {
          x = std::stod(v, &n);
        } catch (const std::exception&) {
          n = 0;
        }
        const bool ok =
            n > 0 && n == v.size() && std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
        return ok ? "" : "takes a number " + range + " (got '" + v + "')";
      },
      range);
}

CLI::Validator one_of(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return CLI::Validator(
      [names, list](std::string& v) -> std::string {
        for (const auto& n : names)
          if (v == n) return "";
        return "must be " + list + " (got '" + v + "')";
      },
      "one of " + list);
}

CLI::Validator point3() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        try {
          parse_point("", v);
        } catch (const Error&) {
          return "takes three comma-separated numbers such as 0.5,0,1.2 (got '" + v + "')";
        }
        return "";
      },
      "");
}

const std::vector<CommandSummary>& command_summaries() {
  static const std::vector<CommandSummary> c = {
      {"run", "SCENE [options]", "run a scene: diagnostics.csv, summary.json, surfaces, checkpoints"},
      {"check", "SCENE [-o DIR]", "validate a scene and the paths a run writes; print its parameters and effects"},
      {"pair", "[options]", "the pair interaction between two walls, until the stationary distance is known"},
      {"probe", "SCENE [options]", "the flow of a scene's cells at points, or each cell's velocity (CSV)"},
      {"study", "SCENE --vary KEY=V1,... --observe OBS [options]",
       "convergence ladders of a scene: value, error, observed order, cost (CSV, figure)"},
      {"compare", "--run DIR (--hemocell DIR ... | --csv FILE) [options]",
       "an LBM result next to a bics run: differences (CSV, Markdown), figure"},
      {"accuracy", "STUDY [--csv]", "error-versus-cost tables of one module (bics accuracy --help lists them)"},
      {"green", "--walls none|one|two --source x,y,z --target x,y,z [options]",
       "a domain's Green's function (3x3) or stress kernel"},
      {"version", "", "print the version"},
      {"help", "", "this text"},
  };
  return c;
}

}  // namespace bics::app
