// bics probe SCENE: the flow of a scene's cells (as they start, or in a saved state) at points in
// the fluid, from probe spheres that carry no load (solver/probe.hpp): the velocity at each point,
// its mean over the probe sphere and its Laplacian; or, with --cell-velocities, every cell's
// centroid velocity from some cells' loads only. `bics probe --help` lists the options.
#include <petscsys.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bics/io/checkpoint.hpp"
#include "bics/scene/build.hpp"
#include "bics/solver/probe.hpp"
#include "bics/surface/surface.hpp"
#include "cli.hpp"
#include "parse.hpp"

namespace bics::app {

namespace {
std::string point_str(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", p[0], p[1], p[2]);
  return b;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// the CSV on stdout, or in file (whole or not at all)
void write_csv(const std::string& csv, const std::string& file) {
  if (file.empty()) {
    std::fputs(csv.c_str(), stdout);
    return;
  }
  const std::string tmp = file + ".tmp";
  {
    std::ofstream o(tmp);
    require(bool(o), "-o: cannot write '" + file + "'");
    o << csv;
  }
  std::filesystem::rename(tmp, file);
}

// --line A:B:N, N points from A to B inclusive
std::vector<Eigen::Vector3d> parse_line(const std::string& v) {
  const std::size_t a = v.find(':'), b = a == std::string::npos ? a : v.find(':', a + 1);
  require(b != std::string::npos, "--line takes x,y,z:x,y,z:N such as 0,0,4:0,0,6:21 (got '" + v + "')");
  const Eigen::Vector3d p0 = parse_point("--line", v.substr(0, a)),
                        p1 = parse_point("--line", v.substr(a + 1, b - a - 1));
  const double n = parse_number("--line", v.substr(b + 1));
  require(n >= 2 && n == std::floor(n) && n <= 100000,
          "--line: the number of points must be a whole number from 2 on (got '" + v.substr(b + 1) + "')");
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < int(n); ++k) out.push_back(p0 + (p1 - p0) * (k / (n - 1)));
  return out;
}
}  // namespace

int probe(const Args& args) {
  std::string scene_path, state, out_file;
  std::vector<Eigen::Vector3d> centers;
  std::vector<int> keep;  // 1-based cells whose flow is taken (empty: all)
  double radius = 1.0;
  bool cell_velocities = false, no_loads = false, radius_given = false;
  std::string cells;
  CommandLine cl(
      "probe",
      "The flow of the scene's cells at points in the fluid, as the cells start or in a saved state. At each point a "
      "probe sphere that carries no load and has the fluid's viscosity (so it does not disturb the flow) takes the "
      "flow on its grid, near-singularly close to a cell. A Stokes velocity's mean over a sphere is u + r^2/6 lap u, "
      "so the means over radii R and R/2 give the velocity at the point and its Laplacian; the mean over radius R is "
      "Faxen's velocity of a free rigid sphere of radius R there (without the disturbance it would make itself). "
      "One rank.",
      "Columns: x,y,z, the velocity ux,uy,uz, its sphere mean mean_ux,mean_uy,mean_uz and its Laplacian "
      "lap_ux,lap_uy,lap_uz (units: R, 1/shear rate); with --cell-velocities: cell, its centroid x,y,z and velocity "
      "vx,vy,vz.");
  cl->add_option("SCENE", scene_path, "the scene (TOML)")->required();
  cl->add_option("--state", state,
                 "a checkpoint of the scene's cells (bics run's checkpoint-*.h5, bics pair's state-W<W>.h5), "
                 "resampled to the scene's p (default: the scene's start)")
      ->type_name("FILE");
  cl->add_option_function<std::string>(
        "--at", [&](const std::string& v) { centers.push_back(parse_point("--at", v)); }, "a point (repeatable)")
      ->type_name("x,y,z")
      ->check(point3())
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
  cl->add_option_function<std::string>(
        "--line",
        [&](const std::string& v) {
          const auto l = parse_line(v);
          centers.insert(centers.end(), l.begin(), l.end());
        },
        "N points from A to B, e.g. 0,0,4:0,0,6:21 (repeatable)")
      ->type_name("A:B:N")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
  cl->add_option("--radius", radius,
                 "the probe spheres' radius (default 1, a cell's); each sphere must lie between the walls and clear "
                 "of every cell")
      ->type_name("R")
      ->check(number_in(0, 1e6, true));
  cl->add_option("--cells", cells,
                 "the flow of these cells only (numbered from 1), the others left out: e.g. --cells 1 for the flow "
                 "one cell of a pair makes where the other is; with --cell-velocities the cells that carry their "
                 "loads (none: no loads at all)")
      ->type_name("I,J,...|none");
  cl->add_option("-o,--output", out_file, "write the CSV there (whole or not at all) instead of stdout")
      ->type_name("FILE");
  cl->add_flag("--cell-velocities", cell_velocities,
               "every cell's centroid velocity instead (no points): with --cells, only those cells carry their loads "
               "and the others stay in the fluid unloaded. For fixed shapes a cell's velocity is linear in the "
               "loads, V[all] = V[cells 1] + V[cells 2] - V[none], so this splits a cell's motion into its own "
               "membrane's part and its neighbours'");
  if (!cl.parse(args)) return 0;
  radius_given = cl.given("--radius");
  if (cells == "none")
    no_loads = true;
  else if (!cells.empty()) {
    std::stringstream ss(cells);
    std::string item;
    while (std::getline(ss, item, ',')) {
      const double k = parse_number("--cells", item);
      require(k >= 1 && k == std::floor(k), "--cells takes cell numbers from 1 on such as 1,3 (got '" + item + "')");
      keep.push_back(int(k));
    }
    require(!keep.empty(), "--cells needs at least one cell number");
  }
  if (cell_velocities)
    require(centers.empty() && !radius_given,
            "bics probe: --cell-velocities gives the cells' velocities, not the flow at points; leave out --at, --line "
            "and --radius");
  else {
    require(!centers.empty(), "bics probe: no points; give --at x,y,z or --line x,y,z:x,y,z:N (or --cell-velocities)");
    require(!no_loads,
            "--cells none: with no cell kept there is no flow at the points but the imposed one; it is meant for "
            "--cell-velocities");
  }
  require(!(no_loads && !keep.empty()), "--cells: give cell numbers or none, not both");
  require(radius > 0 && std::isfinite(radius), "--radius must be a positive number (the probe spheres' radius, in R)");
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  require(size == 1, "bics probe runs on one rank (start it without mpirun)");

  // everything the command line names is checked before the kernel (a table for two walls) is built
  const scene::Scene s = scene::load_scene(scene_path);
  const int p = s.numerics.p;
  const std::size_t ncells = s.cells.size();
  io::Checkpoint ck;
  if (!state.empty()) {
    require(std::filesystem::is_regular_file(state), "--state: no checkpoint file '" + state + "'");
    ck = io::read_checkpoint(state);
    require(ck.shapes.size() == ncells, "--state: " + state + " holds " + std::to_string(ck.shapes.size()) +
                                            " cells, the scene " + std::to_string(ncells) +
                                            "; give the scene that wrote it");
  }
  for (int k : keep)
    require(k <= int(ncells),
            "--cells: the scene has " + std::to_string(ncells) + " cells (got cell " + std::to_string(k) + ")");
  scene::RunModel rm = scene::build(s, PETSC_COMM_WORLD);
  std::vector<sh::ShVector> x = rm.initial;
  const double t = state.empty() ? 0.0 : ck.time;
  if (!state.empty())
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = sh::resample(ck.shapes[i], p);
  std::vector<bool> kept(x.size(), keep.empty() && !no_loads);
  for (int k : keep) kept[k - 1] = true;
  std::ostringstream csv;
  csv.precision(12);
  if (cell_velocities) {
    // every cell stays in the fluid; the cells not kept carry no load
    std::vector<sh::ShVector> f = rm.model->loads(x);
    std::vector<solver::Body> bodies;
    for (std::size_t i = 0; i < x.size(); ++i) {
      bodies.push_back(rm.model->cell(i).body);
      if (!kept[i]) f[i] = {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
    }
    const auto v = solver::cell_velocities(*rm.solver, x, f, bodies);
    csv << "cell,x,y,z,vx,vy,vz\n";
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Eigen::Vector3d &c = v[i].centroid, &u = v[i].velocity;
      require(std::isfinite(u.norm()), "bics probe: the velocity of cell " + std::to_string(i + 1) + " is not finite");
      csv << i + 1 << ',' << c[0] << ',' << c[1] << ',' << c[2] << ',' << u[0] << ',' << u[1] << ',' << u[2] << '\n';
    }
    write_csv(csv.str(), out_file);
    std::fprintf(stderr, "%zu cells at t = %g (%s), loads of %s\n", x.size(), t,
                 state.empty() ? "the scene's start" : state.c_str(),
                 no_loads       ? "no cell"
                 : keep.empty() ? "every cell"
                                : "the cells given by --cells");
    return 0;
  }
  // every probe sphere in the fluid: between the walls, and clear of every cell kept
  const sh::ShTransform tr(p);
  std::vector<kernels::Points> surf;
  for (const auto& xi : x) surf.push_back(quadrature::to_points(surface::Surface(tr, xi).position()));
  for (const Eigen::Vector3d& c : centers) {
    require(std::isfinite(c.norm()), "bics probe: a point is not finite");
    if (s.walls == scene::Walls::two)
      require(std::abs(c[0]) + radius < 0.5 * s.gap, "probe at " + point_str(c) + ": its sphere of radius " +
                                                         num(radius) + " crosses a wall (walls at x = +-" +
                                                         num(0.5 * s.gap) +
                                                         "); move the point towards x = 0 or lower --radius");
    if (s.walls == scene::Walls::one)
      require(c[0] - radius > s.wall, "probe at " + point_str(c) + ": its sphere of radius " + num(radius) +
                                          " crosses the wall at x = " + num(s.wall) +
                                          "; move the point or lower --radius");
    for (std::size_t i = 0; i < surf.size(); ++i) {
      if (!kept[i]) continue;
      double dmin = INFINITY;
      for (Eigen::Index j = 0; j < surf[i].rows(); ++j) {
        Eigen::Vector3d d = surf[i].row(j).transpose() - c;
        d -= scene::nearest_lattice_vector(s, d);
        dmin = std::min(dmin, d.norm());
      }
      require(dmin > radius, "probe at " + point_str(c) + ": its sphere of radius " + num(radius) + " reaches cell " +
                                 std::to_string(i + 1) + " (whose surface comes within " + num(dmin) +
                                 " of the point); move the point or lower --radius");
    }
  }
  std::vector<solver::Body> bodies;
  std::vector<sh::ShVector> xk, fk;
  const std::vector<sh::ShVector> f = rm.model->loads(x);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kept[i]) xk.push_back(x[i]), fk.push_back(f[i]), bodies.push_back(rm.model->cell(i).body);
  const auto v = solver::probe(*rm.solver, xk, fk, bodies, centers, radius);
  csv << "x,y,z,ux,uy,uz,mean_ux,mean_uy,mean_uz,lap_ux,lap_uy,lap_uz\n";
  for (const auto& pv : v) {
    require(std::isfinite(pv.u.norm() + pv.mean.norm() + pv.laplacian.norm()),
            "bics probe: the flow at " + point_str(pv.center) + " is not finite");
    csv << pv.center[0] << ',' << pv.center[1] << ',' << pv.center[2];
    for (const Eigen::Vector3d* q : {&pv.u, &pv.mean, &pv.laplacian})
      csv << ',' << (*q)[0] << ',' << (*q)[1] << ',' << (*q)[2];
    csv << '\n';
  }
  write_csv(csv.str(), out_file);
  std::fprintf(stderr, "%zu points at t = %g (%s), probe radius %g\n", v.size(), t,
               state.empty() ? "the scene's start" : state.c_str(), radius);
  return 0;
}

}  // namespace bics::app
