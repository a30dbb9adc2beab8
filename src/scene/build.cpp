#include "bics/scene/build.hpp"

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"

namespace bics::scene {

RunModel build(const Scene& s, MPI_Comm comm) {
  RunModel m;
  if (s.walls == Walls::none)
    m.kernel = std::make_unique<kernels::FreeSpaceKernel>();
  else if (s.walls == Walls::one)
    m.kernel = std::make_unique<kernels::BlakeKernel>(s.wall, 1);
  else if (s.numerics.kernel == KernelEvaluation::exact)
    m.kernel = std::make_unique<kernels::TwoWallKernel>(s.gap);
  else {
    kernels::TwoWallTable::Options o;
    o.tol = s.numerics.kernel_tol;
    o.cache = s.numerics.kernel_cache;
    o.comm = comm;
    if (s.lateral == Lateral::periodic) {
      auto k = std::make_unique<kernels::PeriodicTwoWallKernel>(s.gap, o, s.box_y, s.box_z);
      if (s.numerics.wall_smooth == WallSmooth::spectral) k->enable_spectral_smooth(s.numerics.kernel_tol);
      m.kernel = std::move(k);
    } else
      m.kernel = std::make_unique<kernels::TwoWallKernel>(s.gap, o);
  }
  const int p = s.numerics.p, q = s.numerics.upsample * p;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = q;
  d.gmres_rtol = s.numerics.gmres_rtol;
  d.near_singular = s.numerics.near_singular;
  d.pair_cutoff = s.numerics.pair_cutoff;
  if (s.walls == Walls::two && s.numerics.wall_order != p) d.q_wall = s.numerics.wall_order;
  m.solver = std::make_unique<solver::VelocitySolver>(*m.kernel, solver::ShearFlow{s.shear_rate}, d, comm);
  if (s.numerics.semi_implicit())
    m.linear = std::make_unique<solver::VelocitySolver>(*m.kernel, solver::ShearFlow{0.0}, d, comm);
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int n = int(s.cells.size());
  m.first = int(std::int64_t(rank) * n / size);
  const int last = int(std::int64_t(rank + 1) * n / size);
  std::vector<solver::CellSpec> cells;
  for (int i = m.first; i < last; ++i) {
    const CellConfig& c = s.cells[i];
    const sh::ShVector x0 = initial_shape(c, p);
    solver::CellSpec spec;
    if (c.model == Model::rigid) {
      spec.body = solver::Body::rigid_particle();
    } else {
      spec.body = solver::Body::fluid(c.viscosity_ratio);
      spec.membrane = std::make_unique<membrane::Membrane>(x0, s.numerics.load_upsample * p);
      if (c.model == Model::drop) {
        spec.membrane->add(std::make_unique<membrane::SurfaceTensionLaw>(s.shear_rate / c.Ca));
        spec.normal_motion = true;
      } else {
        const double Gs = s.shear_rate / c.Ca;  // Ca = mu gamma_dot R/G_s with mu = R = 1
        if (c.law == Law::skalak)
          spec.membrane->add(std::make_unique<membrane::SkalakLaw>(Gs, c.C));
        else
          spec.membrane->add(std::make_unique<membrane::NeoHookeanLaw>(Gs));
        if (c.bending > 0)
          spec.membrane->add(std::make_unique<membrane::HelfrichLaw>(c.bending * Gs, c.spontaneous_curvature));
      }
    }
    cells.push_back(std::move(spec));
    m.initial.push_back(x0);
  }
  m.model = std::make_unique<solver::CellModel>(*m.solver, std::move(cells));
  return m;
}

solver::SimulationOptions simulation_options(const Scene& s) {
  solver::SimulationOptions o;
  o.dt = s.numerics.dt;
  o.volume_correction_above = s.numerics.volume_correction;
  if (s.numerics.integrator == Integrator::heun)
    o.stepper = solver::SimulationOptions::Stepper::Heun2;
  else if (s.numerics.integrator == Integrator::rk4)
    o.stepper = solver::SimulationOptions::Stepper::Classic4;
  else if (s.numerics.semi_implicit()) {
    o.stepper = solver::SimulationOptions::Stepper::SemiImplicit;
    o.semi.order = s.numerics.integrator == Integrator::ros2 ? 2 : 1;
    o.semi.precondition_every = s.numerics.precondition_every;
    o.semi.gmres_rtol = s.numerics.gmres_rtol;
  } else {
    o.stepper = solver::SimulationOptions::Stepper::Adaptive23;
    o.adaptive.rtol = s.numerics.tolerance;
    o.adaptive.atol = 1e-3 * s.numerics.tolerance;
    o.adaptive.dt_max = s.output.every;
  }
  return o;
}

}  // namespace bics::scene
