// bics run SCENE: a scene's run, with its outputs and checkpoints (`bics run --help`, below, and
// docs/user-guide.md say what it writes). A finished run (summary.json present) is never
// overwritten without --overwrite; an unfinished one is continued with --resume; --from starts a
// new run from another run's checkpoint, resampled to the scene's p (padded exactly when it is
// higher, truncated when lower).
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bics/io/checkpoint.hpp"
#include "bics/io/paths.hpp"
#include "bics/io/run_writer.hpp"
#include "bics/scene/build.hpp"
#include "bics/sh/coeffs.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"
#include "cli.hpp"

namespace bics::app {

namespace fs = std::filesystem;

namespace {

// --from starts a new run from another run's state: its numerics may differ, and its cells'
// initial centers and axes are replaced by the state
bool from_may_change(const std::string& k) {
  return k.rfind("numerics.", 0) == 0 ||
         (k.rfind("cell", 0) == 0 && (k.find(".center") != std::string::npos || k.find(".axis") != std::string::npos));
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
  const auto ckpts = io::list_checkpoints(dir);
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
  std::size_t keep = 0;  // its lines to keep
  if (resume && fs::exists(csv)) keep = io::diagnostics_rows_until(csv, resumed.time * io::output_time_unit(s), s);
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
  io::RunWriter writer(s, definition, dir, sim, *rm.model, comm);
  writer.open(overwrite, resume, keep, ckpts);
  auto write_checkpoint = [&]() {
    writer.write_checkpoint(wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };

  if (rank == 0) {
    std::printf("%s", scene::describe(s).c_str());
    for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
    for (const auto& c : changed) std::printf("note: --from with a changed definition: %s\n", c.c_str());
    std::fflush(stdout);  // the resolved scene survives an interrupted run whose output is redirected
  }
  if (!resume) writer.write_row(writer.rows(), {}, 0.0);
  if (!resume) writer.write_surfaces();
  setup_stage.reset();
  const PetscLogStage stepping = log::stage("TimeStepping"), output = log::stage("Output");
  const double t_end = s.numerics.t_end, every = s.output.every, ck_every = s.output.checkpoint_every;
  const double sf_every = s.output.surfaces ? s.output.surfaces_every : 2.0 * t_end + 1.0;
  io::OutputTimes next_out(every, sim.time()), next_ck(ck_every, sim.time()), next_sf(sf_every, sim.time());
  const double t_start = sim.time();
  long steps_here = 0;
  std::size_t logged = 0;  // lines of sim.log() printed
  bool stopped = false;
  const auto at_end = [&] { return sim.time() >= t_end - 1e-12 * std::max(1.0, t_end); };
  while (!at_end()) {
    const double until = std::min({next_out.next(), next_ck.next(), next_sf.next(), t_end});
    const bool lands = sim.time() + sim.next_dt() >= until - 1e-9 * sim.next_dt();
    const std::vector<io::CellRow> before = lands ? writer.rows(false) : std::vector<io::CellRow>{};
    {
      log::StageScope in_stepping(stepping);
      sim.step(until);
    }
    for (; logged < sim.log().size(); ++logged)
      std::fprintf(stderr, "%s\n", sim.log()[logged].c_str());  // volume corrections
    ++steps_here;
    log::StageScope in_output(output);
    if (next_out.due(sim.time(), sim.last_dt()) || at_end()) {
      writer.write_row(writer.rows(), before.empty() ? writer.rows(false) : before, sim.last_dt());
      next_out.advance();
      if (rank == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = el / std::max(sim.time() - t_start, 1e-300) * (t_end - sim.time());
        std::fprintf(stderr, "t = %.10g / %.10g  step %d  dt %.2e  GMRES %d  elapsed %.1f s  left ~%.0f s\n",
                     sim.time(), t_end, sim.steps(), sim.last_dt(), writer.gmres_iterations(), el, left);
      }
    }
    if (next_sf.due(sim.time(), sim.last_dt()) || (at_end() && s.output.surfaces)) {
      if (next_sf.due(sim.time(), sim.last_dt())) next_sf.advance();
      writer.write_surfaces();
    }
    if (next_ck.due(sim.time(), sim.last_dt())) {
      write_checkpoint();
      next_ck.advance();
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
  writer.write_summary(scene_path, from, changed, wall_total);
  if (rank == 0) {
    std::printf("finished: t = %.6g, %d steps, %.1f s; results in %s\n", sim.time(), sim.steps(), wall,
                out_dir.c_str());
  }
  return 0;
}

}  // namespace bics::app
