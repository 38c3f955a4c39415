#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/hdf5_file.hpp"
#include "io/packing_file.hpp"

namespace gp {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("greenpack-test-" + std::to_string(::getpid()) + "-" + name);
}

RelaxedPacking small_packing() {
  PackingSpec spec;
  spec.cells = 3;
  spec.remove = 10;
  spec.seed = 42;
  return make_relaxed_packing(spec, "test");
}

}  // namespace

TEST(PackingFile, RoundTripKeepsEveryBitAndParameter) {
  const RelaxedPacking rp = small_packing();
  const auto path = temp_path("roundtrip.h5");
  io::write_packing_file(path, rp);
  const RelaxedPacking back = io::read_packing_file(path);
  EXPECT_EQ(back.packing.positions, rp.packing.positions);
  EXPECT_EQ(back.packing.diameters, rp.packing.diameters);
  EXPECT_EQ(back.packing.box.L, rp.packing.box.L);
  EXPECT_EQ(back.spec.cells, 3);
  EXPECT_EQ(back.spec.remove, 10u);
  EXPECT_EQ(back.spec.seed, 42u);
  EXPECT_EQ(back.spec.fire.f_tol, rp.spec.fire.f_tol);
  EXPECT_EQ(back.relax.final.max_force, rp.relax.final.max_force);
  EXPECT_EQ(back.relax.iterations, rp.relax.iterations);
  EXPECT_EQ(back.spec.fire.newton.start_below, rp.spec.fire.newton.start_below);
  EXPECT_EQ(back.relax.newton.steps, rp.relax.newton.steps);
  EXPECT_EQ(back.relax.newton.cg_iterations, rp.relax.newton.cg_iterations);
  EXPECT_EQ(back.stats.z, rp.stats.z);
  EXPECT_EQ(back.stats.rattlers, rp.stats.rattlers);
  // No temporary file is left beside it.
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(e.path().string().find(path.string() + ".tmp"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(PackingFile, TheContactLawIsStoredAndOlderFilesAreHookean) {
  PackingSpec spec;
  spec.cells = 3;
  spec.remove = 10;
  spec.law = "hertz";
  const RelaxedPacking rp = make_relaxed_packing(spec, "test");
  const auto path = temp_path("hertz.h5");
  io::write_packing_file(path, rp);
  EXPECT_EQ(io::read_packing_file(path).spec.law, "hertz");
  // A file from before the law attribute: read as Hookean.
  {
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    file.openGroup("packing").removeAttr("law");
  }
  EXPECT_EQ(io::read_packing_file(path).spec.law, "hooke");
  // An unknown law is an error naming the file and the attribute.
  {
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    H5::Group g = file.openGroup("packing");
    io::set_attr(g, "law", std::string("coulomb"));
  }
  try {
    io::read_packing_file(path);
    ADD_FAILURE() << "no error";
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'law': contact law \"coulomb\" must be one of"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(PackingFile, MissingTruncatedAndForeignFilesGiveClearErrors) {
  auto expect_error = [](const std::filesystem::path& p, const std::string& fragment) {
    try {
      io::read_packing_file(p);
      ADD_FAILURE() << "no error for " << p;
    } catch (const io::FileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  };
  expect_error(temp_path("does-not-exist.h5"), "no such file");

  const auto good = temp_path("good.h5");
  io::write_packing_file(good, small_packing());
  const auto truncated = temp_path("truncated.h5");
  std::filesystem::copy_file(good, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 2);
  expect_error(truncated, truncated.string());

  const auto text = temp_path("text.h5");
  std::ofstream(text) << "not hdf5\n";
  expect_error(text, "not an HDF5 file");

  const auto foreign = temp_path("foreign.h5");
  io::write_atomically(foreign, [](H5::H5File& f) { f.createGroup("/other"); });
  expect_error(foreign, "no /packing group");

  for (const auto& p : {good, truncated, text, foreign}) std::filesystem::remove(p);
}

}  // namespace gp
