// bics COMMAND --help: what each subcommand does, its options with defaults, and what it writes.
#include <cstring>

#include "commands.hpp"

namespace bics::app {

namespace {
struct CommandHelp {
  const char* name;
  const char* text;
};

const CommandHelp helps[] = {
    {"run",
     "usage: bics run SCENE [-o DIR] [--overwrite | --resume | --from CHECKPOINT [--allow-changed KEY,...]]\n"
     "                [--max-steps N] [PETSc options]\n"
     "\n"
     "Runs the scene SCENE (TOML, docs/user-guide.md) and writes into DIR (default out/<scene name>):\n"
     "summary.json, diagnostics.csv, run.h5 + run.xmf (surfaces for ParaView) and checkpoints.\n"
     "\n"
     "  -o DIR          output directory\n"
     "  --overwrite     replace the outputs of an earlier run in DIR\n"
     "  --resume        continue from DIR's newest checkpoint that reads back whole (also on another\n"
     "                  number of ranks; a later t_end continues a finished run, fixed steps go on\n"
     "                  with the scene's dt). The scene must define the same run as the checkpoint\n"
     "                  says: only numerics.t_end, dt, volume_correction, kernel_cache and [output]\n"
     "                  may change; any other difference is refused, naming the key and both values\n"
     "  --from FILE     start a new run in DIR from another run's checkpoint FILE: its time, shapes\n"
     "                  (resampled to the scene's p) and reference volumes and areas; to go on at\n"
     "                  another resolution or time step. A changed domain or cell parameter is\n"
     "                  refused unless named in --allow-changed (cell.Ca: every cell's Ca; cell2.Ca:\n"
     "                  the second cell's); allowed changes are noted and kept in summary.json\n"
     "  --max-steps N   stop after N >= 1 steps (a checkpoint is written; --resume goes on)\n"
     "\n"
     "Cells are shared among MPI ranks: mpirun -n 2 bics run SCENE. PETSc options such as\n"
     "-log_view (time by stage) and -bics_ksp_monitor (GMRES residuals) follow the arguments; a\n"
     "single-dash option of no PETSc family is refused, and one that nothing used is an error.\n"},
    {"check",
     "usage: bics check SCENE [-o DIR]\n"
     "\n"
     "Parses and validates SCENE, prints the resolved parameters, the dimensionless groups and the\n"
     "effects the run would compute, and checks the paths a run would write: the output directory\n"
     "(DIR, default out/<scene name>) and numerics.kernel_cache. Writes nothing; exit status 0 for a\n"
     "valid scene, 1 otherwise.\n"},
    {"pair",
     "usage: bics pair [-o DIR] [--model capsule|rbc|rigid] [--gaps W1,W2,...] [--dz0 F] [--dx0 D]\n"
     "                 [--ca CA] [--law neo-hookean|skalak] [--c C] [--bending KB] [--p P] [--load-upsample U]\n"
     "                 [--integrator rk4|heun|semi-implicit|ros2] [--dt DT] [--precondition-every N]\n"
     "                 [--gmres-rtol E] [--t-max T] [--rule fit|range|mean] [--accuracy A]\n"
     "                 [--fit-window L] [--window T] [--tol V] [--dx-rel X] [--wall-order Q]\n"
     "                 [--box Ly,Lz|none] [--wall-smooth S] [--volume-correction E] [--max-steps N]\n"
     "\n"
     "The pair interaction between two walls, in the paper's periodic box: for each gap W two cells\n"
     "start on the mid-plane at (-D, 0, -F W/2) and (D, 0, F W/2) in shear along z and run until\n"
     "their stationary distance dZ0 is known to the accuracy asked for (the limit of dZ(t) fitted\n"
     "as it relaxes, with an error bar), or until the time limit.\n"
     "\n"
     "  -o DIR            output directory (default out/pair): pair.csv, and per gap orbit-W<W>.csv,\n"
     "                    scene-W<W>.toml (the scene that ran) and state-W<W>.h5 (its last state,\n"
     "                    saved every strain unit). Run again, the same command skips the gaps in\n"
     "                    pair.csv and continues an interrupted gap from its state; with a larger\n"
     "                    --t-max it also continues a gap reported as not stationary. Another\n"
     "                    command on an unfinished gap is refused\n"
     "  --model M         capsule (reduced volume 0.98, default), rbc (0.64) or rigid spheres\n"
     "  --gaps LIST       W/R values (default 2.9,3.5,4,5,6)\n"
     "  --dz0 F           initial dZ in units of W (default 1.2)\n"
     "  --dx0 D           initial half offset normal to the walls, in R (default 0.05)\n"
     "  --ca CA           capillary number in G_s units (default 0.15)\n"
     "  --law L           membrane law: neo-hookean (default) or skalak\n"
     "  --c C             Skalak's area dilation K_alpha/G_s (default 200, the paper's)\n"
     "  --bending KB      reduced bending modulus (default 2.4e-3, an RBC's; 0 switches it off,\n"
     "                    and a capsule's shape then does not converge in P, docs/membrane.md)\n"
     "  --p P             spherical-harmonic order (default 6; rbc needs at least 6)\n"
     "  --load-upsample U the membrane loads' grid of order U x P (default 4, where P x 4 <= 128):\n"
     "                    on the quadrature grids' 2P they alias, by 0.2 % of dZ at t = 20 at\n"
     "                    P = 6 (0.8 % without bending); 4 costs 6 % more time (docs/validation.md)\n"
     "  --wall-order Q    order of the target grid for the wall kernel's smooth part, 2 ... P\n"
     "                    (default P; P - 2 takes two thirds of the time, docs/walls.md)\n"
     "  --integrator I    rk4 (default) or heun, fixed step; semi-implicit or ros2 for stiff\n"
     "                    membranes (Skalak C = 200), with a per-cell preconditioner\n"
     "  --precondition-every N  steps between rebuilds of that preconditioner (default 20)\n"
     "  --dt DT           time step in strain units (default 0.02)\n"
     "  --gmres-rtol E    GMRES tolerance: rigid spheres' solve (default 1e-10), the semi-implicit\n"
     "                    steps' systems (default 1e-8)\n"
     "  --t-max T         strain units before a gap is reported as not stationary (default 200)\n"
     "  --rule R          fit (default): every strain unit dZ(t) = Z + B exp(-t/tau) is fitted over\n"
     "                    the last L, 1.5 L and 2 L strain units; dZ0 is the mean of the three Z,\n"
     "                    its error bar the larger of their spread and the change of dZ0 over the\n"
     "                    last L/2; the gap is done when the error bar is within A dZ0.\n"
     "                    range: dZ and dX themselves within V T over the last T strain units, dX\n"
     "                    also within X |dX|; mean: their means over the last two windows within\n"
     "                    those bounds of each other, the last window's means reported (for a pair\n"
     "                    that oscillates about its distance; use several periods, --window 15)\n"
     "  --accuracy A      fit: the relative error bar asked for (default 0.01)\n"
     "  --fit-window L    fit: the shortest fit window in strain units (default 20)\n"
     "  --window T        range, mean: stationarity window in strain units (default 5)\n"
     "  --tol V           range, mean: tolerance in R per strain unit (default 1e-3)\n"
     "  --dx-rel X        range, mean: dX also within X |dX| over the window (default 0.05; 0:\n"
     "                    only the absolute bound)\n"
     "  --box Ly,Lz|none  the periodic box (default the paper's: 18,36 for capsules and rigid\n"
     "                    spheres, 12,27 for RBCs; dZ by minimum image), none: an unbounded gap\n"
     "  --wall-smooth S   the walls' smooth part: spectral (its Ewald-type split; the default in\n"
     "                    boxes whose shorter side is 12 R or more) or table\n"
     "  --volume-correction E  restore a cell's volume (a uniform normal shift) when |dV/V0|\n"
     "                    exceeds E (default 0: never; 1e-4 for long semi-implicit runs)\n"
     "  --max-steps N     stop after N steps, the gap's state saved (for batch jobs)\n"
     "\n"
     "Plots: /usr/bin/python3 scripts/plot_pair_study.py DIR\n"},
    {"accuracy",
     "usage: bics accuracy STUDY [--csv] [study options]\n"
     "\n"
     "Error-versus-cost tables against exact values or a fine reference, with seconds per\n"
     "evaluation, so that the cost of each digit is visible. STUDY is one of:\n"
     "  surface      geometry of spherical-harmonic surfaces versus p\n"
     "  membrane     membrane loads versus p\n"
     "  quadrature   on-surface and near-surface layer potentials versus p\n"
     "  capsule      a capsule in shear versus p and dt, seconds per step\n"
     "  green        the fast two-wall Green's function versus tolerance: table size, build\n"
     "               time, ns per tensor next to the free-space Stokeslet, measured error\n"
     "               (options --pairs N, --gap W, --tolmin T)\n"
     "  drag         a rigid sphere on the mid-plane between two walls through the solver,\n"
     "               a/l = 0.1 ... 0.5, p = 4 ... pmax, against the expansion exact through\n"
     "               (a/l)^5 and Faxen's series (option --pmax P, default 8)\n"
     "  wall-grid    three capsules between two walls: the smooth wall part summed on grids\n"
     "               of order p ... p - 3 (numerics.wall_order), velocity change and seconds\n"
     "  wall-spectral  the periodic two-wall smooth part by its Ewald-type split, mode by mode,\n"
     "               against the table at 1e-10: xi, k_max, modes, error, seconds per pair\n"
     "               (options --pairs N, --gap W, --box Ly,Lz)\n"
     "  --csv        machine-readable output (same columns as the table)\n"},
    {"green",
     "usage: bics green --walls none|one|two --source x,y,z --target x,y,z [--wall X] [--side 1|-1]\n"
     "                  [--gap W] [--regular] [--stress] [--exact | --fast [--tol T]] [--periodic Ly,Lz]\n"
     "\n"
     "Prints the Green's function G (3x3, row = velocity component, column = force component,\n"
     "u = G F / (8 pi mu)) of the domain: free space, one wall at x = X (fluid on --side), or two\n"
     "walls at x = -W/2 and W/2.\n"
     "\n"
     "  --regular        G minus the free-space Stokeslet (finite at coincident points)\n"
     "  --stress         the stress kernel T_ijk instead of G\n"
     "  --exact          two walls by adaptive Hankel quadrature (the reference)\n"
     "  --fast [--tol T] two walls from the tabulated evaluator (default, T = 1e-6)\n"
     "  --periodic Ly,Lz two walls, laterally periodic box\n"},
    {"probe",
     "usage: bics probe SCENE [--state FILE] --at x,y,z [--at x,y,z ...] [--line x,y,z:x,y,z:N]\n"
     "                  [--radius R] [--cells I,J,...] [-o FILE]\n"
     "       bics probe SCENE [--state FILE] --cell-velocities [--cells I,J,...|none] [-o FILE]\n"
     "\n"
     "The flow of the scene's cells at points in the fluid, as the cells start or in a saved state.\n"
     "At each point a probe sphere that carries no load and has the fluid's viscosity (so it does\n"
     "not disturb the flow) takes the flow on its grid, near-singularly close to a cell. A Stokes\n"
     "velocity's mean over a sphere is u + r^2/6 lap u, so the means over radii R and R/2 give the\n"
     "velocity at the point and its Laplacian; the mean over radius R is Faxen's velocity of a free\n"
     "rigid sphere of radius R there (without the disturbance it would make itself). One rank.\n"
     "\n"
     "  --state FILE      a checkpoint of the scene's cells (bics run's checkpoint-*.h5, bics pair's\n"
     "                    state-W<W>.h5), resampled to the scene's p (default: the scene's start)\n"
     "  --at x,y,z        a point (repeatable)\n"
     "  --line A:B:N      N points from A to B, e.g. 0,0,4:0,0,6:21\n"
     "  --radius R        the probe spheres' radius (default 1, a cell's); each sphere must lie\n"
     "                    between the walls and clear of every cell\n"
     "  --cells I,J,...   the flow of these cells only (numbered from 1), the others left out:\n"
     "                    e.g. --cells 1 for the flow one cell of a pair makes where the other is\n"
     "  -o FILE           write the CSV there instead of stdout\n"
     "  --cell-velocities every cell's centroid velocity instead (no points): with --cells, only\n"
     "                    those cells carry their loads and the others stay in the fluid unloaded\n"
     "                    (--cells none: no loads at all). For fixed shapes a cell's velocity is\n"
     "                    linear in the loads, V[all] = V[cells 1] + V[cells 2] - V[none], so this\n"
     "                    splits a cell's motion into its own membrane's part and its neighbours'\n"
     "\n"
     "Columns: x,y,z, the velocity ux,uy,uz, its sphere mean mean_ux,mean_uy,mean_uz and its\n"
     "Laplacian lap_ux,lap_uy,lap_uz (units: R, 1/shear rate); with --cell-velocities: cell,\n"
     "its centroid x,y,z and velocity vx,vy,vz.\n"},
    {"version", "usage: bics version\n\nPrints the version.\n"},
};
}  // namespace

const char* command_help(const std::string& command) {
  for (const auto& h : helps)
    if (command == h.name) return h.text;
  return nullptr;
}

}  // namespace bics::app
