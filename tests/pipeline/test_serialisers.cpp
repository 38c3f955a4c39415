// One serialiser per result type (io/serialisers.hpp): a map and a profile round-trip bit for
// bit (NaN included), have one on-disk layout wherever they are stored (checked by listing the
// HDF5 objects directly, not through the reader), and a response file of the previous format is
// refused with a message naming both formats, which makes the stage cache compute it again.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "io/hdf5_file.hpp"
#include "io/response_file.hpp"
#include "io/serialisers.hpp"
#include "scratch_dir.hpp"

namespace gp {
namespace {

StressMap sample_map() {
  StressMap m;
  m.nu = 3;
  m.nv = 2;
  m.pixel = 0.5;
  m.first_u = -1;
  m.first_v = -1;
  m.value = {1.0, NAN, -2.5e-9, 0.1 + 0.2, 4.0, 1e-300};
  m.weight = {1, 0, 2, 3, 4, 5};
  return m;
}

// The names of the attributes (their units left out) and of the objects (datasets, groups) of
// group `name` in `file`.
std::set<std::string> names_in(const std::filesystem::path& file, const std::string& name) {
  H5::H5File f(file.string(), H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup(name);
  std::set<std::string> out;
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    const std::string attribute = g.openAttribute(static_cast<unsigned>(i)).getName();
    if (!attribute.ends_with("_unit")) out.insert("@" + attribute);
  }
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.insert(g.getObjnameByIdx(i));
  return out;
}

TEST(Serialisers, MapsAndProfilesRoundTripBitForBit) {
  const auto dir = test::scratch_dir("serialisers", "roundtrip");
  const StressMap m = sample_map();
  const std::vector<double> error = {0.1, NAN, 0.3, 0.4, 0.5, 0.6};
  const Profile1D p{{-1.0, 0.0, 1.0}, {NAN, 2.0, 3.0}, {0.0, 1.0, 2.0}};
  const analysis::Profile mean{{-1.0, 1.0}, {5.0, 6.0}, {0.5, 0.25}};
  io::write_atomically(dir / "f.h5", [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/g");
    io::write_map(g, "map", m, &error);
    io::write_map(g, "empty", StressMap{});
    io::write_profile(g, "realisation", p);
    io::write_profile(g, "mean", mean);
  });
  H5::H5File file = io::open_for_reading(dir / "f.h5");
  const H5::Group g = file.openGroup("g");
  std::vector<double> error_back;
  const StressMap back = io::read_map(g, "map", &error_back);
  EXPECT_EQ(back.nu, m.nu);
  EXPECT_EQ(back.nv, m.nv);
  EXPECT_EQ(back.first_u, m.first_u);
  EXPECT_EQ(back.pixel, m.pixel);
  ASSERT_EQ(back.value.size(), m.value.size());
  for (std::size_t i = 0; i < m.value.size(); ++i) {
    EXPECT_TRUE(back.value[i] == m.value[i] || (std::isnan(back.value[i]) && std::isnan(m.value[i])));
    EXPECT_EQ(back.weight[i], m.weight[i]);
  }
  EXPECT_EQ(error_back.size(), error.size());
  EXPECT_EQ(io::read_map(g, "empty").nu, 0u);
  const Profile1D pb = io::read_realisation_profile(g, "realisation");
  EXPECT_EQ(pb.x, p.x);
  EXPECT_EQ(pb.weight, p.weight);
  EXPECT_TRUE(std::isnan(pb.value[0]));
  const analysis::Profile mb = io::read_mean_profile(g, "mean");
  EXPECT_EQ(mb.value, mean.value);
  EXPECT_EQ(mb.error, mean.error);
  // A mean profile has no weights: it is not a realisation's profile.
  EXPECT_THROW(io::read_realisation_profile(g, "mean"), io::FileError);
}

TEST(Serialisers, OneLayoutForMapsAndProfilesInEveryFile) {
  const auto dir = test::scratch_dir("serialisers", "layout");
  const StressMap m = sample_map();
  io::write_atomically(dir / "results-like.h5", [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/g");
    io::write_map(g, "map", m);
    io::write_profile(g, "cut", analysis::Profile{{0.0, 1.0}, {1.0, 2.0}, {}});
  });
  ResponseResult r;
  r.runs.resize(1);
  r.runs[0].side = m;
  r.runs[0].depths.resize(1);
  r.runs[0].depths[0].mean = m;
  r.runs[0].depths[0].cut = Profile1D{{0.0, 1.0}, {1.0, 2.0}, {1.0, 1.0}};
  r.runs[0].depths[0].radial = r.runs[0].depths[0].cut;
  RelaxedPacking rp;
  io::write_response_file(dir / "response.h5", r, ResponseSpec{}, rp, "packing.h5");
  const std::set<std::string> map_layout = {"@nu", "@nv", "@pixel", "@first_u", "@first_v", "@u_min", "@v_min",
                                            "value", "weight"};
  EXPECT_EQ(names_in(dir / "results-like.h5", "/g/map"), map_layout);
  EXPECT_EQ(names_in(dir / "response.h5", "/response/run_0/side_view"), map_layout);
  EXPECT_EQ(names_in(dir / "response.h5", "/response/run_0/depth_0/mean"), map_layout);
  EXPECT_EQ(names_in(dir / "results-like.h5", "/g/cut"), (std::set<std::string>{"x", "value"}));
  EXPECT_EQ(names_in(dir / "response.h5", "/response/run_0/depth_0/cut"),
            (std::set<std::string>{"x", "value", "weight"}));
}

TEST(Serialisers, AResponseFileOfThePreviousFormatIsRefusedNamingBoth) {
  const auto dir = test::scratch_dir("serialisers", "old-format");
  ResponseResult r;
  RelaxedPacking rp;
  io::write_response_file(dir / "response.h5", r, ResponseSpec{}, rp, "packing.h5");
  {
    H5::H5File f((dir / "response.h5").string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("response");
    g.removeAttr("format");
    g.removeAttr("format_unit");
    io::set_attr(g, "format", std::string("greenpack-response/2"));
  }
  try {
    io::read_response_summary(dir / "response.h5");
    FAIL() << "an old response file was read";
  } catch (const io::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("greenpack-response/2"), std::string::npos) << what;
    EXPECT_NE(what.find(io::response_format), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gp
