// bics run SCENE: a scene's run, with its outputs and checkpoints (`bics run --help`, below, and
// docs/user-guide.md say what it writes). A finished run (summary.json present) is never
// overwritten without --overwrite; an unfinished one is continued with --resume; --from starts a
// new run from another run's checkpoint, resampled to the scene's p (padded exactly when it is
// higher, truncated when lower).
#include <petscsys.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bics/diagnostics/shape.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/io/paths.hpp"
#include "bics/io/surface_output.hpp"
#include "bics/scene/build.hpp"
#include "bics/sh/coeffs.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"
#include "bics/version.hpp"
#include "cli.hpp"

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

// the stresslet columns: cells without viscosity contrast, where it is the membrane load's moment
bool has_stresslets(const scene::Scene& s) {
  bool st = true;
  for (const auto& c : s.cells) st = st && c.model != scene::Model::rigid && c.viscosity_ratio == 1.0;
  return st;
}

// The units of the outputs: R, 1/shear_rate, shear_rate R and mu shear_rate R^3 (the stresslet),
// or with [output] units = "physical" um, s, um/s and Pa um^3, named in the columns' suffixes.
struct OutputUnits {
  double length = 1, time = 1, velocity = 1, stresslet = 1;
  std::string l, t, v, s;  // column suffixes ("" in reduced units)
  explicit OutputUnits(const scene::Scene& sc) {
    if (sc.output.units != scene::OutputUnits::physical) return;
    const double R = sc.units.radius_um, rate = sc.units.shear_rate_per_s, mu = sc.units.viscosity_mPas * 1e-3;
    length = R, time = 1.0 / rate, velocity = R * rate, stresslet = mu * rate * R * R * R;
    l = "_um", t = "_s", v = "_um_per_s", s = "_Pa_um3";
  }
};

std::string csv_header(const scene::Scene& s) {
  const OutputUnits u(s);
  const std::size_t ncells = s.cells.size();
  std::string h = "t" + u.t + ",step,dt" + u.t + ",gmres_iterations";
  for (std::size_t i = 1; i <= ncells; ++i) {
    const std::string c = ",cell" + std::to_string(i) + "_";
    h += c + "x" + u.l + c + "y" + u.l + c + "z" + u.l + c + "vx" + u.v + c + "vy" + u.v + c + "vz" + u.v + c + "D" +
         c + "angle" + c + "volume_error" + c + "area_error";
  }
  if (has_stresslets(s))
    for (std::size_t i = 1; i <= ncells; ++i)
      h += ",cell" + std::to_string(i) + "_Sxx" + u.s + ",cell" + std::to_string(i) + "_Sxz" + u.s;
  if (ncells == 2) h += ",dX" + u.l + ",dY" + u.l + ",dZ" + u.l + ",gap" + u.l;
  return h;
}

// The header and rows of diagnostics.csv up to time t (a resumed run's checkpoint): the header must
// be this scene's, every row whole. Only the last line may be cut short (a run killed while writing
// it, after its last checkpoint); it is dropped.
std::vector<std::string> rows_until(const fs::path& csv, double t, const std::string& header) {  // t in the csv's unit
  std::ifstream in(csv);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::string fix = "; restore it from a copy, or start the run anew with --overwrite";
  require(!lines.empty() && lines[0] == header, csv.string() + " does not begin with this scene's header" + fix);
  const auto fields = std::count(header.begin(), header.end(), ',');
  std::vector<std::string> keep = {lines[0]};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    char* end = nullptr;
    const double ti = std::strtod(l.c_str(), &end);
    const bool whole =
        std::count(l.begin(), l.end(), ',') == fields && end != l.c_str() && *end == ',' && std::isfinite(ti);
    if (!whole) {
      require(i + 1 == lines.size(),
              csv.string() + ":" + std::to_string(i + 1) + " is damaged (not a whole row)" + fix);
      break;
    }
    if (ti > t + 1e-12 * std::max(1.0, std::abs(t))) break;
    keep.push_back(l);
  }
  require(keep.size() > 1, csv.string() + " holds no row up to the checkpoint's t = " + std::to_string(t) + fix);
  return keep;
}

// The resolved scene as JSON fields: the run's definition (scene::definition, "cell2.Ca" as
// cells[1].Ca, numbers and lists typed) and the keys that may change on resume.
nlohmann::ordered_json resolved_json(const scene::Scene& s,
                                     const std::vector<std::pair<std::string, std::string>>& def) {
  auto value = [](const std::string& key, const std::string& v) -> nlohmann::ordered_json {
    if (v == "true" || v == "false") return v == "true";
    for (const char* k : {"numerics.p", "numerics.upsample", "numerics.load_upsample", "numerics.wall_order",
                          "numerics.precondition_every"})
      if (key == k) return std::stol(v);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (!v.empty() && end == v.c_str() + v.size()) return d;
    if (v.size() > 1 && v.front() == '[' && v.back() == ']') {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      std::stringstream ss(v.substr(1, v.size() - 2));
      for (std::string x; std::getline(ss, x, ',');) a.push_back(std::strtod(x.c_str(), nullptr));
      return a;
    }
    return v;
  };
  nlohmann::ordered_json r;
  for (const auto& [key, v] : def) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) continue;  // "cells": the count, the length of r["cells"]
    const std::string head = key.substr(0, dot), tail = key.substr(dot + 1);
    if (head.rfind("cell", 0) == 0 && head.size() > 4 && std::isdigit(static_cast<unsigned char>(head[4]))) {
      const std::size_t i = std::stoul(head.substr(4)) - 1;
      while (r["cells"].size() <= i) r["cells"].push_back(nlohmann::ordered_json::object());
      r["cells"][i][tail] = value(key, v);
    } else {
      r[head][tail] = value(key, v);
    }
  }
  r["numerics"]["dt"] = s.numerics.dt;
  r["numerics"]["t_end"] = s.numerics.t_end;
  r["numerics"]["volume_correction"] = s.numerics.volume_correction;
  if (!s.numerics.kernel_cache.empty()) r["numerics"]["kernel_cache"] = s.numerics.kernel_cache;
  if (s.walls == scene::Walls::two && s.lateral == scene::Lateral::periodic) {
    r["numerics"]["wall_smooth"] = scene::name(s.numerics.wall_smooth);
    if (s.numerics.wall_smooth == scene::WallSmooth::spectral) r["numerics"]["pair_cutoff"] = s.numerics.pair_cutoff;
  }
  r["output"] = {{"every", s.output.every},
                 {"checkpoint_every", s.output.checkpoint_every},
                 {"checkpoints_kept", s.output.checkpoints_kept},
                 {"surfaces", s.output.surfaces},
                 {"surfaces_every", s.output.surfaces_every}};
  return r;
}

// The units of every number in the outputs, and their SI values for a scene in physical units.
nlohmann::ordered_json units_json(const scene::Scene& s) {
  nlohmann::ordered_json u = {{"length", "R (equivalent-sphere radius)"},
                              {"time", "1/shear_rate"},
                              {"velocity", "shear_rate R"},
                              {"stress", "mu shear_rate (mu: the suspending fluid's viscosity)"}};
  if (s.units.system == scene::UnitSystem::physical) {
    const double R = s.units.radius_um * 1e-6, rate = s.units.shear_rate_per_s, mu = s.units.viscosity_mPas * 1e-3;
    u["SI"] = {{"R_m", R},
               {"time_s", 1.0 / rate},
               {"velocity_m_per_s", rate * R},
               {"stress_Pa", mu * rate},
               {"tension_N_per_m", mu * rate * R}};
  }
  u["diagnostics_and_surfaces"] = s.output.units == scene::OutputUnits::physical
                                      ? "um, s, um/s, Pa um^3 (the columns' suffixes name them)"
                                      : "R, 1/shear_rate, shear_rate R, mu shear_rate R^3";
  return u;
}

// --from starts a new run from another run's state: its numerics may differ, and its cells'
// initial centers and axes are replaced by the state
bool from_may_change(const std::string& k) {
  return k.rfind("numerics.", 0) == 0 ||
         (k.rfind("cell", 0) == 0 && (k.find(".center") != std::string::npos || k.find(".axis") != std::string::npos));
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
  std::vector<std::string> allowed;  // --allow-changed: definition keys --from may change
  CommandLine cl("run",
                 "Runs the scene SCENE (TOML, docs/user-guide.md) and writes into DIR: summary.json, "
                 "diagnostics.csv, run.h5 + run.xmf (surfaces for ParaView) and checkpoints. Nothing is written "
                 "before the scene and the paths have been checked.",
                 "Cells are shared among MPI ranks: mpirun -n 2 bics run SCENE. PETSc options such as -log_view "
                 "(time by stage) and -bics_ksp_monitor (GMRES residuals) follow the arguments; a single-dash option "
                 "of no PETSc family is refused, and one that nothing used is an error.");
  cl->add_option("SCENE", scene_path, "the scene (TOML)")->required();
  cl->add_option("-o,--output", out_dir, "output directory (default out/<scene name>)")->type_name("DIR");
  cl->add_flag("--overwrite", overwrite, "replace the outputs of an earlier run in DIR");
  cl->add_flag("--resume", resume,
               "continue from DIR's newest checkpoint that reads back whole (also on another number of ranks; a "
               "later t_end continues a finished run). The scene must define the same run as the checkpoint says: "
               "only numerics.t_end, dt, volume_correction, kernel_cache and [output] may change; any other "
               "difference is refused, naming the key and both values");
  cl->add_option("--from", from,
                 "start a new run in DIR from another run's checkpoint FILE: its time, shapes (resampled to the "
                 "scene's p) and reference volumes and areas; to go on at another resolution or time step. A "
                 "changed domain or cell parameter is refused unless named in --allow-changed")
      ->type_name("FILE");
  cl->add_option("--allow-changed", allowed,
                 "with --from: the definition keys that may change (cell.Ca: every cell's Ca; cell2.Ca: the second "
                 "cell's; domain.gap); they are noted and kept in summary.json")
      ->type_name("KEY,...")
      ->delimiter(',');
  cl->add_option("--max-steps", max_steps, "stop after N steps, with a checkpoint (--resume goes on)")
      ->type_name("N")
      ->check(whole_in(1, std::numeric_limits<long>::max()));
  if (!cl.parse(args)) return 0;
  require(!(overwrite && resume), "--overwrite and --resume exclude each other: continue a run or start it anew");
  require(!(resume && !from.empty()),
          "--resume and --from exclude each other: --resume continues the run in -o DIR, --from starts a new one from "
          "another run's checkpoint");
  require(allowed.empty() || !from.empty(),
          "--allow-changed goes with --from (a new run from a checkpoint); --resume continues a run only as it was "
          "defined");
  const scene::Scene s = scene::load_scene(scene_path);  // validates; nothing written yet
  const auto definition = scene::definition(s);
  std::vector<std::string> changed;  // --from: the definition keys that differ and were allowed
  std::vector<std::string> notes;    // printed with the resolved scene
  io::Checkpoint start;              // --from: read and checked before anything is written
  if (!from.empty()) {
    require(fs::is_regular_file(from), "--from: no checkpoint file '" + from + "'");
    start = io::read_checkpoint(from);
    require(start.shapes.size() == s.cells.size(), "--from: " + from + " holds " + std::to_string(start.shapes.size()) +
                                                       " cells, the scene " + std::to_string(s.cells.size()) +
                                                       "; start from a checkpoint of a run of the same cells");
    require(start.time < s.numerics.t_end, "--from: the checkpoint is at t = " + std::to_string(start.time) +
                                               ", not before the scene's t_end; raise t_end");
  }
  if (!from.empty() && start.definition.empty()) {
    notes.push_back(
        "the checkpoint was written by an earlier bics, without its run's definition: the scene could not be compared "
        "with it");
  } else if (!from.empty()) {
    // a new run from another run's state: its numerics may differ; the domain and the cells'
    // parameters (not their initial centers and axes, which the state replaces) only if allowed
    std::vector<std::string> refused;
    for (const std::string& d : io::definition_changes(start.definition, definition, from_may_change)) {
      const std::string key = d.substr(0, d.find(':'));
      const std::string generic =
          key.rfind("cell", 0) == 0 && key.find('.') != std::string::npos ? "cell" + key.substr(key.find('.')) : key;
      const bool ok = std::find(allowed.begin(), allowed.end(), key) != allowed.end() ||
                      std::find(allowed.begin(), allowed.end(), generic) != allowed.end();
      (ok ? changed : refused).push_back(d);
    }
    if (!refused.empty()) {
      std::string m = "--from: the scene changes what defined the run of " + from + ":";
      for (const auto& r : refused) m += "\n  " + r;
      throw Error(
          m + "\nundo the change, or allow it explicitly with --allow-changed KEY[,KEY...] (cell.Ca: every cell's Ca)");
    }
  }
  if (out_dir.empty()) out_dir = "out/" + fs::path(scene_path).stem().string();
  io::check_output_directory(out_dir, "-o");
  if (!s.numerics.kernel_cache.empty() && s.walls == scene::Walls::two) io::check_cache_file(s.numerics.kernel_cache);
  const fs::path dir(out_dir);
  const bool finished = fs::exists(dir / "summary.json");
  const auto ckpts = checkpoints(dir);
  if (resume) require(!ckpts.empty(), "--resume: " + out_dir + " holds no checkpoint to continue from");
  // --resume: the newest checkpoint that reads back whole (a damaged one is passed over, and said
  // so), and the scene must define the same run
  io::Checkpoint resumed;
  if (resume) {
    std::string why;
    for (auto it = ckpts.rbegin(); it != ckpts.rend(); ++it) {
      try {
        resumed = io::read_checkpoint(it->string());
      } catch (const Error& e) {
        why += std::string("\n  ") + e.what();
        notes.push_back(std::string(e.what()) + "; passed over");
        continue;
      }
      if (it != ckpts.rbegin()) notes.push_back("resuming from the older checkpoint " + it->string());
      why.clear();
      break;
    }
    require(why.empty(),
            "--resume: no checkpoint in " + out_dir + " can be read:" + why + "\nstart the run anew with --overwrite");
    if (resumed.definition.empty()) {
      notes.push_back(
          "the checkpoint was written by an earlier bics, without its run's definition: the scene could not be "
          "compared with it");
    } else {
      const std::vector<std::string> d = io::definition_changes(resumed.definition, definition);
      if (!d.empty()) {
        std::string m = "--resume: the scene differs from the run in " + out_dir + ":";
        for (const auto& x : d) m += "\n  " + x;
        throw Error(m + "\nundo the change to continue that run, or start a new one from its checkpoint with --from " +
                    ckpts.back().string() + " -o NEW_DIR (--allow-changed KEY for a cell parameter)");
      }
    }
    notes.push_back(
        "resuming: numerics.t_end, numerics.dt, numerics.volume_correction, numerics.kernel_cache, "
        "numerics.wall_smooth, numerics.pair_cutoff and [output] are taken from the scene; everything else must match "
        "the run");
  }
  // --resume: the diagnostics rows up to the checkpoint's time, checked before anything is written
  const fs::path csv = dir / "diagnostics.csv";
  std::vector<std::string> keep;
  if (resume && fs::exists(csv)) keep = rows_until(csv, resumed.time * OutputUnits(s).time, csv_header(s));
  if (!from.empty())
    require(fs::weakly_canonical(fs::absolute(from).parent_path()) != fs::weakly_canonical(fs::absolute(dir)),
            "--from: the checkpoint lies in the output directory " + out_dir +
                "; continue that run with --resume, or write the new one elsewhere with -o");
  if (finished && !overwrite && !resume)
    throw Error(out_dir +
                " holds a finished run; use --overwrite to replace it, -o for another directory, or --resume with a "
                "later t_end to continue it");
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
    const io::Checkpoint& c = resume ? resumed : start;
    if (resume) wall_before = c.wall_seconds;
    const bool adaptive = s.numerics.integrator == scene::Integrator::adaptive;
    const double dt = resume && adaptive ? c.dt : s.numerics.dt;
    const int q = c.shapes[0][0].p;
    if (rank == 0 && resume && !adaptive && std::abs(dt - c.dt) > 1e-12 * c.dt)
      std::fprintf(stderr, "resuming with the scene's dt = %g (the checkpoint's steps were %g)\n", dt, c.dt);
    if (rank == 0 && !resume) {
      const std::string how =
          q == p ? "as they are" : (q < p ? "padded" : "truncated") + std::string(" to p = ") + std::to_string(p);
      std::fprintf(stderr, "starting from %s at t = %g: shapes of order %d %s, dt = %g\n", from.c_str(), c.time, q,
                   how.c_str(), dt);
    }
    // the state must lie in this domain (a --from of another gap, or a damaged state)
    for (std::size_t i = 0; i < c.shapes.size() && s.walls != scene::Walls::none; ++i) {
      const double lo = surface::extreme_coordinate(c.shapes[i], 0, -1, 2 * q);
      const double hi = surface::extreme_coordinate(c.shapes[i], 0, 1, 2 * q);
      const bool out = s.walls == scene::Walls::one ? lo <= s.wall : (lo <= -0.5 * s.gap || hi >= 0.5 * s.gap);
      require(!out, std::string(resume ? "--resume" : "--from") + ": in the state at t = " + std::to_string(c.time) +
                        " cell " + std::to_string(i + 1) + " spans x = " + std::to_string(lo) + " ... " +
                        std::to_string(hi) +
                        ", beyond a wall of this scene's domain; start from a state that fits between its walls");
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

  const bool stresslets = has_stresslets(s);
  // CSV: header, or on resume the rows up to the checkpoint's time (written to a temporary file
  // renamed into place, so that an interruption loses nothing)
  std::ofstream out;
  if (rank == 0) {
    const fs::path tmp = dir / "diagnostics.csv.tmp";
    out.open(tmp, std::ios::trunc);
    require(bool(out), "cannot write " + tmp.string() + "; check that the output directory is writable");
    out.precision(12);
    if (keep.empty()) out << csv_header(s) << "\n";
    for (const auto& l : keep) out << l << "\n";
    out.close();
    fs::rename(tmp, csv);
    out.open(csv, std::ios::app);
    out.precision(12);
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
      rows.push_back({c.x(), c.y(), c.z(), td.D, td.angle, sim.drift()[i].volume_error, sim.drift()[i].area_error,
                      S(0, 0), S(0, 2)});
    }
    return gather_rows(rows, comm);
  };
  // GMRES iterations of the last step: the velocity solve's, or the semi-implicit step's
  auto gmres_iterations = [&] {
    return sim.semi_implicit() ? sim.semi_implicit()->last_iterations() : rm.model->last_iterations();
  };
  const OutputUnits ou(s);
  auto write_row = [&](const std::vector<CellRow>& now, const std::vector<CellRow>& before, double dt_last) {
    // two cells: the smallest distance between their surfaces (nearest images in a periodic box)
    double gap = 0.0;
    if (ncells == 2) {
      const std::vector<sh::ShVector> both = io::gather_shapes(sim.shapes(), p, comm);
      if (rank == 0) {
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // moves cell 1 to its image nearest cell 2
        if (s.lateral == scene::Lateral::periodic)
          shift = {0.0, s.box_y * std::round((now[1].y - now[0].y) / s.box_y),
                   s.box_z * std::round((now[1].z - now[0].z) / s.box_z)};
        gap = surface::min_signed_distance(both[0], both[1], 2 * p, shift);
      }
    }
    if (rank != 0) return;
    const double L = ou.length, T = ou.time, V = ou.velocity;
    out << sim.time() * T << "," << sim.steps() << "," << dt_last * T << "," << gmres_iterations();
    for (std::size_t i = 0; i < now.size(); ++i) {
      const CellRow& r = now[i];
      const double h = dt_last > 0 ? dt_last : 1.0;
      const double vx = before.empty() ? 0.0 : (r.x - before[i].x) / h,
                   vy = before.empty() ? 0.0 : (r.y - before[i].y) / h,
                   vz = before.empty() ? 0.0 : (r.z - before[i].z) / h;
      out << "," << r.x * L << "," << r.y * L << "," << r.z * L << "," << vx * V << "," << vy * V << "," << vz * V
          << "," << r.D << "," << r.angle << "," << r.dV << "," << r.dA;
    }
    if (stresslets)
      for (const CellRow& r : now) out << "," << r.Sxx * ou.stresslet << "," << r.Sxz * ou.stresslet;
    if (now.size() == 2) {
      // the minimum image in a periodic box
      double dy = now[1].y - now[0].y, dz = now[1].z - now[0].z;
      if (s.lateral == scene::Lateral::periodic)
        dy -= s.box_y * std::round(dy / s.box_y), dz -= s.box_z * std::round(dz / s.box_z);
      out << "," << 0.5 * (now[1].x - now[0].x) * L << "," << dy * L << "," << dz * L << "," << gap * L;
    }
    out << "\n";
    out.flush();
  };
  auto write_checkpoint = [&]() {
    const double wall = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    io::Checkpoint c = io::snapshot(sim, p, comm, wall);
    c.definition = definition;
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
    surfaces = std::make_unique<io::SurfaceWriter>(dir.string(), p, resume ? sim.time() * ou.time : -1.0,
                                                   ou.l.empty() ? "R (equivalent-sphere radius)" : "um",
                                                   ou.t.empty() ? "1/shear_rate" : "s", ou.length, ou.time);
  auto write_surfaces = [&]() {
    if (!s.output.surfaces) return;
    const std::vector<sh::ShVector> all = io::gather_shapes(sim.shapes(), p, comm);
    if (rank == 0) surfaces->write(sim.time(), sim.steps(), all);
  };

  if (rank == 0) {
    std::printf("%s", scene::describe(s).c_str());
    for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
    for (const auto& c : changed) std::printf("note: --from with a changed definition: %s\n", c.c_str());
    std::fflush(stdout);  // the resolved scene survives an interrupted run whose output is redirected
  }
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
    for (; logged < sim.log().size(); ++logged)
      std::fprintf(stderr, "%s\n", sim.log()[logged].c_str());  // volume corrections
    ++steps_here;
    log::StageScope in_output(output);
    if (sim.time() >= next_out - 1e-9 * sim.last_dt() || at_end()) {
      write_row(local_rows(), before.empty() ? local_rows(false) : before, sim.last_dt());
      next_out += every;
      if (rank == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = el / std::max(sim.time() - t_start, 1e-300) * (t_end - sim.time());
        std::fprintf(stderr, "t = %.10g / %.10g  step %d  dt %.2e  GMRES %d  elapsed %.1f s  left ~%.0f s\n",
                     sim.time(), t_end, sim.steps(), sim.last_dt(), gmres_iterations(), el, left);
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
    if (rank == 0)
      std::printf("stopped after %ld steps at t = %.6g; continue with: bics run %s -o %s --resume\n", steps_here,
                  sim.time(), scene_path.c_str(), out_dir.c_str());
    return 0;
  }
  const std::vector<CellRow> final_rows = local_rows();
  if (rank == 0) {
    // written whole or not at all: its presence marks a finished run
    nlohmann::ordered_json j;
    j["bics_version"] = bics::version;
    j["scene"] = scene_path;
    if (!from.empty()) j["from"] = from;
    if (!changed.empty()) j["allowed_changes"] = changed;
    j["resolved"] = resolved_json(s, definition);
    j["units"] = units_json(s);
    j["description"] = scene::describe(s);
    j["t_end"] = sim.time();
    j["steps"] = sim.steps();
    j["wall_seconds"] = wall_total;
    for (const CellRow& r : final_rows)
      j["cells"].push_back({{"centroid", {r.x, r.y, r.z}},
                            {"D", r.D},
                            {"angle", r.angle},
                            {"volume_error", r.dV},
                            {"area_error", r.dA}});
    nlohmann::ordered_json timing = nlohmann::ordered_json::object();
    for (const auto& [name, seconds] : log::times()) timing[name] = seconds;
    j["timing_seconds_rank0"] = timing;
    io::write_file_atomically(dir / "summary.json", j.dump(2) + "\n", "is the disk full?");
    std::printf("finished: t = %.6g, %d steps, %.1f s; results in %s\n", sim.time(), sim.steps(), wall,
                out_dir.c_str());
  }
  return 0;
}

}  // namespace bics::app
