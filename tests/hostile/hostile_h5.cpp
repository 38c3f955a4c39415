// hostile_h5: writes the malformed and tampered HDF5 files the hostile cases feed to greenpack.
// The tampered packings are written by greenpack's own writer, so their checksums are valid and
// their `residual` attribute still claims the original equilibrium: only a reader that checks
// the contents can tell.
//
//   hostile_h5 packing-as-dataset OUT        /packing is a dataset, not a group
//   hostile_h5 dangling-packing OUT          /packing is a soft link to nothing
//   hostile_h5 tamper IN OUT noise AMP       every coordinate moved by up to AMP d (seeded)
//   hostile_h5 tamper IN OUT flip-bit BIT    bit BIT of particle 0's x flipped
//   hostile_h5 tamper IN OUT move DX         particle 0 moved by DX d along x
//   hostile_h5 tamper IN OUT scale-L F       the box side L multiplied by F, positions kept
//   hostile_h5 tamper IN OUT coincident D    particle 1 put D d from particle 0
//   hostile_h5 tamper IN OUT diameter V      particle 0's diameter set to V
//   hostile_h5 float32 FILE                  /packing/positions rewritten as float32
//   hostile_h5 set-attr FILE NAME VALUE      the float64 attribute /packing@NAME set to VALUE
#include <H5Cpp.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include "io/packing_file.hpp"

namespace {

int usage() {
  std::cerr << "usage: hostile_h5 packing-as-dataset|dangling-packing OUT | tamper IN OUT WHAT VALUE |"
               " float32 FILE | set-attr FILE NAME VALUE\n";
  return 2;
}

void tamper(const std::string& in, const std::string& out, const std::string& what, double value) {
  gp::RelaxedPacking rp = gp::io::read_packing_file(in, {.require_equilibrium = false});
  gp::Packing& p = rp.packing;
  const double L = p.box.L;
  if (what == "noise") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-value, value);
    for (double& x : p.positions) x = p.box.wrap(x + u(rng));
  } else if (what == "flip-bit") {
    p.positions[0] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(p.positions[0]) ^ (std::uint64_t{1} << static_cast<int>(value)));
    p.positions[0] = p.box.wrap(p.positions[0]);
  } else if (what == "move") {
    p.positions[0] = p.box.wrap(p.positions[0] + value);
  } else if (what == "scale-L") {
    p.box.L = L * value;
  } else if (what == "coincident") {
    for (int c = 0; c < 3; ++c) p.positions[3 + c] = p.positions[c];
    p.positions[3] = p.box.wrap(p.positions[0] + value);
  } else if (what == "diameter") {
    p.diameters[0] = value;
  } else {
    throw std::invalid_argument("unknown tampering '" + what + "'");
  }
  gp::io::write_packing_file(out, rp);
}

void rewrite_float32(const std::string& path) {
  H5::H5File file(path, H5F_ACC_RDWR);
  H5::Group g = file.openGroup("packing");
  const H5::DataSet old = g.openDataSet("positions");
  hsize_t dims[2] = {0, 0};
  old.getSpace().getSimpleExtentDims(dims);
  std::vector<double> x(dims[0] * dims[1]);
  old.read(x.data(), H5::PredType::NATIVE_DOUBLE);
  g.unlink("positions");
  g.createDataSet("positions", H5::PredType::IEEE_F32LE, H5::DataSpace(2, dims))
      .write(x.data(), H5::PredType::NATIVE_DOUBLE);
}

void set_attribute(const std::string& path, const std::string& name, double value) {
  H5::H5File file(path, H5F_ACC_RDWR);
  H5::Group g = file.openGroup("packing");
  if (g.attrExists(name)) g.removeAttr(name);
  g.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace()).write(H5::PredType::NATIVE_DOUBLE, &value);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  try {
    if (cmd == "packing-as-dataset") {
      H5::H5File file(argv[2], H5F_ACC_TRUNC);
      const hsize_t dims[1] = {3};
      const double v[3] = {1, 2, 3};
      file.createDataSet("packing", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims))
          .write(v, H5::PredType::NATIVE_DOUBLE);
    } else if (cmd == "dangling-packing") {
      H5::H5File file(argv[2], H5F_ACC_TRUNC);
      file.link(H5L_TYPE_SOFT, "/nowhere", "packing");
    } else if (cmd == "tamper" && argc == 6) {
      tamper(argv[2], argv[3], argv[4], std::strtod(argv[5], nullptr));
    } else if (cmd == "float32") {
      rewrite_float32(argv[2]);
    } else if (cmd == "set-attr" && argc == 5) {
      set_attribute(argv[2], argv[3], std::strtod(argv[4], nullptr));
    } else {
      return usage();
    }
  } catch (const std::exception& e) {
    std::cerr << "hostile_h5: " << e.what() << '\n';
    return 1;
  } catch (const H5::Exception& e) {
    std::cerr << "hostile_h5: HDF5: " << e.getDetailMsg() << '\n';
    return 1;
  }
  return 0;
}
