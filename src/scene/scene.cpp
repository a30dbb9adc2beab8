#include "bics/scene/scene.hpp"

#include <toml++/toml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

#include "bics/membrane/shen2018.hpp"
#include "bics/sh/transform.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"

namespace bics::scene {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

// "a", "b" or "c": an enumeration's names for a message
template <class E>
std::string quoted_names() {
  const std::vector<std::string> n = names<E>();
  std::string out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + ("\"" + n[i] + "\"");
  return out;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Typed, range-checked access to one table; unknown keys are reported with a suggestion.
class Reader {
 public:
  Reader(const toml::table& t, std::string file, std::string section, const std::vector<std::string>& allowed, int line)
      : t_(t), file_(std::move(file)), section_(std::move(section)), line_(line) {
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string best;
      std::size_t bd = 1000;
      for (const auto& a : allowed)
        if (edit_distance(key, a) < bd) bd = edit_distance(key, a), best = a;
      std::string msg = "unknown key '" + key + "'";
      if (key == "Ca_seed" && std::find(allowed.begin(), allowed.end(), "Ca_shen2018") != allowed.end())
        msg += "; it is now called Ca_shen2018 (the capillary number of Shen et al. 2018): rename it";
      else if (bd <= 3)
        msg += "; did you mean '" + best + "'?";
      else {
        msg += "; the keys of " + section_ + " are:";
        for (const auto& a : allowed) msg += " " + a;
      }
      fail_at(int(v.source().begin.line), key, msg);
    }
  }

  [[noreturn]] void fail_at(int line, const std::string& key, const std::string& msg) const {
    throw Error(file_ + ":" + std::to_string(line) + ": " + section_ + (key.empty() ? "" : " " + key) + ": " + msg);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const { fail_at(line_of(key), key, msg); }
  int line_of(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return n ? int(n->source().begin.line) : line_;
  }
  bool has(const std::string& key) const { return t_.contains(key); }

  double number(const std::string& key, double def, double lo, double hi, bool lo_open = false) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    double v;
    if (auto d = n->value_exact<double>())
      v = *d;
    else if (auto i = n->value_exact<int64_t>())
      v = double(*i);
    else
      fail(key, "expected a number, got " + type_name(*n));
    if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo))
      fail(key, "value " + fmt(v) + " is out of range; use a value in " + (lo_open ? "(" : "[") + fmt(lo) + ", " +
                    fmt(hi) + "]");
    return v;
  }
  int integer(const std::string& key, int def, int lo, int hi) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    auto i = n->value_exact<int64_t>();
    if (!i) fail(key, "expected a whole number, got " + type_name(*n));
    if (*i < lo || *i > hi)
      fail(key, "value " + std::to_string(*i) + " is out of range; use " + std::to_string(lo) + " ... " +
                    std::to_string(hi));
    return int(*i);
  }
  bool boolean(const std::string& key, bool def) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    auto b = n->value_exact<bool>();
    if (!b) fail(key, "expected true or false, got " + type_name(*n));
    return *b;
  }
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& options) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    auto s = n->value_exact<std::string>();
    if (!s) fail(key, "expected a string, got " + type_name(*n));
    if (std::find(options.begin(), options.end(), *s) == options.end()) {
      std::string msg = "'" + *s + "' is not one of";
      for (const auto& o : options) msg += " \"" + o + "\"";
      fail(key, msg);
    }
    return *s;
  }
  /// One of an enumeration's names (enums.hpp), def where the key is absent.
  template <class E>
  E choice(const std::string& key, E def) const {
    return *from_name<E>(choice(key, scene::name(def), names<E>()));
  }
  std::string text(const std::string& key, const std::string& def) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    auto s = n->value_exact<std::string>();
    if (!s) fail(key, "expected a string, got " + type_name(*n));
    return *s;
  }
  std::vector<double> numbers(const std::string& key, std::size_t count, const std::vector<double>& def) const {
    const toml::node* n = t_.get(key);
    if (!n) return def;
    const toml::array* a = n->as_array();
    if (!a || a->size() != count) fail(key, "expected an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& e : *a) {
      if (auto d = e.value_exact<double>())
        out.push_back(*d);
      else if (auto i = e.value_exact<int64_t>())
        out.push_back(double(*i));
      else
        fail(key, "expected an array of " + std::to_string(count) + " numbers");
    }
    return out;
  }

 private:
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "another type";
    }
  }
  const toml::table& t_;
  std::string file_, section_;
  int line_;
};

const toml::table& sub_table(const toml::table& root, const std::string& name, const std::string& file) {
  static const toml::table empty;
  const toml::node* n = root.get(name);
  if (!n) return empty;
  if (!n->is_table())
    throw Error(file + ":" + std::to_string(n->source().begin.line) + ": " + name + ": expected a table [" + name +
                "]");
  return *n->as_table();
}

// [placement]: count copies of the one [[cell]] given, centers at random (seed) on the plane x =
// plane, by random sequential addition with a clearance of 0.1 between the cells' bounding
// spheres: in a laterally unbounded domain within a square of the (y, z) plane whose side gives the
// requested 2D area fraction count pi R^2/side^2 (R = 1); in a periodic box within the box, whose
// size sets the area fraction (distances by the minimum image).
void place_randomly(const toml::table& root, const std::string& name, Scene& s) {
  if (!root.contains("placement")) return;
  const Reader pl(sub_table(root, "placement", name), name, "[placement]", {"count", "seed", "area_fraction", "plane"},
                  1);
  if (s.cells.size() != 1)
    pl.fail("", "random placement copies one [[cell]] table (the template); this scene has " +
                    std::to_string(s.cells.size()));
  const int count = pl.integer("count", 2, 1, 10000);
  const int seed = pl.integer("seed", 1, 0, 2147483647);
  const bool periodic = s.lateral == Lateral::periodic;
  double phi = 0.0, Ly = 0.0, Lz = 0.0;
  if (periodic) {
    Ly = s.box_y, Lz = s.box_z;
    phi = count * M_PI / (Ly * Lz);
    if (pl.has("area_fraction") && std::abs(pl.number("area_fraction", phi, 0.0, 1.0, true) - phi) > 0.01 * phi)
      pl.fail("area_fraction", "in a periodic box the area fraction is count pi R^2/(L_y L_z) = " + fmt(phi) +
                                   "; remove area_fraction or change count or [domain] box");
  } else {
    if (!pl.has("area_fraction"))
      pl.fail("area_fraction", "random placement needs the 2D area fraction, e.g. area_fraction = 0.1");
    phi = pl.number("area_fraction", 0.1, 0.0, 0.5, true);
    Ly = Lz = std::sqrt(count * M_PI / phi);
  }
  const double plane =
      pl.number("plane", 0.0, -1e6, 1e6) / (s.units.system == UnitSystem::physical ? s.units.radius_um : 1.0);
  CellConfig tpl = s.cells[0];
  // the template's bounding sphere about its center
  tpl.center = Eigen::Vector3d::Zero();
  const sh::ShTransform tr(s.numerics.p);
  const sh::GridVector g = tr.synthesize(initial_shape(tpl, s.numerics.p));
  double rb = 0;
  for (Eigen::Index j = 0; j < g[0].size(); ++j) rb = std::max(rb, Eigen::Vector3d(g[0](j), g[1](j), g[2](j)).norm());
  const double dmin = 2.0 * rb + 0.1;
  std::mt19937_64 gen{static_cast<std::uint64_t>(seed)};
  std::uniform_real_distribution<double> Uy(-0.5 * Ly, 0.5 * Ly), Uz(-0.5 * Lz, 0.5 * Lz);
  auto distance = [&](Eigen::Vector2d d) {
    if (periodic) d -= Eigen::Vector2d(Ly * std::round(d[0] / Ly), Lz * std::round(d[1] / Lz));
    return d.norm();
  };
  std::vector<Eigen::Vector2d> centers;
  for (long tries = 0; int(centers.size()) < count; ++tries) {
    if (tries > 200000L * count)
      pl.fail(periodic ? "count" : "area_fraction",
              "could not place " + std::to_string(count) + " cells without overlap at area fraction " + fmt(phi) +
                  (periodic ? "; lower count or enlarge [domain] box" : "; lower area_fraction or count"));
    const Eigen::Vector2d c(Uy(gen), Uz(gen));
    bool ok = true;
    for (const auto& o : centers) ok = ok && distance(o - c) >= dmin;
    if (ok) centers.push_back(c);
  }
  s.cells.clear();
  for (const auto& c : centers) {
    CellConfig cc = tpl;
    cc.center = Eigen::Vector3d(plane, c[0], c[1]);
    s.cells.push_back(cc);
  }
  s.placement = "random: " + std::to_string(count) + " cells, seed " + std::to_string(seed) + ", area fraction " +
                fmt(phi) + (periodic ? " (in the periodic box" : " (a square of side " + fmt(Ly)) +
                " in y, z at x = " + fmt(plane) + ")";
}

void validate_geometry(const Scene& s) {
  const int p = s.numerics.p;
  sh::ShTransform tr(p);
  std::vector<sh::ShVector> shapes;
  std::vector<Eigen::AlignedBox3d> boxes;
  auto where = [&](std::size_t i) {
    return s.file + ":" + std::to_string(s.cells[i].line) + ": [[cell]] " + std::to_string(i + 1);
  };
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    shapes.push_back(initial_shape(s.cells[i], p));
    const surface::Surface sf(tr, shapes.back());
    Eigen::AlignedBox3d b;
    for (Eigen::Index j = 0; j < sf.position()[0].size(); ++j)
      b.extend(Eigen::Vector3d(sf.position()[0](j), sf.position()[1](j), sf.position()[2](j)));
    boxes.push_back(b);
    // the exact extent across the gap (the grid points alone can miss it)
    const double c = kMinClearance;
    if (s.walls != Walls::none) {
      const double lo = surface::extreme_coordinate(shapes.back(), 0, -1, 2 * p);
      const double hi = s.walls == Walls::two ? surface::extreme_coordinate(shapes.back(), 0, 1, 2 * p) : 0.0;
      if (s.walls == Walls::one && lo < s.wall + c)
        throw Error(where(i) + ": the cell reaches x = " + fmt(lo) + ", closer than " + fmt(c) +
                    " R to the wall at x = " + fmt(s.wall) +
                    " or beyond it; move its center to x >= " + fmt(s.cells[i].center.x() + s.wall + c - lo));
      if (s.walls == Walls::two && (lo < -0.5 * s.gap + c || hi > 0.5 * s.gap - c))
        throw Error(where(i) + ": the cell spans x = " + fmt(lo) + " ... " + fmt(hi) + ", closer than " + fmt(c) +
                    " R to a wall (walls at +-" + fmt(0.5 * s.gap) +
                    ") or beyond it; move its center towards x = 0 or widen [domain] gap");
    }
    if (s.lateral == Lateral::periodic && (b.sizes().y() >= s.box_y || b.sizes().z() >= s.box_z))
      throw Error(where(i) + ": the cell (extent " + fmt(b.sizes().y()) + " x " + fmt(b.sizes().z()) +
                  " in y, z) does not fit in the periodic box " + fmt(s.box_y) + " x " + fmt(s.box_z) +
                  "; enlarge [domain] box");
  }
  // overlaps: one cell reaching into another (a negative smallest signed distance); in a
  // periodic box cell i is first moved by the lattice vector that brings it nearest to cell j
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      const Eigen::Vector3d shift = nearest_lattice_vector(s, s.cells[i].center - s.cells[j].center);
      const Eigen::AlignedBox3d bi(boxes[i].min() - shift, boxes[i].max() - shift);
      if (i == j) continue;
      // the grid points' box misses the surface's extent (no grid point at the poles) by up to
      // about 0.1 R: a margin of 0.25 R keeps the prefilter on the safe side
      const Eigen::AlignedBox3d bj(boxes[j].min().array() - 0.25, boxes[j].max().array() + 0.25);
      if (!bi.intersects(bj)) continue;
      const double d = surface::min_signed_distance(shapes[i], shapes[j], tr.order(), -shift);
      if (d < kMinClearance)
        throw Error(where(i) +
                    (d < 0 ? ": the cell overlaps cell "
                           : ": the cell comes closer than " + fmt(kMinClearance) + " R (" + fmt(d) + " R) to cell ") +
                    std::to_string(j + 1) + " (line " + std::to_string(s.cells[j].line) + ")" +
                    (shift.squaredNorm() > 0 ? " across the periodic box boundary" : "") +
                    "; move the centers further apart");
    }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw Error(name + ":" + std::to_string(e.source().begin.line) +
                ": not valid TOML: " + std::string(e.description()));
  }
  Scene s;
  s.file = name;
  const Reader top(root, name, "scene", {"domain", "flow", "cell", "numerics", "output", "units", "placement"},
                   1);  // unknown tables

  // units first: in the physical system lengths are in um, times in s, the shear rate in 1/s,
  // moduli and tensions in uN/m, bending moduli in J; everything is converted to R, 1/shear_rate, mu
  const Reader units(sub_table(root, "units", name), name, "[units]", {"system", "radius", "viscosity"}, 1);
  s.units.system = units.choice("system", UnitSystem::dimensionless);
  const bool physical = s.units.system == UnitSystem::physical;
  if (physical) {
    if (!units.has("radius")) units.fail("radius", "physical units need the cell radius R in um, e.g. radius = 3.91");
    if (!units.has("viscosity"))
      units.fail("viscosity", "physical units need the fluid viscosity in mPa s, e.g. viscosity = 1.2");
    s.units.radius_um = units.number("radius", 1.0, 0.0, 1e6, true);
    s.units.viscosity_mPas = units.number("viscosity", 1.0, 0.0, 1e9, true);
    // values in the wrong unit: no liquid is thinner than about 0.2 mPa s (water 0.9, plasma 1.2),
    // and no cell smaller than a tenth of a micrometre
    if (s.units.viscosity_mPas < 0.1)
      units.fail("viscosity", fmt(s.units.viscosity_mPas) +
                                  " mPa s is thinner than any liquid; it looks like a value in Pa s (" +
                                  fmt(s.units.viscosity_mPas) + " Pa s = " + fmt(1e3 * s.units.viscosity_mPas) +
                                  " mPa s): give the viscosity in mPa s");
    if (s.units.radius_um < 0.1)
      units.fail("radius", fmt(s.units.radius_um) +
                               " um is smaller than any cell; it looks like a value in m or mm: give R in um");
  } else {
    for (const char* k : {"radius", "viscosity"})
      if (units.has(k)) units.fail(k, "applies to system = \"physical\" only");
  }
  const double L = physical ? s.units.radius_um : 1.0;  // lengths are given in this unit

  const Reader dom(sub_table(root, "domain", name), name, "[domain]", {"walls", "wall", "gap", "lateral", "box"}, 1);
  s.walls = dom.choice("walls", Walls::none);
  s.wall = dom.number("wall", 0.0, -1e6, 1e6) / L;
  if (s.walls == Walls::two) {
    if (!dom.has("gap")) dom.fail("gap", "two walls need the gap W (in units of R), e.g. gap = 3.0");
    s.gap = dom.number("gap", 0.0, 0.0, 1e6, true) / L;
  } else if (dom.has("gap")) {
    dom.fail("gap", "a gap applies only to walls = \"two\"");
  }
  s.lateral = dom.choice("lateral", Lateral::unbounded);
  if (s.lateral == Lateral::periodic) {
    if (!dom.has("box")) dom.fail("box", "a periodic domain needs its box, e.g. box = [18.0, 36.0] (L_y, L_z)");
    const auto b = dom.numbers("box", 2, {0, 0});
    s.box_y = b[0] / L;
    s.box_z = b[1] / L;
    if (!(s.box_y > 0 && s.box_z > 0)) dom.fail("box", "box lengths must be positive");
  }

  const Reader flow(sub_table(root, "flow", name), name, "[flow]", {"shear_rate"}, 1);
  s.shear_rate = flow.number("shear_rate", 1.0, 0.0, 1e6, true);
  if (physical) {
    if (!flow.has("shear_rate"))
      flow.fail("shear_rate", "physical units need the shear rate in 1/s, e.g. shear_rate = 100");
    s.units.shear_rate_per_s = s.shear_rate;
    s.shear_rate = 1.0;  // the time unit is 1/shear_rate
  }
  const double T = physical ? s.units.shear_rate_per_s : 1.0;  // times given in s: t gamma_dot

  const Reader num(sub_table(root, "numerics", name), name, "[numerics]",
                   {"p", "upsample", "load_upsample", "integrator", "dt", "tolerance", "t_end", "gmres_rtol",
                    "near_singular", "kernel", "kernel_tol", "kernel_cache", "wall_order", "wall_smooth", "pair_cutoff",
                    "precondition_every", "volume_correction"},
                   1);
  s.numerics.p = num.integer("p", 12, 4, 64);
  s.numerics.upsample = num.integer("upsample", 2, 1, 4);
  if (s.numerics.p * s.numerics.upsample > 128)
    num.fail("upsample", "p x upsample = " + std::to_string(s.numerics.p * s.numerics.upsample) +
                             " exceeds 128; lower p or upsample");
  s.numerics.integrator = num.choice("integrator", Integrator::rk4);
  s.numerics.dt = num.number("dt", 0.005 / T, 0.0, 10.0 / T, true) * T;
  s.numerics.tolerance = num.number("tolerance", 1e-4, 0.0, 0.1, true);
  s.numerics.t_end = num.number("t_end", 1.0 / T, 0.0, 1e7 / T, true) * T;
  // GMRES of the scene's linear solves: the velocity (viscosity contrast, rigid particles) to
  // 1e-10, or the semi-implicit stages (deformable cells without contrast only) to 1e-8, well
  // below the steps' own error
  s.numerics.gmres_rtol = num.number("gmres_rtol", s.numerics.semi_implicit() ? 1e-8 : 1e-10, 0.0, 1e-2, true);
  s.numerics.near_singular = num.boolean("near_singular", true);
  s.numerics.kernel = num.choice("kernel", KernelEvaluation::fast);
  s.numerics.kernel_tol = num.number("kernel_tol", 1e-6, 1e-11, 1e-3, false);
  s.numerics.kernel_cache = num.text("kernel_cache", "");
  s.numerics.wall_order = num.integer("wall_order", s.numerics.p, 2, s.numerics.p);
  // "auto": the spectral smooth part where it pays (spectral_smooth_pays), the table otherwise
  const std::string wall_smooth = num.choice("wall_smooth", "auto", {"auto", "table", "spectral"});
  s.numerics.pair_cutoff = num.boolean("pair_cutoff", true);
  if (wall_smooth == "auto")
    s.numerics.wall_smooth = s.walls == Walls::two && s.lateral == Lateral::periodic &&
                                     s.numerics.kernel == KernelEvaluation::fast &&
                                     spectral_smooth_pays(s.box_y, s.box_z)
                                 ? WallSmooth::spectral
                                 : WallSmooth::table;
  else
    s.numerics.wall_smooth = *from_name<WallSmooth>(wall_smooth);
  if (s.numerics.wall_smooth == WallSmooth::spectral) {
    if (s.walls != Walls::two || s.lateral != Lateral::periodic)
      num.fail("wall_smooth",
               "the spectral smooth part is for the periodic box between two walls ([domain] walls = \"two\", "
               "lateral = \"periodic\"); remove the key");
    if (s.numerics.kernel == KernelEvaluation::exact)
      num.fail("wall_smooth", "applies to the fast kernel; remove kernel = \"exact\" or this key");
    if (0.5 * std::min(s.box_y, s.box_z) - 2.6 <= 1.0)
      num.fail("wall_smooth",
               "needs a box whose shorter side exceeds 7.2 R (cells and their images apart); use \"table\"");
  }
  s.numerics.precondition_every = num.integer("precondition_every", 20, 0, 1000000);
  s.numerics.volume_correction = num.number("volume_correction", 0.0, 0.0, 1e-2);
  if (num.has("precondition_every") && !s.numerics.semi_implicit())
    num.fail("precondition_every",
             "applies to the semi-implicit integrators only (integrator = \"semi-implicit\" or \"ros2\")");
  if (s.walls != Walls::two &&
      (num.has("kernel") || num.has("kernel_tol") || num.has("kernel_cache") || num.has("wall_order")))
    num.fail(num.has("kernel")         ? "kernel"
             : num.has("kernel_tol")   ? "kernel_tol"
             : num.has("kernel_cache") ? "kernel_cache"
                                       : "wall_order",
             "applies to the two-wall kernel only ([domain] walls = \"two\")");

  const Reader out(sub_table(root, "output", name), name, "[output]",
                   {"every", "checkpoint_every", "checkpoints_kept", "surfaces", "surfaces_every", "units"}, 1);
  s.output.every = out.number("every", 0.1 / T, 0.0, 1e7 / T, true) * T;
  s.output.checkpoint_every = out.number("checkpoint_every", 1.0 / T, 0.0, 1e7 / T, true) * T;
  s.output.checkpoints_kept = out.integer("checkpoints_kept", 2, 0, 1000000);
  s.output.surfaces = out.boolean("surfaces", true);
  s.output.surfaces_every = out.number("surfaces_every", 1.0 / T, 0.0, 1e7 / T, true) * T;
  s.output.units = out.choice("units", OutputUnits::reduced);
  if (s.output.units == OutputUnits::physical && s.units.system != UnitSystem::physical)
    out.fail("units",
             "\"physical\" needs the scene in physical units, a [units] table with system = \"physical\" (radius_um, "
             "viscosity_mPas, shear_rate_per_s: docs/user-guide.md); or leave it out for output in R and 1/shear_rate");

  // cells
  const toml::node* cn = root.get("cell");
  if (!cn) throw Error(name + ":1: no [[cell]] given; a scene needs at least one cell (see docs/user-guide.md)");
  const toml::array* cells = cn->as_array();
  if (!cells)
    throw Error(name + ":" + std::to_string(cn->source().begin.line) + ": cell: write cells as [[cell]] tables");
  for (const auto& node : *cells) {
    const toml::table* ct = node.as_table();
    if (!ct)
      throw Error(name + ":" + std::to_string(node.source().begin.line) + ": cell: write cells as [[cell]] tables");
    const int line = int(ct->source().begin.line);
    const Reader c(*ct, name, "[[cell]]",
                   {"model", "reduced_volume", "law", "Ca", "C", "Ca_shen2018", "kappa_alpha_over_kappa_s", "bending",
                    "spontaneous_curvature", "viscosity_ratio", "center", "axis", "shear_modulus", "bending_modulus",
                    "surface_tension"},
                   line);
    CellConfig cc;
    cc.line = line;
    if (!c.has("model")) c.fail("model", "each cell needs a model: " + quoted_names<Model>());
    cc.model = c.choice("model", Model::capsule);  // present: the default is never taken
    const double nu_def = cc.model == Model::capsule ? 0.98 : cc.model == Model::rbc ? 0.64 : 1.0;
    if (cc.model == Model::rbc)
      cc.reduced_volume = c.number("reduced_volume", nu_def, 0.3, 0.74);
    else
      cc.reduced_volume = c.number("reduced_volume", nu_def, 0.0, 1.0, true);
    const bool elastic = cc.elastic();
    // mu gamma_dot R in N/m for the physical system
    const double stress_scale =
        physical ? s.units.viscosity_mPas * 1e-3 * s.units.shear_rate_per_s * s.units.radius_um * 1e-6 : 0.0;
    if (physical) {
      for (const char* k : {"Ca", "Ca_shen2018", "bending"})
        if (c.has(k))
          c.fail(k,
                 std::string("in physical units give the moduli instead: shear_modulus (uN/m), bending_modulus (J)") +
                     (cc.model == Model::drop ? ", surface_tension (uN/m)" : ""));
    } else {
      for (const char* k : {"shear_modulus", "bending_modulus", "surface_tension"})
        if (c.has(k))
          c.fail(k, "is a physical quantity; set [units] system = \"physical\" or give the dimensionless group");
    }
    if (elastic && c.has("surface_tension"))
      c.fail("surface_tension", "applies to drops; a capsule or RBC has a shear_modulus");
    if (physical && elastic) {
      if (!c.has("shear_modulus"))
        c.fail("shear_modulus", "an elastic cell needs its shear modulus G_s in uN/m, e.g. 5.3");
      const double Gs = c.number("shear_modulus", 1.0, 0.0, 1e9, true) * 1e-6;
      cc.law = c.choice("law", Law::skalak);
      cc.Ca = stress_scale / Gs;
      cc.C = c.number("C", cc.law == Law::skalak ? 1.0 : 0.0, -0.5, 1e6, true);
      if (cc.law == Law::neo_hookean && c.has("C"))
        c.fail("C", "the neo-Hookean law has no area-dilation ratio; remove C");
      if (c.has("kappa_alpha_over_kappa_s"))
        c.fail("kappa_alpha_over_kappa_s", "use it with Ca_shen2018; with a shear modulus, set C");
      const double R = s.units.radius_um * 1e-6;
      cc.bending = c.number("bending_modulus", 0.0, 0.0, 1e-9) / (Gs * R * R);
      cc.spontaneous_curvature = c.number("spontaneous_curvature", 0.0, -1e3, 1e3);
      if (cc.Ca > 1e3) c.fail("shear_modulus", "gives Ca = " + fmt(cc.Ca) + " > 1000; check the units (uN/m)");
    } else if (physical && cc.model == Model::drop) {
      if (!c.has("surface_tension")) c.fail("surface_tension", "a drop needs its surface tension in uN/m");
      cc.Ca = stress_scale / (c.number("surface_tension", 1.0, 0.0, 1e12, true) * 1e-6);
      if (cc.Ca > 1e3) c.fail("surface_tension", "gives Ca = " + fmt(cc.Ca) + " > 1000; check the units (uN/m)");
    }
    if (!physical && elastic) {
      cc.law = c.choice("law", Law::skalak);
      if (c.has("Ca_shen2018")) {
        if (c.has("Ca"))
          c.fail("Ca_shen2018", "give either Ca (with G_s) or Ca_shen2018 (the paper's, with kappa_s), not both");
        cc.from_paper = true;
        cc.Ca_shen2018 = c.number("Ca_shen2018", 0.05, 0.0, 1e3, true);
        cc.kappa_ratio = c.number("kappa_alpha_over_kappa_s", 200.0, 0.0, 1e6, true);
        if (c.has("C")) c.fail("C", "with Ca_shen2018 the area-dilation ratio is kappa_alpha_over_kappa_s; remove C");
        const membrane::SkalakModuli m = membrane::from_shen2018({1.0, cc.kappa_ratio, 0.0});
        cc.Ca = membrane::capillary_from_shen2018(cc.Ca_shen2018);
        cc.C = m.C;
      } else {
        if (!c.has("Ca"))
          c.fail("Ca", "an elastic cell needs its capillary number Ca = mu gamma_dot R/G_s (or Ca_shen2018)");
        cc.Ca = c.number("Ca", 0.1, 0.0, 1e3, true);
        if (c.has("kappa_alpha_over_kappa_s"))
          c.fail("kappa_alpha_over_kappa_s", "use it with Ca_shen2018; with Ca, set C");
        cc.C = c.number("C", cc.law == Law::skalak ? 1.0 : 0.0, -0.5, 1e6, true);
        if (cc.law == Law::neo_hookean && c.has("C"))
          c.fail("C", "the neo-Hookean law has no area-dilation ratio; remove C");
      }
      cc.bending = c.number("bending", 0.0, 0.0, 1e6);
      cc.spontaneous_curvature = c.number("spontaneous_curvature", 0.0, -1e3, 1e3);
    }
    if (!elastic) {
      for (const char* k : {"law", "C", "Ca_shen2018", "kappa_alpha_over_kappa_s", "bending", "spontaneous_curvature",
                            "shear_modulus", "bending_modulus"})
        if (c.has(k)) c.fail(k, "does not apply to a " + scene::name(cc.model) + " (only to capsules and RBCs)");
      if (cc.model == Model::drop && !physical) {
        if (!c.has("Ca")) c.fail("Ca", "a drop needs its capillary number Ca = mu gamma_dot R/sigma");
        cc.Ca = c.number("Ca", 0.1, 0.0, 1e3, true);
      } else if (cc.model == Model::rigid && c.has("Ca")) {
        c.fail("Ca", "a rigid particle has no capillary number; remove Ca");
      } else if (cc.model == Model::rigid && c.has("surface_tension")) {
        c.fail("surface_tension", "does not apply to a rigid particle");
      }
    }
    if (cc.model == Model::rigid && c.has("viscosity_ratio"))
      c.fail("viscosity_ratio", "a rigid particle has no viscosity ratio");
    cc.viscosity_ratio = c.number("viscosity_ratio", 1.0, 0.0, 1e6, true);
    const auto ctr = c.numbers("center", 3, {0, 0, 0});
    cc.center = Eigen::Vector3d(ctr[0], ctr[1], ctr[2]) / L;
    const auto ax = c.numbers("axis", 3, {0, 0, 1});
    cc.axis = Eigen::Vector3d(ax[0], ax[1], ax[2]);
    if (cc.axis.norm() == 0) c.fail("axis", "the axis must be a nonzero vector");
    if (cc.model == Model::rbc && s.numerics.p < 6)
      num.fail("p", "RBC shapes need p >= 6 (the Evans-Fung surface has degree 5)");
    s.cells.push_back(cc);
  }
  // Skalak membranes with a large area modulus alias on the upsample-2 grids: a single C = 200 red
  // cell in unbounded shear goes unstable within two strain units at p = 8 and 10 (its shape's
  // mirror asymmetry grows from round-off by 1e4 ... 1e9 between t = 1 and 2, docs/membrane.md),
  // at p = 6 within a quarter of one, while upsample 3 holds it at p = 8. Upsample 2 is tested up
  // to C = 10.
  bool stiff_area = false;
  for (const auto& c : s.cells) stiff_area = stiff_area || (c.elastic() && c.law == Law::skalak && c.C > 10);
  if (stiff_area && !num.has("upsample")) {
    s.numerics.upsample = 3;
    if (s.numerics.p * s.numerics.upsample > 128)
      num.fail("p", "a Skalak membrane with C > 10 needs upsample 3, and p x 3 exceeds 128; lower p");
  }
  // the membrane loads' grid: its nonlinear products alias on coarse grids, and at p = 6 the
  // capsule pair at W = 3 moves by 0.7 % from loads on 2p to 3p, while finer quadrature grids
  // change it by 1e-5 (docs/validation.md); it costs little next to the velocity
  s.numerics.load_upsample = num.integer("load_upsample", s.numerics.upsample, 1, 8);
  if (s.numerics.load_upsample < s.numerics.upsample)
    num.fail("load_upsample",
             "must be at least upsample (" + std::to_string(s.numerics.upsample) + "); raise it or remove the key");
  if (s.numerics.p * s.numerics.load_upsample > 128)
    num.fail("load_upsample", "p x load_upsample = " + std::to_string(s.numerics.p * s.numerics.load_upsample) +
                                  " exceeds 128; lower p or load_upsample");
  if (stiff_area && s.numerics.load_upsample < 3)
    s.notes.push_back(std::string(s.numerics.load_upsample != s.numerics.upsample ? "load_upsample" : "upsample") +
                      " = " + std::to_string(s.numerics.load_upsample) +
                      " with a Skalak membrane of C > 10: its loads alias (a C = 200 red cell goes unstable within two "
                      "strain units at upsample 2); the default for such cells is 3 (docs/membrane.md)");
  if (s.numerics.semi_implicit())
    for (const auto& c : s.cells)
      if (c.model == Model::rigid || c.viscosity_ratio != 1.0)
        num.fail("integrator",
                 "the semi-implicit scheme handles deformable cells with viscosity_ratio 1 only; "
                 "use \"rk4\" or \"adaptive\" for cell " +
                     std::to_string(c.line));
  place_randomly(root, name, s);
  // A membrane without bending stiffness buckles where its tensions turn compressive, as a
  // capsule's do at low Ca in shear (Lac et al. 2004): nothing then sets the wrinkles' wavelength,
  // and the shape does not converge in p (docs/membrane.md, "Bending and convergence").
  std::string unbent;
  int n_unbent = 0;
  for (std::size_t i = 0; i < s.cells.size(); ++i)
    if (s.cells[i].elastic() && s.cells[i].bending == 0.0 && ++n_unbent <= 3)
      unbent += (unbent.empty() ? "" : ", ") + std::to_string(i + 1);
  if (n_unbent > 3) unbent += " and " + std::to_string(n_unbent - 3) + " more";
  if (n_unbent > 0)
    s.notes.push_back((n_unbent == 1 ? "cell " : "cells ") + unbent +
                      ": no bending stiffness; where a membrane's tensions turn compressive it buckles, with "
                      "no wavelength set, and its shape does not converge in p (a capsule at Ca = 0.15 in shear: "
                      "D differs by 1 % between p = 10 and 12 after 12 strain units, with bending = 2.4e-3 "
                      "by less than 1e-6); set bending (the paper's membrane: 2.4e-3, docs/membrane.md)");
  validate_geometry(s);
  if (s.lateral == Lateral::periodic) {
    if (s.walls != Walls::two)
      dom.fail("lateral",
               "periodic boxes are implemented between two walls only; set walls = \"two\" or lateral = \"unbounded\"");
    if (s.numerics.kernel == KernelEvaluation::exact)
      num.fail("kernel", "a periodic box needs the tabulated kernel; remove kernel = \"exact\"");
  }
  return s;
}

sh::ShVector initial_shape(const CellConfig& c, int p) {
  sh::ShVector x;
  if (c.model == Model::rbc)
    x = surface::shapes::rbc_reference(p, c.reduced_volume);
  else if (c.reduced_volume < 1.0)
    x = surface::shapes::capsule_reference(p, c.reduced_volume);
  else
    x = surface::shapes::sphere(p);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), c.axis.normalized()).toRotationMatrix();
  return surface::shapes::transformed(x, R, c.center);
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the scene file '" + path + "' (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

std::vector<std::string> active_effects(const Scene& s) {
  std::vector<std::string> e;
  e.push_back(s.walls == Walls::none  ? "unbounded shear flow (free-space kernel)"
              : s.walls == Walls::one ? "one wall at x = " + fmt(s.wall) + " (Blake kernel)"
                                      : "two walls, gap W = " + fmt(s.gap) + " (Liron-Mochon kernel, " +
                                            (s.numerics.kernel == KernelEvaluation::exact
                                                 ? std::string("exact quadrature: slow, for reference")
                                                 : "tabulated to " + fmt(s.numerics.kernel_tol)) +
                                            ")");
  if (s.lateral == Lateral::periodic) e.push_back("lateral periodicity " + fmt(s.box_y) + " x " + fmt(s.box_z));
  bool contrast = false, rigid = false, elastic = false, area = false, bend = false, tension = false;
  for (const auto& c : s.cells) {
    contrast = contrast || (c.model != Model::rigid && c.viscosity_ratio != 1.0);
    rigid = rigid || c.model == Model::rigid;
    elastic = elastic || c.elastic();
    area = area || (c.elastic() && c.law == Law::skalak);
    bend = bend || c.bending > 0;
    tension = tension || c.model == Model::drop;
  }
  if (elastic) e.push_back("shear elasticity");
  if (area) e.push_back("area dilation (Skalak)");
  if (bend) e.push_back("bending (Helfrich)");
  if (tension) e.push_back("surface tension (drops)");
  if (contrast) e.push_back("viscosity contrast (double layer, GMRES)");
  if (rigid) e.push_back("rigid particles (completed double layer, GMRES)");
  if (s.cells.size() > 1) e.push_back("cell-cell interactions (" + std::to_string(s.cells.size()) + " cells)");
  if (s.numerics.semi_implicit())
    e.push_back("a linear solve per step: the semi-implicit stages (GMRES, rtol " + fmt(s.numerics.gmres_rtol) +
                (s.numerics.precondition_every > 0 ? ", per-cell preconditioner)" : ", no preconditioner)"));
  else if (!contrast && !rigid)
    e.push_back("no linear solve: every velocity is an explicit integral");
  return e;
}

std::vector<std::pair<std::string, std::string>> definition(const Scene& s) {
  std::vector<std::pair<std::string, std::string>> d;
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  auto vec = [&](const Eigen::Vector3d& v) {
    std::string r = "[";
    r.append(num(v.x())).append(", ").append(num(v.y())).append(", ").append(num(v.z())).append("]");
    return r;
  };
  d.emplace_back("domain.walls", scene::name(s.walls));
  if (s.walls == Walls::one) d.emplace_back("domain.wall", num(s.wall));
  if (s.walls == Walls::two) d.emplace_back("domain.gap", num(s.gap));
  d.emplace_back("domain.lateral", scene::name(s.lateral));
  if (s.lateral == Lateral::periodic)
    d.emplace_back("domain.box", std::string("[").append(num(s.box_y)).append(", ").append(num(s.box_z)).append("]"));
  d.emplace_back("flow.shear_rate", num(s.shear_rate));
  d.emplace_back("cells", std::to_string(s.cells.size()));
  const Numerics& n = s.numerics;
  d.emplace_back("numerics.p", std::to_string(n.p));
  d.emplace_back("numerics.upsample", std::to_string(n.upsample));
  if (n.load_upsample != n.upsample) d.emplace_back("numerics.load_upsample", std::to_string(n.load_upsample));
  d.emplace_back("numerics.integrator", scene::name(n.integrator));
  if (n.integrator == Integrator::adaptive) d.emplace_back("numerics.tolerance", num(n.tolerance));
  d.emplace_back("numerics.gmres_rtol", num(n.gmres_rtol));
  d.emplace_back("numerics.near_singular", n.near_singular ? "true" : "false");
  if (s.walls == Walls::two) {
    d.emplace_back("numerics.kernel", scene::name(n.kernel));
    d.emplace_back("numerics.kernel_tol", num(n.kernel_tol));
    d.emplace_back("numerics.wall_order", std::to_string(n.wall_order));
  }
  if (n.semi_implicit()) d.emplace_back("numerics.precondition_every", std::to_string(n.precondition_every));
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    const CellConfig& c = s.cells[i];
    const std::string k = "cell" + std::to_string(i + 1) + ".";
    d.emplace_back(k + "model", scene::name(c.model));
    d.emplace_back(k + "reduced_volume", num(c.reduced_volume));
    if (c.elastic()) {
      d.emplace_back(k + "law", scene::name(c.law));
      d.emplace_back(k + "Ca", num(c.Ca));
      if (c.law == Law::skalak) d.emplace_back(k + "C", num(c.C));
      d.emplace_back(k + "bending", num(c.bending));
      d.emplace_back(k + "spontaneous_curvature", num(c.spontaneous_curvature));
    }
    if (c.model == Model::drop) d.emplace_back(k + "Ca", num(c.Ca));
    if (c.model != Model::rigid) d.emplace_back(k + "viscosity_ratio", num(c.viscosity_ratio));
    d.emplace_back(k + "center", vec(c.center));
    d.emplace_back(k + "axis", vec(c.axis));
  }
  return d;
}

std::string describe(const Scene& s) {
  std::ostringstream o;
  o << "scene " << s.file << "\n";
  o << "domain: walls = " << s.walls;
  if (s.walls == Walls::one) o << " at x = " << s.wall << " (fluid at x > " << s.wall << ")";
  if (s.walls == Walls::two) o << ", gap W = " << s.gap << " R";
  o << ", lateral " << s.lateral;
  if (s.lateral == Lateral::periodic) o << " (box L_y x L_z = " << s.box_y << " x " << s.box_z << ")";
  o << "\n";
  o << "flow: shear rate " << s.shear_rate << " (u = shear_rate x e_z); units: R = 1, 1/shear rate, mu = 1\n";
  if (!s.placement.empty()) o << "placement: " << s.placement << "\n";
  if (s.units.system == UnitSystem::physical)
    o << "physical units: R = " << s.units.radius_um << " um, mu = " << s.units.viscosity_mPas << " mPa s, shear rate "
      << s.units.shear_rate_per_s << " 1/s: time unit " << 1.0 / s.units.shear_rate_per_s
      << " s, stress unit mu gamma_dot = " << s.units.viscosity_mPas * 1e-3 * s.units.shear_rate_per_s
      << " Pa, tension unit mu gamma_dot R = "
      << s.units.viscosity_mPas * 1e-3 * s.units.shear_rate_per_s * s.units.radius_um << " uN/m\n";
  o << "numerics: p = " << s.numerics.p << ", evaluation grids of order " << s.numerics.p * s.numerics.upsample;
  if (s.numerics.load_upsample != s.numerics.upsample)
    o << " (membrane loads " << s.numerics.p * s.numerics.load_upsample << ")";
  o << ", integrator " << s.numerics.integrator << ", dt = " << s.numerics.dt;
  if (s.numerics.integrator == Integrator::adaptive) o << ", tolerance " << s.numerics.tolerance;
  if (s.numerics.semi_implicit()) {
    if (s.numerics.precondition_every > 0)
      o << ", per-cell preconditioner rebuilt every " << s.numerics.precondition_every << " steps";
    else
      o << ", no preconditioner";
  }
  if (s.numerics.wall_order != s.numerics.p)
    o << ", smooth wall part on the order-" << s.numerics.wall_order << " grid";
  if (s.numerics.wall_smooth == WallSmooth::spectral)
    o << ", smooth wall part by its Ewald-type split (spectral"
      << (s.numerics.pair_cutoff ? ", pair cutoff)" : ", every pair)");
  if (s.numerics.volume_correction > 0) o << ", volume corrected above |dV/V0| = " << s.numerics.volume_correction;
  o << ", t_end = " << s.numerics.t_end << ", GMRES rtol " << s.numerics.gmres_rtol << ", near-singular "
    << (s.numerics.near_singular ? "on" : "off") << "\n";
  o << "output: every " << s.output.every << ", checkpoints every " << s.output.checkpoint_every
    << (s.output.checkpoints_kept == 0 ? " (all kept)"
                                       : " (the newest " + std::to_string(s.output.checkpoints_kept) + " kept)");
  if (s.output.surfaces) o << ", surfaces (run.h5, run.xmf) every " << s.output.surfaces_every;
  if (s.output.units == OutputUnits::physical) o << "; written in um, s and Pa";
  o << "\n";
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    const CellConfig& c = s.cells[i];
    o << "cell " << i + 1 << " (line " << c.line << "): " << c.model << ", reduced volume " << c.reduced_volume
      << ", center (" << c.center.x() << ", " << c.center.y() << ", " << c.center.z() << ")";
    if (c.elastic()) {
      o << ", " << c.law << " Ca = " << c.Ca;
      if (c.law == Law::skalak) o << ", C = " << c.C;
      if (c.bending > 0) o << ", kb = " << c.bending;
    }
    if (c.model == Model::drop) o << ", Ca = " << c.Ca;
    if (c.model != Model::rigid) o << ", lambda = " << c.viscosity_ratio;
    o << "\n";
    if (c.from_paper) o << membrane::describe_shen2018_conversion({1.0, c.kappa_ratio, 0.0}, c.Ca_shen2018);
  }
  if (s.walls == Walls::one) {
    double hmin = 1e300;
    for (const auto& c : s.cells) hmin = std::min(hmin, c.center.x() - s.wall);
    o << "dimensionless groups: R/h (closest cell) = " << 1.0 / hmin << "\n";
  }
  o << "active effects:\n";
  for (const auto& e : active_effects(s)) o << "  " << e << "\n";
  for (const auto& n : s.notes) o << "note: " << n << "\n";
  return o.str();
}

}  // namespace bics::scene
