#pragma once
// A cell membrane: the sum of the configured constitutive laws, evaluated on an upsampled grid
// and filtered back to the order of the shape (anti-aliasing of the nonlinear products).
// A law that is not configured is not evaluated; with no law the load is zero and no geometry
// is computed.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bics/membrane/law.hpp"

namespace bics::membrane {

class Membrane {
 public:
  /// reference: the stress-free shape at order p; q >= p: order of the evaluation grid.
  /// filter (optional): sigma(l, p) applied when the load is brought back to order p.
  Membrane(const sh::ShVector& reference, int q, std::function<double(int, int)> filter = {});

  void add(std::unique_ptr<MembraneLaw> law);
  bool empty() const { return laws_.empty(); }
  const std::vector<std::unique_ptr<MembraneLaw>>& laws() const { return laws_; }
  int order() const { return p_; }
  int evaluation_order() const { return tq_.order(); }
  const sh::ShTransform& evaluation_transform() const { return tq_; }
  const Surface& reference() const { return *reference_; }

  /// Load density on the evaluation grid (before filtering), for the shape x (order p).
  GridVector load_on_grid(const sh::ShVector& x) const;
  /// Load density as coefficients of order p: evaluated on the grid of order q, analyzed,
  /// filtered, truncated.
  sh::ShVector load(const sh::ShVector& x) const;
  /// Total elastic energy (evaluation grid quadrature).
  double energy(const sh::ShVector& x) const;
  /// The active laws, one per line.
  std::string describe() const;

 private:
  int p_;
  sh::ShTransform tq_;
  std::unique_ptr<Surface> reference_;
  std::function<double(int, int)> filter_;
  std::vector<std::unique_ptr<MembraneLaw>> laws_;
};

}  // namespace bics::membrane
