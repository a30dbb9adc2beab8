#pragma once
// The smooth part of the laterally periodic two-wall kernel by an Ewald-type split (docs/walls.md,
// "A spectral smooth part"): with D = S + B_lower + B_upper (the Stokeslet and both walls' Blake
// images) and Hasimoto's split D = D^R + D^F (kernels/screened.hpp),
//   G_per(x, y) - D(x - y) = H(x, y) - D^F(x - y) + sum over the other images of D^R,
//   H = G_per - sum over all images of D^R,
// where y is the source's image nearest x. H is smooth and periodic; per lateral wavevector k its
// transform is H^(k) = R^(k) + D^F^(k), R^ = G_W^ - B^ the Liron-Mochon remainder (exact per k,
// kernels/liron_mochon.hpp) and D^F^ the screened singularities' transform (a quadrature across the
// gap); it decays like exp(-k W) and exp(-k^2/(4 xi^2)). The other images' D^R is below the
// tolerance when xi >= sqrt(ln(1/tol))/d, d the smallest distance to another image.
//
// This class evaluates H mode by mode for a given pair of points (a reference for the fast sum over
// many points, which is still to come); H^(0) follows the periodic-pressure convention.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <utility>
#include <vector>

namespace bics::kernels {

class TwoWallSpectral {
 public:
  struct Options {
    double tol = 1e-8;
    double min_image_distance = 0.0;  // d; 0: min(Ly, Lz)/2 - 2.2 (cells of radius 1.1 at most)
  };
  /// walls at x = -W/2 and W/2, box Ly x Lz in (y, z)
  TwoWallSpectral(double W, double Ly, double Lz, const Options& opt);

  /// A tensor's transform in the frame (global x, k-hat, t-hat): row velocity, column force.
  struct Mode {
    std::complex<double> nn, nk, kn, kk, tt;
  };
  /// D^F^(k): the screened Stokeslet and both walls' screened Blake images; heights x in (-W/2, W/2)
  Mode screened_images(double k, double xt, double xs) const;
  /// H^(k) = R^(k) + D^F^(k), k > 0
  Mode far_mode(double k, double xt, double xs) const;
  /// The quadrature across the gap of a wavenumber k, for many pairs of heights at that k.
  struct Quadrature;
  std::shared_ptr<const Quadrature> quadrature(double k) const;
  Mode screened_images(const Quadrature& q, double k, double xt, double xs) const;
  Mode far_mode(const Quadrature& q, double k, double xt, double xs) const;
  /// H(x, y) summed over the modes |k| <= k_max
  Eigen::Matrix3d far_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;
  /// G_per(x, y) - D(x - y): the periodic smooth part for a source y at its image nearest x
  Eigen::Matrix3d smooth_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;

  /// H^'s term k = 0 at a pair of heights: its nn entry and its (isotropic) lateral entry
  std::pair<double, double> zero_mode(double xt, double xs) const;

  double xi() const { return xi_; }
  /// d: beyond it the screened part D^R of the Stokeslet and of its images is below the tolerance
  /// (relative to D), so pairs of points further apart need only H
  double cutoff() const { return d_; }
  double k_max() const { return k_max_; }
  double gap() const { return W_; }
  double box_y() const { return Ly_; }
  double box_z() const { return Lz_; }
  int modes() const { return int(modes_.size()); }

 private:
  double W_, Ly_, Lz_, d_, xi_, k_max_;
  struct Wave {
    double ky, kz;
  };
  std::vector<Wave> modes_;  // k != 0 with |k| <= k_max
};

}  // namespace bics::kernels

#include <memory>

#include "bics/kernels/kernel.hpp"

namespace bics::kernels {

/// The sum over many points of TwoWallSpectral's smooth part: H by Chebyshev interpolation across
/// the gap (its transform at nx nodes per mode, tabulated once) and a non-uniform FFT along the
/// walls (spreading by the "exponential of semicircle" kernel, Barnett, Magland & af Klinteberg
/// 2019, on FFTW), the near image's D^F over pairs of points in closed form.
class TwoWallSpectralSum {
 public:
  /// nx: Chebyshev nodes across the gap (0: from the tolerance)
  explicit TwoWallSpectralSum(const TwoWallSpectral& sp, double tol, int nx = 0);
  ~TwoWallSpectralSum();
  /// H's field of the sources y with densities q, on the grid: made once, read at any targets
  struct Field {
    std::vector<double> grid;  // per target node and component, the inverse transform on the grid
  };
  Field spread(const Points& y, const Points& q) const;
  /// u_i += the field at the targets x
  void interpolate(const Field& f, const Points& x, Points& u) const;
  /// u_i += sum_j H(x_i, y_j) q_j over all targets and sources (periodic: any images of them)
  void add_periodic(const Points& x, const Points& y, const Points& q, Points& u) const {
    interpolate(spread(y, q), x, u);
  }
  /// u_i -= sum_j D^F(x_i - y_j) q_j, the sources y at their images nearest the targets
  void subtract_near(const Points& x, const Points& y, const Points& q, Points& u) const;
  int nodes() const { return nx_; }
  /// TwoWallSpectral's cutoff: beyond it a pair of points needs only the field
  double cutoff() const;
  int grid_y() const { return mry_; }
  int grid_z() const { return mrz_; }
  double setup_seconds() const { return setup_seconds_; }

 private:
  const TwoWallSpectral& sp_;
  int nx_, my_, mz_, mry_, mrz_, width_;  // width_: the spreading kernel's points per dimension
  double W_, Ly_, Lz_, beta_, setup_seconds_ = 0.0;
  std::vector<double> xa_, wa_;  // Chebyshev nodes and barycentric weights
  struct HalfMode {
    int a, c, m;  // mode (a, c), c >= 0, and its |k| in the table (-1: k = 0)
    double ky, kz, deconv;
  };
  std::vector<HalfMode> modes_;
  std::vector<TwoWallSpectral::Mode> table_;  // [m][a][b]
  std::vector<double> nn0_, tt0_;             // k = 0: [a][b]
  struct Fft;
  std::unique_ptr<Fft> fft_;
  void lagrange(double x, double* l) const;
  void kernel_1d(double t, int n, int& i0, double* g) const;
  double kernel_transform(double k, int n) const;
  struct Stencil {
    explicit Stencil(int w) : gy(w), gz(w), jy(w), jz(w) {}
    std::vector<double> gy, gz;
    std::vector<int> jy, jz;
  };
  void make_stencil(double py, double pz, Stencil& st) const;
  static double wrap_(double v, double L);
};

}  // namespace bics::kernels
