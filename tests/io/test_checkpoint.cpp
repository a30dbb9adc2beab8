// Checkpoints: a round trip keeps time, step, dt, the shapes' coefficients, the initial volumes and
// areas and the wall time exactly; gather_shapes on one rank returns the shapes; files that are not
// checkpoints are refused with the file named.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bics/io/checkpoint.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
using Catch::Matchers::Contains;

TEST_CASE("A checkpoint round trip keeps the state and the wall time exactly", "[io]") {
  const std::string path = (std::filesystem::temp_directory_path() / "bics-test-checkpoint.h5").string();
  io::Checkpoint c;
  c.time = 12.345678901234;
  c.dt = 0.0123;
  c.step = 4711;
  c.shapes = {surface::shapes::capsule_reference(6),
              surface::shapes::smoothly_deformed(surface::shapes::sphere(6), 0.1)};
  c.initial_volumes = {4.1, 4.2};
  c.initial_areas = {12.5, 12.6};
  c.wall_seconds = 3600.25;
  io::write_checkpoint(path, c);
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));  // written under a temporary name, renamed into place
  const io::Checkpoint r = io::read_checkpoint(path);
  CHECK(r.time == c.time);
  CHECK(r.dt == c.dt);
  CHECK(r.step == c.step);
  CHECK(r.initial_volumes == c.initial_volumes);
  CHECK(r.initial_areas == c.initial_areas);
  CHECK(r.wall_seconds == c.wall_seconds);
  REQUIRE(r.shapes.size() == 2);
  for (std::size_t i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) {
      REQUIRE(r.shapes[i][k].p == 6);
      CHECK((r.shapes[i][k].c - c.shapes[i][k].c).cwiseAbs().maxCoeff() == 0.0);
    }
  const std::vector<sh::ShVector> g = io::gather_shapes(c.shapes, 6, MPI_COMM_SELF);
  REQUIRE(g.size() == 2);
  CHECK((g[1][2].c - c.shapes[1][2].c).cwiseAbs().maxCoeff() == 0.0);
  std::filesystem::remove(path);
}

TEST_CASE("A file that is not a checkpoint is refused with its name", "[io]") {
  const std::string path = (std::filesystem::temp_directory_path() / "bics-test-not-a-checkpoint.h5").string();
  std::ofstream(path) << "not HDF5\n";
  CHECK_THROWS_WITH(io::read_checkpoint(path), Contains("is damaged: it is not an HDF5 file") && Contains(path));
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(io::read_checkpoint(path), Contains("no checkpoint file") && Contains(path));
}

TEST_CASE("A checkpoint keeps its run's definition and fails its checksum when a byte changes", "[io]") {
  const std::string path = (std::filesystem::temp_directory_path() / "bics-test-checkpoint-sum.h5").string();
  io::Checkpoint c;
  c.time = 1.5;
  c.dt = 0.01;
  c.step = 150;
  c.shapes = {surface::shapes::sphere(4)};
  c.initial_volumes = {4.18879};
  c.initial_areas = {12.566};
  c.definition = {{"domain.walls", "two"}, {"cell1.Ca", "0.10000000000000001"}};
  io::write_checkpoint(path, c);
  const io::Checkpoint r = io::read_checkpoint(path);
  CHECK(r.format == io::kCheckpointFormat);
  CHECK(r.definition == c.definition);
  // the differences the resume check reports: changed, missing and added keys
  const std::vector<std::pair<std::string, std::string>> scene = {
      {"domain.walls", "two"}, {"cell1.Ca", "0.25"}, {"cell2.Ca", "0.1"}};
  const std::vector<std::string> d = io::definition_changes(r.definition, scene);
  REQUIRE(d.size() == 2);
  CHECK(d[0] == "cell1.Ca: the checkpoint has 0.10000000000000001, the scene 0.25");
  CHECK(d[1] == "cell2.Ca: the scene has 0.1, the checkpoint none");
  CHECK(io::definition_changes(r.definition, r.definition).empty());
  // one byte of a value changed (the initial volume, found in the file): the checksum fails
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const double v0 = c.initial_volumes[0];
  const std::string needle(reinterpret_cast<const char*>(&v0), sizeof v0);
  const std::size_t at = bytes.find(needle);
  REQUIRE(at != std::string::npos);
  bytes[at + 3] ^= 0x10;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  CHECK_THROWS_WITH(io::read_checkpoint(path), Contains("is damaged: its checksum does not match") && Contains(path));
  std::filesystem::remove(path);
}
