#include "bics/io/surface_output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bics/sh/transform.hpp"
#include "bics/util/error.hpp"
#include "bics/util/hdf5.hpp"

namespace bics::io {

namespace fs = std::filesystem;

namespace {
void set_attr(hid_t obj, const char* name, const std::string& value) {
  if (!util::h5::write_attr(obj, name, value))
    throw Error(std::string("cannot write the attribute ") + name + " to run.h5");
}
void set_attr(hid_t obj, const char* name, double value) {
  if (!util::h5::write_attr(obj, name, value))
    throw Error(std::string("cannot write the attribute ") + name + " to run.h5");
}
double get_attr(hid_t obj, const char* name) { return util::h5::read_double_attr(obj, name).value_or(NAN); }
void write_array(hid_t loc, const char* name, const std::vector<double>& v, hsize_t rows, hsize_t cols) {
  if (!util::h5::write_doubles(loc, name, v.data(), rows, cols))
    throw Error(std::string("cannot write ") + name + " to run.h5");
}
void write_array(hid_t loc, const char* name, const std::vector<int>& v, hsize_t rows, hsize_t cols) {
  if (!util::h5::write_ints(loc, name, v.data(), rows, cols))
    throw Error(std::string("cannot write ") + name + " to run.h5");
}
struct Listing {
  std::vector<std::pair<std::string, double>> frames;
};
herr_t collect(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto* l = static_cast<Listing*>(data);
  const hid_t g = H5Gopen2(group, name, H5P_DEFAULT);
  if (g >= 0) {
    l->frames.push_back({name, get_attr(g, "time")});
    H5Gclose(g);
  }
  return 0;
}
}  // namespace

SurfaceWriter::SurfaceWriter(const std::string& dir, int p, double resume_time, const std::string& length_unit,
                             const std::string& time_unit, double length_scale, double time_scale)
    : dir_(dir), p_(p), length_scale_(length_scale), time_scale_(time_scale) {
  const sh::ShGrid grid(p);
  const int nlat = grid.nlat(), nlon = grid.nlon();
  npts_ = nlat * nlon + 2;
  nquads_ = (nlat + 1) * nlon;
  const fs::path h5 = fs::path(dir) / "run.h5";
  util::h5::quiet_errors();
  if (resume_time >= 0 && fs::exists(h5)) {
    // changed on a copy renamed into place, as every change of run.h5 (a run killed while HDF5
    // writes would leave a file it cannot open)
    const fs::path tmp = fs::path(dir) / "run.h5.tmp";
    fs::copy_file(h5, tmp, fs::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) throw Error("cannot open " + h5.string() + " to continue it; remove it or rerun with --overwrite");
    const hid_t frames = H5Gopen2(f, "frames", H5P_DEFAULT);
    Listing l;
    if (frames >= 0) {
      H5Literate(frames, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &l);
      for (const auto& [name, t] : l.frames) {
        if (t > resume_time + 1e-12) {
          H5Ldelete(frames, name.c_str(), H5P_DEFAULT);
          continue;
        }
        const hid_t g = H5Gopen2(frames, name.c_str(), H5P_DEFAULT);
        frames_.push_back({name, t, int(get_attr(g, "cells"))});
        H5Gclose(g);
      }
      H5Gclose(frames);
    }
    if (H5Fclose(f) < 0) throw Error("cannot write " + tmp.string() + "; is the disk full?");
    fs::rename(tmp, h5);
    std::sort(frames_.begin(), frames_.end(), [](const Frame& a, const Frame& b) { return a.time < b.time; });
    write_xmf();
    return;
  }
  // a new file with the shared topology: rings i = 0..nlat-1 (theta ascending), the north pole at
  // index nlat*nlon, the south pole after it
  std::vector<int> quads;
  quads.reserve(std::size_t(nquads_) * 4);
  const int north = nlat * nlon, south = north + 1;
  auto id = [&](int i, int k) { return i * nlon + (k % nlon); };
  for (int k = 0; k < nlon; ++k) quads.insert(quads.end(), {north, id(0, k), id(0, k + 1), north});
  for (int i = 0; i + 1 < nlat; ++i)
    for (int k = 0; k < nlon; ++k) quads.insert(quads.end(), {id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k + 1)});
  for (int k = 0; k < nlon; ++k) quads.insert(quads.end(), {id(nlat - 1, k), south, south, id(nlat - 1, k + 1)});
  const fs::path tmp = fs::path(dir) / "run.h5.tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw Error("cannot create " + h5.string() + "; check that the output directory is writable");
  write_array(f, "topology", quads, hsize_t(nquads_), 4);
  set_attr(f, "length_unit", length_unit);
  set_attr(f, "time_unit", time_unit);
  set_attr(f, "p", double(p));
  set_attr(f, "layout", "frames/<number>/cell_<i>: points (order-p grid rings, then the two poles); topology: quads");
  const hid_t g = H5Gcreate2(f, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  if (H5Fclose(f) < 0) throw Error("cannot write " + tmp.string() + "; is the disk full?");
  fs::rename(tmp, h5);
  write_xmf();
}

void SurfaceWriter::write(double solver_time, int step, const std::vector<sh::ShVector>& shapes) {
  const sh::ShTransform tp(p_);
  const double time = solver_time * time_scale_;
  const fs::path h5 = fs::path(dir_) / "run.h5", tmp = fs::path(dir_) / "run.h5.tmp";
  fs::copy_file(h5, tmp, fs::copy_options::overwrite_existing);
  const hid_t f = H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) throw Error("cannot open " + h5.string() + " to add a frame");
  char name[32];
  std::snprintf(name, sizeof name, "frames/%06d", step);
  H5Ldelete(f, name, H5P_DEFAULT);  // a frame of the same step from an interrupted run
  const hid_t g = H5Gcreate2(f, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  set_attr(g, "time", time);
  set_attr(g, "step", double(step));
  set_attr(g, "cells", double(shapes.size()));
  for (std::size_t c = 0; c < shapes.size(); ++c) {
    const sh::GridVector x = tp.synthesize(shapes[c]);
    std::vector<double> pts;
    pts.reserve(std::size_t(npts_) * 3);
    for (int i = 0; i < x[0].rows(); ++i)
      for (int k = 0; k < x[0].cols(); ++k)
        for (int d = 0; d < 3; ++d) pts.push_back(x[d](i, k));
    for (double th : {0.0, M_PI}) {
      const Eigen::Vector3d pole = sh::evaluate(shapes[c], th, 0.0);
      pts.insert(pts.end(), {pole[0], pole[1], pole[2]});
    }
    for (double& v : pts) {
      if (!std::isfinite(v)) throw Error("a cell surface holds a non-finite coordinate at t = " + std::to_string(time));
      v *= length_scale_;
    }
    write_array(g, ("cell_" + std::to_string(c + 1)).c_str(), pts, hsize_t(npts_), 3);
  }
  H5Gclose(g);
  if (H5Fclose(f) < 0) throw Error("cannot write " + tmp.string() + "; is the disk full?");
  fs::rename(tmp, h5);
  frames_.push_back({name + 7, time, int(shapes.size())});
  write_xmf();
}

void SurfaceWriter::write_xmf() const {
  const fs::path xmf = fs::path(dir_) / "run.xmf", tmp = fs::path(dir_) / "run.xmf.tmp";
  {
    std::ofstream o(tmp);
    o.precision(12);
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"cells\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Frame& fr : frames_) {
      o << "   <Grid Name=\"frame " << fr.name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << fr.time << "\"/>\n";
      for (int c = 1; c <= fr.cells; ++c) {
        o << "    <Grid Name=\"cell_" << c << "\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << nquads_ << "\">\n"
          << "      <DataItem Dimensions=\"" << nquads_
          << " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">run.h5:/topology</DataItem>\n"
          << "     </Topology>\n     <Geometry GeometryType=\"XYZ\">\n"
          << "      <DataItem Dimensions=\"" << npts_
          << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">run.h5:/frames/" << fr.name << "/cell_" << c
          << "</DataItem>\n     </Geometry>\n"
          << "     <Attribute Name=\"cell\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
          << "      <DataItem Dimensions=\"1\" NumberType=\"Int\" Format=\"XML\">" << c
          << "</DataItem>\n     </Attribute>\n"
          << "    </Grid>\n";
      }
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  fs::rename(tmp, xmf);
}

}  // namespace bics::io
