#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/sh/grid.hpp"
#include "bics/util/error.hpp"
#include "bics/util/hdf5.hpp"
#include "bics/util/log.hpp"
#include "lagrange.hpp"
#include "liron_mochon.hpp"

namespace bics::kernels {

namespace {
constexpr double kFormat = 4.0;
// parity of the seven scalars in signed rho (g0..g4, p0, p1)
constexpr double kParity[7] = {1.0, -1.0, -1.0, 1.0, 1.0, 1.0, -1.0};

// Nodes per gap W and interpolation degree for a tolerance (measured against the exact
// evaluator, bics accuracy green; docs/walls.md).
struct Resolution {
  int N, degree;
};
Resolution resolution(double tol) {
  if (tol >= 1e-4) return {16, 7};
  if (tol >= 1e-6) return {32, 7};
  if (tol >= 1e-8) return {48, 9};
  return {64, 9};
}

// The tensor-product contraction of an N x N x N stencil of the seven scalars with the weights in
// x_s (ws), x_t (wt, dwt) and rho (wr, dwr): values v and, with D, their rho- and x_t-derivatives
// and the two pressure scalars (without D the five velocity scalars only: G needs no more).
// Sizes known at compile time let the compiler unroll and vectorize over the scalars.
template <int N, bool D>
void contract(const double* origin, std::size_t sstride, std::size_t tstride, const double* wr, const double* dwr,
              const double* wt, const double* dwt, const double* ws, double* v, double* vr, double* vt) {
  constexpr int M = D ? 7 : 5;
  for (int a = 0; a < N; ++a) {
    double va[7] = {0}, var[7] = {0}, vat[7] = {0};
    for (int b = 0; b < N; ++b) {
      const double* base = origin + a * sstride + b * tstride;
      double vb[7] = {0}, vbr[7] = {0};
      for (int c = 0; c < N; ++c)
        for (int m = 0; m < M; ++m) {
          vb[m] += wr[c] * base[c * 7 + m];
          if constexpr (D) vbr[m] += dwr[c] * base[c * 7 + m];
        }
      for (int m = 0; m < M; ++m) {
        va[m] += wt[b] * vb[m];
        if constexpr (D) var[m] += wt[b] * vbr[m], vat[m] += dwt[b] * vb[m];
      }
    }
    for (int m = 0; m < M; ++m) {
      v[m] += ws[a] * va[m];
      if constexpr (D) vr[m] += ws[a] * var[m], vt[m] += ws[a] * vat[m];
    }
  }
}
}  // namespace

TwoWallTable::TwoWallTable(double gap, const Options& opt) : W_(gap), tol_(opt.tol) {
  require(gap > 0.0, "the two-wall kernel needs a positive gap W");
  require(opt.tol >= 1e-11 && opt.tol <= 1e-3,
          "numerics.kernel_tol must lie in [1e-11, 1e-3] (the fast two-wall evaluator's accuracy)");
  const Resolution res = resolution(tol_);
  const int N = res.N;
  sten_ = res.degree + 1;
  // beyond rho_far the Hele-Shaw term alone: the rest decays like exp(-pi rho/W)
  rho_far_ = W_ * (std::log(1.0 / tol_) + 5.0) / M_PI;
  ht_ = W_ / N;
  hs_ = W_ / N;
  hr_ = W_ / N;
  // x_t on [0, W + 4h] and x_s on [0, W/2 + 4h] (ghost nodes beyond the far wall and the mid-plane,
  // where the remainder continues analytically, so that stencils stay centred there);
  // rho on [-ghost h, rho_far + sten h] with the ghosts filled by parity
  ghost_ = sten_ / 2;
  nt_ = N + 1 + ghost_;
  ns_ = N / 2 + 1 + ghost_;
  nr_ = int(std::ceil(rho_far_ / hr_)) + ghost_ + sten_;
  rho_mid_ = W_;
  const int ir_mid = ghost_ + int(std::floor(rho_mid_ / hr_));
  nr_near_ = std::min(nr_, ir_mid + sten_ + 2);
  r0_far_ = std::max(ghost_, ir_mid - sten_ - 1);
  int rank = 0;
  MPI_Comm_rank(opt.comm, &rank);
  const auto t0 = std::chrono::steady_clock::now();
  if (!opt.cache.empty() && read_cache(opt.cache)) {
    from_cache_ = true;
  } else {
    build(opt.comm);
    if (!opt.cache.empty() && rank == 0) write_cache(opt.cache);
  }
  far_stencils();
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void TwoWallTable::build(MPI_Comm comm) {
  log::Scope scope(log::event("KernelTwoWallTable"));
  const double H = W_;
  // k rule for the remainder, whose integrands decay like exp(-k d), d >= W - ghost layers:
  // geometric panels towards k = 0, then panels of at most a few Bessel oscillations at rho_far
  std::vector<double> t, w, kq, wq;
  sh::gauss_legendre(16, t, w);
  auto add_panel = [&](double a, double b) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      kq.push_back(a + 0.5 * (b - a) * (t[i] + 1.0));
      wq.push_back(0.5 * (b - a) * w[i]);
    }
  };
  const double unit = 1.0 / H, wpanel = std::min(unit, 2.5 / rho_far_);
  const double dmin = 2.0 * H - (nt_ - 1) * ht_;  // nearest remaining image: 2W - |x_t - x_s|
  require(dmin > 0.1 * H, "two-wall table: the ghost layers reach the images; use fewer ghost nodes");
  const double kmax = 46.0 / dmin;
  double a = 0.0;
  for (int j = 12; j >= 1; --j) add_panel(a, std::ldexp(unit, -j)), a = std::ldexp(unit, -j);
  for (; a < kmax - 1e-12; a += wpanel) add_panel(a, a + wpanel);
  const std::size_t per_s = std::size_t(nt_) * nr_ * 7;
  data_.assign(std::size_t(ns_) * per_s, 0.0);
  far_.assign(std::size_t(ns_) * per_s, 0.0);
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::vector<lm::Bessel> J(nr_);
  for (int is = rank; is < ns_; is += size) {
    const double xs = is * hs_;
    double* slab = data_.data() + is * per_s;
    for (std::size_t q = 0; q < kq.size(); ++q) {
      const double k = kq[q];
      const lm::Modes m = lm::image_modes(k, xs, H);
      for (int ir = ghost_; ir < nr_; ++ir) J[ir] = lm::bessel(k * (ir - ghost_) * hr_);
      for (int it = 0; it < nt_; ++it) {
        const double xt = it * ht_;
        lm::Values v = lm::evaluate(m, xt, H);
        lm::subtract(v, lm::wall_images(k, xs, xt, H));
        double* row = slab + std::size_t(it) * nr_ * 7;
        const double c = wq[q] * k / (2.0 * M_PI);
        for (int ir = ghost_; ir < nr_; ++ir) {
          // the value and pressure integrands of lm::integrands, weighted
          const lm::Bessel& B = J[ir];
          double* cell = row + ir * 7;
          cell[0] += c * v.Wn * B.J0;
          cell[1] -= c * v.Un * B.J1;
          cell[2] += c * v.Wk * B.J1;
          cell[3] += c * (v.Tt * (B.J0 - B.J1x) + v.Uk * B.J1x);
          cell[4] += c * (v.Tt - v.Uk) * B.J2;
          cell[5] += c * v.Pn * B.J0;
          cell[6] += c * v.Pk * B.J1;
        }
      }
    }
    // the far part E = G - (Hele-Shaw) = Q + (Blake images) + S - HS at the nodes from rho_mid on,
    // where S and the images nearly cancel the Hele-Shaw decay of G
    double* fslab = far_.data() + is * per_s;
    for (int it = 0; it < nt_; ++it)
      for (int ir = ghost_; ir < nr_; ++ir) {
        const double rho = (ir - ghost_) * hr_;
        if (ir < r0_far_) continue;
        const double xtp = it * ht_ - 0.5 * H, xsp = xs - 0.5 * H;
        WallScalars e;
        const double* q = slab + (std::size_t(it) * nr_ + ir) * 7;
        for (int c = 0; c < 5; ++c) e.g[c] = q[c];
        e.p = {q[5], q[6]};
        e += blake_image_scalars(rho, xtp, xsp, -0.5 * H, 1, false);
        e += blake_image_scalars(rho, xtp, xsp, 0.5 * H, -1, false);
        e += stokeslet_scalars(rho, xtp, xsp);
        e -= hele_shaw(rho, it * ht_, xs, H);
        double* f = fslab + (std::size_t(it) * nr_ + ir) * 7;
        for (int c = 0; c < 5; ++c) f[c] = e.g[c];
        f[5] = e.p[0];
        f[6] = e.p[1];
      }
    // the near part holds R - C (edge_blend), which vanishes on the walls x_t = +-W/2 and x_s = -W/2,
    // so that its interpolation error vanishes there as G does
    for (int it = 0; it < nt_; ++it)
      for (int ir = ghost_; ir < std::min(nr_, nr_near_); ++ir) {
        const WallScalars c = edge_blend((ir - ghost_) * hr_, it * ht_ - 0.5 * H, xs - 0.5 * H, false);
        double* cell = slab + (std::size_t(it) * nr_ + ir) * 7;
        for (int m = 0; m < 5; ++m) cell[m] -= c.g[m];
        cell[5] -= c.p[0];
        cell[6] -= c.p[1];
      }
    // ghost layers by parity
    for (int it = 0; it < nt_; ++it) {
      double* row = slab + std::size_t(it) * nr_ * 7;
      for (int g = 0; g < ghost_; ++g)
        for (int c = 0; c < 7; ++c) row[g * 7 + c] = kParity[c] * row[(2 * ghost_ - g) * 7 + c];
    }
  }
  // every rank holds the whole table
  if (size > 1) {
    for (int is = 0; is < ns_; ++is)
      MPI_Bcast(data_.data() + is * per_s, int(per_s), MPI_DOUBLE, is % size, comm),
          MPI_Bcast(far_.data() + is * per_s, int(per_s), MPI_DOUBLE, is % size, comm);
  }
  // keep the near part below rho_mid and the far part above it, each with a stencil's margin
  auto compact = [&](std::vector<double>& tab, int lo, int hi) {
    std::vector<double> c(std::size_t(ns_) * nt_ * (hi - lo) * 7);
    for (int is = 0; is < ns_; ++is)
      for (int it = 0; it < nt_; ++it)
        std::copy(tab.begin() + ((std::size_t(is) * nt_ + it) * nr_ + lo) * 7,
                  tab.begin() + ((std::size_t(is) * nt_ + it) * nr_ + hi) * 7,
                  c.begin() + ((std::size_t(is) * nt_ + it) * (hi - lo)) * 7);
    tab = std::move(c);
  };
  compact(data_, 0, nr_near_);
  compact(far_, r0_far_, nr_);
}

namespace {
// out += c s (values, pressure and rho-derivatives; g_x apart)
void axpy(WallScalars& out, double c, const WallScalars& s) {
  for (int i = 0; i < 5; ++i) out.g[i] += c * s.g[i], out.g_rho[i] += c * s.g_rho[i];
  for (int i = 0; i < 2; ++i) out.p[i] += c * s.p[i];
}
}  // namespace

WallScalars TwoWallTable::edge_blend(double rho, double a, double b, bool derivatives) const {
  // G = 0 with the target or the source on a wall, where S and that wall's Blake image cancel, so
  // R = G - S - (both images) is minus the other wall's image there (closed form). C blends these
  // edge values of the square (x_t, x_s) in [L, U] x [L, ...] linearly in x_t and x_s (x_s <= 0 here,
  // so its lower edge only): C = R on the edges x_t = L, x_t = U, x_s = L.
  const double W = W_, L = -0.5 * W, U = 0.5 * W;
  auto upper = [&](double xt, double xs, bool d) { return blake_image_scalars(rho, xt, xs, U, -1, d); };
  auto lower = [&](double xt, double xs, bool d) { return blake_image_scalars(rho, xt, xs, L, 1, d); };
  const WallScalars Es = upper(a, L, derivatives), EtL = upper(L, b, derivatives), EtU = lower(U, b, derivatives);
  const WallScalars EsL = upper(L, L, derivatives), EsU = upper(U, L, derivatives);
  const double phi = (U - b) / W, psiL = (U - a) / W, psiU = (a - L) / W;
  // C = -[phi Es + psiL (EtL - phi EsL) + psiU (EtU - phi EsU)]
  WallScalars dL = EtL, dU = EtU;
  axpy(dL, -phi, EsL);
  axpy(dU, -phi, EsU);
  WallScalars c;
  axpy(c, -phi, Es);
  axpy(c, -psiL, dL);
  axpy(c, -psiU, dU);
  if (derivatives)
    for (int i = 0; i < 5; ++i) c.g_x[i] = -phi * Es.g_x[i] + (dL.g[i] - dU.g[i]) / W;
  return c;
}

WallScalars TwoWallTable::interpolate_far(double rho, double xt, double xs, bool derivatives) const {
  const int n = rho >= rho_sten4_ ? 4 : rho >= rho_sten6_ ? 6 : sten_;
  return interpolate(far_, r0_far_, nr_, rho, xt, xs, derivatives, n);
}

void TwoWallTable::far_stencils() {
  rho_sten4_ = rho_sten6_ = rho_far_;
  if (sten_ <= 6) return;
  // bins of W/4 from rho_mid to rho_far; in each, points with the heights anywhere in the gap, near
  // one wall, near both (0.01 ... 0.05 W away); a bin passes when the lower stencil's values,
  // derivatives and pressure differ from the full stencil's by at most tol/8 (values) and tol/4
  // (derivatives, pressure: the stress kernel) of the largest of G's
  // (the far part at full stencil plus the Hele-Shaw term) at every point
  const double H = W_, bin = 0.25 * H;
  const int nbins = int(std::ceil((rho_far_ - rho_mid_) / bin));
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto height = [&](int kind) {
    if (kind == 0) return H * (u01(gen) - 0.5);
    const double d = H * (0.01 + 0.04 * u01(gen));
    return (0.5 * H - d) * (kind == 1 ? 1.0 : -1.0);
  };
  auto group_error = [](const auto& a, const auto& b, const auto& ref) {
    double d = 0, m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      d = std::max(d, std::abs(a[i] - b[i])), m = std::max(m, std::abs(ref[i]));
    return m > 0 ? d / m : 0.0;
  };
  std::vector<char> pass4(nbins, 1), pass6(nbins, 1);
  for (int b = 0; b < nbins; ++b)
    for (int i = 0; i < 96; ++i) {
      const double rho = std::min(rho_mid_ + bin * (b + u01(gen)), rho_far_);
      const int kind = i % 4;  // anywhere; target near the upper wall; source near the lower; both (opposite)
      double xt = height(kind == 1 || kind == 3 ? 1 : 0), xs = height(kind == 2 || kind == 3 ? 2 : 0);
      const WallScalars full = interpolate(far_, r0_far_, nr_, rho, xt, xs, true);
      WallScalars g = full;
      g += hele_shaw(rho, xt + 0.5 * H, xs + 0.5 * H, H);
      for (int n : {4, 6}) {
        const WallScalars low = interpolate(far_, r0_far_, nr_, rho, xt, xs, true, n);
        std::array<double, 10> dl{}, df{}, dg{};
        for (int c = 0; c < 5; ++c)
          dl[c] = low.g_rho[c], dl[5 + c] = low.g_x[c], df[c] = full.g_rho[c], df[5 + c] = full.g_x[c],
          dg[c] = g.g_rho[c], dg[5 + c] = g.g_x[c];
        // the stress kernel (derivatives, pressure) is allowed a quarter of the tolerance
        const double e = std::max(8.0 * group_error(low.g, full.g, g.g),
                                  4.0 * std::max(group_error(low.p, full.p, g.p), group_error(dl, df, dg)));
        if (e > tol_) (n == 4 ? pass4 : pass6)[b] = 0;
      }
    }
  for (int b = nbins - 1; b >= 0 && pass4[b]; --b) rho_sten4_ = rho_mid_ + bin * b;
  for (int b = nbins - 1; b >= 0 && pass6[b]; --b) rho_sten6_ = rho_mid_ + bin * b;
  rho_sten6_ = std::min(rho_sten6_, rho_sten4_);
}

WallScalars TwoWallTable::remainder(double rho, double xt, double xs, bool derivatives) const {
  return interpolate(data_, 0, nr_near_, rho, xt, xs, derivatives, 0, true);
}

WallScalars TwoWallTable::interpolate(const std::vector<double>& table, int r_lo, int r_hi, double rho, double xt_paper,
                                      double xs_paper, bool derivatives, int n, bool blend) const {
  const double H = W_;
  bool flip = xs_paper > 0.0;
  const double xt = (flip ? -xt_paper : xt_paper) + 0.5 * H, xs = (flip ? -xs_paper : xs_paper) + 0.5 * H;
  if (n == 0) n = sten_;
  const int nrt = r_hi - r_lo;
  const double tr = rho / hr_ + ghost_ - r_lo, tt = xt / ht_, ts = xs / hs_;
  const int r0 = stencil_start(tr, nrt, n), t0 = stencil_start(tt, nt_, n), s0 = stencil_start(ts, ns_, n);
  double wr[kMaxSten], dwr[kMaxSten], wt[kMaxSten], dwt[kMaxSten], ws[kMaxSten], dws[kMaxSten];
  lagrange(tr, r0, n, wr, dwr);
  lagrange(tt, t0, n, wt, dwt);
  lagrange(ts, s0, n, ws, dws);
  double v[7] = {0}, vr[7] = {0}, vt[7] = {0};
  const double* origin = table.data() + ((std::size_t(s0) * nt_ + t0) * nrt + r0) * 7;
  const std::size_t sstride = std::size_t(nt_) * nrt * 7, tstride = std::size_t(nrt) * 7;
  if (n == 4 && derivatives)
    contract<4, true>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 4)
    contract<4, false>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 6 && derivatives)
    contract<6, true>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 6)
    contract<6, false>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 8 && derivatives)
    contract<8, true>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 8)
    contract<8, false>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 10 && derivatives)
    contract<10, true>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else if (n == 10)
    contract<10, false>(origin, sstride, tstride, wr, dwr, wt, dwt, ws, v, vr, vt);
  else
    throw Error("two-wall table: no interpolation stencil of " + std::to_string(n) + " nodes");
  WallScalars s;
  for (int i = 0; i < 5; ++i) {
    s.g[i] = v[i];
    s.g_rho[i] = vr[i] / hr_;
    s.g_x[i] = vt[i] / ht_;
  }
  s.p[0] = v[5];
  s.p[1] = v[6];
  if (blend) s += edge_blend(rho, xt - 0.5 * H, xs - 0.5 * H, derivatives);
  return flip ? reflected(s) : s;
}

namespace {
// G(x, y) = G(y, x)^T in scalar form: under the swap rho -> -rho and G_a0 <-> G_0a. Values only.
WallScalars transposed(WallScalars t) {
  std::swap(t.g[1], t.g[2]);
  t.g[1] = -t.g[1];
  t.g[2] = -t.g[2];
  return t;
}
}  // namespace

WallScalars TwoWallTable::correction(double rho, double xt, double xs, bool derivatives) const {
  const double H = W_;
  // by symmetry, evaluate with the point nearer a wall as the source, where the tabulated
  // remainder and its interpolation error vanish with the distance to that wall, so that G keeps
  // its relative accuracy where it is small
  if (!derivatives && std::abs(xt) > std::abs(xs)) return transposed(correction(rho, xs, xt, false));
  if (rho >= rho_far_) {
    WallScalars s = hele_shaw(rho, xt + 0.5 * H, xs + 0.5 * H, H);
    s -= stokeslet_scalars(rho, xt, xs);
    return s;
  }
  if (rho >= rho_mid_) {
    WallScalars s = interpolate_far(rho, xt, xs, derivatives);
    s += hele_shaw(rho, xt + 0.5 * H, xs + 0.5 * H, H);
    s -= stokeslet_scalars(rho, xt, xs);
    return s;
  }
  WallScalars s = remainder(rho, xt, xs, derivatives);
  s += blake_image_scalars(rho, xt, xs, -0.5 * H, 1, derivatives);
  s += blake_image_scalars(rho, xt, xs, 0.5 * H, -1, derivatives);
  return s;
}

WallScalars TwoWallTable::beyond_hele_shaw(double rho, double xt, double xs, bool derivatives) const {
  if (rho >= rho_far_) return WallScalars{};
  return interpolate_far(rho, xt, xs, derivatives);
}

WallScalars TwoWallTable::smooth(double rho, double xt, double xs, bool derivatives) const {
  const double H = W_;
  if (!derivatives && std::abs(xt) > std::abs(xs)) return transposed(smooth(rho, xs, xt, false));  // as in correction()
  if (rho < rho_mid_) return remainder(rho, xt, xs, derivatives);
  WallScalars s = hele_shaw(rho, xt + 0.5 * H, xs + 0.5 * H, H);
  if (rho < rho_far_) s += interpolate_far(rho, xt, xs, derivatives);
  s -= stokeslet_scalars(rho, xt, xs);
  s -= blake_image_scalars(rho, xt, xs, -0.5 * H, 1, derivatives);
  s -= blake_image_scalars(rho, xt, xs, 0.5 * H, -1, derivatives);
  return s;
}

bool TwoWallTable::read_cache(const std::string& file) {
  if (!std::filesystem::exists(file)) return false;
  util::h5::quiet_errors();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  bool ok = false;
  const auto h = util::h5::read_doubles(f, "header");
  if (h && h->size() == 9 && (*h)[0] == kFormat && (*h)[1] == W_ && (*h)[2] == tol_ && (*h)[3] == nr_ &&
      (*h)[4] == nt_ && (*h)[5] == ns_ && (*h)[6] == hr_ && (*h)[7] == rho_far_ && (*h)[8] == sten_) {
    const std::size_t nn = std::size_t(nt_) * ns_ * 7 * nr_near_, nf = std::size_t(nt_) * ns_ * 7 * (nr_ - r0_far_);
    const auto d = util::h5::read_doubles(f, "remainder");
    if (d && d->size() == nn + nf) {
      data_.assign(d->begin(), d->begin() + std::ptrdiff_t(nn));
      far_.assign(d->begin() + std::ptrdiff_t(nn), d->end());
      ok = true;
    }
  }
  H5Fclose(f);
  return ok;
}

void TwoWallTable::write_cache(const std::string& file) const {
  const std::filesystem::path p(file);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string tmp = file + ".tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw Error("cannot create the two-wall table cache " + tmp + "; check that its folder is writable");
  const double h[9] = {kFormat, W_, tol_, double(nr_), double(nt_), double(ns_), hr_, rho_far_, double(sten_)};
  std::vector<double> both(data_);
  both.insert(both.end(), far_.begin(), far_.end());
  const bool ok =
      util::h5::write_doubles(f, "header", h, 9) && util::h5::write_doubles(f, "remainder", both.data(), both.size());
  H5Fclose(f);
  if (!ok) {
    std::filesystem::remove(tmp);
    throw Error("cannot write the two-wall table cache " + tmp);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace bics::kernels
