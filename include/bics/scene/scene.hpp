#pragma once
// Scene files (TOML): the plain-data description of a run, parsed and validated before anything
// is computed. Every problem is reported as one bics::Error naming the file, line and key and
// saying how to fix it (docs/user-guide.md lists every key).
#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>
#include "bics/scene/enums.hpp"
#include "bics/sh/coeffs.hpp"

namespace bics::scene {

struct CellConfig {
  Model model = Model::capsule;
  double reduced_volume = 0;  // capsule: 0.98, rbc: 0.64; drop/rigid: 1 (sphere) unless set
  Law law = Law::skalak;      // capsule/rbc (drops and rigid particles have none)
  double Ca = 0;              // capsule/rbc: mu gamma_dot R/G_s; drop: mu gamma_dot R/sigma
  double C = 0;               // Skalak area-dilation ratio K_alpha/G_s
  bool from_paper = false;    // Ca and C were given as the paper's (Ca_shen2018, kappa_alpha/kappa_s)
  double Ca_shen2018 = 0, kappa_ratio = 0;
  double bending = 0;  // reduced bending modulus kappa_b/(G_s R^2); 0: no bending term
  double spontaneous_curvature = 0;
  double viscosity_ratio = 1.0;  // mu_in/mu (not for rigid)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // direction of the reference shape's symmetry axis
  int line = 0;                                     // line of its [[cell]] header in the scene file
  /// A membrane with an elastic law: a capsule or an RBC.
  bool elastic() const { return model == Model::capsule || model == Model::rbc; }
};

struct Numerics {
  int p = 12;
  int upsample = 2;       // the quadrature grids (far field, rotated singular grid) of order upsample * p
  int load_upsample = 2;  // the membrane loads' grid of order load_upsample * p (default: upsample)
  Integrator integrator = Integrator::rk4;
  double dt = 0.005;
  double tolerance = 1e-4;  // adaptive: rtol
  double t_end = 1.0;
  double gmres_rtol = 1e-10;
  bool near_singular = true;
  KernelEvaluation kernel = KernelEvaluation::fast;  // two walls
  double kernel_tol = 1e-6;                          // two walls: accuracy of the tabulated kernel
  std::string kernel_cache;                          // two walls: HDF5 file caching the table ("" = build every run)
  int wall_order = 12;      // two walls: order of the grid for the kernel's smooth part (default p)
  bool pair_cutoff = true;  // spectral smooth part: pairs of cells beyond its cutoff through the field alone
  WallSmooth wall_smooth = WallSmooth::table;  // periodic box between two walls (the scene's "auto" resolved)
  int precondition_every = 20;   // semi-implicit: steps between rebuilds of the per-cell preconditioner (0: none)
  double volume_correction = 0;  // > 0: a cell whose |dV/V0| exceeds it is shifted back to V0 along its normal
  /// semi-implicit or ros2: linearly implicit steps (the linear solver, the preconditioner)
  bool semi_implicit() const { return integrator == Integrator::semi_implicit || integrator == Integrator::ros2; }
};

struct Output {
  double every = 0.1;  // diagnostics cadence (time units)
  double checkpoint_every = 1.0;
  int checkpoints_kept = 2;  // the newest N checkpoints are kept (0: all of them)
  bool surfaces = true;      // run.h5 + run.xmf
  double surfaces_every = 1.0;
  OutputUnits units = OutputUnits::reduced;  // physical: diagnostics.csv and run.h5 in um, s, Pa ([units] physical)
};

struct Units {
  UnitSystem system = UnitSystem::dimensionless;  // physical: um, s, 1/s, mPa s, uN/m, J in the scene
  double radius_um = 0, viscosity_mPas = 0, shear_rate_per_s = 0;
};

struct Scene {
  std::string file;
  Units units;
  std::string placement;  // how the cells were placed at random ("" = as given)
  Walls walls = Walls::none;
  double wall = 0.0;  // one wall: its position x (fluid at x > wall)
  double gap = 0.0;   // two walls: W (walls at x = -W/2, +W/2)
  Lateral lateral = Lateral::unbounded;
  double box_y = 0, box_z = 0;  // periodic box
  double shear_rate = 1.0;
  std::vector<CellConfig> cells;
  std::vector<std::string> notes;  // advice on valid but risky settings, printed by describe()
  Numerics numerics;
  Output output;
};

/// The smallest clearance (in R) a scene may give a cell from a wall and from another cell, measured
/// on the exact surfaces: closer, the near-singular quadrature would need a finer grid than the
/// scene's to resolve the thin film.
constexpr double kMinClearance = 0.02;

/// Parses and validates a scene file. Throws bics::Error("FILE:LINE: key: problem; fix") on the
/// first problem found. Writes nothing.
Scene load_scene(const std::string& path);
/// The same from TOML text (name: used in messages).
Scene parse_scene(const std::string& text, const std::string& name);

/// Resolved parameters, dimensionless groups and active effects, as `bics check` prints them.
std::string describe(const Scene& s);

/// What defines a run, as (key, value) pairs with values at full precision: the domain, the flow,
/// the order p and the numerics that shape the solution, and each cell's parameters ("cell2.Ca").
/// A checkpoint stores it; `bics run --resume` refuses any difference from the scene, and
/// `--from` any difference in the domain and the cells' parameters (their centers and axes aside)
/// unless allowed. Keys that may change on resume are not in it: numerics.t_end, numerics.dt,
/// numerics.volume_correction, numerics.kernel_cache, numerics.wall_smooth and numerics.pair_cutoff
/// (evaluators of the same kernel to its tolerance) and the whole [output] table.
std::vector<std::pair<std::string, std::string>> definition(const Scene& s);

/// numerics.wall_smooth = "auto" in a periodic box between two walls: the spectral smooth part
/// where it pays, in boxes whose shorter side is 12 R or more (its setup grows as the box shrinks).
inline bool spectral_smooth_pays(double box_y, double box_z) { return box_y >= 12.0 && box_z >= 12.0; }

/// The lattice vector of the scene's periodic box nearest d (zero without a box): d minus it is
/// the minimum image of a separation d, and a point moved by minus it comes nearest its partner.
inline Eigen::Vector3d nearest_lattice_vector(const Scene& s, const Eigen::Vector3d& d) {
  if (s.lateral != Lateral::periodic) return Eigen::Vector3d::Zero();
  return {0.0, s.box_y * std::round(d.y() / s.box_y), s.box_z * std::round(d.z() / s.box_z)};
}

/// The initial (stress-free reference) shape of a cell at order p: its model's reference shape,
/// symmetry axis turned to `axis`, centroid at `center`.
sh::ShVector initial_shape(const CellConfig& c, int p);

/// The effects a scene activates (docs/theory.md section 8), in words.
std::vector<std::string> active_effects(const Scene& s);

}  // namespace bics::scene
