#pragma once
// Checks of the paths a command will write, made before any work is done, so that a mistake in
// them is a message naming the path and the fix (exit status 1), not a failure hours later.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bics/util/error.hpp"

namespace bics::io {

namespace detail {
// whether a file can be created in the existing directory d (tried, then removed: it also catches
// read-only file systems and directories that refuse new files whatever their mode bits say)
inline bool can_create_in(const std::filesystem::path& d) {
  std::string t = (d / ".bics-write-test-XXXXXX").string();
  const int fd = mkstemp(t.data());
  if (fd < 0) return false;
  close(fd);
  std::filesystem::remove(t);
  return true;
}
// the path itself if it exists, else its nearest existing ancestor
inline std::filesystem::path existing_ancestor(const std::filesystem::path& p) {
  std::filesystem::path a = std::filesystem::absolute(p);
  while (!a.empty() && !std::filesystem::exists(a) && a != a.parent_path()) a = a.parent_path();
  return a;
}
}  // namespace detail

/// An output directory (given by option `flag`, or its default): a directory or a path where one
/// can be made, in which files can be created.
inline void check_output_directory(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  require(!dir.empty(), flag + " needs a directory");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw Error(flag + " " + dir + ": this is a file, not a directory; name a directory for the output");
  const fs::path a = detail::existing_ancestor(dir);
  if (!fs::is_directory(a))
    throw Error(flag + " " + dir + ": " + a.string() +
                " is a file, so the directory cannot be made there; name another directory");
  if (!detail::can_create_in(a))
    throw Error(flag + " " + dir + ": cannot create files in " + a.string() +
                " (no permission, or a read-only file system); name a writable directory with " + flag);
}

/// A kernel cache file: read if it exists (it must be a file), else written, so its directory must
/// exist or be creatable and take new files.
inline void check_cache_file(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string what = "numerics.kernel_cache = \"" + path + "\": ";
  if (fs::exists(path)) {
    require(fs::is_regular_file(path), what + "this is not a file; name an HDF5 file (it is made on the first run)");
    require(access(path.c_str(), R_OK) == 0,
            what + "the file cannot be read; fix its permissions or name another file");
    return;
  }
  const fs::path parent = fs::absolute(path).parent_path();
  const fs::path a = detail::existing_ancestor(parent);
  require(fs::is_directory(a),
          what + a.string() + " is a file, so the cache cannot be made below it; name another path");
  require(detail::can_create_in(a),
          what + "cannot create files in " + a.string() +
              " (no permission, or a read-only file system); name a writable path or leave the key out");
}

/// Writes `text` to `path` whole: into `path`.tmp, then renamed over it, so that an interruption
/// leaves the old file or the new one, never half of one. `fix` ends the message if it fails.
inline void write_file_atomically(const std::filesystem::path& path, const std::string& text, const std::string& fix) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::trunc);
    o << text;
    o.close();
    require(bool(o), "cannot write " + tmp.string() + "; " + fix);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace bics::io
