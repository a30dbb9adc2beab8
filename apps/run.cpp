// bics run SCENE [-o DIR] [--overwrite | --resume | --from CHECKPOINT] [--max-steps N] [PETSc options]
//
// Runs a scene and writes into DIR (default out/<scene name>):
//   diagnostics.csv   time series, one row per output time (columns: docs/user-guide.md)
//   summary.json      resolved parameters, final per-cell diagnostics, timing by stage, version
//   run.h5, run.xmf   cell surfaces (quadrilateral meshes) every output.surfaces_every, for ParaView
//   checkpoint-*.h5   the newest two checkpoints ([output] checkpoints_kept); --resume continues from the newest
// A finished run (summary.json present) is never overwritten without --overwrite; an unfinished
// one is continued with --resume. --max-steps N stops after N steps with a checkpoint (for batch
// systems with wall-time limits). --from CHECKPOINT starts a new run (into DIR) from the shapes and
// time of a checkpoint of another run, resampled to the scene's p (padded exactly when it is
// higher, truncated when lower) and with that run's initial volumes and areas as reference: to
// continue at another resolution or time step. Nothing is written before the scene has been validated.
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "bics/diagnostics/shape.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/io/surface_output.hpp"
#include "bics/scene/build.hpp"
#include "bics/sh/coeffs.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"
#include "bics/version.hpp"
#include "commands.hpp"

namespace bics::app {

namespace fs = std::filesystem;

namespace {

struct CellRow {
  double x, y, z, D, angle, dV, dA, Sxx, Sxz;
};
constexpr int kRowFields = 9;

// Diagnostics of this rank's cells gathered on every rank, in global order.
std::vector<CellRow> gather_rows(const std::vector<CellRow>& local, MPI_Comm comm) {
  const std::vector<double> all =
      mpi::allgather(reinterpret_cast<const double*>(local.data()), int(local.size() * kRowFields), comm);
  std::vector<CellRow> out(all.size() / kRowFields);
  std::copy(all.begin(), all.end(), reinterpret_cast<double*>(out.data()));
  return out;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else o += c;
  }
  return o;
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint-", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int run(const Args& args) {
  std::string scene_path, out_dir;
  std::string from;  // --from: a checkpoint of another run to start from
  bool overwrite = false, resume = false;
  long max_steps = -1;
  const std::string usage = "usage: bics run SCENE [-o DIR] [--overwrite | --resume | --from CHECKPOINT] [--max-steps N]";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      require(i + 1 < args.size(), "-o needs a directory; " + usage);
      out_dir = args[++i];
    } else if (a == "--overwrite") overwrite = true;
    else if (a == "--from") {
      require(i + 1 < args.size(), "--from needs a checkpoint file (checkpoint-*.h5 of another run); " + usage);
      from = args[++i];
    }
    else if (a == "--resume") resume = true;
    else if (a == "--max-steps") {
      require(i + 1 < args.size(), "--max-steps needs a number; " + usage);
      const std::string& v = args[++i];
      std::size_t n = 0;
      try {
        max_steps = std::stol(v, &n);
      } catch (const std::exception&) {
        n = 0;
      }
      require(n == v.size() && n > 0 && max_steps >= 0, "--max-steps takes a whole number >= 0 (got '" + v + "')");
    } else if (a.rfind("--", 0) == 0) throw Error("bics run: unknown option '" + a + "'; " + usage);
    else if (a[0] == '-') { if (i + 1 < args.size() && args[i + 1][0] != '-') ++i; }  // PETSc option
    else if (scene_path.empty()) scene_path = a;
    else throw Error("bics run takes one scene (got '" + scene_path + "' and '" + a + "'); " + usage);
  }
  require(!scene_path.empty(), usage);
  require(!(overwrite && resume), "--overwrite and --resume exclude each other: continue a run or start it anew");
  require(!(resume && !from.empty()),
          "--resume and --from exclude each other: --resume continues the run in -o DIR, --from starts a new one from another run's checkpoint");
  const scene::Scene s = scene::load_scene(scene_path);  // validates; nothing written yet
  io::Checkpoint start;  // --from: read and checked before anything is written
  if (!from.empty()) {
    require(fs::is_regular_file(from), "--from: no checkpoint file '" + from + "'");
    start = io::read_checkpoint(from);
    require(start.shapes.size() == s.cells.size(), "--from: " + from + " holds " + std::to_string(start.shapes.size()) +
                                                        " cells, the scene " + std::to_string(s.cells.size()) +
                                                        "; start from a checkpoint of a run of the same cells");
    require(start.time < s.numerics.t_end, "--from: the checkpoint is at t = " + std::to_string(start.time) +
                                               ", not before the scene's t_end; raise t_end");
  }
  if (out_dir.empty()) out_dir = "out/" + fs::path(scene_path).stem().string();
  const fs::path dir(out_dir);
  const bool finished = fs::exists(dir / "summary.json");
  const auto ckpts = checkpoints(dir);
  if (resume) require(!ckpts.empty(), "--resume: " + out_dir + " holds no checkpoint to continue from");
  if (!from.empty())
    require(fs::weakly_canonical(fs::absolute(from).parent_path()) != fs::weakly_canonical(fs::absolute(dir)),
            "--from: the checkpoint lies in the output directory " + out_dir + "; continue that run with --resume, or write the new one elsewhere with -o");
  if (finished && !overwrite && !resume)
    throw Error(out_dir + " holds a finished run; use --overwrite to replace it, -o for another directory, or --resume with a later t_end to continue it");
  if (!finished && !ckpts.empty() && !overwrite && !resume)
    throw Error(out_dir + " holds an unfinished run; use --resume to continue it or --overwrite to start anew");

  MPI_Comm comm = PETSC_COMM_WORLD;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  PetscLogDefaultBegin();
  std::unique_ptr<log::StageScope> setup_stage = std::make_unique<log::StageScope>(log::stage("Setup"));
  scene::RunModel rm = scene::build(s, comm);
  solver::SimulationOptions sim_options = scene::simulation_options(s);
  sim_options.first_cell = rm.first;
  solver::Simulation sim(*rm.model, rm.initial, sim_options, rm.linear.get());
  const int p = s.numerics.p;
  const std::size_t ncells = s.cells.size();
  // --resume: this run's newest checkpoint, at the scene's p; --from: another run's, resampled to
  // it. Fixed steps go on with the scene's dt (a run that went unstable is resumed with a smaller
  // one); the adaptive stepper resumes with the step it had reached
  const auto t0 = std::chrono::steady_clock::now();
  double wall_before = 0.0;  // --resume: the wall time of the run's earlier parts
  if (resume || !from.empty()) {
    const io::Checkpoint c = resume ? io::read_checkpoint(ckpts.back().string()) : start;
    if (resume) wall_before = c.wall_seconds;
    const bool adaptive = s.numerics.integrator == "adaptive";
    const double dt = resume && adaptive ? c.dt : s.numerics.dt;
    const int q = c.shapes[0][0].p;
    if (rank == 0 && resume && !adaptive && std::abs(dt - c.dt) > 1e-12 * c.dt)
      std::fprintf(stderr, "resuming with the scene's dt = %g (the checkpoint's steps were %g)\n", dt, c.dt);
    if (rank == 0 && !resume) {
      const std::string how = q == p ? "as they are" : (q < p ? "padded" : "truncated") + std::string(" to p = ") + std::to_string(p);
      std::fprintf(stderr, "starting from %s at t = %g: shapes of order %d %s, dt = %g\n", from.c_str(), c.time, q, how.c_str(), dt);
    }
    // on --resume a checkpoint of another order is refused by restore (run.h5's mesh is fixed)
    io::restore(sim, c, rm.first, int(rm.initial.size()), dt, resume ? -1 : p);
  }
  if (rank == 0) {
    fs::create_directories(dir);
    if (overwrite) {
      fs::remove(dir / "summary.json");
      fs::remove(dir / "diagnostics.csv");
      fs::remove(dir / "run.h5");
      fs::remove(dir / "run.xmf");
      for (const auto& c : ckpts) fs::remove(c);
    }
  }
  MPI_Barrier(comm);

  // the stresslet columns: cells without viscosity contrast, where it is the membrane load's moment
  bool stresslets = true;
  for (const auto& c : s.cells) stresslets = stresslets && c.model != "rigid" && c.viscosity_ratio == 1.0;
  // CSV: header, or on resume the rows up to the checkpoint's time
  const fs::path csv = dir / "diagnostics.csv";
  std::ofstream out;
  if (rank == 0) {
    std::vector<std::string> keep;
    if (resume && fs::exists(csv)) {
      std::ifstream in(csv);
      std::string line;
      while (std::getline(in, line)) {
        if (!keep.empty() && std::stod(line.substr(0, line.find(','))) > sim.time() + 1e-12) break;
        keep.push_back(line);
      }
    }
    out.open(csv, std::ios::trunc);
    out.precision(12);
    if (keep.empty()) {
      out << "t,step,dt,gmres_iterations";
      for (std::size_t i = 1; i <= ncells; ++i)
        for (const char* q : {"x", "y", "z", "vx", "vy", "vz", "D", "angle", "volume_error", "area_error"})
          out << ",cell" << i << "_" << q;
      if (stresslets)
        for (std::size_t i = 1; i <= ncells; ++i) out << ",cell" << i << "_Sxx,cell" << i << "_Sxz";
      if (ncells == 2) out << ",dX,dY,dZ,gap";
      out << "\n";
    }
    for (const auto& l : keep) out << l << "\n";
  }

  sh::ShTransform tp(p);
  // with_stress: also the stresslets (membrane loads); the rows taken before a step only give positions
  auto local_rows = [&](bool with_stress = true) {
    std::vector<CellRow> rows;
    const bool st = stresslets && with_stress;
    const std::vector<sh::ShVector> f = st ? rm.model->loads(sim.shapes()) : std::vector<sh::ShVector>{};
    for (std::size_t i = 0; i < sim.shapes().size(); ++i) {
      const surface::Surface sf(tp, sim.shapes()[i]);
      const Eigen::Vector3d c = sf.centroid();
      const auto td = diagnostics::taylor_deformation(sf);
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      if (st) S = diagnostics::stresslet(sf, tp.synthesize(f[i]));
      rows.push_back({c.x(), c.y(), c.z(), td.D, td.angle, sim.drift()[i].volume_error, sim.drift()[i].area_error, S(0, 0),
                      S(0, 2)});
    }
    return gather_rows(rows, comm);
  };
  // GMRES iterations of the last step: the velocity solve's, or the semi-implicit step's
  auto gmres_iterations = [&] {
    return sim.semi_implicit() ? sim.semi_implicit()->last_iterations() : rm.model->last_iterations();
  };
  auto write_row = [&](const std::vector<CellRow>& now, const std::vector<CellRow>& before, double dt_last) {
    // two cells: the smallest distance between their surfaces (nearest images in a periodic box)
    double gap = 0.0;
    if (ncells == 2) {
      const std::vector<sh::ShVector> both = io::gather_shapes(sim.shapes(), p, comm);
      if (rank == 0) {
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // moves cell 1 to its image nearest cell 2
        if (s.lateral == "periodic")
          shift = {0.0, s.box_y * std::round((now[1].y - now[0].y) / s.box_y), s.box_z * std::round((now[1].z - now[0].z) / s.box_z)};
        gap = surface::min_signed_distance(both[0], both[1], 2 * p, shift);
      }
    }
    if (rank != 0) return;
    out << sim.time() << "," << sim.steps() << "," << dt_last << "," << gmres_iterations();
    for (std::size_t i = 0; i < now.size(); ++i) {
      const CellRow& r = now[i];
      const double h = dt_last > 0 ? dt_last : 1.0;
      const double vx = before.empty() ? 0.0 : (r.x - before[i].x) / h, vy = before.empty() ? 0.0 : (r.y - before[i].y) / h,
                   vz = before.empty() ? 0.0 : (r.z - before[i].z) / h;
      out << "," << r.x << "," << r.y << "," << r.z << "," << vx << "," << vy << "," << vz << "," << r.D << "," << r.angle
          << "," << r.dV << "," << r.dA;
    }
    if (stresslets)
      for (const CellRow& r : now) out << "," << r.Sxx << "," << r.Sxz;
    if (now.size() == 2) {
      // the minimum image in a periodic box
      double dy = now[1].y - now[0].y, dz = now[1].z - now[0].z;
      if (s.lateral == "periodic") dy -= s.box_y * std::round(dy / s.box_y), dz -= s.box_z * std::round(dz / s.box_z);
      out << "," << 0.5 * (now[1].x - now[0].x) << "," << dy << "," << dz << "," << gap;
    }
    out << "\n";
    out.flush();
  };
  auto write_checkpoint = [&]() {
    const double wall = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const io::Checkpoint c = io::snapshot(sim, p, comm, wall);
    if (rank != 0) return;
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint-%09d.h5", sim.steps());
    io::write_checkpoint((dir / name).string(), c);
    auto list = checkpoints(dir);
    const std::size_t kept = std::size_t(s.output.checkpoints_kept);
    while (kept > 0 && list.size() > kept) fs::remove(list.front()), list.erase(list.begin());
  };

  std::unique_ptr<io::SurfaceWriter> surfaces;
  if (s.output.surfaces && rank == 0)
    surfaces = std::make_unique<io::SurfaceWriter>(dir.string(), p, resume ? sim.time() : -1.0, "R (equivalent-sphere radius)",
                                                   "1/shear_rate");
  auto write_surfaces = [&]() {
    if (!s.output.surfaces) return;
    const std::vector<sh::ShVector> all = io::gather_shapes(sim.shapes(), p, comm);
    if (rank == 0) surfaces->write(sim.time(), sim.steps(), all);
  };

  if (rank == 0) std::printf("%s", scene::describe(s).c_str());
  if (!resume) write_row(local_rows(), {}, 0.0);
  if (!resume) write_surfaces();
  setup_stage.reset();
  const PetscLogStage stepping = log::stage("TimeStepping"), output = log::stage("Output");
  const double t_end = s.numerics.t_end, every = s.output.every, ck_every = s.output.checkpoint_every;
  double next_out = (std::floor(sim.time() / every + 1e-9) + 1) * every;
  double next_ck = (std::floor(sim.time() / ck_every + 1e-9) + 1) * ck_every;
  const double sf_every = s.output.surfaces ? s.output.surfaces_every : 2.0 * t_end + 1.0;
  double next_sf = (std::floor(sim.time() / sf_every + 1e-9) + 1) * sf_every;
  const double t_start = sim.time();
  long steps_here = 0;
  std::size_t logged = 0;  // lines of sim.log() printed
  bool stopped = false;
  const auto at_end = [&] { return sim.time() >= t_end - 1e-12 * std::max(1.0, t_end); };
  while (!at_end()) {
    const double until = std::min({next_out, next_ck, next_sf, t_end});
    const bool lands = sim.time() + sim.next_dt() >= until - 1e-9 * sim.next_dt();
    const std::vector<CellRow> before = lands ? local_rows(false) : std::vector<CellRow>{};
    {
      log::StageScope in_stepping(stepping);
      sim.step(until);
    }
    for (; logged < sim.log().size(); ++logged) std::fprintf(stderr, "%s\n", sim.log()[logged].c_str());  // volume corrections
    ++steps_here;
    log::StageScope in_output(output);
    if (sim.time() >= next_out - 1e-9 * sim.last_dt() || at_end()) {
      write_row(local_rows(), before.empty() ? local_rows(false) : before, sim.last_dt());
      next_out += every;
      if (rank == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = el / std::max(sim.time() - t_start, 1e-300) * (t_end - sim.time());
        std::fprintf(stderr, "t = %.10g / %.10g  step %d  dt %.2e  GMRES %d  elapsed %.1f s  left ~%.0f s\n", sim.time(), t_end,
                     sim.steps(), sim.last_dt(), gmres_iterations(), el, left);
      }
    }
    if (sim.time() >= next_sf - 1e-9 * sim.last_dt() || (at_end() && s.output.surfaces)) {
      if (sim.time() >= next_sf - 1e-9 * sim.last_dt()) next_sf += sf_every;
      write_surfaces();
    }
    if (sim.time() >= next_ck - 1e-9 * sim.last_dt()) {
      write_checkpoint();
      next_ck += ck_every;
    }
    if (max_steps >= 0 && steps_here >= max_steps) {
      write_checkpoint();
      stopped = true;
      break;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double wall_total = wall_before + wall;
  if (stopped) {
    if (rank == 0) std::printf("stopped after %ld steps at t = %.6g; continue with: bics run %s -o %s --resume\n", steps_here,
                               sim.time(), scene_path.c_str(), out_dir.c_str());
    return 0;
  }
  const std::vector<CellRow> final_rows = local_rows();
  if (rank == 0) {
    std::ofstream js(dir / "summary.json");
    js.precision(12);
    js << "{\n  \"bics_version\": \"" << bics::version << "\",\n  \"scene\": \"" << json_escape(scene_path) << "\",\n"
       << "  \"resolved\": \"" << json_escape(scene::describe(s)) << "\",\n"
       << "  \"t_end\": " << sim.time() << ",\n  \"steps\": " << sim.steps() << ",\n  \"wall_seconds\": " << wall_total << ",\n"
       << "  \"cells\": [\n";
    for (std::size_t i = 0; i < final_rows.size(); ++i) {
      const CellRow& r = final_rows[i];
      js << "    {\"centroid\": [" << r.x << ", " << r.y << ", " << r.z << "], \"D\": " << r.D << ", \"angle\": " << r.angle
         << ", \"volume_error\": " << r.dV << ", \"area_error\": " << r.dA << "}" << (i + 1 < final_rows.size() ? "," : "") << "\n";
    }
    js << "  ],\n  \"timing_seconds_rank0\": {";
    const auto t = log::times();
    for (std::size_t i = 0; i < t.size(); ++i) js << (i ? ", " : "") << "\"" << t[i].first << "\": " << t[i].second;
    js << "}\n}\n";
    std::printf("finished: t = %.6g, %d steps, %.1f s; results in %s\n", sim.time(), sim.steps(), wall, out_dir.c_str());
  }
  return 0;
}

}  // namespace bics::app
