#include "bics/io/checkpoint.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>

#include "bics/solver/simulation.hpp"
#include "bics/util/error.hpp"
#include "bics/util/mpi.hpp"

namespace bics::io {

namespace {
void write_doubles(hid_t file, const char* name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t ds = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0 || H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw Error(std::string("cannot write the checkpoint dataset ") + name);
  H5Dclose(ds);
  H5Sclose(space);
}
std::vector<double> read_doubles(hid_t file, const char* name, const std::string& path) {
  const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) throw Error("the checkpoint " + path + " has no dataset " + name + "; it is not a bics checkpoint");
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> v(n);
  H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(ds);
  return v;
}
}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw Error("cannot create the checkpoint file " + tmp);
  const int p = c.shapes.empty() ? 0 : c.shapes[0][0].p;
  write_doubles(f, "header", {c.time, c.dt, double(c.step), double(c.shapes.size()), double(p)});
  std::vector<double> coeffs;
  for (const auto& x : c.shapes)
    for (const auto& comp : x)
      for (Eigen::Index j = 0; j < comp.c.size(); ++j) {
        coeffs.push_back(comp.c[j].real());
        coeffs.push_back(comp.c[j].imag());
      }
  write_doubles(f, "coefficients", coeffs);
  write_doubles(f, "initial_volumes", c.initial_volumes);
  write_doubles(f, "initial_areas", c.initial_areas);
  write_doubles(f, "wall_seconds", {c.wall_seconds});
  H5Fclose(f);
  std::filesystem::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("cannot open the checkpoint " + path);
  Checkpoint c;
  const std::vector<double> h = read_doubles(f, "header", path);
  if (h.size() != 5) throw Error("the checkpoint " + path + " has a malformed header");
  c.time = h[0];
  c.dt = h[1];
  c.step = int(h[2]);
  const int n = int(h[3]), p = int(h[4]);
  const std::vector<double> coeffs = read_doubles(f, "coefficients", path);
  if (coeffs.size() != std::size_t(n) * 3 * sh::num_lm(p) * 2) throw Error("the checkpoint " + path + " is truncated");
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    sh::ShVector x{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
    for (auto& comp : x)
      for (Eigen::Index j = 0; j < comp.c.size(); ++j, k += 2) comp.c[j] = {coeffs[k], coeffs[k + 1]};
    c.shapes.push_back(x);
  }
  c.initial_volumes = read_doubles(f, "initial_volumes", path);
  c.initial_areas = read_doubles(f, "initial_areas", path);
  if (H5Lexists(f, "wall_seconds", H5P_DEFAULT) > 0) {
    const std::vector<double> w = read_doubles(f, "wall_seconds", path);
    if (!w.empty()) c.wall_seconds = w[0];
  }
  H5Fclose(f);
  return c;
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
  return {sim.time(), sim.next_dt(), sim.steps(), gather_shapes(sim.shapes(), p, comm),
          mpi::allgather(sim.initial_volumes(), comm), mpi::allgather(sim.initial_areas(), comm), wall_seconds};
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
