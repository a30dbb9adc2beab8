// bics pair [options]: the pair-interaction study between two walls (studies::PairStudy, whose
// header says what it runs and writes) from the command line; `bics pair --help` lists the
// options, from their declarations below, which also check how they combine.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bics/diagnostics/stationarity.hpp"
#include "bics/scene/build.hpp"
#include "bics/studies/pair_study.hpp"
#include "bics/util/error.hpp"
#include "cli.hpp"

namespace bics::app {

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
                 "dZ0 over the last L/2; the gap is done when the error bar is within A dZ0 and dX has stayed "
                 "positive over the last L (a stable pair's downstream cell sits above the mid-plane). The fits use "
                 "dZ from its first maximum on (the pair overshoots its distance; at the turning point dZ looks as "
                 "if at rest). range: dZ and dX themselves within V T over the last T strain units, dX also within X "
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

  studies::PairOptions o;
  o.model = model, o.law = law, o.integrator = integrator, o.wall_smooth = wall_smooth;
  o.Ca = Ca, o.C = C, o.bending = bending;
  o.p = p, o.wall_order = wall_order, o.load_upsample = std::max(load_upsample, 0);
  o.precondition_every = precondition_every;
  o.dt = dt, o.gmres_rtol = gmres_rtol, o.gmres_rtol_given = rtol_given, o.volume_correction = volume_correction;
  o.dz0 = dz0, o.dx0 = dx0, o.box = box, o.t_max = t_max;
  o.rule = rule == "fit" ? studies::PairRule::fit : rule == "mean" ? studies::PairRule::mean : studies::PairRule::range;
  o.accuracy = accuracy, o.fit_window = fit_window;
  o.window_rule = {rule == "mean" ? diagnostics::WindowRule::Kind::mean : diagnostics::WindowRule::Kind::range, window,
                   tol, dx_rel};
  o.max_steps = max_steps;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rule == "fit" && t_max < 3 * fit_window && rank == 0)
    std::fprintf(stderr,
                 "note: --t-max %g is shorter than the fit rule's first estimate (3 x --fit-window = %g strain "
                 "units): every gap will be reported as not stationary\n",
                 t_max, 3 * fit_window);
  studies::PairStudy study(o, out_dir, MPI_COMM_WORLD);
  study.check(gaps, "-o");  // before anything is written
  study.run(gaps);
  return 0;
}

}  // namespace bics::app
