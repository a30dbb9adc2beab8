// Cells between two walls through the whole chain (scene, tabulated Liron-Mochon kernel, solver,
// time stepping): a capsule started off the mid-plane migrates towards it; a rigid sphere does
// not move across the streamlines; a capsule close to a wall stays stable ([hard]).
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/scene/build.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

namespace {
struct Track {
  std::vector<double> t, x;
  double volume_error = 0, energy_max = 0;
  bool finite = true;
};
Track run(const std::string& text, double t_end) {
  const scene::Scene s = scene::parse_scene(text, "two-walls.toml");
  scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
  solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s));
  sh::ShTransform tp(s.numerics.p);
  Track tr;
  tr.t.push_back(0.0);
  tr.x.push_back(surface::Surface(tp, m.initial[0]).centroid().x());
  while (sim.time() < t_end - 1e-9) {
    sim.step();
    const surface::Surface surf(tp, sim.shapes()[0]);
    tr.t.push_back(sim.time());
    tr.x.push_back(surf.centroid().x());
    tr.finite = tr.finite && std::isfinite(surf.volume());
    tr.volume_error = std::max(tr.volume_error, std::abs(sim.drift()[0].volume_error));
  }
  return tr;
}
const std::string walls = "[domain]\nwalls = \"two\"\ngap = 3.0\n";
}  // namespace

TEST_CASE("A capsule between two walls started off the mid-plane migrates towards it", "[solver][walls][slow]") {
  const Track tr = run(walls +
                           "[[cell]]\nmodel = \"capsule\"\nreduced_volume = 0.98\nlaw = \"neo-hookean\"\nCa = 0.15\n"
                           "center = [0.4, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n"
                           "[numerics]\np = 8\nupsample = 1\ndt = 0.02\n",
                       2.0);
  REQUIRE(tr.finite);
  const double dx = tr.x.back() - tr.x.front(),
               v = (tr.x.back() - tr.x[tr.x.size() / 2]) / (tr.t.back() - tr.t[tr.t.size() / 2]);
  INFO("x from " << tr.x.front() << " to " << tr.x.back() << " in " << tr.t.back() << " strain units; lateral velocity "
                 << v << "; volume error " << tr.volume_error);
  CHECK(dx < -2e-3);  // towards x = 0
  CHECK(v < 0);
  CHECK(tr.x.back() > 0);
  CHECK(tr.volume_error < 2e-3);
}

TEST_CASE("A rigid sphere between two walls off the mid-plane does not migrate (Stokes reversibility)",
          "[solver][walls][slow]") {
  const Track tr = run(walls +
                           "[[cell]]\nmodel = \"rigid\"\ncenter = [0.2, 0.0, 0.0]\n[numerics]\np = 8\nupsample = 2\ndt "
                           "= 0.25\nintegrator = \"heun\"\n",
                       0.5);
  REQUIRE(tr.finite);
  INFO("x from " << tr.x.front() << " to " << tr.x.back());
  // a discretization error, not migration: 1.8e-5 at upsample = 1, 1e-6 at upsample = 2
  CHECK(std::abs(tr.x.back() - tr.x.front()) < 1e-5);
}

TEST_CASE("A capsule 0.1R from a wall stays stable for 20 strain units", "[solver][walls][hard]") {
  // reduced volume 0.98 (semi-axes 0.904 across the gap, 1.14 along the flow), Ca = 0.05; its center
  // 0.496 from the mid-plane of a gap of 3, so that its surface starts 0.1 from the wall x = 1.5.
  // The wall images of a cell this close are integrated on the near-field grid (4p).
  const Track tr = run(walls +
                           "[[cell]]\nmodel = \"capsule\"\nreduced_volume = 0.98\nlaw = \"neo-hookean\"\nCa = 0.05\n"
                           "center = [0.496, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n"
                           "[numerics]\np = 6\nupsample = 2\ndt = 0.02\n",
                       20.0);
  INFO("x from " << tr.x.front() << " to " << tr.x.back() << "; max volume error " << tr.volume_error);
  CHECK(tr.finite);
  CHECK(tr.volume_error < 1e-3);
  CHECK(tr.x.back() < tr.x.front() - 0.1);  // away from the wall, towards the mid-plane
  CHECK(tr.x.back() > -0.05);
}

namespace {
// Velocities of a two-cell scene (cells(z2): the [[cell]] and [numerics] text with the second cell at
// z = z2; deform: the shapes given loads) in a box 6 x 8, the same with the second cell a box
// length further, a box 80 x 80 and the unbounded gap: the largest differences, relative scale m.
struct BoxComparison {
  double shifted = 0, m = 0, big = 0, small = 0;
};
template <class Cells, class Deform>
BoxComparison compare_boxes(Cells&& cells, Deform&& deform) {
  auto velocities = [&](const std::string& domain, double z2) {
    const scene::Scene s = scene::parse_scene(domain + cells(z2), "periodic.toml");
    scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
    std::vector<sh::ShVector> x = m.initial;
    deform(x);
    return m.model->velocity(x);
  };
  const std::string walls2 = "[domain]\nwalls = \"two\"\ngap = 3.0\n";
  const std::string box = walls2 + "lateral = \"periodic\"\nbox = [6.0, 8.0]\n";
  const auto a = velocities(box, 1.4), b = velocities(box, 1.4 - 8.0);
  const auto big = velocities(walls2 + "lateral = \"periodic\"\nbox = [80.0, 80.0]\n", 1.4);
  const auto free = velocities(walls2, 1.4);
  BoxComparison r;
  for (std::size_t i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      r.shifted = std::max(r.shifted, (a[i][c].c - b[i][c].c).cwiseAbs().maxCoeff());
      r.m = std::max(r.m, a[i][c].c.cwiseAbs().maxCoeff());
      r.big = std::max(r.big, (big[i][c].c - free[i][c].c).cwiseAbs().maxCoeff());
      r.small = std::max(r.small, (a[i][c].c - free[i][c].c).cwiseAbs().maxCoeff());
    }
  return r;
}
}  // namespace

TEST_CASE("A periodic box between two walls: images across the boundary, and the unbounded gap as the box grows",
          "[solver][walls][slow]") {
  const BoxComparison r = compare_boxes(
      [](double z2) {
        return "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [-0.05, 0.0, -1.4]\n"
               "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [0.05, 0.0, " +
               std::to_string(z2) + "]\n[numerics]\np = 6\n";
      },
      // a deformed start so that the membranes carry loads
      [](std::vector<sh::ShVector>& x) {
        for (auto& c : x) c = surface::shapes::smoothly_deformed(c, 0.05);
      });
  INFO("shifted " << r.shifted << " of " << r.m << "; box 80 x 80: " << r.big << ", box 6 x 8: " << r.small);
  CHECK(r.shifted < 1e-9 * r.m);  // the second cell one box length further: the same suspension
  CHECK(r.big < 1e-3 * r.m);      // a large box approaches the unbounded gap, a small one does not
  CHECK(r.small > 10 * r.big);
}

TEST_CASE("A periodic box between two walls with a rigid sphere and a viscous drop: the periodic double layer",
          "[solver][walls][slow]") {
  // the same checks as for capsules, now through GMRES with the periodic stress kernel
  const BoxComparison r = compare_boxes(
      [](double z2) {
        return "[[cell]]\nmodel = \"rigid\"\ncenter = [-0.05, 0.0, -1.4]\n"
               "[[cell]]\nmodel = \"drop\"\nCa = 0.1\nviscosity_ratio = 5.0\ncenter = [0.05, 0.0, " +
               std::to_string(z2) + "]\n[numerics]\np = 4\ngmres_rtol = 1e-9\n";
      },
      [](std::vector<sh::ShVector>& x) { x[1] = surface::shapes::smoothly_deformed(x[1], 0.05); });  // a loaded drop
  INFO("shifted " << r.shifted << " of " << r.m << "; box 80 x 80: " << r.big << ", box 6 x 8: " << r.small);
  CHECK(r.shifted < 1e-7 * r.m);  // GMRES tolerance 1e-9
  CHECK(r.big < 1e-3 * r.m);
  CHECK(r.small > 10 * r.big);
}

TEST_CASE("A periodic box between two walls: the velocities are continuous as a pair of cells crosses half a box",
          "[solver][walls][slow]") {
  // Each source cell is taken at its periodic image nearest the target cell: the central image
  // with the Stokeslet and Blake images on the fine grids and the smooth part on the order-q_wall
  // grid, the others through the smooth part only. Where the nearest image changes (the cells half
  // a box apart along the flow) the two sums must agree, also on a coarser smooth-part grid,
  // whose sources therefore keep the order-p grid (truncated to degree q_wall, each cell's force
  // and stresslet would change and with them the far field of all its images).
  auto velocities = [](int wall_order, double dz) {
    const std::string text =
        "[domain]\nwalls = \"two\"\ngap = 2.9\nlateral = \"periodic\"\nbox = [10.0, 10.0]\n"
        "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [0.02, 0.3, -2.5]\n"
        "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [-0.03, -0.4, " +
        std::to_string(-2.5 + dz) + "]\n[numerics]\np = 6\nwall_order = " + std::to_string(wall_order) + "\n";
    const scene::Scene s = scene::parse_scene(text, "half-box.toml");
    scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
    std::vector<sh::ShVector> x = m.initial;
    x[0] = surface::shapes::smoothly_deformed(x[0], 0.06);  // loaded, and unlike each other
    x[1] = surface::shapes::smoothly_deformed(x[1], 0.1);
    // the solver's cell centres, the means of its source points (order 2p): cell 2 moved so that
    // theirs lie dz apart along the flow
    const sh::ShTransform tq(2 * s.numerics.p);
    auto mean_z = [&](const sh::ShVector& xi) { return tq.synthesize(xi[2]).mean(); };
    x[1] = surface::shapes::transformed(x[1], Eigen::Matrix3d::Identity(),
                                        Eigen::Vector3d(0.0, 0.0, mean_z(x[0]) + dz - mean_z(x[1])));
    return m.model->velocity(x);
  };
  // the largest difference of the cells' mean velocities (degree 0) between two separations
  auto change = [](const std::vector<sh::ShVector>& a, const std::vector<sh::ShVector>& b) {
    double e = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(a[i][c].c[0] - b[i][c].c[0]) * 0.5 / std::sqrt(M_PI));
    return e;
  };
  const double d = 1e-5;
  for (int q : {6, 4}) {
    const auto below = velocities(q, 5.0 - d), above = velocities(q, 5.0 + d);
    const auto far_below = velocities(q, 5.0 - 3 * d), far_above = velocities(q, 5.0 + 3 * d);
    // across the switch, against the smooth change over the same distance on either side
    const double jump = change(below, above);
    const double smooth = 0.5 * (change(far_below, below) + change(above, far_above));
    INFO("wall_order " << q << ": change across half a box " << jump << ", over 2e-5 R on either side " << smooth);
    // measured: 4.7e-7 at both orders, against 1.0e-7 on either side (the central image's
    // Stokeslet and Blake images on the order-2p grid, the others' on the order-p one); 5.6e-5 at
    // wall_order 4 with the smooth part's sources truncated to degree 4
    CHECK(jump < smooth + 2e-6);
  }
}

namespace {
// the velocities of a scene with the table's and with the spectral smooth wall part (or with any
// two [numerics] additions): the largest difference relative to the largest velocity
double spectral_against_table(const std::string& text, bool deform_all,
                              const std::string& first = "wall_smooth = \"table\"\n",
                              const std::string& second = "wall_smooth = \"spectral\"\n") {
  auto velocities = [&](const std::string& extra) {
    std::string t = text;
    t.replace(t.find("[numerics]\n"), 11, "[numerics]\n" + extra);
    const scene::Scene s = scene::parse_scene(t, "spectral.toml");
    scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
    std::vector<sh::ShVector> x = m.initial;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (deform_all || i == 1) x[i] = surface::shapes::smoothly_deformed(x[i], 0.05);
    return m.model->velocity(x);
  };
  const auto a = velocities(first), b = velocities(second);
  double d = 0, m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, (a[i][c].c - b[i][c].c).cwiseAbs().maxCoeff());
      m = std::max(m, a[i][c].c.cwiseAbs().maxCoeff());
    }
  return d / m;
}
}  // namespace

TEST_CASE("A periodic box between two walls: the spectral smooth part gives the table's velocities",
          "[solver][walls][slow]") {
  // W = 3, box 18 x 36, kernel tolerance 1e-6 for both evaluators: two loaded capsules 2.6 R apart
  // across the box's boundary, one 0.1 R from a wall (p = 6); two on the mid-plane with the smooth
  // part at the targets of the order-5 grid (wall_order); a rigid sphere and a loaded drop with
  // viscosity ratio 5 (p = 4; GMRES with the single layer's smooth part spectral and the double
  // layer's from the table)
  const std::string box = "[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [18.0, 36.0]\n";
  const struct {
    const char* what;
    std::string cells;
    bool deform_all;
  } cases[] = {{"capsules",
                "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [-0.4, 0.0, 16.7]\n"
                "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [0.4, 0.5, -16.7]\n"
                "[numerics]\np = 6\nkernel_tol = 1e-6\n",
                true},
               {"capsules, smooth part at order-5 targets",
                "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [-0.05, 0.0, -2.8]\n"
                "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\ncenter = [0.05, 0.0, 2.8]\n"
                "[numerics]\np = 6\nwall_order = 5\nkernel_tol = 1e-6\n",
                true},
               {"rigid sphere and drop",
                "[[cell]]\nmodel = \"rigid\"\ncenter = [-0.05, 0.0, -1.4]\n"
                "[[cell]]\nmodel = \"drop\"\nCa = 0.1\nviscosity_ratio = 5.0\ncenter = [0.05, 0.0, 1.4]\n"
                "[numerics]\np = 4\ngmres_rtol = 1e-10\nkernel_tol = 1e-6\n",
                false}};
  for (const auto& c : cases) {
    const double e = spectral_against_table(box + c.cells, c.deform_all);
    INFO(c.what << ": " << e);
    CHECK(e < 1e-6);
  }
}

TEST_CASE("A periodic box between two walls: the pair cutoff keeps the all-pairs velocities", "[solver][walls][slow]") {
  // 16 loaded capsules at random on the mid-plane of W = 3 in the box 30 x 30 (1e-6): with the
  // spectral smooth part, cells further apart than its cutoff (6.6 R here) reach each other through
  // the field alone, so on the order-p grid instead of the upsampled one for the Stokeslet and
  // Blake images; against every pair summed directly. What changes is that rule's error at such
  // distances, falling with p (measured 1.9e-5, 1.5e-6, 7.8e-8 at p = 4, 6, 8).
  auto change = [](int p) {
    const std::string text =
        "[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [30.0, 30.0]\n"
        "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\n"
        "[placement]\ncount = 16\nseed = 3\n"
        "[numerics]\np = " +
        std::to_string(p) + "\nkernel_tol = 1e-6\nwall_smooth = \"spectral\"\n";
    return spectral_against_table(text, true, "pair_cutoff = false\n", "");
  };
  const double e4 = change(4), e6 = change(6), e8 = change(8);
  INFO("largest velocity change by the cutoff, relative to the largest velocity, at p = 4, 6, 8: " << e4 << ", " << e6
                                                                                                   << ", " << e8);
  CHECK(e8 < 1e-6);
  CHECK(e6 < e4 / 5);
  CHECK(e8 < e6 / 5);
  CHECK(e8 > 0.0);  // the cutoff took pairs out
}
