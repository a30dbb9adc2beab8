#include "bics/membrane/membrane.hpp"

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::membrane {

Membrane::Membrane(const sh::ShVector& reference, int q, std::function<double(int, int)> filter)
    : p_(reference[0].p), tq_(q), filter_(std::move(filter)) {
  require(q >= p_, "membrane: the evaluation order q = " + std::to_string(q) +
                       " must be at least the shape's order p = " + std::to_string(p_));
  reference_ = std::make_unique<Surface>(tq_, reference);
}

void Membrane::add(std::unique_ptr<MembraneLaw> law) {
  require(law != nullptr, "membrane: no law given");
  laws_.push_back(std::move(law));
}

GridVector Membrane::load_on_grid(const sh::ShVector& x) const {
  require(x[0].p == p_, "membrane: the shape's order differs from the reference's");
  const sh::ShGrid& g = tq_.grid();
  GridVector f{g.zeros(), g.zeros(), g.zeros()};
  if (laws_.empty()) return f;
  const Surface s = [&] {
    log::Scope scope(log::event("MembraneGeometry"));
    return Surface(tq_, x);
  }();
  for (const auto& law : laws_) {
    log::Scope scope(log::event(law->event_name()));
    law->add_load(s, *reference_, f);
  }
  return f;
}

sh::ShVector Membrane::load(const sh::ShVector& x) const {
  if (laws_.empty()) return {sh::ShCoeffs(p_), sh::ShCoeffs(p_), sh::ShCoeffs(p_)};
  const GridVector f = load_on_grid(x);
  return sh::resample(tq_.analyze(f), p_, filter_);
}

double Membrane::energy(const sh::ShVector& x) const {
  if (laws_.empty()) return 0.0;
  const Surface s(tq_, x);
  double e = 0.0;
  for (const auto& law : laws_) e += law->energy(s, *reference_);
  return e;
}

std::string Membrane::describe() const {
  if (laws_.empty()) return "membrane: no elastic law (load zero)\n";
  std::string out =
      "membrane laws (p = " + std::to_string(p_) + ", evaluated at q = " + std::to_string(tq_.order()) + "):\n";
  for (const auto& law : laws_) out += "  " + law->describe() + "\n";
  return out;
}

}  // namespace bics::membrane
