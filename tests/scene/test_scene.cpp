// Scene parsing and validation: every bad input gets one message naming file, line, key and fix.
#include <catch2/catch.hpp>

#include "bics/scene/build.hpp"
#include "bics/scene/scene.hpp"
#include "bics/util/error.hpp"

using namespace bics;
using Catch::Contains;

namespace {
const std::string capsule = R"(
[[cell]]
model = "capsule"
Ca = 0.1
)";
scene::Scene parse(const std::string& text) { return scene::parse_scene(text, "test.toml"); }
}  // namespace

TEST_CASE("Scene: a minimal scene resolves to documented defaults", "[scene]") {
  const scene::Scene s = parse(capsule);
  REQUIRE(s.cells.size() == 1);
  CHECK(s.walls == scene::Walls::none);
  CHECK(s.shear_rate == 1.0);
  CHECK(s.cells[0].reduced_volume == 0.98);
  CHECK(s.cells[0].law == scene::Law::skalak);
  CHECK(s.cells[0].C == 1.0);
  CHECK(s.numerics.p == 12);
  CHECK(s.numerics.integrator == scene::Integrator::rk4);
  const auto e = scene::active_effects(s);
  CHECK(std::find(e.begin(), e.end(), "no linear solve: every velocity is an explicit integral") != e.end());
  for (const auto& x : e) CHECK_THAT(x, !Contains("cell-cell"));
}

TEST_CASE("Scene: the paper's parameters are converted explicitly and printed", "[scene]") {
  const scene::Scene s = parse(R"(
[[cell]]
model = "capsule"
Ca_shen2018 = 0.05
kappa_alpha_over_kappa_s = 200
)");
  CHECK(s.cells[0].Ca == Approx(0.15));
  CHECK(s.cells[0].C == 200.0);
  CHECK_THAT(scene::describe(s), Contains("Ca = mu gamma_dot R/G_s = 0.15") && Contains("G_s = kappa_s/3"));
}

TEST_CASE("Scene: unknown keys get a did-you-mean with file and line", "[scene]") {
  CHECK_THROWS_WITH(parse("[flow]\nshear_rat = 2.0\n" + capsule),
                    Contains("test.toml:2:") && Contains("did you mean 'shear_rate'"));
  CHECK_THROWS_WITH(parse("[numerix]\np = 8\n" + capsule), Contains("did you mean 'numerics'"));
  CHECK_THROWS_WITH(parse(capsule + "centre = [0, 0, 0]\n"), Contains("did you mean 'center'"));
}

TEST_CASE("Scene: wrong types and out-of-range values name the key and the allowed range", "[scene]") {
  CHECK_THROWS_WITH(parse("[numerics]\np = \"twelve\"\n" + capsule), Contains("[numerics] p: expected a whole number"));
  CHECK_THROWS_WITH(parse("[numerics]\np = 2\n" + capsule), Contains("out of range; use 4 ... 64"));
  CHECK_THROWS_WITH(parse("[numerics]\ndt = -0.1\n" + capsule), Contains("[numerics] dt: value -0.1 is out of range"));
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"capsule\"\nCa = -1\n"), Contains("test.toml:3: [[cell]] Ca"));
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"blob\"\n"), Contains("'blob' is not one of"));
  CHECK_THROWS_WITH(parse("[domain]\nwalls = \"three\"\n" + capsule), Contains("[domain] walls"));
  CHECK_THROWS_WITH(parse("[numerics]\nintegrator = \"euler\"\n" + capsule), Contains("\"rk4\""));
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"capsule\"\n"), Contains("needs its capillary number"));
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"rigid\"\nCa = 0.1\n"),
                    Contains("rigid particle has no capillary number"));
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"capsule\"\nCa = 0.1\nCa_shen2018 = 0.05\n"), Contains("not both"));
  CHECK_THROWS_WITH(parse("[domain]\n"), Contains("no [[cell]]"));
  CHECK_THROWS_WITH(parse("[domain\nwalls = 1\n"), Contains("not valid TOML"));
  CHECK_THROWS_WITH(parse("[numerics]\nprecondition_every = 5\n" + capsule),
                    Contains("[numerics] precondition_every: applies to the semi-implicit integrators only"));
  CHECK_THROWS_WITH(parse("[numerics]\nintegrator = \"ros2\"\nprecondition_every = -1\n" + capsule),
                    Contains("out of range"));
  CHECK_THROWS_WITH(parse("[output]\ncheckpoints_kept = -1\n" + capsule),
                    Contains("checkpoints_kept") && Contains("out of range"));
  CHECK_THROWS_WITH(parse("[output]\ncheckpoints_kept = 1.5\n" + capsule), Contains("checkpoints_kept"));
}

TEST_CASE("Scene: the checkpoints kept, two by default, all with 0, and said", "[scene]") {
  CHECK(parse(capsule).output.checkpoints_kept == 2);
  CHECK_THAT(scene::describe(parse(capsule)), Contains("(the newest 2 kept)"));
  const scene::Scene all = parse("[output]\ncheckpoints_kept = 0\n" + capsule);
  CHECK(all.output.checkpoints_kept == 0);
  CHECK_THAT(scene::describe(all), Contains("(all kept)"));
}

TEST_CASE("Scene: the semi-implicit integrators and their preconditioner are resolved and printed", "[scene]") {
  const scene::Scene s = parse("[numerics]\nintegrator = \"ros2\"\n" + capsule);
  CHECK(s.numerics.precondition_every == 20);
  CHECK_THAT(scene::describe(s),
             Contains("integrator ros2") && Contains("per-cell preconditioner rebuilt every 20 steps"));
  // the stages' GMRES: 1e-8 unless given, said among the active effects (not "no linear solve")
  CHECK(s.numerics.gmres_rtol == 1e-8);
  CHECK(scene::simulation_options(s).semi.gmres_rtol == 1e-8);
  CHECK_THAT(scene::describe(s), Contains("a linear solve per step: the semi-implicit stages (GMRES, rtol 1e-08") &&
                                     !Contains("no linear solve"));
  const scene::Scene t = parse("[numerics]\nintegrator = \"ros2\"\ngmres_rtol = 1e-10\n" + capsule);
  CHECK(scene::simulation_options(t).semi.gmres_rtol == 1e-10);
  CHECK(parse(capsule).numerics.gmres_rtol == 1e-10);
  const scene::Scene e = parse("[numerics]\nintegrator = \"semi-implicit\"\nprecondition_every = 0\n" + capsule);
  CHECK_THAT(scene::describe(e), Contains("no preconditioner"));
  // the volume correction: off unless given
  CHECK(scene::simulation_options(s).volume_correction_above == 0.0);
  CHECK_THAT(scene::describe(s), !Contains("volume corrected"));
  const scene::Scene vc = parse("[numerics]\nintegrator = \"ros2\"\nvolume_correction = 1e-4\n" + capsule);
  CHECK(scene::simulation_options(vc).volume_correction_above == 1e-4);
  CHECK_THAT(scene::describe(vc), Contains("volume corrected above |dV/V0| = 0.0001"));
  CHECK_THROWS_WITH(parse("[numerics]\nvolume_correction = 0.1\n" + capsule),
                    Contains("[numerics] volume_correction") && Contains("out of range"));
  CHECK_THROWS_WITH(parse("[numerics]\nintegrator = \"ros2\"\n[[cell]]\nmodel = \"rigid\"\n"),
                    Contains("deformable cells with viscosity_ratio 1 only"));
}

TEST_CASE("Scene: a physical viscosity or radius in the wrong unit is refused with the fix", "[scene]") {
  const std::string cell = "[flow]\nshear_rate = 100.0\n[[cell]]\nmodel = \"drop\"\nsurface_tension = 10.0\n";
  CHECK_THROWS_WITH(parse("[units]\nsystem = \"physical\"\nradius = 4.0\nviscosity = 0.0012\n" + cell),
                    Contains("test.toml:4: [units] viscosity") && Contains("looks like a value in Pa s") &&
                        Contains("0.0012 Pa s = 1.2 mPa s"));
  CHECK_THROWS_WITH(parse("[units]\nsystem = \"physical\"\nradius = 4e-6\nviscosity = 1.2\n" + cell),
                    Contains("[units] radius") && Contains("give R in um"));
  CHECK(parse("[units]\nsystem = \"physical\"\nradius = 4.0\nviscosity = 1.2\n" + cell).units.viscosity_mPas == 1.2);
}

TEST_CASE("Scene: the old key Ca_seed is refused with its new name", "[scene]") {
  CHECK_THROWS_WITH(parse("[[cell]]\nmodel = \"capsule\"\nCa_seed = 0.05\n"),
                    Contains("test.toml:3") && Contains("now called Ca_shen2018"));
  CHECK(parse("[[cell]]\nmodel = \"capsule\"\nCa_shen2018 = 0.05\n").cells[0].Ca == Approx(0.15));
}

TEST_CASE("Scene: cells crossing a wall and overlapping cells are refused with the fix", "[scene]") {
  CHECK_THROWS_WITH(
      parse("[domain]\nwalls = \"one\"\nwall = 0.0\n[[cell]]\nmodel = \"drop\"\nCa = 0.1\ncenter = [0.5, 0, 0]\n"),
      Contains("reaches x = -0.5") && Contains("move its center to x >= 1.02"));
  CHECK_NOTHROW(parse("[domain]\nwalls = \"one\"\n[[cell]]\nmodel = \"drop\"\nCa = 0.1\ncenter = [1.2, 0, 0]\n"));
  // the exact surface, not its grid points: a sphere touching the wall, and at odd p one 0.005 R
  // into it (its grid points, none at the pole, all lie outside), are refused; 0.03 R away it is valid
  const std::string wall =
      "[domain]\nwalls = \"one\"\nwall = 0.0\n[numerics]\np = 5\n[[cell]]\nmodel = \"drop\"\nCa = 0.1\ncenter = [";
  CHECK_THROWS_WITH(parse(wall + "1.0, 0, 0]\n"), Contains("closer than 0.02 R to the wall"));
  CHECK_THROWS_WITH(parse(wall + "0.995, 0, 0]\n"), Contains("reaches x = -0.005"));
  CHECK_NOTHROW(parse(wall + "1.03, 0, 0]\n"));
  const std::string gap =
      "[domain]\nwalls = \"two\"\ngap = 3.0\n[numerics]\np = 5\n[[cell]]\nmodel = \"drop\"\nCa = 0.1\ncenter = [";
  CHECK_THROWS_WITH(parse(gap + "0.495, 0, 0]\n"),
                    Contains("spans x = -0.505 ... 1.495") && Contains("closer than 0.02 R to a wall"));
  CHECK_NOTHROW(parse(gap + "0.47, 0, 0]\n"));
  const std::string two =
      "[[cell]]\nmodel = \"capsule\"\nCa = 0.1\ncenter = [0, 0, 0]\n"
      "[[cell]]\nmodel = \"capsule\"\nCa = 0.1\ncenter = [0, 0, ";
  CHECK_THROWS_WITH(parse(two + "1.5]\n"), Contains("overlaps cell 2") && Contains("further apart"));
  // closer than the minimum clearance without overlapping: the capsules' tips are 2 x 1.19904 apart
  CHECK_THROWS_WITH(parse(two + "2.41]\n"), Contains("comes closer than 0.02 R") && Contains("to cell 2"));
  const scene::Scene ok = parse(two + "2.8]\n");  // the prolate capsules' axes lie along z: 2 x 1.21 < 2.8
  const auto e = scene::active_effects(ok);
  CHECK(std::find(e.begin(), e.end(), "cell-cell interactions (2 cells)") != e.end());
}

TEST_CASE("Scene: resolution and box checks", "[scene]") {
  CHECK_THROWS_WITH(parse("[numerics]\np = 4\n[[cell]]\nmodel = \"rbc\"\nCa = 0.1\n"),
                    Contains("RBC shapes need p >= 6"));
  CHECK_THROWS_WITH(parse("[numerics]\np = 48\nupsample = 3\n" + capsule), Contains("exceeds 128"));
  CHECK_THROWS_WITH(parse("[domain]\nlateral = \"periodic\"\nbox = [1.5, 20]\n" + capsule),
                    Contains("does not fit in the periodic box"));
  CHECK_THROWS_WITH(parse("[domain]\nlateral = \"periodic\"\n" + capsule), Contains("needs its box"));
  CHECK_THROWS_WITH(parse("[domain]\nlateral = \"periodic\"\nbox = [18, 36]\n" + capsule),
                    Contains("between two walls only"));
  const std::string pbox = "[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [18, 36]\n";
  CHECK_NOTHROW(parse(pbox + "[[cell]]\nmodel = \"rigid\"\n"));  // the periodic double layer
  CHECK_NOTHROW(parse(pbox + capsule + "viscosity_ratio = 5.0\n"));
  CHECK_THAT(scene::describe(parse(pbox + capsule)), Contains("box L_y x L_z = 18 x 36"));
  CHECK_THROWS_WITH(parse("[domain]\nwalls = \"two\"\n" + capsule), Contains("need the gap"));
  // the smooth wall part's grid: p by default, 2 ... p, two walls only, printed when set
  const std::string two = "[domain]\nwalls = \"two\"\ngap = 3.0\n";
  CHECK(parse(two + "[numerics]\np = 8\n" + capsule).numerics.wall_order == 8);
  CHECK(parse(two + "[numerics]\np = 8\nwall_order = 6\n" + capsule).numerics.wall_order == 6);
  CHECK_THAT(scene::describe(parse(two + "[numerics]\np = 8\nwall_order = 6\n" + capsule)),
             Contains("smooth wall part on the order-6 grid"));
  CHECK_THROWS_WITH(parse(two + "[numerics]\np = 8\nwall_order = 9\n" + capsule), Contains("use 2 ... 8"));
  CHECK_THROWS_WITH(parse("[numerics]\nwall_order = 6\n" + capsule), Contains("two-wall kernel only"));
  // the smooth wall part by its Ewald-type split: the periodic box between two walls (any
  // wall_order), the fast kernel, a box that keeps the cells' images apart
  CHECK(parse(pbox + capsule).numerics.wall_smooth == scene::WallSmooth::spectral);  // auto: the box 18 x 36
  CHECK(parse(pbox + "[numerics]\nwall_smooth = \"table\"\n" + capsule).numerics.wall_smooth ==
        scene::WallSmooth::table);
  CHECK(parse("[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [9, 16]\n" + capsule)
            .numerics.wall_smooth == scene::WallSmooth::table);  // auto: a box below 12 R
  CHECK(parse(two + capsule).numerics.wall_smooth == scene::WallSmooth::table);
  CHECK(parse(pbox + "[numerics]\nwall_smooth = \"spectral\"\n" + capsule).numerics.wall_smooth ==
        scene::WallSmooth::spectral);
  CHECK_THAT(scene::describe(parse(pbox + "[numerics]\nwall_smooth = \"spectral\"\n" + capsule)),
             Contains("Ewald-type split"));
  CHECK_THROWS_WITH(parse(two + "[numerics]\nwall_smooth = \"spectral\"\n" + capsule),
                    Contains("periodic box between two walls"));
  CHECK_NOTHROW(parse(pbox + "[numerics]\np = 8\nwall_order = 6\nwall_smooth = \"spectral\"\n" + capsule));
  CHECK_THROWS_WITH(parse(pbox + "[numerics]\nkernel = \"exact\"\nwall_smooth = \"spectral\"\n" + capsule),
                    Contains("fast kernel"));
  CHECK_THROWS_WITH(parse("[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [7, 36]\n[numerics]\n"
                          "wall_smooth = \"spectral\"\n" +
                          capsule),
                    Contains("shorter side exceeds 7.2 R"));
  CHECK_THROWS_WITH(parse(pbox + "[numerics]\nwall_smooth = \"fft\"\n" + capsule), Contains("spectral"));
}

TEST_CASE("Scene: physical units are converted to R, 1/shear_rate, mu and printed", "[scene]") {
  // R = 4 um, mu = 1.2 mPa s, shear rate 50/s: mu gamma_dot R = 0.24 uN/m, time unit 0.02 s
  const scene::Scene s = parse(R"(
[units]
system = "physical"
radius = 4.0
viscosity = 1.2
[domain]
walls = "two"
gap = 12.0
[flow]
shear_rate = 50.0
[[cell]]
model = "capsule"
law = "neo-hookean"
shear_modulus = 4.8
bending_modulus = 2e-19
center = [0.0, 0.0, 8.0]
[[cell]]
model = "drop"
surface_tension = 2.4
center = [0.0, 0.0, -8.0]
[numerics]
dt = 1e-4
t_end = 0.2
)");
  CHECK(s.gap == Approx(3.0));
  CHECK(s.shear_rate == 1.0);
  CHECK(s.cells[0].Ca == Approx(0.24 / 4.8));
  CHECK(s.cells[0].bending == Approx(2e-19 / (4.8e-6 * 16e-12)));
  CHECK(s.cells[1].Ca == Approx(0.1));
  CHECK(s.cells[0].center.z() == Approx(2.0));
  CHECK(s.numerics.dt == Approx(5e-3));
  CHECK(s.numerics.t_end == Approx(10.0));
  CHECK_THAT(scene::describe(s), Contains("R = 4 um") && Contains("time unit 0.02 s"));
  // the dimensionless groups and physical moduli do not mix
  const std::string u = "[units]\nsystem = \"physical\"\nradius = 4.0\nviscosity = 1.2\n[flow]\nshear_rate = 50.0\n";
  CHECK_THROWS_WITH(parse(u + capsule), Contains("[[cell]] Ca: in physical units give the moduli instead"));
  CHECK_THROWS_WITH(parse(u + "[[cell]]\nmodel = \"capsule\"\n"), Contains("shear_modulus"));
  CHECK_THROWS_WITH(parse(capsule + "shear_modulus = 5.0\n"), Contains("set [units] system = \"physical\""));
  CHECK_THROWS_WITH(parse("[units]\nsystem = \"physical\"\nradius = 4.0\n" + capsule), Contains("viscosity"));
  CHECK_THROWS_WITH(parse("[units]\nsystem = \"physical\"\nradius = 4.0\nviscosity = 1.0\n" + capsule),
                    Contains("shear rate in 1/s"));
}

TEST_CASE("Scene: random placement at a 2D area fraction, reproducible by its seed", "[scene]") {
  const std::string tpl = "[domain]\nwalls = \"two\"\ngap = 3.0\n[[cell]]\nmodel = \"capsule\"\nCa = 0.1\n";
  auto placed = [&](int seed, double phi) {
    return parse(tpl + "[placement]\ncount = 5\nseed = " + std::to_string(seed) +
                 "\narea_fraction = " + std::to_string(phi) + "\n");
  };
  const scene::Scene a = placed(3, 0.15), b = placed(3, 0.15), c = placed(4, 0.15);
  REQUIRE(a.cells.size() == 5);
  double ymax = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(a.cells[i].center == b.cells[i].center);  // same seed, same cells
    CHECK(a.cells[i].center.x() == 0.0);            // on the mid-plane
    ymax = std::max({ymax, std::abs(a.cells[i].center.y()), std::abs(a.cells[i].center.z())});
    for (std::size_t j = 0; j < i; ++j) CHECK((a.cells[i].center - a.cells[j].center).norm() > 2.0);
  }
  CHECK(ymax <= 0.5 * std::sqrt(5 * M_PI / 0.15));  // inside the square of the area fraction
  CHECK(a.cells[0].center != c.cells[0].center);    // another seed, other cells
  CHECK_THAT(scene::describe(a), Contains("placement: random: 5 cells, seed 3"));
  // 40 cells with bounding spheres of radius ~1.15 at 0.5: beyond random sequential packing
  CHECK_THROWS_WITH(parse(tpl + "[placement]\ncount = 40\narea_fraction = 0.5\n"), Contains("lower area_fraction"));
  CHECK_THROWS_WITH(parse(tpl + capsule + "[placement]\narea_fraction = 0.1\n"), Contains("copies one [[cell]]"));
  CHECK_THROWS_WITH(parse(tpl + "[placement]\ncount = 3\n"), Contains("needs the 2D area fraction"));
}

TEST_CASE("Scene: random placement in a periodic box fills the box, minimum-image clearance", "[scene][slow]") {
  const std::string box = "[domain]\nwalls = \"two\"\ngap = 2.9\nlateral = \"periodic\"\nbox = [18.0, 25.0]\n";
  const std::string cell = "[[cell]]\nmodel = \"capsule\"\nCa = 0.15\nlaw = \"neo-hookean\"\n";
  const scene::Scene a = parse(box + cell + "[placement]\ncount = 5\nseed = 7\n");
  REQUIRE(a.cells.size() == 5);
  double ymax = 0, zmax = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    ymax = std::max(ymax, std::abs(a.cells[i].center.y()));
    zmax = std::max(zmax, std::abs(a.cells[i].center.z()));
    for (std::size_t j = 0; j < i; ++j) {
      Eigen::Vector3d d = a.cells[i].center - a.cells[j].center;
      d.y() -= 18.0 * std::round(d.y() / 18.0);
      d.z() -= 25.0 * std::round(d.z() / 25.0);
      CHECK(d.norm() > 2.0);
    }
  }
  CHECK(ymax <= 9.0);
  CHECK(zmax <= 12.5);
  CHECK(zmax > 6.25);  // spread over the box, not a square of the default area fraction
  CHECK_THAT(scene::describe(a), Contains("area fraction 0.0349") && Contains("in the periodic box"));
  CHECK_THROWS_WITH(parse(box + cell + "[placement]\ncount = 5\narea_fraction = 0.2\n"),
                    Contains("count pi R^2/(L_y L_z)"));
  CHECK_NOTHROW(parse(box + cell + "[placement]\ncount = 5\narea_fraction = 0.0349\n"));
  CHECK_THROWS_WITH(parse(box + cell + "[placement]\ncount = 200\n"), Contains("enlarge [domain] box"));
  // cells given by hand that overlap only through the box boundary
  const std::string two = box + cell + "center = [0.0, 0.0, 12.0]\n" + cell + "center = [0.0, 0.0, -12.0]\n";
  CHECK_THROWS_WITH(parse(two), Contains("across the periodic box boundary"));
}

TEST_CASE("Scene: Skalak membranes with C > 10 default to upsample 3, and upsample 2 for them is noted", "[scene]") {
  const std::string skalak =
      "[[cell]]\nmodel = \"rbc\"\nreduced_volume = 0.64\nlaw = \"skalak\"\nCa = 0.15\nbending = 0.0024\n";
  CHECK(parse("[numerics]\np = 8\n" + skalak + "C = 200.0\n").numerics.upsample == 3);
  CHECK(parse("[numerics]\np = 8\n" + skalak + "C = 10.0\n").numerics.upsample == 2);
  CHECK(parse(capsule).numerics.upsample == 2);
  const scene::Scene s = parse("[numerics]\np = 8\nupsample = 2\n" + skalak + "C = 200.0\n");
  CHECK(s.numerics.upsample == 2);
  CHECK_THAT(scene::describe(s), Contains("note: upsample = 2 with a Skalak membrane of C > 10: its loads alias"));
  CHECK_THAT(scene::describe(parse("[numerics]\np = 8\n" + skalak + "C = 200.0\n")), !Contains("note:"));
  CHECK_THROWS_WITH(parse("[numerics]\np = 48\n" + skalak + "C = 200.0\n"),
                    Contains("needs upsample 3, and p x 3 exceeds 128"));
}

TEST_CASE("Scene: membranes without bending are noted, by cell", "[scene]") {
  const std::string bent = "[[cell]]\nmodel = \"capsule\"\nlaw = \"neo-hookean\"\nCa = 0.15\nbending = 0.0024\n";
  const std::string flat =
      "[[cell]]\nmodel = \"capsule\"\nlaw = \"neo-hookean\"\nCa = 0.15\ncenter = [0.0, 0.0, 3.0]\n";
  CHECK_THAT(scene::describe(parse(bent)), !Contains("note:"));
  CHECK_THAT(scene::describe(parse(flat)), Contains("note: cell 1: no bending stiffness") &&
                                               Contains("does not converge in p") && Contains("set bending"));
  CHECK_THAT(scene::describe(parse(bent + flat)), Contains("note: cell 2: no bending stiffness"));
  // drops and rigid particles have no membrane to buckle
  CHECK_THAT(scene::describe(parse("[[cell]]\nmodel = \"drop\"\nCa = 0.1\n")), !Contains("note:"));
  CHECK_THAT(scene::describe(parse("[[cell]]\nmodel = \"rigid\"\n")), !Contains("note:"));
}

TEST_CASE("Scene: the membrane loads' grid follows upsample unless load_upsample is given", "[scene]") {
  const scene::Scene d = parse("[numerics]\np = 6\n" + capsule);
  CHECK(d.numerics.load_upsample == 2);
  auto has_key = [](const scene::Scene& s) {
    for (const auto& [k, v] : scene::definition(s))
      if (k == "numerics.load_upsample") return true;
    return false;
  };
  CHECK_FALSE(has_key(d));  // the definition of earlier runs, whose loads shared the grid, is unchanged
  CHECK(parse("[numerics]\np = 6\nupsample = 3\n" + capsule).numerics.load_upsample == 3);
  const scene::Scene l = parse("[numerics]\np = 6\nload_upsample = 4\n" + capsule);
  CHECK(l.numerics.upsample == 2);
  CHECK(l.numerics.load_upsample == 4);
  CHECK(has_key(l));
  CHECK_THAT(scene::describe(l), Contains("evaluation grids of order 12 (membrane loads 24)"));
  CHECK_THROWS_WITH(parse("[numerics]\np = 6\nupsample = 3\nload_upsample = 2\n" + capsule),
                    Contains("load_upsample") && Contains("must be at least upsample (3)"));
  CHECK_THROWS_WITH(parse("[numerics]\np = 40\nload_upsample = 4\n" + capsule),
                    Contains("p x load_upsample = 160 exceeds 128"));
  // with the loads on 3p a stiff Skalak membrane is not noted, at 2 it is, by the key that set it
  const std::string skalak =
      "[[cell]]\nmodel = \"rbc\"\nreduced_volume = 0.64\nlaw = \"skalak\"\nCa = 0.15\nC = 200.0\nbending = 0.0024\n";
  CHECK_THAT(scene::describe(parse("[numerics]\np = 8\nupsample = 2\nload_upsample = 3\n" + skalak)),
             !Contains("note:"));
}
