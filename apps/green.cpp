// bics green: the Green's function of a domain between a source and a target point, printed as
// a 3x3 matrix (or the stress kernel); `bics green --help` lists the options.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/kernel.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"
#include "cli.hpp"
#include "parse.hpp"

namespace bics::app {

int green(const Args& args) {
  std::string walls, source_s, target_s, periodic;
  double wall = 0.0, gap = 0.0, tol = 1e-6;
  int side = 1;
  bool regular = false, stress = false, exact = false, fast = false;
  CommandLine cl("green",
                 "Prints the Green's function G of a domain (3x3, row = velocity component, column = force "
                 "component, u = G F / (8 pi mu), mu = 1): free space, one wall at x = X (fluid on --side), or two "
                 "walls at x = -W/2 and W/2; or its stress kernel. Axes: x normal to the walls, z the flow "
                 "direction.");
  cl->add_option("--walls", walls, "the domain")
      ->type_name("none|one|two")
      ->required()
      ->check(one_of({"none", "one", "two"}));
  cl->add_option("--source", source_s, "the source point (the force's)")
      ->type_name("x,y,z")
      ->required()
      ->check(point3());
  cl->add_option("--target", target_s, "the target point (the velocity's)")
      ->type_name("x,y,z")
      ->required()
      ->check(point3());
  cl->add_option("--wall", wall, "one wall: its position x = X")
      ->type_name("X")
      ->capture_default_str()
      ->check(number_in(-1e6, 1e6));
  cl->add_option("--side", side, "one wall: the fluid at x > X (1) or x < X (-1)")
      ->type_name("1|-1")
      ->capture_default_str()
      ->check(one_of({"1", "-1"}));
  cl->add_option("--gap", gap, "two walls: the gap W")->type_name("W")->check(number_in(0, 1e6, true));
  cl->add_flag("--regular", regular, "G minus the free-space Stokeslet (finite at coincident points)");
  cl->add_flag("--stress", stress, "the stress kernel T_ijk instead of G");
  auto* ex = cl->add_flag("--exact", exact, "two walls by adaptive Hankel quadrature (the reference)");
  cl->add_flag("--fast", fast, "two walls from the tabulated evaluator (the default)")->excludes(ex);
  cl->add_option("--tol", tol, "the tabulated evaluator's tolerance")
      ->type_name("T")
      ->capture_default_str()
      ->check(number_in(1e-12, 1e-2));
  cl->add_option("--periodic", periodic, "two walls in a laterally periodic box Ly x Lz, e.g. 18,36")
      ->type_name("Ly,Lz");
  if (!cl.parse(args)) return 0;
  const std::string evaluator = exact ? "exact" : "fast";
  const Eigen::Vector3d source = parse_point("--source", source_s), target = parse_point("--target", target_s);
  const bool have_gap = cl.given("--gap");
  double box_y = 0, box_z = 0;
  if (!periodic.empty()) {
    const auto c = periodic.find(',');
    require(c != std::string::npos, "--periodic takes the box as Ly,Lz, e.g. --periodic 18,36");
    box_y = parse_number("--periodic", periodic.substr(0, c));
    box_z = parse_number("--periodic", periodic.substr(c + 1));
    require(box_y > 0 && box_z > 0, "--periodic: the box lengths must be positive");
  }
  require(regular || (target - source).norm() > 0,
          "source and target coincide: G is singular there (use --regular for G minus the free-space Stokeslet)");
  require(box_y == 0 || walls == "two", "--periodic applies to --walls two only");
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  std::array<Eigen::Matrix3d, 3> T{};
  // the stress kernel T_ijk(y, x): stress at the source point y of the flow due to a force e_i at the target x
  if (walls == "none") {
    const Eigen::Vector3d r = target - source;
    if (!regular) {
      G = Eigen::Matrix3d::Identity() / r.norm() + r * r.transpose() / std::pow(r.norm(), 3);
      const Eigen::Vector3d rh = source - target;
      for (int k = 0; k < 3; ++k) T[k] = -6.0 * rh[k] * rh * rh.transpose() / std::pow(rh.norm(), 5);
    }
  } else if (walls == "one") {
    require(side == 1 || side == -1, "--side is 1 (fluid at x > wall) or -1 (fluid at x < wall)");
    require(side * (source[0] - wall) > 0 && side * (target[0] - wall) >= 0,
            "source and target must lie in the fluid (x " + std::string(side > 0 ? ">" : "<") + " " +
                std::to_string(wall) + " for --wall " + std::to_string(wall) + " --side " + std::to_string(side) + ")");
    G = kernels::blake_tensor(target, source, wall, side, regular);
    if (stress) T = kernels::blake_stress(source, target, wall, side, regular);
  } else if (walls == "two") {
    require(have_gap && gap > 0, "--walls two needs the gap, e.g. --gap 3 (walls at x = -W/2, +W/2)");
    require(std::abs(source[0]) < 0.5 * gap && std::abs(target[0]) < 0.5 * gap,
            "source and target must lie between the walls, |x| < W/2 = " + std::to_string(0.5 * gap));
    std::unique_ptr<kernels::TwoWallKernel> k;
    if (evaluator == "exact")
      k = std::make_unique<kernels::TwoWallKernel>(gap);
    else {
      kernels::TwoWallTable::Options o;
      o.tol = tol;
      k = std::make_unique<kernels::TwoWallKernel>(gap, o);
    }
    if (box_y > 0) {
      require(evaluator == "fast", "--periodic uses the tabulated kernel; drop --exact");
      const kernels::PeriodicTwoWall per(*k, box_y, box_z);
      G = per.tensor(target, source, regular);
      if (stress) T = per.stress(source, target, regular);
    } else {
      G = k->tensor(target, source, regular);
      if (stress) T = k->stress(source, target, regular);
    }
  } else {
    throw Error("--walls takes none, one or two (got '" + walls + "')");
  }
  if (stress) {
    std::printf("# %s T_ijk(y, x), y = source, x = target: block i = force direction at x; rows j, columns k\n",
                regular ? "regular part of the stress kernel" : "stress kernel");
    for (int i = 0; i < 3; ++i) {
      std::printf("# i = %c\n", "xyz"[i]);
      for (int r = 0; r < 3; ++r) std::printf("% .16e % .16e % .16e\n", T[i](r, 0), T[i](r, 1), T[i](r, 2));
    }
    return 0;
  }
  std::printf("# %s, u = G F/(8 pi mu): rows velocity x,y,z, columns force x,y,z\n",
              regular ? "G - S (regular part)" : "G");
  for (int r = 0; r < 3; ++r) std::printf("% .16e % .16e % .16e\n", G(r, 0), G(r, 1), G(r, 2));
  return 0;
}

}  // namespace bics::app
