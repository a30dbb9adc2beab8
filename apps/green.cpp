// bics green --walls none|one|two [--wall X] [--side +1|-1] [--gap W] --source x,y,z --target x,y,z
//            [--regular] [--stress] [--exact|--fast [--tol T]] [--periodic Ly,Lz]
//
// Prints the 3x3 Green's function G of the domain (row: velocity component, column: force
// component; u = G F/(8 pi mu), mu = 1), or with --regular G minus the free-space Stokeslet
// (finite at coincident points). Axes: x normal to the walls, z the flow direction.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/kernel.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"
#include "commands.hpp"
#include "parse.hpp"

namespace bics::app {

namespace {
const char* green_usage =
    "usage: bics green --walls none|one|two [--wall X] [--side 1|-1] [--gap W] --source x,y,z --target x,y,z "
    "[--regular] [--stress] [--exact|--fast [--tol T]] [--periodic Ly,Lz]";
}  // namespace

int green(const Args& args) {
  std::string walls, evaluator = "fast";
  double wall = 0.0, gap = 0.0, tol = 1e-6;
  int side = 1;
  bool regular = false, stress = false, have_source = false, have_target = false, have_gap = false;
  double box_y = 0, box_z = 0;
  Eigen::Vector3d source, target;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      require(i + 1 < args.size(), a + " needs a value; " + green_usage);
      return args[++i];
    };
    if (a == "--walls")
      walls = value();
    else if (a == "--wall")
      wall = parse_number(a, value());
    else if (a == "--side")
      side = int(parse_number(a, value()));
    else if (a == "--gap")
      gap = parse_number(a, value()), have_gap = true;
    else if (a == "--source")
      source = parse_point(a, value()), have_source = true;
    else if (a == "--target")
      target = parse_point(a, value()), have_target = true;
    else if (a == "--regular")
      regular = true;
    else if (a == "--stress")
      stress = true;
    else if (a == "--exact")
      evaluator = "exact";
    else if (a == "--fast")
      evaluator = "fast";
    else if (a == "--tol")
      tol = parse_number(a, value());
    else if (a == "--periodic") {
      const std::string v = value();
      const auto c = v.find(',');
      require(c != std::string::npos, "--periodic takes the box as Ly,Lz, e.g. --periodic 18,36");
      box_y = parse_number(a, v.substr(0, c));
      box_z = parse_number(a, v.substr(c + 1));
      require(box_y > 0 && box_z > 0, "--periodic: the box lengths must be positive");
    } else if (a.size() > 1 && a[0] == '-' && a[1] != '-')
      i += petsc_option(args, i, "bics green") - 1;
    else
      throw Error("bics green: unknown argument '" + a + "'; " + green_usage);
  }
  require(!walls.empty(), std::string("bics green needs --walls none|one|two; ") + green_usage);
  require(have_source && have_target, std::string("bics green needs --source and --target; ") + green_usage);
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
