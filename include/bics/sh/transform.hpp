#pragma once
// Forward (analysis) and backward (synthesis) spherical-harmonic transforms on the grid of
// order p: FFTW in longitude, precomputed fully normalized Legendre tables in latitude.
// Analysis of a band-limited field (degree <= p) is exact: the Gauss rule integrates the
// products, and 2p+2 longitudes resolve every m <= p.
//
// Cost: O(p^3) per field (Legendre, matrix products) + O(p^2 log p) (FFT).
// FFTW plans are made with FFTW_ESTIMATE, so results are bit-identical from run to run
// and rank to rank. An ShTransform owns FFT buffers: use one per thread.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "bics/sh/coeffs.hpp"
#include "bics/sh/grid.hpp"

namespace bics::sh {

/// Which derivative a synthesis returns.
enum class Deriv { None, Theta, Phi, ThetaTheta, ThetaPhi, PhiPhi };

using GridVector = std::array<GridField, 3>;

/// A field and its first and second derivatives on the grid.
struct GridDerivatives {
  GridField f, f_t, f_p, f_tt, f_tp, f_pp;
};

class ShTransform {
 public:
  explicit ShTransform(int p);
  ~ShTransform();
  ShTransform(const ShTransform&) = delete;
  ShTransform& operator=(const ShTransform&) = delete;

  int order() const { return grid_.order(); }
  const ShGrid& grid() const { return grid_; }

  /// Coefficients of order p of a field sampled on the grid.
  ShCoeffs analyze(const GridField& f) const;
  ShVector analyze(const GridVector& f) const;

  /// The field (or a derivative) on the grid. Coefficients of order below p are
  /// zero-padded; of order above p they are refused (resample them explicitly).
  GridField synthesize(const ShCoeffs& c, Deriv d = Deriv::None) const;
  GridVector synthesize(const ShVector& c, Deriv d = Deriv::None) const;
  /// Value and all first and second derivatives at once (shares the Legendre sums).
  GridDerivatives synthesize_derivatives(const ShCoeffs& c) const;

  /// d/dphi of a grid field by FFT on each latitude ring (degrees up to p per ring; the ring's
  /// Nyquist mode is dropped). For fields that are smooth along rings but not on the sphere.
  GridField d_phi(const GridField& f) const;

  /// Legendre table of order m (rows: latitudes, columns: l = m..p) and its theta-derivatives.
  const Eigen::MatrixXd& legendre(int m) const { return P_[m]; }

 private:
  // Legendre sums G_m(theta_i) = sum_l c_lm T_m(i, l) into the half-spectrum buffer.
  void legendre_sum(const std::vector<Eigen::MatrixXd>& T, const ShCoeffs& c,
                    std::vector<std::complex<double>>& G) const;
  // half-spectrum (nlat x (nlon/2+1)) times (i m)^power -> grid field
  GridField fourier_synthesis(const std::vector<std::complex<double>>& G, int phi_power) const;

  ShGrid grid_;
  int nhalf_;
  std::vector<Eigen::MatrixXd> P_, dP_, d2P_;
  struct Fft;
  std::unique_ptr<Fft> fft_;
};

/// f(theta, phi) at an arbitrary point, O(p^2).
double evaluate(const ShCoeffs& c, double theta, double phi);
Eigen::Vector3d evaluate(const ShVector& c, double theta, double phi);

/// Several fields at one point with one Legendre table: out[k] = fields[k](theta, phi).
void evaluate(const std::vector<const ShCoeffs*>& fields, double theta, double phi, std::vector<double>& out);

/// A vector field and its first and second parameter derivatives at one point.
struct PointDerivatives {
  Eigen::Vector3d x, x_t, x_p, x_tt, x_tp, x_pp;
};
PointDerivatives evaluate_derivatives(const ShVector& c, double theta, double phi);

/// Spherical angles (theta in [0, pi], phi in [0, 2 pi)) of a nonzero vector.
void to_spherical(const Eigen::Vector3d& v, double& theta, double& phi);

}  // namespace bics::sh
