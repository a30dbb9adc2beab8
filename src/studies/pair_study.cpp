#include "bics/studies/pair_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bics/diagnostics/relaxation.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/io/paths.hpp"
#include "bics/scene/build.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"
#include "bics/util/mpi.hpp"

namespace bics::studies {

namespace fs = std::filesystem;

namespace {
using Point = diagnostics::OrbitPoint;

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string t_end_line(double t_max) {
  std::ostringstream te;
  te.precision(12);
  te << "t_end = " << t_max << "\n";
  return te.str();
}
}  // namespace

std::string pair_scene(const PairOptions& o, double W) {
  std::ostringstream sc;
  sc.precision(12);
  sc << "# bics pair, gap W = " << W << " R\n[domain]\nwalls = \"two\"\ngap = " << W << "\n";
  if (!o.box.empty()) sc << "lateral = \"periodic\"\nbox = [" << o.box[0] << ", " << o.box[1] << "]\n";
  for (int sg : {-1, 1}) {
    sc << "[[cell]]\nmodel = \"" << o.model << "\"\n";
    if (o.model == "capsule") sc << "reduced_volume = 0.98\n";
    if (o.model != "rigid") {
      sc << "law = \"" << o.law << "\"\nCa = " << o.Ca << "\nbending = " << o.bending << "\n";
      if (o.law == "skalak") sc << "C = " << o.C << "\n";
    }
    sc << "axis = " << (o.model == "rbc" ? "[1.0, 0.0, 0.0]" : "[0.0, 0.0, 1.0]") << "\ncenter = [" << sg * o.dx0
       << ", 0.0, " << sg * 0.5 * o.dz0 * W << "]\n";
  }
  // upsample: the scene's default (2, or 3 for a stiff Skalak membrane, whose loads alias at 2:
  // docs/membrane.md; a C = 200 capsule pair at upsample 2 went unstable after 127 strain units)
  sc << "[numerics]\np = " << o.p << "\nintegrator = \"" << o.integrator << "\"\ndt = " << o.dt << "\n";
  // GMRES: rigid spheres' velocity solve (1e-10 unless given), the semi-implicit stages (the scene's 1e-8)
  if (o.model == "rigid" || o.gmres_rtol_given) sc << "gmres_rtol = " << o.gmres_rtol << "\n";
  if (o.wall_order > 0) sc << "wall_order = " << o.wall_order << "\n";
  if (o.load_upsample > 0) sc << "load_upsample = " << o.load_upsample << "\n";
  if (!o.box.empty()) sc << "wall_smooth = \"" << o.wall_smooth << "\"\n";
  if (o.precondition_every > 0) sc << "precondition_every = " << o.precondition_every << "\n";
  if (o.volume_correction > 0) sc << "volume_correction = " << o.volume_correction << "\n";
  return sc.str();
}

std::string gap_tag(double W) {
  const std::string w = std::to_string(W);  // "3.500000": two decimals kept, as the files were always named
  const std::size_t d = w.find('.');
  return "W" + (d == std::string::npos ? w : w.substr(0, d + 3));
}

PairStudy::PairStudy(PairOptions o, fs::path dir, MPI_Comm comm)
    : o_(std::move(o)), dir_(std::move(dir)), table_(dir_ / "pair.csv"), comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  if (fs::exists(table_)) {
    std::ifstream in(table_);
    std::string line;
    std::getline(in, line);
    // rows of studies written before the error column get an empty one
    while (std::getline(in, line))
      if (!line.empty()) done_.push_back(std::count(line.begin(), line.end(), ',') == 7 ? line + "," : line);
  }
}

// per gap: orbit-W<W>.csv, scene-W<W>.toml (what ran; bics run can take it) and state-W<W>.h5
// (its last state, saved every strain unit; a gap not in pair.csv continues from it)
fs::path PairStudy::orbit_path(double W) const { return dir_ / ("orbit-" + gap_tag(W) + ".csv"); }
fs::path PairStudy::scene_path(double W) const { return dir_ / ("scene-" + gap_tag(W) + ".toml"); }
fs::path PairStudy::state_path(double W) const { return dir_ / ("state-" + gap_tag(W) + ".h5"); }

const std::string* PairStudy::row_of(double W) const {
  for (const auto& l : done_)
    if (std::abs(std::stod(l.substr(0, l.find(','))) - W) < 1e-9) return &l;
  return nullptr;
}

// a gap is done once in pair.csv, unless it was not stationary and a raised t_max continues it
// from its saved state
bool PairStudy::continues(double W) const {
  const std::string* r = row_of(W);
  if (!r || !fs::exists(state_path(W))) return false;
  std::vector<std::string> f;
  std::stringstream ss(*r);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  return f.size() >= 8 && f[7] == "no" && o_.t_max > std::stod(f[5]) + 1e-9;
}

void PairStudy::write_table() const {
  if (rank_ != 0) return;
  std::string text =
      "W_over_R,dZ0_over_R,dZ0_over_W,dX0_over_R,sign_dX0,strain_units,wall_seconds,stationary,dZ0_error_over_R\n";
  for (const auto& l : done_) text += l + "\n";
  io::write_file_atomically(table_, text, "is the disk full?");
}

void PairStudy::check(const std::vector<double>& gaps, const std::string& option_name) const {
  // a saved state must come from this gap's scene
  for (double W : gaps) {
    if ((row_of(W) && !continues(W)) || !fs::exists(state_path(W))) continue;
    std::string saved = fs::exists(scene_path(W)) ? slurp(scene_path(W)) : "";
    saved = saved.substr(0, saved.rfind("t_end = "));
    require(saved == pair_scene(o_, W),
            dir_.string() + " holds the state of an unfinished W = " + gap_tag(W).substr(1) +
                " run with other options (its scene: " + scene_path(W).string() +
                "); repeat the command that started it to continue it, write this one elsewhere with " + option_name +
                ", or remove " + state_path(W).string() + " to start that gap anew");
  }
  // every gap's scene is valid and the output directory writable
  for (double W : gaps) scene::parse_scene(pair_scene(o_, W) + t_end_line(o_.t_max), "pair W = " + std::to_string(W));
  io::check_output_directory(dir_.string(), option_name);
}

bool PairStudy::run(const std::vector<double>& gaps) {
  if (rank_ == 0) fs::create_directories(dir_);
  MPI_Barrier(comm_);
  write_table();
  long steps = 0;
  for (double W : gaps) {
    if (row_of(W) && !continues(W)) {
      if (rank_ == 0) std::fprintf(stderr, "W = %g R: already in %s, skipped\n", W, table_.c_str());
      continue;
    }
    if (row_of(W)) {  // not stationary by its t_max: continued, and its row replaced when it is done
      done_.erase(std::find(done_.begin(), done_.end(), *row_of(W)));
      write_table();
    }
    if (!run_gap(W, steps)) return false;
  }
  return true;
}

bool PairStudy::run_gap(double W, long& steps_here) {
  const PairOptions& o = o_;
  const bool fit = o.rule == PairRule::fit, mean = o.rule == PairRule::mean;
  const double t_max = o.t_max, accuracy = o.accuracy, fit_window = o.fit_window, dz0 = o.dz0;
  const double window = o.window_rule.window, volume_correction = o.volume_correction;
  const long max_steps = o.max_steps;
  const int p = o.p, rank = rank_;
  const diagnostics::WindowRule& window_rule = o.window_rule;
  MPI_Comm comm = comm_;
  auto write_table = [this] { this->write_table(); };
  const std::string scene_text = pair_scene(o_, W) + t_end_line(t_max);
  const scene::Scene s = scene::parse_scene(scene_text, "pair W = " + std::to_string(W));
  scene::RunModel m = scene::build(s, comm);
  solver::SimulationOptions sim_options = scene::simulation_options(s);
  sim_options.first_cell = m.first;
  solver::Simulation sim(*m.model, m.initial, sim_options, m.linear.get());
  const sh::ShTransform tp(p);
  auto centroids = [&]() {
    std::vector<double> local;
    for (const auto& x : sim.shapes()) {
      const Eigen::Vector3d c = surface::Surface(tp, x).centroid();
      local.insert(local.end(), {c.x(), c.y(), c.z()});
    }
    return mpi::allgather(local.data(), int(local.size()), comm);
  };
  std::vector<Point> orbit;
  // --rule fit: the limit of dZ estimated every strain unit (a window whose dZ stays within a
  // quarter of the accuracy is its own limit), from dZ's first maximum on: a pair started below
  // its distance overshoots it, and at the turning point dZ looks as if at rest (at W = 3.5 and
  // 5 the fits called 2.04 W and 2.46 W there)
  diagnostics::LimitEstimator estimator(fit_window, 0.25 * accuracy * dz0 * W, true);
  diagnostics::LimitEstimate estimate;
  // fed t and dZ as orbit-W<W>.csv holds them (10 digits), so that a continued gap, which reads its
  // orbit back, makes the same estimates as an uninterrupted one
  auto feed = [&](const Point& q) {
    auto held = [](double v) {
      char text[32];
      std::snprintf(text, sizeof text, "%.10g", v);
      return std::strtod(text, nullptr);
    };
    estimator.add(held(q.t), held(q.dZ));
    if ((orbit.size() - 1) % 10 == 0) estimate = estimator.update();
  };
  std::vector<std::string> kept;  // a continued gap's orbit rows up to its state, rewritten as they were
  double worst_volume = 0.0;      // the largest |dV/V0| of either cell so far
  long corrections = 0;           // volume corrections of this rank's cells in this run
  double wall_before = 0.0;       // of the earlier runs of a continued gap
  const bool continued = fs::exists(state_path(W));
  if (continued) {
    const io::Checkpoint c = io::read_checkpoint(state_path(W).string());
    io::restore(sim, c, m.first, int(m.initial.size()), c.dt);
    wall_before = c.wall_seconds;
    std::ifstream in(orbit_path(W));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      Point q{};
      double dv = 0.0;
      const int got = std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &q.t, &q.dX, &q.dZ, &dv);
      if (got < 3 || q.t > c.time + 1e-9) break;
      orbit.push_back(q);
      feed(q);
      kept.push_back(line);
      if (got == 4) worst_volume = std::max(worst_volume, dv);
    }
    require(!orbit.empty() && orbit.back().t > c.time - 0.1 - 1e-9,
            orbit_path(W).string() + " does not reach the saved state's t = " + std::to_string(c.time) + "; remove " +
                state_path(W).string() + " to start that gap anew");
    if (rank == 0) std::fprintf(stderr, "W = %g R: continuing from %s at t = %g\n", W, state_path(W).c_str(), c.time);
  }
  // the orbit is written as it grows (a long gap can be watched, and what was done survives an
  // interruption); the table row follows when the gap is done
  std::ofstream orbit_file;
  if (rank == 0) {
    std::ofstream(scene_path(W), std::ios::trunc) << scene_text;
    orbit_file.open(orbit_path(W), std::ios::trunc);
    orbit_file.precision(10);
    orbit_file << "t,dX,dZ,volume_error,area_error\n";
    for (const std::string& l : kept) orbit_file << l << "\n";
    orbit_file.flush();
  }
  // a row: t, dX, dZ and the larger of the two cells' |dV/V0| and |dA/A0| (the conservation check)
  auto record = [&]() {
    const std::vector<double> c = centroids();
    const Eigen::Vector3d sep(0.0, c[4] - c[1], c[5] - c[2]);
    const double dz = (sep - scene::nearest_lattice_vector(s, sep)).z();
    orbit.push_back({sim.time(), 0.5 * (c[3] - c[0]), dz});
    feed(orbit.back());
    std::vector<double> local;
    for (const auto& d : sim.drift()) local.insert(local.end(), {std::abs(d.volume_error), std::abs(d.area_error)});
    const std::vector<double> e = mpi::allgather(local, comm);
    const double dv = std::max(e[0], e[2]), da = std::max(e[1], e[3]);
    worst_volume = std::max(worst_volume, dv);
    if (rank == 0)
      orbit_file << orbit.back().t << "," << orbit.back().dX << "," << orbit.back().dZ << "," << dv << "," << da
                 << std::endl;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const double t_start = sim.time();
  auto wall_now = [&] {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto save_state = [&]() {
    io::Checkpoint c = io::snapshot(sim, p, comm, wall_now());
    c.definition = scene::definition(s);
    if (rank == 0) io::write_checkpoint(state_path(W).string(), c);
  };
  if (!continued) record();
  bool stationary = false;
  diagnostics::WindowStats last_window{};  // --rule mean reports its means
  double dz_error = -1.0;                  // the reported dZ0's error bar (< 0: none yet)
  double next = 0.1;                       // the same sequence of output times as an uninterrupted run
  while (next < sim.time() + 1e-9) next += 0.1;
  // the rule's verdict at the orbit's last point
  auto verdict = [&]() {
    if (fit) {
      // the estimate made at this strain unit (feed, every tenth orbit point)
      if ((orbit.size() - 1) % 10 == 0 && estimate.valid) {
        dz_error = estimate.error;
        stationary = diagnostics::fit_rule_stationary(estimate, accuracy, orbit, fit_window);
      }
    } else {
      const diagnostics::WindowVerdict v = diagnostics::judge(window_rule, orbit);
      if (v.judged) stationary = v.stationary, dz_error = v.dz_spread, last_window = v.last;
    }
  };
  // a continued gap is judged where it continues, as the uninterrupted run was: its state is
  // saved at a strain unit before the rule is asked there, and a run stopped in between (or a
  // stationary gap whose row was lost) would otherwise pass over that verdict
  if (continued) verdict();
  while (sim.time() < t_max - 1e-9 && !stationary) {
    sim.step(next);
    for (const auto& d : sim.drift()) corrections += d.corrected ? 1 : 0;
    const bool stop_here = max_steps > 0 && ++steps_here >= max_steps;
    auto stop = [&]() {
      save_state();
      if (rank == 0)
        std::printf("stopped after %ld steps at W = %g R, t = %.6g; the same command continues from %s\n", steps_here,
                    W, sim.time(), state_path(W).c_str());
    };
    if (sim.time() < next - 1e-9) {
      if (stop_here) return stop(), false;
      continue;
    }
    next += 0.1;
    record();
    if (orbit.size() % 10 == 1) save_state();  // every strain unit
    verdict();
    if (rank == 0 && (orbit.size() % 50 == 1 || orbit.size() == 11)) {
      // after the first strain unit and every 5: the rate of dZ over the last strain unit, the
      // fit rule's estimate, and the time left at most (to --t-max, at the pace since this
      // run's start)
      const Point& back = orbit.back();
      const Point& before = orbit[orbit.size() > 10 ? orbit.size() - 11 : 0];
      const double rate = back.t > before.t ? (back.dZ - before.dZ) / (back.t - before.t) : 0.0;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = el / std::max(sim.time() - t_start, 1e-300) * (t_max - sim.time());
      char limit[192] = "";
      if (fit && estimate.valid)
        std::snprintf(limit, sizeof limit, "  limit %.4f +- %.4f W (%.2f %%, asked %.2g %%%s)", estimate.value / W,
                      estimate.error / W, 100 * estimate.error / std::abs(estimate.value), 100 * accuracy,
                      estimate.error <= accuracy * std::abs(estimate.value) && !stationary
                          ? "; dX <= 0 in the last fit window: not a stable pair's rest"
                          : "");
      else if (fit && std::isnan(estimator.first_maximum()))
        std::snprintf(limit, sizeof limit, "  (the fit waits for dZ's first maximum)");
      std::fprintf(stderr,
                   "W = %g R: t = %.10g  dZ = %.4f (%.4f W)  dX = %.4f  dZ rate %+.2e R per unit%s  elapsed %.0f s  "
                   "left ~%.0f s at most\n",
                   W, sim.time(), back.dZ, back.dZ / W, back.dX, rate, limit, el, left);
    }
    if (stop_here && !stationary) return stop(), false;
  }
  save_state();  // the final state: bics run DIR/scene-W<W>.toml --from it runs the pair on as a scene
  const double wall = wall_now();
  long corrections_all = 0;
  MPI_Allreduce(&corrections, &corrections_all, 1, MPI_LONG, MPI_SUM, comm);
  if (rank == 0) {
    orbit_file.close();
    Point f = orbit.back();
    if (mean) f.dX = last_window.x_mean, f.dZ = last_window.z_mean;
    if (fit) {  // the fitted limit with its error bar, or without an estimate the last dZ
      if (estimate.valid) f.dZ = estimate.value;
      dz_error = estimate.valid ? estimate.error : -1.0;
    }
    // the row joins the table's rows in memory too: a later gap of this command that continues
    // rewrites the table from them
    std::ostringstream t;
    t.precision(8);
    t << W << "," << f.dZ << "," << f.dZ / W << "," << f.dX << ","
      << (f.dX > 0   ? 1
          : f.dX < 0 ? -1
                     : 0)
      << "," << f.t << "," << wall << "," << (stationary ? "yes" : "no") << ",";
    if (dz_error >= 0) t << dz_error;
    done_.push_back(t.str());
    write_table();
    char means[128] = "";
    if (mean)
      std::snprintf(means, sizeof means, " (means over the last %g strain units; dZ ranged over %.4f R)", window,
                    last_window.z_hi - last_window.z_lo);
    char corrected[96] = "";
    if (volume_correction > 0) std::snprintf(corrected, sizeof corrected, " (%ld corrections)", corrections_all);
    char bar[96] = "";
    if (dz_error >= 0) std::snprintf(bar, sizeof bar, " +- %.5f W", dz_error / W);
    std::printf(
        "W = %g R: dZ0 = %.5f R = %.5f W%s, dX0 = %+.5f R after %.4g strain units (%s), %.0f s%s; volume error up to "
        "%.1e%s\n",
        W, f.dZ, f.dZ / W, bar, f.dX, f.t, stationary ? "stationary" : "NOT stationary", wall, means, worst_volume,
        corrected);
    if (fit && !stationary && std::isnan(estimator.first_maximum()))
      std::printf("W = %g R: dZ has not passed its first maximum, from which the fit rule starts: raise --t-max\n", W);
  }
  return true;
}

}  // namespace bics::studies
