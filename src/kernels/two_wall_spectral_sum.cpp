#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bics/kernels/screened.hpp"
#include "bics/kernels/two_wall_spectral.hpp"
#include "bics/util/error.hpp"
#include "bics/util/fftw.hpp"

namespace bics::kernels {

namespace {
using cd = std::complex<double>;
// the smallest n >= m of the form 2^a 3^b 5^c (a fast FFT length)
int fft_length(int m) {
  for (int n = std::max(m, 2);; ++n) {
    int r = n;
    for (int f : {2, 3, 5})
      while (r % f == 0) r /= f;
    if (r == 1) return n;
  }
}
}  // namespace

struct TwoWallSpectralSum::Fft : util::FftwPair {
  int channels = 0, my = 0, mz = 0;
  std::size_t real_size() const { return std::size_t(my) * mz; }
  std::size_t half_size() const { return std::size_t(my) * (mz / 2 + 1); }
};

TwoWallSpectralSum::TwoWallSpectralSum(const TwoWallSpectral& sp, double tol, int nx)
    : sp_(sp), fft_(std::make_unique<Fft>()) {
  const auto t0 = std::chrono::steady_clock::now();
  W_ = sp.gap(), Ly_ = sp.box_y(), Lz_ = sp.box_z();
  const double L = std::log10(1.0 / tol);
  // nodes across the gap: measured for xi of about 0.6 (the box 18 x 36); the screened
  // singularities' transform narrows in height as xi grows
  nx_ = nx > 0 ? nx : int(std::ceil((6 + 1.4 * L) * std::max(1.0, sp.xi() / 0.6)));
  // the spreading kernel exp(beta (sqrt(1 - z^2) - 1)) on width_ grid points at oversampling 2:
  // error about 10^-(width_ - 1) (Barnett, Magland & af Klinteberg 2019), one digit to spare
  width_ = int(std::ceil(L)) + 2;
  beta_ = 2.30 * width_;
  // Chebyshev points of the first kind across the gap (interior: the kernel at a wall is a limit)
  for (int a = 0; a < nx_; ++a) {
    const double th = M_PI * (2 * a + 1) / (2.0 * nx_);
    xa_.push_back(-0.5 * W_ * std::cos(th));
    wa_.push_back((a % 2 ? -1.0 : 1.0) * std::sin(th));
  }
  const double kmax = sp.k_max();
  my_ = int(std::floor(kmax * Ly_ / (2 * M_PI))), mz_ = int(std::floor(kmax * Lz_ / (2 * M_PI)));
  mry_ = fft_length(2 * (2 * my_ + 1)), mrz_ = fft_length(2 * (2 * mz_ + 1));
  if (mrz_ % 2) mrz_ = fft_length(mrz_ + 1);
  // the modes of the half spectrum (c >= 0) within k_max, and their distinct |k|
  std::vector<double> ks;
  // the deconvolution's factors 2 pi / phi^(k), once per |a| and per c (phi is even)
  std::vector<double> dy(my_ + 1), dz(mz_ + 1);
  for (int a = 0; a <= my_; ++a) dy[a] = 2 * M_PI / kernel_transform(a, mry_);
  for (int c = 0; c <= mz_; ++c) dz[c] = 2 * M_PI / kernel_transform(c, mrz_);
  for (int a = -my_; a <= my_; ++a)
    for (int c = 0; c <= mz_; ++c) {
      const double ky = 2 * M_PI * a / Ly_, kz = 2 * M_PI * c / Lz_, k2 = ky * ky + kz * kz;
      if (k2 > kmax * kmax) continue;
      const double deconv = dy[std::abs(a)] * dz[c];
      modes_.push_back({a, c, -1, ky, kz, deconv});
      if (a != 0 || c != 0) ks.push_back(std::sqrt(k2));
    }
  std::sort(ks.begin(), ks.end());
  std::vector<double> uk;
  for (double k : ks)
    if (uk.empty() || k > uk.back() * (1 + 1e-12)) uk.push_back(k);
  for (HalfMode& h : modes_)
    if (h.a != 0 || h.c != 0) {
      const double k = std::hypot(h.ky, h.kz);
      h.m = int(std::lower_bound(uk.begin(), uk.end(), k * (1 - 1e-12)) - uk.begin());
    }
  // the transform at the node pairs, per distinct |k|, and the k = 0 term (as TwoWallSpectral)
  const int n2 = nx_ * nx_;
  table_.resize(uk.size() * n2);
  for (std::size_t m = 0; m < uk.size(); ++m) {
    const auto quad = sp.quadrature(uk[m]);
    for (int a = 0; a < nx_; ++a)
      for (int b = 0; b < nx_; ++b) table_[m * n2 + a * nx_ + b] = sp.far_mode(*quad, uk[m], xa_[a], xa_[b]);
  }
  nn0_.resize(n2), tt0_.resize(n2);
  for (int a = 0; a < nx_; ++a)
    for (int b = 0; b < nx_; ++b) {
      const auto z = sp.zero_mode(xa_[a], xa_[b]);
      nn0_[a * nx_ + b] = z.first, tt0_[a * nx_ + b] = z.second;
    }
  // FFTW: 3 nx channels (force component, source node), real grids mry x mrz
  fft_->channels = 3 * nx_, fft_->my = mry_, fft_->mz = mrz_;
  fft_->real = fftw_alloc_real(fft_->real_size() * fft_->channels);
  fft_->half = fftw_alloc_complex(fft_->half_size() * fft_->channels);
  const int n[2] = {mry_, mrz_};
  fft_->r2c = fftw_plan_many_dft_r2c(2, n, fft_->channels, fft_->real, nullptr, 1, int(fft_->real_size()), fft_->half,
                                     nullptr, 1, int(fft_->half_size()), FFTW_ESTIMATE);
  fft_->c2r = fftw_plan_many_dft_c2r(2, n, fft_->channels, fft_->half, nullptr, 1, int(fft_->half_size()), fft_->real,
                                     nullptr, 1, int(fft_->real_size()), FFTW_ESTIMATE);
  require(fft_->r2c && fft_->c2r, "TwoWallSpectralSum: FFTW could not plan the transforms");
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TwoWallSpectralSum::~TwoWallSpectralSum() = default;

double TwoWallSpectralSum::cutoff() const { return sp_.cutoff(); }

void TwoWallSpectralSum::lagrange(double x, double* l) const {
  double s = 0.0;
  for (int a = 0; a < nx_; ++a) {
    const double d = x - xa_[a];
    if (d == 0.0) {
      for (int b = 0; b < nx_; ++b) l[b] = a == b ? 1.0 : 0.0;
      return;
    }
    l[a] = wa_[a] / d, s += l[a];
  }
  for (int a = 0; a < nx_; ++a) l[a] /= s;
}

// a point's spreading stencil: the kernel's values along y and z and the wrapped grid indices
void TwoWallSpectralSum::make_stencil(double py, double pz, Stencil& st) const {
  int iy, iz;
  kernel_1d(wrap_(py, Ly_), mry_, iy, st.gy.data());
  kernel_1d(wrap_(pz, Lz_), mrz_, iz, st.gz.data());
  for (std::size_t s = 0; s < st.jy.size(); ++s) {
    st.jy[s] = ((iy + int(s)) % mry_ + mry_) % mry_;
    st.jz[s] = ((iz + int(s)) % mrz_ + mrz_) % mrz_;
  }
}

// a lateral coordinate as the angle 2 pi v/L in [0, 2 pi)
double TwoWallSpectralSum::wrap_(double v, double L) {
  const double t = std::fmod(v, L);
  return 2 * M_PI * (t < 0 ? t + L : t) / L;
}

// the kernel phi(t - t_m) = exp(beta (sqrt(1 - z^2) - 1)), z = (t - t_m)/alpha, alpha = width h/2,
// at the width_ grid points t_m = m h (h = 2 pi/n) within alpha of the normalized coordinate t in
// [0, 2 pi): the first index i0 (unwrapped) and the values
void TwoWallSpectralSum::kernel_1d(double t, int n, int& i0, double* g) const {
  const double h = 2 * M_PI / n, alpha = 0.5 * width_ * h;
  i0 = int(std::ceil((t - alpha) / h));
  for (int l = 0; l < width_; ++l) {
    const double z = (t - (i0 + l) * h) / alpha, r = 1.0 - z * z;
    g[l] = r > 0 ? std::exp(beta_ * (std::sqrt(r) - 1.0)) : 0.0;
  }
}

// phi's Fourier transform int phi(t) e^(-i k t) dt at the integer k on a grid of n points: Gauss-
// Legendre on [-1, 1] (phi is even; 200 nodes resolve it, and cos(k alpha z) with k alpha < pi width/2,
// to round-off)
double TwoWallSpectralSum::kernel_transform(double k, int n) const {
  static const std::vector<std::pair<double, double>> gl = [] {
    const int m = 200;
    std::vector<std::pair<double, double>> r;
    for (int i = 1; i <= m; ++i) {
      double x = std::cos(M_PI * (i - 0.25) / (m + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int j = 2; j <= m; ++j) {
          const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
          p0 = p1, p1 = p2;
        }
        dp = m * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      r.emplace_back(x, 2.0 / ((1.0 - x * x) * dp * dp));
    }
    return r;
  }();
  const double alpha = 0.5 * width_ * 2 * M_PI / n;
  double s = 0.0;
  for (const auto& [z, w] : gl) s += w * std::exp(beta_ * (std::sqrt(1.0 - z * z) - 1.0)) * std::cos(k * alpha * z);
  return alpha * s;
}

TwoWallSpectralSum::Field TwoWallSpectralSum::spread(const Points& y, const Points& q) const {
  const int nch = fft_->channels, w = width_;
  const std::size_t rs = fft_->real_size(), hs = fft_->half_size();
  std::fill(fft_->real, fft_->real + rs * nch, 0.0);
  std::vector<double> l(nx_), gyz(w * w);
  Stencil st(w);
  // spread the sources' channels L_b(x_j) q_j onto the grids
  for (Eigen::Index j = 0; j < y.rows(); ++j) {
    make_stencil(y(j, 1), y(j, 2), st);
    for (int s = 0; s < w; ++s)
      for (int t = 0; t < w; ++t) gyz[s * w + t] = st.gy[s] * st.gz[t];
    lagrange(y(j, 0), l.data());
    const bool contiguous = st.jz[w - 1] == st.jz[0] + w - 1;
    for (int b = 0; b < nx_; ++b)
      for (int c = 0; c < 3; ++c) {
        const double v = l[b] * q(j, c);
        double* g = fft_->real + rs * (3 * b + c);
        for (int s = 0; s < w; ++s) {
          double* row = g + std::size_t(st.jy[s]) * mrz_;
          const double* k = gyz.data() + s * w;
          if (contiguous) {  // the stencil does not wrap along z: a loop that vectorizes
            double* r0 = row + st.jz[0];
            for (int t = 0; t < w; ++t) r0[t] += v * k[t];
          } else {
            for (int t = 0; t < w; ++t) row[st.jz[t]] += v * k[t];
          }
        }
      }
  }
  fftw_execute(fft_->r2c);
  // per mode: the sources' moments F_b (deconvolved), U_a = sum_b H^_ab F_b, pre-scaled for the
  // inverse; every other entry of the half spectrum zero
  const int n2 = nx_ * nx_;
  const double norm = 1.0 / (double(mry_) * mrz_), area = Ly_ * Lz_;
  std::vector<cd> out(modes_.size() * nch);
  std::vector<cd> F(nch);
  std::vector<double> fr(nx_), fi(nx_), kr(nx_), ki(nx_), tr(nx_), ti(nx_);
  for (std::size_t i = 0; i < modes_.size(); ++i) {
    const HalfMode& h = modes_[i];
    const std::size_t at = std::size_t((h.a % mry_ + mry_) % mry_) * (mrz_ / 2 + 1) + h.c;
    for (int ch = 0; ch < nch; ++ch) {
      const fftw_complex& v = fft_->half[hs * ch + at];
      F[ch] = cd(v[0], v[1]) * (h.deconv * norm);
    }
    cd* U = out.data() + i * nch;
    if (h.m < 0) {  // k = 0
      for (int a = 0; a < nx_; ++a) {
        cd ux = 0, uy = 0, uz = 0;
        for (int b = 0; b < nx_; ++b) {
          ux += nn0_[a * nx_ + b] * F[3 * b], uy += tt0_[a * nx_ + b] * F[3 * b + 1],
              uz += tt0_[a * nx_ + b] * F[3 * b + 2];
        }
        U[3 * a] = ux, U[3 * a + 1] = uy, U[3 * a + 2] = uz;
      }
    } else {
      // in the mode's frame (n, k along the wavevector, t across it): the moments' components,
      // then U_a = sum_b T_ab F_b in real arithmetic
      const double k = std::hypot(h.ky, h.kz), cy = h.ky / k, cz = h.kz / k;
      const TwoWallSpectral::Mode* T = table_.data() + std::size_t(h.m) * n2;
      for (int b = 0; b < nx_; ++b) {
        const cd fk = cy * F[3 * b + 1] + cz * F[3 * b + 2], ft = -cz * F[3 * b + 1] + cy * F[3 * b + 2];
        fr[b] = F[3 * b].real(), fi[b] = F[3 * b].imag(), kr[b] = fk.real(), ki[b] = fk.imag(), tr[b] = ft.real(),
        ti[b] = ft.imag();
      }
      for (int a = 0; a < nx_; ++a) {
        const TwoWallSpectral::Mode* Ta = T + a * nx_;
        double unr = 0, uni = 0, ukr = 0, uki = 0, utr = 0, uti = 0;
#pragma omp simd reduction(+ : unr, uni, ukr, uki, utr, uti)
        for (int b = 0; b < nx_; ++b) {
          const TwoWallSpectral::Mode& t = Ta[b];
          const double nnr = t.nn.real(), nni = t.nn.imag(), nkr = t.nk.real(), nki = t.nk.imag();
          const double knr = t.kn.real(), kni = t.kn.imag(), kkr = t.kk.real(), kki = t.kk.imag();
          const double ttr = t.tt.real(), tti = t.tt.imag();
          unr += nnr * fr[b] - nni * fi[b] + nkr * kr[b] - nki * ki[b];
          uni += nnr * fi[b] + nni * fr[b] + nkr * ki[b] + nki * kr[b];
          ukr += knr * fr[b] - kni * fi[b] + kkr * kr[b] - kki * ki[b];
          uki += knr * fi[b] + kni * fr[b] + kkr * ki[b] + kki * kr[b];
          utr += ttr * tr[b] - tti * ti[b];
          uti += ttr * ti[b] + tti * tr[b];
        }
        const cd un(unr, uni), uk(ukr, uki), ut(utr, uti);
        U[3 * a] = un, U[3 * a + 1] = cy * uk - cz * ut, U[3 * a + 2] = cz * uk + cy * ut;
      }
    }
    for (int ch = 0; ch < nch; ++ch) U[ch] *= h.deconv / area;
  }
  std::fill(reinterpret_cast<double*>(fft_->half), reinterpret_cast<double*>(fft_->half) + 2 * hs * nch, 0.0);
  for (std::size_t i = 0; i < modes_.size(); ++i) {
    const HalfMode& h = modes_[i];
    const std::size_t at = std::size_t((h.a % mry_ + mry_) % mry_) * (mrz_ / 2 + 1) + h.c;
    for (int ch = 0; ch < nch; ++ch) {
      fft_->half[hs * ch + at][0] = out[i * nch + ch].real();
      fft_->half[hs * ch + at][1] = out[i * nch + ch].imag();
    }
  }
  fftw_execute(fft_->c2r);
  return Field{std::vector<double>(fft_->real, fft_->real + rs * nch)};
}

void TwoWallSpectralSum::interpolate(const Field& f, const Points& x, Points& u) const {
  require(f.grid.size() == fft_->real_size() * fft_->channels, "TwoWallSpectralSum: a field of another grid");
  const int w = width_;
  const std::size_t rs = fft_->real_size();
  const double norm = 1.0 / (double(mry_) * mrz_);
  std::vector<double> l(nx_);
  Stencil st(w);
  // u_i = sum_a L_a(x_i) (1/(Mry Mrz)) sum_m g(rho_i - rho_m) U~_a(rho_m)
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    make_stencil(x(i, 1), x(i, 2), st);
    lagrange(x(i, 0), l.data());
    const bool contiguous = st.jz[w - 1] == st.jz[0] + w - 1;
    for (int c = 0; c < 3; ++c) {
      double acc = 0.0;
      for (int a = 0; a < nx_; ++a) {
        const double* g = f.grid.data() + rs * (3 * a + c);
        double s = 0.0;
        for (int r = 0; r < w; ++r) {
          const double* row = g + std::size_t(st.jy[r]) * mrz_;
          double t = 0.0;
          if (contiguous) {
            const double* r0 = row + st.jz[0];
#pragma omp simd reduction(+ : t)
            for (int v = 0; v < w; ++v) t += st.gz[v] * r0[v];
          } else {
            for (int v = 0; v < w; ++v) t += st.gz[v] * row[st.jz[v]];
          }
          s += st.gy[r] * t;
        }
        acc += l[a] * s;
      }
      u(i, c) += acc * norm;
    }
  }
}

void TwoWallSpectralSum::subtract_near(const Points& x, const Points& y, const Points& q, Points& u) const {
  const std::size_t n = std::size_t(y.rows());
  std::vector<double> buf(6 * n);
  for (std::size_t j = 0; j < n; ++j)
    for (int c = 0; c < 3; ++c) buf[c * n + j] = y(Eigen::Index(j), c), buf[(3 + c) * n + j] = q(Eigen::Index(j), c);
  const double* ys[3] = {buf.data(), buf.data() + n, buf.data() + 2 * n};
  const double* qs[3] = {buf.data() + 3 * n, buf.data() + 4 * n, buf.data() + 5 * n};
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double xt[3] = {x(i, 0), x(i, 1), x(i, 2)};
    double acc[3] = {0.0, 0.0, 0.0};
    add_two_wall_far(xt, ys, qs, n, W_, sp_.xi(), acc);
    for (int c = 0; c < 3; ++c) u(i, c) -= acc[c];
  }
}

}  // namespace bics::kernels
