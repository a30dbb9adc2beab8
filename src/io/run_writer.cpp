#include "bics/io/run_writer.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bics/diagnostics/shape.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/io/paths.hpp"
#include "bics/io/surface_output.hpp"
#include "bics/solver/model.hpp"
#include "bics/solver/semi_implicit.hpp"
#include "bics/solver/simulation.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"
#include "bics/version.hpp"

namespace bics::io {

namespace fs = std::filesystem;

namespace {
constexpr int kRowFields = 9;
static_assert(sizeof(CellRow) == kRowFields * sizeof(double));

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

}  // namespace

std::string diagnostics_header(const scene::Scene& s) {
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

std::size_t diagnostics_rows_until(const fs::path& csv, double t, const scene::Scene& s) {
  // read line by line: a long run's diagnostics.csv is not held in memory
  const std::string header = diagnostics_header(s);
  std::ifstream in(csv);
  const std::string fix = "; restore it from a copy, or start the run anew with --overwrite";
  std::string l;
  require(std::getline(in, l) && l == header, csv.string() + " does not begin with this scene's header" + fix);
  const auto fields = std::count(header.begin(), header.end(), ',');
  std::size_t keep = 1, line = 1;
  while (std::getline(in, l)) {
    ++line;
    char* end = nullptr;
    const double ti = std::strtod(l.c_str(), &end);
    const bool whole =
        std::count(l.begin(), l.end(), ',') == fields && end != l.c_str() && *end == ',' && std::isfinite(ti);
    if (!whole) {
      std::string next;
      require(!std::getline(in, next),
              csv.string() + ":" + std::to_string(line) + " is damaged (not a whole row)" + fix);
      break;
    }
    if (ti > t + 1e-12 * std::max(1.0, std::abs(t))) break;  // the rows after the checkpoint are dropped
    keep = line;
  }
  require(keep > 1, csv.string() + " holds no row up to the checkpoint's t = " + std::to_string(t) + fix);
  return keep;
}

double output_time_unit(const scene::Scene& s) { return OutputUnits(s).time; }

std::vector<fs::path> list_checkpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint-", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct RunWriter::Csv {
  std::ofstream out;
};

RunWriter::RunWriter(const scene::Scene& s, std::vector<std::pair<std::string, std::string>> definition, fs::path dir,
                     const solver::Simulation& sim, const solver::CellModel& model, MPI_Comm comm)
    : s_(s),
      definition_(std::move(definition)),
      dir_(std::move(dir)),
      sim_(sim),
      model_(model),
      comm_(comm),
      stresslets_(has_stresslets(s)),
      csv_(std::make_unique<Csv>()),
      tp_(std::make_unique<sh::ShTransform>(s.numerics.p)) {
  MPI_Comm_rank(comm_, &rank_);
}

RunWriter::~RunWriter() = default;

void RunWriter::open(bool overwrite, bool resume, std::size_t kept_lines,
                     const std::vector<fs::path>& old_checkpoints) {
  if (rank_ == 0) {
    fs::create_directories(dir_);
    if (overwrite) {
      fs::remove(dir_ / "summary.json");
      fs::remove(dir_ / "diagnostics.csv");
      fs::remove(dir_ / "run.h5");
      fs::remove(dir_ / "run.xmf");
      for (const auto& c : old_checkpoints) fs::remove(c);
    }
  }
  MPI_Barrier(comm_);
  // CSV: header, or on resume the rows up to the checkpoint's time (written to a temporary file
  // renamed into place, so that an interruption loses nothing)
  const OutputUnits ou(s_);
  if (rank_ == 0) {
    const fs::path csv = dir_ / "diagnostics.csv", tmp = dir_ / "diagnostics.csv.tmp";
    std::ofstream& out = csv_->out;
    out.open(tmp, std::ios::trunc);
    require(bool(out), "cannot write " + tmp.string() + "; check that the output directory is writable");
    out.precision(12);
    if (kept_lines == 0) out << diagnostics_header(s_) << "\n";
    std::ifstream old(csv);  // on resume its first kept_lines lines, as diagnostics_rows_until checked them
    std::string l;
    for (std::size_t k = 0; k < kept_lines && std::getline(old, l); ++k) out << l << "\n";
    out.close();
    fs::rename(tmp, csv);
    out.open(csv, std::ios::app);
    out.precision(12);
    if (s_.output.surfaces)
      surfaces_ = std::make_unique<SurfaceWriter>(dir_.string(), s_.numerics.p, resume ? sim_.time() * ou.time : -1.0,
                                                  ou.l.empty() ? "R (equivalent-sphere radius)" : "um",
                                                  ou.t.empty() ? "1/shear_rate" : "s", ou.length, ou.time);
  }
}

std::vector<CellRow> RunWriter::rows(bool with_stress) const {
  const sh::ShTransform& tp = *tp_;
  std::vector<CellRow> rows;
  const bool st = stresslets_ && with_stress;
  const std::vector<sh::ShVector> f = st ? model_.loads(sim_.shapes()) : std::vector<sh::ShVector>{};
  for (std::size_t i = 0; i < sim_.shapes().size(); ++i) {
    const surface::Surface sf(tp, sim_.shapes()[i]);
    const Eigen::Vector3d c = sf.centroid();
    const auto td = diagnostics::taylor_deformation(sf);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    if (st) S = diagnostics::stresslet(sf, tp.synthesize(f[i]));
    rows.push_back({c.x(), c.y(), c.z(), td.D, td.angle, sim_.drift()[i].volume_error, sim_.drift()[i].area_error,
                    S(0, 0), S(0, 2)});
  }
  return gather_rows(rows, comm_);
}

int RunWriter::gmres_iterations() const {
  return sim_.semi_implicit() ? sim_.semi_implicit()->last_iterations() : model_.last_iterations();
}

void RunWriter::write_row(const std::vector<CellRow>& now, const std::vector<CellRow>& before, double dt_last) {
  const scene::Scene& s = s_;
  const int p = s.numerics.p;
  // two cells: the smallest distance between their surfaces (nearest images in a periodic box)
  double gap = 0.0;
  if (now.size() == 2) {
    const std::vector<sh::ShVector> both = gather_shapes(sim_.shapes(), p, comm_);
    if (rank_ == 0) {
      // moves cell 1 to its image nearest cell 2
      const Eigen::Vector3d shift = scene::nearest_lattice_vector(s, {0.0, now[1].y - now[0].y, now[1].z - now[0].z});
      gap = surface::min_signed_distance(both[0], both[1], 2 * p, shift);
    }
  }
  if (rank_ != 0) return;
  const OutputUnits ou(s);
  const double L = ou.length, T = ou.time, V = ou.velocity;
  std::ofstream& out = csv_->out;
  out << sim_.time() * T << "," << sim_.steps() << "," << dt_last * T << "," << gmres_iterations();
  for (std::size_t i = 0; i < now.size(); ++i) {
    const CellRow& r = now[i];
    const double h = dt_last > 0 ? dt_last : 1.0;
    const double vx = before.empty() ? 0.0 : (r.x - before[i].x) / h,
                 vy = before.empty() ? 0.0 : (r.y - before[i].y) / h,
                 vz = before.empty() ? 0.0 : (r.z - before[i].z) / h;
    out << "," << r.x * L << "," << r.y * L << "," << r.z * L << "," << vx * V << "," << vy * V << "," << vz * V << ","
        << r.D << "," << r.angle << "," << r.dV << "," << r.dA;
  }
  if (stresslets_)
    for (const CellRow& r : now) out << "," << r.Sxx * ou.stresslet << "," << r.Sxz * ou.stresslet;
  if (now.size() == 2) {
    // the minimum image in a periodic box
    const Eigen::Vector3d d(0.0, now[1].y - now[0].y, now[1].z - now[0].z);
    const Eigen::Vector3d m = d - scene::nearest_lattice_vector(s, d);
    const double dy = m.y(), dz = m.z();
    out << "," << 0.5 * (now[1].x - now[0].x) * L << "," << dy * L << "," << dz * L << "," << gap * L;
  }
  out << "\n";
  out.flush();
}

void RunWriter::write_surfaces() {
  if (!s_.output.surfaces) return;
  const std::vector<sh::ShVector> all = gather_shapes(sim_.shapes(), s_.numerics.p, comm_);
  if (rank_ == 0) surfaces_->write(sim_.time(), sim_.steps(), all);
}

void RunWriter::write_checkpoint(double wall_seconds) {
  Checkpoint c = snapshot(sim_, s_.numerics.p, comm_, wall_seconds);
  c.definition = definition_;
  if (rank_ != 0) return;
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint-%09d.h5", sim_.steps());
  io::write_checkpoint((dir_ / name).string(), c);
  auto list = list_checkpoints(dir_);
  const std::size_t kept = std::size_t(s_.output.checkpoints_kept);
  while (kept > 0 && list.size() > kept) fs::remove(list.front()), list.erase(list.begin());
}

void RunWriter::write_summary(const std::string& scene_path, const std::string& from,
                              const std::vector<std::string>& changed, double wall_seconds) {
  const std::vector<CellRow> final_rows = rows();
  if (rank_ != 0) return;
  const scene::Scene& s = s_;
  // written whole or not at all: its presence marks a finished run
  nlohmann::ordered_json j;
  j["bics_version"] = bics::version;
  j["scene"] = scene_path;
  if (!from.empty()) j["from"] = from;
  if (!changed.empty()) j["allowed_changes"] = changed;
  j["resolved"] = resolved_json(s, definition_);
  j["units"] = units_json(s);
  j["description"] = scene::describe(s);
  j["t_end"] = sim_.time();
  j["steps"] = sim_.steps();
  j["wall_seconds"] = wall_seconds;
  for (const CellRow& r : final_rows)
    j["cells"].push_back(
        {{"centroid", {r.x, r.y, r.z}}, {"D", r.D}, {"angle", r.angle}, {"volume_error", r.dV}, {"area_error", r.dA}});
  nlohmann::ordered_json timing = nlohmann::ordered_json::object();
  for (const auto& [name, seconds] : log::times()) timing[name] = seconds;
  j["timing_seconds_rank0"] = timing;
  write_file_atomically(dir_ / "summary.json", j.dump(2) + "\n", "is the disk full?");
}

}  // namespace bics::io
