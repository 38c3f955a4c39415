#include "hdf5_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "io/atomic_file.hpp"

namespace gp::io {
namespace {

// The main thread's stack, before main(); worker threads silence theirs on first use.
struct SilenceHdf5 {
  SilenceHdf5() { silence_hdf5_on_this_thread(); }
};
const SilenceHdf5 silence_hdf5;

[[noreturn]] void fail(const H5::Group& g, const std::string& what) {
  throw FileError(where(g) + ": " + what);
}

// Bob Jenkins' lookup3 hash (hashlittle, public domain), the checksum of HDF5's metadata
// (H5_checksum_lookup3 with initval 0), for restore_superblock_checksum.
std::uint32_t lookup3(const unsigned char* k, std::size_t length) {
  auto rot = [](std::uint32_t x, int r) { return (x << r) | (x >> (32 - r)); };
  auto word = [](const unsigned char* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
  };
  std::uint32_t a = 0xdeadbeef + static_cast<std::uint32_t>(length), b = a, c = a;
  for (; length > 12; length -= 12, k += 12) {
    a += word(k), b += word(k + 4), c += word(k + 8);
    a -= c, a ^= rot(c, 4), c += b;
    b -= a, b ^= rot(a, 6), a += c;
    c -= b, c ^= rot(b, 8), b += a;
    a -= c, a ^= rot(c, 16), c += b;
    b -= a, b ^= rot(a, 19), a += c;
    c -= b, c ^= rot(b, 4), b += a;
  }
  if (length == 0) return c;
  unsigned char tail[12] = {};
  std::copy(k, k + length, tail);
  a += word(tail), b += word(tail + 4), c += word(tail + 8);
  c ^= b, c -= rot(b, 14);
  a ^= c, a -= rot(c, 11);
  b ^= a, b -= rot(a, 25);
  c ^= b, c -= rot(b, 16);
  a ^= c, a -= rot(c, 4);
  b ^= a, b -= rot(a, 14);
  c ^= b, c -= rot(b, 24);
  return c;
}

}  // namespace

void restore_superblock_checksum(std::string& image) {
  // Superblock version 2 or 3 with 8-byte offsets and lengths: signature (8), version, sizes
  // (2), status flags, four addresses (32), then the checksum of those 44 bytes.
  constexpr std::size_t covered = 44;
  if (image.size() < covered + 4 || image.compare(0, 4, "\x89HDF") != 0) return;
  if ((image[8] != 2 && image[8] != 3) || image[9] != 8 || image[10] != 8) return;
  const std::uint32_t sum = lookup3(reinterpret_cast<const unsigned char*>(image.data()), covered);
  for (int i = 0; i < 4; ++i) image[covered + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
}

namespace {

// In-memory files need distinct names while they are open (HDF5 tracks open files by name).
std::string memory_file_name() {
  static std::atomic<unsigned long> count{0};
  return "greenpack-memory-" + std::to_string(count++) + ".h5";
}

}  // namespace

void silence_hdf5_on_this_thread() {
  thread_local bool silenced = false;
  if (silenced) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  silenced = true;
}

std::string hdf5_error_text(const H5::Exception& e) {
  std::string innermost;
  auto first = [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
    if (n == 0 && err->desc) *static_cast<std::string*>(out) = err->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, first, &innermost);
  return innermost.empty() ? e.getDetailMsg() : innermost;
}

std::string where(const H5::Group& g) {
  try {
    return g.getFileName() + ":" + g.getObjName();
  } catch (const H5::Exception&) {
    return "<hdf5 object>";
  }
}

std::string hdf5_image(const std::filesystem::path& path, const std::function<void(H5::H5File&)>& write) {
  silence_hdf5_on_this_thread();
  std::string image;
  try {
    H5::FileAccPropList access;
    access.setCore(std::size_t{1} << 20, false);  // in memory, no backing file
    access.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_V18);  // checksummed metadata
    H5::H5File file(memory_file_name(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
    write(file);
    file.flush(H5F_SCOPE_GLOBAL);
    const ssize_t size = H5Fget_file_image(file.getId(), nullptr, 0);
    if (size > 0) {
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(file.getId(), image.data(), image.size()) != size) image.clear();
    }
    if (image.empty()) throw WriteError(path.string() + ": HDF5 gave no file image");
    file.close();
    restore_superblock_checksum(image);
  } catch (const H5::Exception& e) {
    throw WriteError(path.string() + ": cannot build the HDF5 file: " + hdf5_error_text(e));
  }
  return image;
}

void write_atomically(const std::filesystem::path& path, const std::function<void(H5::H5File&)>& write) {
  require_replaceable(path);  // before the work of building the file
  write_file_atomically(path, hdf5_image(path, write));
}

H5::H5File open_for_reading(const std::filesystem::path& path) {
  silence_hdf5_on_this_thread();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw FileError(path.string() + ": " + (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw FileError(path.string() + ": not a regular file");
  try {
    if (!H5::H5File::isHdf5(path.string()))
      throw FileError(path.string() + ": not an HDF5 file (or truncated)");
    return H5::H5File(path.string(), H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": cannot open (damaged or truncated): " + hdf5_error_text(e));
  }
}

bool has_attr(const H5::Group& g, const std::string& name) { return g.attrExists(name); }

bool has_group(const H5::Group& g, const std::string& name) {
  try {
    return g.nameExists(name) && g.childObjType(name) == H5O_TYPE_GROUP;
  } catch (const H5::Exception&) {  // a dangling soft or external link
    return false;
  }
}

void set_attr(H5::Group& g, const std::string& name, double value) {
  g.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace()).write(H5::PredType::NATIVE_DOUBLE, &value);
}
void set_attr(H5::Group& g, const std::string& name, std::int64_t value) {
  g.createAttribute(name, H5::PredType::NATIVE_INT64, H5::DataSpace()).write(H5::PredType::NATIVE_INT64, &value);
}
void set_attr(H5::Group& g, const std::string& name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
  g.createAttribute(name, type, H5::DataSpace()).write(type, value);
}

namespace {
H5::Attribute open_attr(const H5::Group& g, const std::string& name, H5T_class_t expected) {
  try {
    if (!g.attrExists(name)) fail(g, "missing attribute '" + name + "'");
    H5::Attribute a = g.openAttribute(name);
    if (a.getTypeClass() != expected) fail(g, "attribute '" + name + "' has the wrong type");
    if (a.getSpace().getSimpleExtentNpoints() != 1) fail(g, "attribute '" + name + "' is not a scalar");
    return a;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read attribute '" + name + "': " + hdf5_error_text(e));
  }
}
}  // namespace

double get_double(const H5::Group& g, const std::string& name) {
  double v = 0;
  try {
    open_attr(g, name, H5T_FLOAT).read(H5::PredType::NATIVE_DOUBLE, &v);
  } catch (const H5::Exception& e) {
    fail(g, "cannot read attribute '" + name + "': " + hdf5_error_text(e));
  }
  return v;
}
std::int64_t get_int(const H5::Group& g, const std::string& name) {
  std::int64_t v = 0;
  try {
    open_attr(g, name, H5T_INTEGER).read(H5::PredType::NATIVE_INT64, &v);
  } catch (const H5::Exception& e) {
    fail(g, "cannot read attribute '" + name + "': " + hdf5_error_text(e));
  }
  return v;
}
std::string get_string(const H5::Group& g, const std::string& name) {
  std::string v;
  try {
    H5::Attribute a = open_attr(g, name, H5T_STRING);
    a.read(a.getStrType(), v);
  } catch (const H5::Exception& e) {
    fail(g, "cannot read attribute '" + name + "': " + hdf5_error_text(e));
  }
  return v;
}

H5::DSetCreatPropList checked_layout(int rank, const hsize_t* dims, std::size_t element_bytes) {
  H5::DSetCreatPropList layout;
  if (std::any_of(dims, dims + rank, [](hsize_t d) { return d == 0; })) return layout;
  constexpr hsize_t chunk_bytes = hsize_t{1} << 20;
  const hsize_t row_bytes = element_bytes * (rank == 2 ? dims[1] : 1);
  hsize_t chunk[2] = {std::clamp<hsize_t>(chunk_bytes / row_bytes, 1, dims[0]), rank == 2 ? dims[1] : 1};
  layout.setChunk(rank, chunk);
  layout.setFletcher32();
  return layout;
}

void write_matrix(H5::Group& g, const std::string& name, const std::vector<double>& data,
                  std::size_t rows, std::size_t cols) {
  if (data.size() != rows * cols) throw std::logic_error("write_matrix: size mismatch for " + name);
  const hsize_t dims[2] = {rows, cols};
  const int rank = cols == 1 ? 1 : 2;
  const H5::DataSpace space(rank, dims);
  g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space, checked_layout(rank, dims, sizeof(double)))
      .write(data.data(), H5::PredType::NATIVE_DOUBLE);
}

std::vector<double> read_matrix(const H5::Group& g, const std::string& name, std::size_t expected_cols,
                                std::size_t* rows_out) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_FLOAT) fail(g, "dataset '" + name + "' is not floating point");
    if (ds.getFloatType().getSize() != sizeof(double))
      fail(g, "dataset '" + name + "' holds " + std::to_string(8 * ds.getFloatType().getSize()) +
                  "-bit floating point; greenpack files hold float64");
    const H5::DataSpace space = ds.getSpace();
    const int rank = space.getSimpleExtentNdims();
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2) fail(g, "dataset '" + name + "' has rank " + std::to_string(rank));
    space.getSimpleExtentDims(dims);
    const std::size_t cols = rank == 2 ? dims[1] : 1;
    if (cols != expected_cols)
      fail(g, "dataset '" + name + "' has " + std::to_string(cols) + " columns, expected " +
                  std::to_string(expected_cols));
    std::vector<double> data(dims[0] * cols);
    ds.read(data.data(), H5::PredType::NATIVE_DOUBLE);
    if (rows_out) *rows_out = dims[0];
    return data;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "' (damaged?): " + hdf5_error_text(e));
  }
}

}  // namespace gp::io
