#pragma once
// Error-versus-cost tables shared by every `bics accuracy STUDY`: the same columns
// case,quantity,param,value,error,seconds in the aligned and the CSV form.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bics/util/error.hpp"
#include "cli.hpp"

namespace bics::app {

struct AccuracyRow {
  std::string study_case, quantity;
  double param, value, error, seconds;
};

class AccuracyTable {
 public:
  explicit AccuracyTable(bool csv) : csv_(csv) {
    if (csv_)
      std::printf("case,quantity,param,value,error,seconds\n");
    else
      std::printf("%-16s %-22s %6s %22s %12s %12s\n", "case", "quantity", "param", "value", "error", "seconds");
  }
  void add(const AccuracyRow& r) {
    if (csv_)
      std::printf("%s,%s,%.17g,%.17g,%.6e,%.6e\n", r.study_case.c_str(), r.quantity.c_str(), r.param, r.value, r.error,
                  r.seconds);
    else
      std::printf("%-16s %-22s %6g %22.15g %12.3e %12.3e\n", r.study_case.c_str(), r.quantity.c_str(), r.param, r.value,
                  r.error, r.seconds);
    std::fflush(stdout);
  }

 private:
  bool csv_;
};

/// Options shared by the accuracy studies: --csv and --pmax P (in [lo, hi]).
struct StudyOptions {
  bool csv = false;
  int pmax = 0;
};

/// The command line of `bics accuracy STUDY` with the shared options (summary: what the study
/// measures, for --help); false when --help was asked (printed).
inline bool parse_study_options(const std::vector<std::string>& args, const std::string& study,
                                const std::string& summary, int pmax, int lo, int hi, StudyOptions& o) {
  o = StudyOptions{false, pmax};
  CommandLine cl("accuracy " + study, summary);
  cl->add_flag("--csv", o.csv, "machine-readable output: the columns case,quantity,param,value,error,seconds");
  cl->add_option("--pmax", o.pmax, "the largest order p")
      ->type_name("P")
      ->capture_default_str()
      ->check(whole_in(lo, hi));
  return cl.parse(args);
}

/// Wall time of one call of work: the best of `batches` batches of at least 10 ms each.
inline double best_seconds(const std::function<void()>& work, int batches = 5) {
  using clock = std::chrono::steady_clock;
  double best = 1e300;
  for (int b = 0; b < batches; ++b) {
    int reps = 0;
    double elapsed = 0.0;
    const auto t0 = clock::now();
    do {
      work();
      ++reps;
      elapsed = std::chrono::duration<double>(clock::now() - t0).count();
    } while (elapsed < 0.01);
    best = std::min(best, elapsed / reps);
  }
  return best;
}

}  // namespace bics::app
