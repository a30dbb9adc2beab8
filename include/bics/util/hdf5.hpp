#pragma once
// The few HDF5 operations bics's files need (checkpoints, run.h5, the two-wall table's cache):
// datasets of doubles or ints, string and number attributes. Each returns whether it succeeded;
// the caller names the file and the fix in its message. HDF5's own error printing is off
// (quiet_errors), as bics reports every failure itself.
#include <hdf5.h>

#include <optional>
#include <string>
#include <vector>

namespace bics::util::h5 {

/// Turns HDF5's automatic error printing off.
void quiet_errors();

/// Whether loc has a link (dataset or group) of that name.
bool exists(hid_t loc, const char* name);

/// Writes a dataset of n doubles (rank 1), or of rows x cols (rank 2 when cols > 0), as
/// little-endian float64.
bool write_doubles(hid_t loc, const char* name, const double* v, hsize_t n, hsize_t cols = 0);
/// The same for ints, as little-endian int32.
bool write_ints(hid_t loc, const char* name, const int* v, hsize_t rows, hsize_t cols);
/// Reads a rank-1 dataset of doubles; nothing when it is missing, of another rank or unreadable.
std::optional<std::vector<double>> read_doubles(hid_t loc, const char* name);

bool write_attr(hid_t obj, const char* name, const std::string& value);
bool write_attr(hid_t obj, const char* name, double value);
/// A string attribute (fixed-length, null-terminated or null-padded); nothing when missing.
std::optional<std::string> read_string_attr(hid_t obj, const char* name);
/// A number attribute; nothing when missing or unreadable.
std::optional<double> read_double_attr(hid_t obj, const char* name);

}  // namespace bics::util::h5
