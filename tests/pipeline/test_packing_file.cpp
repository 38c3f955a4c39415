#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "io/hdf5_file.hpp"
#include "io/packing_file.hpp"
#include "run/stage_cache.hpp"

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

TEST(PackingFile, TheLbfgsHandOverAndItsStepsAreRecorded) {
  PackingSpec spec;
  spec.cells = 3;
  spec.remove = 10;
  spec.fire.lbfgs_below = std::numeric_limits<double>::infinity();
  const RelaxedPacking rp = make_relaxed_packing(spec, "test");
  ASSERT_GT(rp.relax.lbfgs.steps, 0u);
  const auto path = temp_path("lbfgs.h5");
  io::write_packing_file(path, rp);
  const RelaxedPacking back = io::read_packing_file(path);
  EXPECT_EQ(back.spec.fire.lbfgs_below, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.relax.lbfgs.steps, rp.relax.lbfgs.steps);
  EXPECT_EQ(back.packing.positions, rp.packing.positions);
  // A file without the attributes (written before L-BFGS existed) was relaxed by FIRE alone.
  {
    H5::H5File f(path.string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("packing");
    g.removeAttr("lbfgs_below");
    g.removeAttr("lbfgs_steps");
  }
  const RelaxedPacking old = io::read_packing_file(path);
  EXPECT_EQ(old.spec.fire.lbfgs_below, 0.0);
  EXPECT_EQ(old.relax.lbfgs.steps, 0u);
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
    H5::Group g = file.openGroup("packing");
    g.removeAttr("law");
    if (g.attrExists("law_unit")) g.removeAttr("law_unit");  // its unit sibling (docs/FORMAT.md)
  }
  // (The Hertzian positions are not a Hookean equilibrium, so the reader's equilibrium check
  // would refuse it; the law is what this reads.)
  EXPECT_EQ(io::read_packing_file(path, {.require_equilibrium = false}).spec.law, "hooke");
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

TEST(PackingFile, TheStoredResidualIsCheckedAgainstTheForcesOfTheStoredState) {
  // A file whose positions were changed after relaxing, with its `residual` attribute still
  // claiming equilibrium: the reader recomputes max|F| and refuses it, or reports the measured
  // value when asked not to refuse.
  RelaxedPacking rp = small_packing();
  const double relaxed_residual = rp.relax.final.max_force;
  rp.packing.positions[0] = rp.packing.box.wrap(rp.packing.positions[0] + 0.05);
  const auto path = temp_path("unbalanced.h5");
  io::write_packing_file(path, rp);
  try {
    io::read_packing_file(path);
    ADD_FAILURE() << "an unbalanced packing was accepted";
  } catch (const io::FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("not in equilibrium"), std::string::npos) << m;
    EXPECT_NE(m.find("f_tol = 1e-13"), std::string::npos) << m;
  }
  const RelaxedPacking back = io::read_packing_file(path, {.require_equilibrium = false});
  EXPECT_GT(back.relax.final.max_force, 1e-3);  // ~ k times the 0.05 d shift
  EXPECT_LT(relaxed_residual, 1e-13);
  std::filesystem::remove(path);
}

TEST(PackingFile, CoincidentCentresAndBadRecordedParametersAreRefused) {
  auto refused = [](RelaxedPacking rp, const std::string& fragment) {
    const auto path = temp_path("refused.h5");
    io::write_packing_file(path, rp);
    try {
      io::read_packing_file(path, {.require_equilibrium = false});
      ADD_FAILURE() << "accepted, expected " << fragment;
    } catch (const io::FileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
  };
  const RelaxedPacking good = small_packing();
  RelaxedPacking p = good;
  for (int c = 0; c < 3; ++c) p.packing.positions[3 + c] = p.packing.positions[c];
  p.packing.positions[3] = p.packing.box.wrap(p.packing.positions[0] + 1e-9);
  refused(p, "coincident centres");
  p = good;
  p.spec.k = -1;
  refused(p, ": k: = ");
  p = good;
  p.spec.k = std::numeric_limits<double>::quiet_NaN();
  refused(p, ": k: = ");
}

TEST(PackingFile, AStageFileIsUsedOnlyUnderTheKeyOfItsOwnParameterRecord) {
  // The stage cache recomputes a file's key from its parameter record: it must give back the
  // key of the parameters the file was written with, bit for bit, and no other.
  const auto path = temp_path("keyed.h5");
  const RelaxedPacking rp = small_packing();
  io::write_packing_file(path, rp);
  const StageKey stored = packing_key(io::read_packing_file(path).spec);
  EXPECT_NO_THROW(require_same_key(path, stored, packing_key(rp.spec)));
  PackingSpec other = rp.spec;
  other.seed += 1;
  try {
    require_same_key(path, stored, packing_key(other));
    ADD_FAILURE() << "another seed's key was accepted";
  } catch (const io::CacheMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("seed="), std::string::npos) << e.what();
  }
  other = rp.spec;
  other.fire.f_tol = std::nextafter(other.fire.f_tol, 1.0);  // one ulp: still another key
  EXPECT_THROW(require_same_key(path, stored, packing_key(other)), io::CacheMismatch);
  std::filesystem::remove(path);
}

TEST(PackingFile, AFlippedBitInTheStoredNumbersIsDetected) {
  // The positions are stored as written (little-endian float64) in one checksummed chunk: a
  // flip inside them fails the read. A flip anywhere else in the file either fails the read
  // too (checksummed metadata) or lands in bytes that hold nothing (every number reads back).
  const RelaxedPacking rp = small_packing();
  const auto path = temp_path("flipped.h5");
  io::write_packing_file(path, rp);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string raw(reinterpret_cast<const char*>(rp.packing.positions.data()), 8 * rp.packing.positions.size());
  const std::size_t data_at = bytes.find(raw);
  ASSERT_NE(data_at, std::string::npos);
  auto read_flipped = [&](std::size_t offset) {
    std::string damaged = bytes;
    damaged[offset] = static_cast<char>(damaged[offset] ^ 0x20);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    return io::read_packing_file(path, {.require_equilibrium = false});
  };
  for (std::size_t offset = data_at; offset < data_at + raw.size(); offset += 97)
    EXPECT_THROW(read_flipped(offset), io::FileError) << "offset " << offset;
  std::size_t detected = 0;
  for (std::size_t offset = 0; offset < bytes.size(); offset += 61) {
    try {
      const RelaxedPacking back = read_flipped(offset);
      EXPECT_EQ(back.packing.positions, rp.packing.positions) << "offset " << offset;
      EXPECT_EQ(back.packing.diameters, rp.packing.diameters) << "offset " << offset;
      EXPECT_EQ(back.packing.box.L, rp.packing.box.L) << "offset " << offset;
      EXPECT_EQ(back.spec.seed, rp.spec.seed) << "offset " << offset;
      EXPECT_EQ(back.spec.k, rp.spec.k) << "offset " << offset;
      EXPECT_EQ(back.stats.z, rp.stats.z) << "offset " << offset;
    } catch (const io::FileError&) {
      ++detected;
    }
  }
  EXPECT_GT(detected, 0u);
  std::filesystem::remove(path);
}

}  // namespace gp
