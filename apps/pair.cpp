// bics pair [options]: `bics pair --help` lists them, from their declarations below.
//
// The pair-interaction study between two walls. For each gap W two cells start on the mid-plane:
// capsules (reduced volume 0.98, neo-Hookean or Skalak with area dilation C, capillary number CA in
// G_s units, reduced bending modulus KB, axis along the flow), RBCs (reduced volume 0.64, the same
// membrane, lying flat: axis normal to the walls) or rigid spheres (the control: no migration, no
// membrane); they start at (-dX, 0, -dZ/2) and (dX, 0, dZ/2) with dZ = F W and dX = D, in the
// paper's periodic box (18 x 36 R, 12 x 27 R for RBCs; dZ is the minimum image), another box, or a
// laterally unbounded gap (--box none). They are advanced until the stationary distance is known:
// by default (--rule fit) until the limit of dZ(t) from its first maximum on (the pair overshoots
// its distance), fitted every strain unit (diagnostics::LimitEstimator), has an error bar within A
// of itself; with --rule range until dZ
// and dX each vary by less than TOL x WINDOW over the last WINDOW strain units (TOL in R per strain
// unit), dX also by less than X |dX| (or 1 % of TOL x WINDOW; X = 0 drops this condition); with
// --rule mean until the means over the last two windows differ by less than that (a pair in a limit
// cycle: its cells' shapes oscillate), the last window's means reported; or until T_MAX (then
// reported as not stationary). Writes DIR/pair.csv (W/R, dZ0/R, dZ0/W, dX0/R, sign of dX0, strain
// units, wall seconds, stationary, dZ0's error bar in R) and per gap DIR/orbit-W<W>.csv (t, dX, dZ,
// written as it grows), scene-W<W>.toml (the scene that ran) and state-W<W>.h5 (a checkpoint,
// every strain unit and at the end). A gap already in pair.csv is skipped, an unfinished one
// continues from its state (a not stationary one too when T_MAX is raised), so an interrupted
// study continues where it stopped. Plots:
//   /usr/bin/python3 scripts/plot_pair_study.py DIR
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bics/diagnostics/relaxation.hpp"
#include "bics/diagnostics/stationarity.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/scene/build.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"
#include "bics/util/mpi.hpp"
#include "cli.hpp"
#include "paths.hpp"

namespace bics::app {

namespace fs = std::filesystem;

namespace {
std::vector<double> parse_list(const std::string& key, const std::string& v) {
  std::vector<double> out;
  std::stringstream ss(v);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t n = 0;
      out.push_back(std::stod(item, &n));
      if (n != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw Error(key + " takes comma-separated numbers such as 2.9,3.5,4 (got '" + v + "')");
    }
  }
  require(!out.empty(), key + " needs at least one value");
  return out;
}

// reduced bending modulus kappa_b/(G_s R^2) of an RBC: 2e-19 J, G_s = 5.3 uN/m, R = 4 um; the
// paper's capsules are its RBC membrane at another reduced volume. Without bending a capsule's
// membrane buckles at the paper's Ca and its shape does not converge in p (docs/membrane.md).
constexpr double kPaperBending = 2.4e-3;

using Point = diagnostics::OrbitPoint;
}  // namespace

int pair(const Args& args) {
  std::string out_dir = "out/pair";
  std::vector<double> gaps = {2.9, 3.5, 4.0, 5.0, 6.0};
  std::string model = "capsule", integrator = "rk4", law = "neo-hookean";
  double dz0 = 1.2, dx0 = 0.05, Ca = 0.15, bending = -1.0, dt = 0.02, t_max = 200.0, window = 5.0, tol = 1e-3;
  double dx_rel = 0.05;
  std::string rule = "fit";
  double accuracy = 0.01, fit_window = 20.0;  // --rule fit: the relative error bar asked for, the fits' window
  bool unbounded = false;
  double gmres_rtol = 1e-10;
  double C = -1.0;                                    // Skalak's area dilation; < 0: the paper's 200
  int p = 6, wall_order = 0, precondition_every = 0;  // 0: p; 0: the scene's default
  int load_upsample = -1;                             // -1: 4 for membranes, else the scene's default
  long max_steps = -1;             // --max-steps: stop after that many steps, with the gap's state saved
  double volume_correction = 0.0;  // --volume-correction: the scene's volume_correction (0: none)
  std::vector<double> box;
  std::string wall_smooth;  // --wall-smooth; empty: spectral in boxes whose shorter side is 12 R or more
  std::string box_s;
  CommandLine cl(
      "pair",
      "The pair interaction between two walls, in the paper's periodic box: for each gap W two cells start on the "
      "mid-plane at (-D, 0, -F W/2) and (D, 0, F W/2) in shear along z and run until their stationary distance dZ0 "
      "is known to the accuracy asked for (the limit of dZ(t) fitted as it relaxes, with an error bar), or until "
      "the time limit.",
      "Writes into DIR pair.csv (W/R, dZ0/R, dZ0/W, dX0/R, the sign of dX0, strain units, wall seconds, "
      "stationary, dZ0's error bar in R), and per gap orbit-W<W>.csv (t, dX, dZ), scene-W<W>.toml (the scene that "
      "ran) and state-W<W>.h5 (its last state, saved every strain unit). Run again, the same command skips the "
      "gaps in pair.csv and continues an interrupted gap from its state; with a larger --t-max it also continues "
      "a gap reported as not stationary. Another command on an unfinished gap is refused.\n"
      "Plots: /usr/bin/python3 scripts/plot_pair_study.py DIR");
  cl->add_option("-o,--output", out_dir, "output directory")->type_name("DIR")->capture_default_str();
  cl->add_option("--model", model,
                 "the cells: capsules of reduced volume 0.98, RBCs (0.64, lying flat) or rigid spheres")
      ->type_name("M")
      ->capture_default_str()
      ->check(one_of({"capsule", "rbc", "rigid"}));
  cl->add_option("--gaps", gaps, "the gaps W/R (a capsule spans 1.8 R)")
      ->type_name("W1,W2,...")
      ->delimiter(',')
      ->default_str("2.9,3.5,4,5,6")
      ->check(number_in(2.5, 100));
  cl->add_option("--dz0", dz0, "initial dZ in units of W")
      ->type_name("F")
      ->capture_default_str()
      ->check(number_in(0.5, 10, true, true));
  cl->add_option("--dx0", dx0, "initial half offset normal to the walls, in R")
      ->type_name("D")
      ->capture_default_str()
      ->check(number_in(-0.3, 0.3, true, true));
  cl->add_option("--ca", Ca, "capillary number in G_s units")
      ->type_name("CA")
      ->capture_default_str()
      ->check(number_in(0, 100, true));
  cl->add_option("--law", law, "membrane law")
      ->type_name("L")
      ->capture_default_str()
      ->check(one_of({"neo-hookean", "skalak"}));
  cl->add_option("--c", C, "Skalak's area dilation K_alpha/G_s (with --law skalak)")
      ->type_name("C")
      ->default_str("200, the paper's")
      ->check(number_in(0, 1e6, true));
  cl->add_option("--bending", bending,
                 "reduced bending modulus kappa_b/(G_s R^2); 0 switches it off, and a capsule's shape then does "
                 "not converge in P (docs/membrane.md)")
      ->type_name("KB")
      ->default_str("2.4e-3, an RBC's")
      ->check(number_in(0, 10));
  cl->add_option("--p", p, "spherical-harmonic order (rbc needs at least 6)")
      ->type_name("P")
      ->capture_default_str()
      ->check(whole_in(2, 64));
  cl->add_option("--load-upsample", load_upsample,
                 "the membrane loads' grid of order U x P, with P x U <= 128: on the quadrature grids' 2P they "
                 "alias, by 0.2 % of dZ at t = 20 at P = 6 (0.8 % without bending); 4 costs 6 % more time "
                 "(docs/validation.md)")
      ->type_name("U")
      ->default_str("4 where P x 4 <= 128")
      ->check(whole_in(1, 8));
  cl->add_option("--wall-order", wall_order,
                 "order of the target grid for the wall kernel's smooth part, 2 ... P (P - 2 takes two thirds of "
                 "the time, docs/walls.md)")
      ->type_name("Q")
      ->default_str("P");
  cl->add_option("--integrator", integrator,
                 "the time stepping: rk4 and heun explicit with a fixed step; semi-implicit and ros2 for stiff "
                 "membranes (Skalak C = 200), with a per-cell preconditioner")
      ->type_name("I")
      ->capture_default_str()
      ->check(one_of({"rk4", "heun", "semi-implicit", "ros2"}));
  cl->add_option("--precondition-every", precondition_every,
                 "semi-implicit, ros2: steps between rebuilds of the preconditioner")
      ->type_name("N")
      ->default_str("20")
      ->check(whole_in(1, 1000000));
  cl->add_option("--dt", dt, "time step in strain units")
      ->type_name("DT")
      ->capture_default_str()
      ->check(number_in(0, 1, true));
  cl->add_option("--gmres-rtol", gmres_rtol,
                 "GMRES tolerance: rigid spheres' solve (default 1e-10), the semi-implicit steps' systems "
                 "(default 1e-8)")
      ->type_name("E")
      ->check(number_in(0, 1e-2, true));
  cl->add_option("--t-max", t_max, "strain units before a gap is reported as not stationary")
      ->type_name("T")
      ->capture_default_str()
      ->check(number_in(0, 1e6, true));
  cl->add_option("--rule", rule,
                 "fit: every strain unit dZ(t) = Z + B exp(-t/tau) is fitted over the last L, 1.5 L and 2 L strain "
                 "units; dZ0 is the mean of the three Z, its error bar the larger of their spread and the change of "
                 "dZ0 over the last L/2; the gap is done when the error bar is within A dZ0. The fits use dZ from "
                 "its first maximum on (the pair overshoots its distance; at the turning point dZ looks as if at "
                 "rest). range: dZ and dX themselves within V T over the last T strain units, dX also within X "
                 "|dX|; mean: their means over the last two windows within those bounds of each other, the last "
                 "window's means reported (for a pair that oscillates about its distance; use several periods, "
                 "--window 15)")
      ->type_name("R")
      ->capture_default_str()
      ->check(one_of({"fit", "range", "mean"}));
  cl->add_option("--accuracy", accuracy, "fit: the relative error bar of dZ0 asked for")
      ->type_name("A")
      ->capture_default_str()
      ->check(number_in(0, 0.5, true, true));
  cl->add_option("--fit-window", fit_window, "fit: the shortest fit window in strain units")
      ->type_name("L")
      ->capture_default_str()
      ->check(number_in(1, 1e6));
  cl->add_option("--window", window, "range, mean: stationarity window T in strain units")
      ->type_name("T")
      ->capture_default_str()
      ->check(number_in(0, 1e6, true));
  cl->add_option("--tol", tol, "range, mean: tolerance V in R per strain unit")
      ->type_name("V")
      ->capture_default_str()
      ->check(number_in(0, 1, true));
  cl->add_option("--dx-rel", dx_rel, "range, mean: dX also within X |dX| over the window (0: only the absolute bound)")
      ->type_name("X")
      ->capture_default_str()
      ->check(number_in(0, 1, false, true));
  cl->add_option("--box", box_s,
                 "the periodic box Ly,Lz (dZ by minimum image), or none: an unbounded gap; default the paper's: "
                 "18,36 for capsules and rigid spheres, 12,27 for RBCs")
      ->type_name("Ly,Lz|none");
  cl->add_option("--wall-smooth", wall_smooth,
                 "the walls' smooth part: by its Ewald-type split (spectral; the default in boxes whose shorter "
                 "side is 12 R or more) or from the table")
      ->type_name("S")
      ->check(one_of({"table", "spectral"}));
  cl->add_option("--volume-correction", volume_correction,
                 "restore a cell's volume (a uniform normal shift) when |dV/V0| exceeds E (0: never; 1e-4 for long "
                 "semi-implicit runs)")
      ->type_name("E")
      ->capture_default_str()
      ->check(number_in(0, 1e-2));
  cl->add_option("--max-steps", max_steps, "stop after N steps, the gap's state saved (for batch jobs)")
      ->type_name("N")
      ->check(whole_in(1, std::numeric_limits<long>::max()));
  if (!cl.parse(args)) return 0;
  const bool ca_given = cl.given("--ca"), rtol_given = cl.given("--gmres-rtol");
  const bool range_options = cl.given("--window") || cl.given("--tol") || cl.given("--dx-rel");
  const bool fit_options = cl.given("--accuracy") || cl.given("--fit-window");
  if (box_s == "none")
    unbounded = true;
  else if (!box_s.empty())
    box = parse_list("--box", box_s);
  const bool semi_implicit = integrator == "semi-implicit" || integrator == "ros2";
  require(precondition_every == 0 || semi_implicit,
          "--precondition-every applies to --integrator semi-implicit or ros2 only; remove it");
  require(model != "rigid" || (!ca_given && bending < 0 && law == "neo-hookean" && C < 0),
          "--ca, --law, --c and --bending do not apply to rigid spheres; remove them");
  require(!semi_implicit || model != "rigid",
          "rigid spheres have no membrane to step implicitly; use --integrator rk4 or heun");
  require(C < 0 || law == "skalak", "--c is Skalak's area dilation; add --law skalak or remove it");
  if (law == "skalak" && C < 0) C = 200.0;  // the paper's C = kappa_alpha/kappa_s
  require(wall_order == 0 || (wall_order >= 2 && wall_order <= p),
          "--wall-order must lie in [2, p] (p = " + std::to_string(p) + "); leave it out for p");
  require(load_upsample == -1 || p * load_upsample <= 128,
          "--load-upsample: P x U must be at most 128 (P = " + std::to_string(p) +
              "); leave it out for the quadrature grids' order");
  require(model != "rbc" || p >= 6, "--model rbc needs --p 6 or more (the Evans-Fung shape has degree 5)");
  if (bending < 0) bending = kPaperBending;
  // the membrane loads on 4p: on the quadrature grids' 2p they alias, by 0.2 % of dZ at t = 20 at
  // p = 6 with bending (0.8 % without), for 6 % of the time (docs/validation.md)
  if (load_upsample < 0 && model != "rigid" && 4 * p <= 128) load_upsample = 4;
  require(rule != "fit" || !range_options,
          "--window, --tol and --dx-rel belong to --rule range or mean; the default rule "
          "(fit) takes --accuracy and --fit-window");
  require(rule == "fit" || !fit_options,
          "--accuracy and --fit-window belong to --rule fit; remove them or drop --rule " + rule);
  require(rule == "fit" || (window > 0 && t_max > 2 * window), "--t-max must exceed twice --window");
  require(box.empty() || (box.size() == 2 && box[0] > 0 && box[1] > 0),
          "--box takes two positive lengths Ly,Lz, e.g. 18,36, or none");
  // the paper's periodic boxes: 18 R x 36 R for capsules (and the rigid control), 12 R x 27 R for RBCs
  if (box.empty() && !unbounded)
    box = model == "rbc" ? std::vector<double>{12.0, 27.0} : std::vector<double>{18.0, 36.0};
  // the smooth wall part by its Ewald-type split where it pays: its setup grows as the box shrinks
  // (docs/walls.md); the table otherwise
  require(wall_smooth != "spectral" || !box.empty(),
          "--wall-smooth spectral needs a periodic box; remove --box none or it");
  if (wall_smooth.empty())
    wall_smooth = !box.empty() && scene::spectral_smooth_pays(box[0], box[1]) ? "spectral" : "table";

  const diagnostics::WindowRule window_rule{
      rule == "mean" ? diagnostics::WindowRule::Kind::mean : diagnostics::WindowRule::Kind::range, window, tol, dx_rel};
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rule == "fit" && t_max < 3 * fit_window && rank == 0)
    std::fprintf(stderr,
                 "note: --t-max %g is shorter than the fit rule's first estimate (3 x --fit-window = %g strain "
                 "units): every gap will be reported as not stationary\n",
                 t_max, 3 * fit_window);
  const fs::path dir(out_dir);
  const fs::path table = dir / "pair.csv";
  // the scene of gap W, all but its t_end (--t-max may be raised when a study is continued)
  auto scene_key = [&](double W) {
    std::ostringstream sc;
    sc.precision(12);
    sc << "# bics pair, gap W = " << W << " R\n[domain]\nwalls = \"two\"\ngap = " << W << "\n";
    if (!box.empty()) sc << "lateral = \"periodic\"\nbox = [" << box[0] << ", " << box[1] << "]\n";
    for (int sg : {-1, 1}) {
      sc << "[[cell]]\nmodel = \"" << model << "\"\n";
      if (model == "capsule") sc << "reduced_volume = 0.98\n";
      if (model != "rigid") {
        sc << "law = \"" << law << "\"\nCa = " << Ca << "\nbending = " << bending << "\n";
        if (law == "skalak") sc << "C = " << C << "\n";
      }
      sc << "axis = " << (model == "rbc" ? "[1.0, 0.0, 0.0]" : "[0.0, 0.0, 1.0]") << "\ncenter = [" << sg * dx0
         << ", 0.0, " << sg * 0.5 * dz0 * W << "]\n";
    }
    // upsample: the scene's default (2, or 3 for a stiff Skalak membrane, whose loads alias at 2:
    // docs/membrane.md; a C = 200 capsule pair at upsample 2 went unstable after 127 strain units)
    sc << "[numerics]\np = " << p << "\nintegrator = \"" << integrator << "\"\ndt = " << dt << "\n";
    // GMRES: rigid spheres' velocity solve (1e-10 unless given), the semi-implicit stages (the scene's 1e-8)
    if (model == "rigid" || rtol_given) sc << "gmres_rtol = " << gmres_rtol << "\n";
    if (wall_order > 0) sc << "wall_order = " << wall_order << "\n";
    if (load_upsample > 0) sc << "load_upsample = " << load_upsample << "\n";
    if (!box.empty()) sc << "wall_smooth = \"" << wall_smooth << "\"\n";
    if (precondition_every > 0) sc << "precondition_every = " << precondition_every << "\n";
    if (volume_correction > 0) sc << "volume_correction = " << volume_correction << "\n";
    return sc.str();
  };
  auto tag = [](double W) {
    const std::string w = std::to_string(W);  // "3.500000": two decimals kept, as the files were always named
    const std::size_t d = w.find('.');
    return "W" + (d == std::string::npos ? w : w.substr(0, d + 3));
  };
  // per gap: orbit-W<W>.csv, scene-W<W>.toml (what ran; bics run can take it) and state-W<W>.h5
  // (its last state, saved every strain unit; a gap not in pair.csv continues from it)
  auto orbit_path = [&](double W) { return dir / ("orbit-" + tag(W) + ".csv"); };
  auto scene_path = [&](double W) { return dir / ("scene-" + tag(W) + ".toml"); };
  auto state_path = [&](double W) { return dir / ("state-" + tag(W) + ".h5"); };
  auto slurp = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::vector<std::string> done;  // lines of gaps already finished
  if (fs::exists(table)) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);
    // rows of studies written before the error column get an empty one
    while (std::getline(in, line))
      if (!line.empty()) done.push_back(std::count(line.begin(), line.end(), ',') == 7 ? line + "," : line);
  }
  auto row_of = [&](double W) -> const std::string* {
    for (const auto& l : done)
      if (std::abs(std::stod(l.substr(0, l.find(','))) - W) < 1e-9) return &l;
    return nullptr;
  };
  // a gap is done once in pair.csv, unless it was not stationary and a raised --t-max continues it
  // from its saved state
  auto continues = [&](double W) {
    const std::string* r = row_of(W);
    if (!r || !fs::exists(state_path(W))) return false;
    std::vector<std::string> f;
    std::stringstream ss(*r);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f.size() >= 8 && f[7] == "no" && t_max > std::stod(f[5]) + 1e-9;
  };
  // before anything is written: a saved state must come from this gap's scene
  for (double W : gaps) {
    if ((row_of(W) && !continues(W)) || !fs::exists(state_path(W))) continue;
    std::string saved = fs::exists(scene_path(W)) ? slurp(scene_path(W)) : "";
    saved = saved.substr(0, saved.rfind("t_end = "));
    require(saved == scene_key(W),
            out_dir + " holds the state of an unfinished W = " + tag(W).substr(1) +
                " run with other options (its scene: " + scene_path(W).string() +
                "); repeat the command that started it to continue it, write this one elsewhere with -o, or remove " +
                state_path(W).string() + " to start that gap anew");
  }
  // every gap's scene is valid and the output directory writable before anything is written
  for (double W : gaps) {
    std::ostringstream te;
    te.precision(12);
    te << "t_end = " << t_max << "\n";
    scene::parse_scene(scene_key(W) + te.str(), "pair W = " + std::to_string(W));
  }
  check_output_directory(out_dir, "-o");
  if (rank == 0) fs::create_directories(dir);
  MPI_Barrier(comm);
  auto write_table = [&]() {
    if (rank != 0) return;
    std::string text =
        "W_over_R,dZ0_over_R,dZ0_over_W,dX0_over_R,sign_dX0,strain_units,wall_seconds,stationary,dZ0_error_over_R\n";
    for (const auto& l : done) text += l + "\n";
    write_file_atomically(table, text, "is the disk full?");
  };
  write_table();
  long steps_here = 0;
  for (double W : gaps) {
    if (row_of(W) && !continues(W)) {
      if (rank == 0) std::fprintf(stderr, "W = %g R: already in %s, skipped\n", W, table.c_str());
      continue;
    }
    if (row_of(W)) {  // not stationary by its t_max: continued, and its row replaced when it is done
      done.erase(std::find(done.begin(), done.end(), *row_of(W)));
      write_table();
    }
    std::ostringstream te;
    te.precision(12);
    te << "t_end = " << t_max << "\n";
    const std::string scene_text = scene_key(W) + te.str();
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
      double dz = c[5] - c[2];
      if (!box.empty()) dz -= box[1] * std::round(dz / box[1]);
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
        if (stop_here) return stop(), 0;
        continue;
      }
      next += 0.1;
      record();
      if (orbit.size() % 10 == 1) save_state();  // every strain unit
      if (rule == "fit") {
        // the estimate made at this strain unit (feed, every tenth orbit point)
        if ((orbit.size() - 1) % 10 == 0 && estimate.valid) {
          dz_error = estimate.error;
          stationary = estimate.error <= accuracy * std::abs(estimate.value);
        }
      } else {
        const diagnostics::WindowVerdict v = diagnostics::judge(window_rule, orbit);
        if (v.judged) stationary = v.stationary, dz_error = v.dz_spread, last_window = v.last;
      }
      if (rank == 0 && (orbit.size() % 50 == 1 || orbit.size() == 11)) {
        // after the first strain unit and every 5: the rate of dZ over the last strain unit, the
        // fit rule's estimate, and the time left at most (to --t-max, at the pace since this
        // run's start)
        const Point& back = orbit.back();
        const Point& before = orbit[orbit.size() > 10 ? orbit.size() - 11 : 0];
        const double rate = back.t > before.t ? (back.dZ - before.dZ) / (back.t - before.t) : 0.0;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = el / std::max(sim.time() - t_start, 1e-300) * (t_max - sim.time());
        char limit[128] = "";
        if (rule == "fit" && estimate.valid)
          std::snprintf(limit, sizeof limit, "  limit %.4f +- %.4f W (%.2f %%, asked %.2g %%)", estimate.value / W,
                        estimate.error / W, 100 * estimate.error / std::abs(estimate.value), 100 * accuracy);
        else if (rule == "fit" && std::isnan(estimator.first_maximum()))
          std::snprintf(limit, sizeof limit, "  (the fit waits for dZ's first maximum)");
        std::fprintf(stderr,
                     "W = %g R: t = %.10g  dZ = %.4f (%.4f W)  dX = %.4f  dZ rate %+.2e R per unit%s  elapsed %.0f s  "
                     "left ~%.0f s at most\n",
                     W, sim.time(), back.dZ, back.dZ / W, back.dX, rate, limit, el, left);
      }
      if (stop_here && !stationary) return stop(), 0;
    }
    save_state();  // the final state: bics run DIR/scene-W<W>.toml --from it runs the pair on as a scene
    const double wall = wall_now();
    long corrections_all = 0;
    MPI_Allreduce(&corrections, &corrections_all, 1, MPI_LONG, MPI_SUM, comm);
    if (rank == 0) {
      orbit_file.close();
      Point f = orbit.back();
      if (rule == "mean") f.dX = last_window.x_mean, f.dZ = last_window.z_mean;
      if (rule == "fit") {  // the fitted limit with its error bar, or without an estimate the last dZ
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
      done.push_back(t.str());
      write_table();
      char means[128] = "";
      if (rule == "mean")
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
      if (rule == "fit" && !stationary && std::isnan(estimator.first_maximum()))
        std::printf("W = %g R: dZ has not passed its first maximum, from which the fit rule starts: raise --t-max\n",
                    W);
    }
  }
  return 0;
}

}  // namespace bics::app
