#pragma once
// The flow anywhere in the fluid, from the cells' shapes and loads. A probe is a sphere of radius r
// that carries no load and has the fluid's viscosity, so it does not disturb the flow: the velocity
// solver gives the flow on its grid points as on any cell's, near-singularly where it comes close to
// a cell. A Stokes velocity is biharmonic, so its mean over a sphere is exactly u + r^2/6 lap u
// (Pizzetti's formula); the means over the radii r and r/2 give the velocity at the centre and its
// Laplacian. The mean over radius r is also Faxen's velocity of a free rigid sphere of that radius
// placed there (without the disturbance it would make itself).
#include <Eigen/Core>
#include <vector>

#include "bics/solver/velocity.hpp"

namespace bics::solver {

struct ProbeValue {
  Eigen::Vector3d center;
  Eigen::Vector3d u;          // the velocity at the centre
  Eigen::Vector3d mean;       // its mean over the sphere of radius r
  Eigen::Vector3d laplacian;  // lap u at the centre
};

/// The flow of the cells with shapes x, loads f and bodies (as VelocitySolver::solve takes them) at
/// the probe centres, with probe spheres of radius r. One rank (the solver's communicator of size 1).
std::vector<ProbeValue> probe(VelocitySolver& solver, const std::vector<sh::ShVector>& x,
                              const std::vector<sh::ShVector>& f, const std::vector<Body>& bodies,
                              const std::vector<Eigen::Vector3d>& centers, double r);

}  // namespace bics::solver
