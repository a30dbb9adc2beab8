#include "bics/io/checkpoint.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "bics/solver/simulation.hpp"
#include "bics/util/error.hpp"
#include "bics/util/hdf5.hpp"
#include "bics/util/mpi.hpp"

namespace bics::io {

namespace {
// FNV-1a, 64 bits, over the bytes of the datasets in the order written
struct Checksum {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void add(const std::vector<double>& v) { add(v.data(), v.size() * sizeof(double)); }
  void add(const std::string& s) { add(s.data(), s.size()); }
  std::string hex() const {
    char b[20];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
  }
};

void write_doubles(hid_t file, const char* name, const std::vector<double>& v, Checksum& sum) {
  if (!util::h5::write_doubles(file, name, v.data(), v.size()))
    throw Error(std::string("cannot write the checkpoint dataset ") + name + "; is the disk full?");
  sum.add(v);
}
void write_string_attr(hid_t obj, const char* name, const std::string& value) {
  if (!util::h5::write_attr(obj, name, value))
    throw Error(std::string("cannot write the checkpoint attribute ") + name);
}
bool read_string_attr(hid_t obj, const char* name, std::string& out) {
  const std::optional<std::string> v = util::h5::read_string_attr(obj, name);
  if (v) out = *v;
  return bool(v);
}

struct Reader {
  hid_t f;
  const std::string& path;
  Checksum sum;
  [[noreturn]] void damaged(const std::string& what) const {
    throw Error("the checkpoint " + path + " is damaged: " + what + "; continue from another checkpoint");
  }
  std::vector<double> doubles(const char* name, std::size_t expected = std::size_t(-1)) {
    if (!util::h5::exists(f, name)) damaged(std::string("it has no dataset ") + name);
    const std::optional<std::vector<double>> read = util::h5::read_doubles(f, name);
    if (!read) damaged(std::string("its dataset ") + name + " cannot be read");
    const std::vector<double>& v = *read;
    if (expected != std::size_t(-1) && v.size() != expected)
      damaged(std::string("its dataset ") + name + " holds " + std::to_string(v.size()) + " values, not " +
              std::to_string(expected));
    sum.add(v);
    return v;
  }
};

std::string definition_text(const std::vector<std::pair<std::string, std::string>>& d) {
  std::string t;
  for (const auto& [k, v] : d) t += k + " = " + v + "\n";
  return t;
}
}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  util::h5::quiet_errors();
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw Error("cannot create the checkpoint file " + tmp + "; check that the output directory is writable");
  try {
    Checksum sum;
    const int p = c.shapes.empty() ? 0 : c.shapes[0][0].p;
    write_doubles(f, "header", {c.time, c.dt, double(c.step), double(c.shapes.size()), double(p)}, sum);
    std::vector<double> coeffs;
    for (const auto& x : c.shapes)
      for (const auto& comp : x)
        for (Eigen::Index j = 0; j < comp.c.size(); ++j) {
          coeffs.push_back(comp.c[j].real());
          coeffs.push_back(comp.c[j].imag());
        }
    write_doubles(f, "coefficients", coeffs, sum);
    write_doubles(f, "initial_volumes", c.initial_volumes, sum);
    write_doubles(f, "initial_areas", c.initial_areas, sum);
    write_doubles(f, "wall_seconds", {c.wall_seconds}, sum);
    const std::string def = definition_text(c.definition);
    write_string_attr(f, "definition", def);
    sum.add(def);
    write_string_attr(f, "format", std::to_string(kCheckpointFormat));
    write_string_attr(f, "checksum", sum.hex());
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) throw Error("cannot flush the checkpoint file " + tmp);
  } catch (...) {
    H5Fclose(f);
    std::filesystem::remove(tmp);
    throw;
  }
  if (H5Fclose(f) < 0) throw Error("cannot close the checkpoint file " + tmp + "; is the disk full?");
  std::filesystem::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  util::h5::quiet_errors();
  if (!std::filesystem::is_regular_file(path)) throw Error("no checkpoint file " + path);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw Error("the checkpoint " + path +
                " is damaged: it is not an HDF5 file (truncated or overwritten); continue from another checkpoint");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    throw Error("the checkpoint " + path + " is damaged: HDF5 cannot open it; continue from another checkpoint");
  Reader r{f, path, {}};
  try {
    Checkpoint c;
    std::string format;
    c.format = read_string_attr(f, "format", format) ? std::atoi(format.c_str()) : 1;
    if (c.format < 1 || c.format > kCheckpointFormat)
      throw Error("the checkpoint " + path + " has format " + format + ", newer than this bics reads (" +
                  std::to_string(kCheckpointFormat) + "); use the bics that wrote it");
    const std::vector<double> h = r.doubles("header", 5);
    c.time = h[0];
    c.dt = h[1];
    c.step = int(h[2]);
    const int n = int(h[3]), p = int(h[4]);
    if (!(n >= 0 && n < 1000000 && p >= 0 && p <= 200 && std::isfinite(c.time) && std::isfinite(c.dt)))
      r.damaged("its header is malformed");
    const std::vector<double> coeffs = r.doubles("coefficients", std::size_t(n) * 3 * sh::num_lm(p) * 2);
    std::size_t k = 0;
    for (int i = 0; i < n; ++i) {
      sh::ShVector x{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
      for (auto& comp : x)
        for (Eigen::Index j = 0; j < comp.c.size(); ++j, k += 2) comp.c[j] = {coeffs[k], coeffs[k + 1]};
      c.shapes.push_back(x);
    }
    c.initial_volumes = r.doubles("initial_volumes", std::size_t(n));
    c.initial_areas = r.doubles("initial_areas", std::size_t(n));
    if (c.format >= 2 || util::h5::exists(f, "wall_seconds")) {
      const std::vector<double> w = r.doubles("wall_seconds", 1);
      c.wall_seconds = w[0];
    }
    if (c.format >= 2) {
      std::string def, checksum;
      if (!read_string_attr(f, "definition", def)) r.damaged("it has no run definition");
      r.sum.add(def);
      if (!read_string_attr(f, "checksum", checksum)) r.damaged("it has no checksum");
      if (checksum != r.sum.hex()) r.damaged("its checksum does not match its contents");
      std::istringstream in(def);
      for (std::string line; std::getline(in, line);) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) r.damaged("its run definition is malformed");
        c.definition.emplace_back(line.substr(0, eq), line.substr(eq + 3));
      }
    }
    H5Fclose(f);
    return c;
  } catch (...) {
    H5Fclose(f);
    throw;
  }
}

std::vector<std::string> definition_changes(const std::vector<std::pair<std::string, std::string>>& checkpoint,
                                            const std::vector<std::pair<std::string, std::string>>& scene,
                                            bool (*skip)(const std::string&)) {
  std::vector<std::string> out;
  auto find = [](const auto& d, const std::string& key) -> const std::string* {
    for (const auto& [k, v] : d)
      if (k == key) return &v;
    return nullptr;
  };
  for (const auto& [k, v] : checkpoint) {
    if (skip && skip(k)) continue;
    const std::string* s = find(scene, k);
    if (!s)
      out.push_back(k + ": the checkpoint has " + v + ", the scene has no such key");
    else if (*s != v)
      out.push_back(k + ": the checkpoint has " + v + ", the scene " + *s);
  }
  for (const auto& [k, v] : scene)
    if (!(skip && skip(k)) && !find(checkpoint, k)) out.push_back(k + ": the scene has " + v + ", the checkpoint none");
  return out;
}

std::vector<sh::ShVector> gather_shapes(const std::vector<sh::ShVector>& local, int p, MPI_Comm comm) {
  std::vector<double> buf;
  for (const auto& x : local)
    for (const auto& c : x)
      for (Eigen::Index j = 0; j < c.c.size(); ++j) buf.push_back(c.c[j].real()), buf.push_back(c.c[j].imag());
  const std::vector<double> all = mpi::allgather(buf, comm);
  const std::size_t per = 3 * sh::num_lm(p) * 2;
  std::vector<sh::ShVector> out(all.size() / per, {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)});
  std::size_t k = 0;
  for (auto& x : out)
    for (auto& c : x)
      for (Eigen::Index j = 0; j < c.c.size(); ++j, k += 2) c.c[j] = {all[k], all[k + 1]};
  return out;
}

Checkpoint snapshot(const solver::Simulation& sim, int p, MPI_Comm comm, double wall_seconds) {
  Checkpoint c;
  c.time = sim.time();
  c.dt = sim.next_dt();
  c.step = sim.steps();
  c.shapes = gather_shapes(sim.shapes(), p, comm);
  c.initial_volumes = mpi::allgather(sim.initial_volumes(), comm);
  c.initial_areas = mpi::allgather(sim.initial_areas(), comm);
  c.wall_seconds = wall_seconds;
  return c;
}

void restore(solver::Simulation& sim, const Checkpoint& c, int first, int count, double dt, int p) {
  const std::size_t n = c.shapes.size();
  require(first >= 0 && count >= 0 && std::size_t(first + count) <= n && c.initial_volumes.size() == n &&
              c.initial_areas.size() == n,
          "checkpoint holds " + std::to_string(n) + " cells; this rank's cells " + std::to_string(first) + " .. " +
              std::to_string(first + count - 1) + " are not all in it");
  std::vector<sh::ShVector> x;
  for (int i = first; i < first + count; ++i) x.push_back(p >= 0 ? sh::resample(c.shapes[i], p) : c.shapes[i]);
  sim.restore(c.time, c.step, dt, std::move(x),
              std::vector<double>(c.initial_volumes.begin() + first, c.initial_volumes.begin() + first + count),
              std::vector<double>(c.initial_areas.begin() + first, c.initial_areas.begin() + first + count));
}

}  // namespace bics::io
