#include "bics/util/hdf5.hpp"

namespace bics::util::h5 {

void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

bool exists(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

namespace {
bool write_dataset(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const void* v, hsize_t rows,
                   hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 0 ? 2 : 1, dims, nullptr);
  if (space < 0) return false;
  const hid_t ds = H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = ds >= 0 && H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0;
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  return ok;
}
}  // namespace

bool write_doubles(hid_t loc, const char* name, const double* v, hsize_t n, hsize_t cols) {
  return write_dataset(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, n, cols);
}

bool write_ints(hid_t loc, const char* name, const int* v, hsize_t rows, hsize_t cols) {
  return write_dataset(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, v, rows, cols);
}

std::optional<std::vector<double>> read_doubles(hid_t loc, const char* name) {
  if (!exists(loc, name)) return std::nullopt;
  const hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
  if (ds < 0) return std::nullopt;
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  const bool one_dim =
      space >= 0 && H5Sget_simple_extent_ndims(space) == 1 && H5Sget_simple_extent_dims(space, &n, nullptr) == 1;
  std::vector<double> v(one_dim ? n : 0);
  const bool ok = one_dim && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0;
  if (space >= 0) H5Sclose(space);
  H5Dclose(ds);
  if (!ok) return std::nullopt;
  return v;
}

bool write_attr(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = a >= 0 && H5Awrite(a, type, value.c_str()) >= 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

bool write_attr(hid_t obj, const char* name, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = a >= 0 && H5Awrite(a, H5T_NATIVE_DOUBLE, &value) >= 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  return ok;
}

std::optional<std::string> read_string_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  const hid_t type = H5Aget_type(a);
  const std::size_t n = H5Tget_size(type);
  std::vector<char> buf(n + 2, '\0');
  const hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, n + 1);  // room for the terminator also when the file's string is null-padded
  const bool ok = H5Aread(a, mem, buf.data()) >= 0;
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(a);
  if (!ok) return std::nullopt;
  return std::string(buf.data());
}

std::optional<double> read_double_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  double v = 0.0;
  const bool ok = H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
  H5Aclose(a);
  if (!ok) return std::nullopt;
  return v;
}

}  // namespace bics::util::h5
