#pragma once
// The flow anywhere in the fluid, from the cells' shapes and loads. A probe is a sphere of radius r
// that carries no load and has the fluid's viscosity, so it does not disturb the flow: the velocity
// solver gives the flow on its grid points as on any cell's, near-singularly where it comes close to
// a cell. A Stokes velocity is biharmonic, so its mean over a sphere is exactly u + r^2/6 lap u
// (Pizzetti's formula); the means over the radii r and r/2 give the velocity at the centre and its
// Laplacian. The mean over radius r is also Faxen's velocity of a free rigid sphere of that radius
// placed there (without the disturbance it would make itself).
//
// The velocity of a cell is that of its volume centroid, dc/dt = (1/V) int (x - c)(u.n) dA over its
// surface (the volume mean of the flow inside it; a rigid body's translation). For fixed shapes it is
// linear in the loads, V[f_1 + f_2] = V[f_1] + V[f_2] - V[0]: with only some cells' loads given it
// splits a cell's motion into the parts due to each cell's membrane (its own and its neighbours').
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

struct CellMotion {
  Eigen::Vector3d centroid;  // of the enclosed volume
  Eigen::Vector3d velocity;  // its velocity
};

/// The centroid and its velocity for every cell of shapes x, loads f and bodies (one rank).
std::vector<CellMotion> cell_velocities(VelocitySolver& solver, const std::vector<sh::ShVector>& x,
                                        const std::vector<sh::ShVector>& f, const std::vector<Body>& bodies);

}  // namespace bics::solver
