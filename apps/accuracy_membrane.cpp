// bics accuracy membrane
//
// Accuracy and cost of the membrane loads versus p. Shapes: the capsule (nu = 0.98) and the RBC
// (nu = 0.64) reference shapes, the current shape being the reference under the fixed smooth
// map shapes::smoothly_deformed (amplitude 0.1). For each law the load is evaluated on the grid
// of order q = 2p, filtered back to order p, and compared with the load at p = 64 (q = 128) on the
// grid of order 64: error = max |f_p - f_64| / max |f_64|. The law "skalak-C200-q=p" is evaluated
// without upsampling, to show what the anti-aliasing buys. seconds: one load evaluation.
#include <cmath>
#include <functional>

#include "bics/membrane/membrane.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/util/error.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

namespace {

namespace shapes = surface::shapes;
using membrane::Membrane;
constexpr int pref = 64;

struct LawCase {
  std::string name;
  std::function<std::unique_ptr<membrane::MembraneLaw>()> make;
  int upsample;  // q = upsample * p
};

double seconds_per_load(const Membrane& m, const sh::ShVector& x) {
  return best_seconds(
      [&] {
        if (!std::isfinite(m.load(x)[0].l2_norm())) throw Error("membrane load produced NaN");
      },
      3);
}

double max_norm(const sh::GridVector& f) { return (f[0].square() + f[1].square() + f[2].square()).sqrt().maxCoeff(); }

}  // namespace

int accuracy_membrane(const Args& args) {
  StudyOptions opt;
  if (!parse_study_options(args, "membrane",
                           "Accuracy and cost of the membrane loads versus p: each law's load on a capsule and the RBC "
                           "under a smooth deformation, evaluated on the grid of order 2p (and without upsampling for "
                           "Skalak C = 200), against p = 64, and the seconds of one load evaluation.",
                           48, 8, 48, opt))
    return 0;
  const bool csv = opt.csv;
  const int pmax = opt.pmax;

  const std::vector<LawCase> laws = {
      {"skalak-C1", [] { return std::make_unique<membrane::SkalakLaw>(1.0, 1.0); }, 2},
      {"skalak-C200", [] { return std::make_unique<membrane::SkalakLaw>(1.0, 200.0); }, 2},
      {"skalak-C200-q=p", [] { return std::make_unique<membrane::SkalakLaw>(1.0, 200.0); }, 1},
      {"neo-hookean", [] { return std::make_unique<membrane::NeoHookeanLaw>(1.0); }, 2},
      {"bending", [] { return std::make_unique<membrane::HelfrichLaw>(1.0); }, 2},
  };
  const std::vector<std::pair<std::string, std::function<sh::ShVector(int)>>> cells = {
      {"capsule", [](int p) { return shapes::capsule_reference(p, 0.98); }},
      {"rbc", [](int p) { return shapes::rbc_reference(p, 0.64); }},
  };
  const sh::ShTransform fine(pref);
  AccuracyTable table(csv);
  for (const auto& [cell, make_ref] : cells) {
    const sh::ShVector Xref = make_ref(pref), xref = shapes::smoothly_deformed(Xref, 0.1);
    for (const LawCase& law : laws) {
      Membrane mref(Xref, 2 * pref);
      mref.add(law.make());
      const sh::GridVector fref = fine.synthesize(mref.load(xref));
      const double scale = max_norm(fref);
      for (int p = 8; p <= pmax; p += (p < 16 ? 4 : (p < 32 ? 8 : 16))) {
        const sh::ShVector X = make_ref(p), x = shapes::smoothly_deformed(X, 0.1);
        Membrane m(X, law.upsample * p);
        m.add(law.make());
        const sh::GridVector f = fine.synthesize(sh::resample(m.load(x), pref));
        sh::GridVector d{f[0] - fref[0], f[1] - fref[1], f[2] - fref[2]};
        const double err = max_norm(d) / scale;
        table.add({cell + ":" + law.name, "load-max-rel", double(p), max_norm(f), err, seconds_per_load(m, x)});
      }
    }
  }
  return 0;
}

}  // namespace bics::app
