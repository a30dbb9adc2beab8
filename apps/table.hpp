#pragma once
// Error-versus-cost tables shared by every `bics accuracy STUDY`: the same columns
// case,quantity,param,value,error,seconds in the aligned and the CSV form.
#include <cstdio>
#include <string>
#include <vector>

namespace bics::app {

struct AccuracyRow {
  std::string study_case, quantity;
  double param, value, error, seconds;
};

class AccuracyTable {
 public:
  explicit AccuracyTable(bool csv) : csv_(csv) {
    if (csv_) std::printf("case,quantity,param,value,error,seconds\n");
    else std::printf("%-16s %-22s %6s %22s %12s %12s\n", "case", "quantity", "param", "value", "error", "seconds");
  }
  void add(const AccuracyRow& r) {
    if (csv_)
      std::printf("%s,%s,%.17g,%.17g,%.6e,%.6e\n", r.study_case.c_str(), r.quantity.c_str(), r.param, r.value,
                  r.error, r.seconds);
    else
      std::printf("%-16s %-22s %6g %22.15g %12.3e %12.3e\n", r.study_case.c_str(), r.quantity.c_str(), r.param,
                  r.value, r.error, r.seconds);
    std::fflush(stdout);
  }

 private:
  bool csv_;
};

}  // namespace bics::app
