#include "io/serialisers.hpp"

namespace gp::io {
namespace {

using i64 = std::int64_t;

[[noreturn]] void fail(const H5::Group& g, const std::string& what) { throw FileError(where(g) + ": " + what); }

std::vector<double> read_map_array(const H5::Group& g, const std::string& name, const StressMap& m, bool optional) {
  if (optional && !g.nameExists(name)) return {};
  std::size_t rows = 0;
  std::vector<double> v = read_matrix(g, name, m.nu, &rows);
  if (rows != m.nv)
    fail(g, "dataset '" + name + "' has " + std::to_string(rows) + " rows, expected nv = " + std::to_string(m.nv));
  return v;
}

// The one profile layout: x, value, and the optional columns.
void write_profile_columns(H5::Group& parent, const std::string& name, const std::vector<double>& x,
                           const std::vector<double>& value, const std::vector<double>& weight,
                           const std::vector<double>& error) {
  H5::Group g = parent.createGroup(name);
  const auto fits = [&](const std::vector<double>& v) { return v.empty() || v.size() == x.size(); };
  if (value.size() != x.size() || !fits(weight) || !fits(error))
    fail(g, "profile x, value, weight and error differ in length (" + std::to_string(x.size()) + ", " +
                std::to_string(value.size()) + ", " + std::to_string(weight.size()) + ", " +
                std::to_string(error.size()) + ")");
  write_vector(g, "x", x, "d");
  write_vector(g, "value", value, dimensionless);
  if (!weight.empty()) write_vector(g, "weight", weight, "d^2");
  if (!error.empty()) write_vector(g, "error", error, dimensionless);
}

struct ProfileColumns {
  std::vector<double> x, value, weight, error;
};

ProfileColumns read_profile_columns(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  ProfileColumns p;
  p.x = read_vector(g, "x");
  p.value = read_vector(g, "value");
  if (g.nameExists("weight")) p.weight = read_vector(g, "weight");
  if (g.nameExists("error")) p.error = read_vector(g, "error");
  const auto fits = [&](const std::vector<double>& v) { return v.empty() || v.size() == p.x.size(); };
  if (p.value.size() != p.x.size() || !fits(p.weight) || !fits(p.error))
    fail(g, "x, value, weight and error differ in length");
  return p;
}

}  // namespace

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v, const std::string& unit) {
  write_matrix(g, name, v, v.size(), 1, unit);
}

std::vector<double> read_vector(const H5::Group& g, const std::string& name) {
  return read_matrix(g, name, 1, nullptr);
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<i64>& v) {
  const hsize_t dims[1] = {v.size()};
  const H5::DataSpace space(1, dims);
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_INT64, space, checked_layout(1, dims, sizeof(i64)));
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT64);
  set_unit(ds, dimensionless);
}

std::vector<i64> read_ints(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_INTEGER) fail(g, "dataset '" + name + "' is not an integer dataset");
    const H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) fail(g, "dataset '" + name + "' is not one-dimensional");
    std::vector<i64> v(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

// A 1-D dataset of variable-length UTF-8 strings (h5py reads it as a list of str).
void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  const hsize_t dims[1] = {v.size()};
  const H5::DataSpace space(1, dims);
  const H5::StrType type = utf8_string_type();
  H5::DataSet ds = g.createDataSet(name, type, space);
  std::vector<const char*> ptrs;
  ptrs.reserve(v.size());
  for (const std::string& s : v) ptrs.push_back(s.c_str());
  if (!ptrs.empty()) ds.write(ptrs.data(), type);
  set_unit(ds, dimensionless);
}

std::vector<std::string> read_strings(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_STRING) fail(g, "dataset '" + name + "' is not a string dataset");
    if (!ds.getStrType().isVariableStr()) fail(g, "dataset '" + name + "' does not hold variable-length strings");
    const H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) fail(g, "dataset '" + name + "' is not one-dimensional");
    const std::size_t n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
    std::vector<std::string> out;
    if (n == 0) return out;
    const H5::StrType type = utf8_string_type();
    std::vector<char*> ptrs(n, nullptr);
    ds.read(ptrs.data(), type);
    out.reserve(n);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    H5::DataSet::vlenReclaim(ptrs.data(), type, space);
    return out;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

// A scalar variable-length string dataset, for text that may exceed the 64 KiB attribute limit.
void write_text(H5::Group& g, const std::string& name, const std::string& text) {
  const H5::StrType type = utf8_string_type();
  H5::DataSet ds = g.createDataSet(name, type, H5::DataSpace());
  ds.write(text, type);
  set_unit(ds, dimensionless);
}

std::string read_text(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_STRING) fail(g, "dataset '" + name + "' is not a string");
    if (ds.getSpace().getSimpleExtentNpoints() != 1) fail(g, "dataset '" + name + "' is not a scalar");
    std::string text;
    ds.read(text, ds.getStrType());
    return text;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

H5::Group child(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing group '" + name + "'");
    if (g.childObjType(name) != H5O_TYPE_GROUP) fail(g, "'" + name + "' is not a group");
    return g.openGroup(name);
  } catch (const H5::Exception& e) {
    fail(g, "cannot open group '" + name + "': " + hdf5_error_text(e));
  }
}

std::size_t get_count(const H5::Group& g, const std::string& name) {
  const i64 v = get_int(g, name);
  if (v < 0) fail(g, "attribute '" + name + "' = " + std::to_string(v) + " is negative");
  return static_cast<std::size_t>(v);
}

void set_count(H5::Group& g, const std::string& name, std::size_t v) {
  set_attr(g, name, static_cast<i64>(v), dimensionless);
}

void set_flag(H5::Group& g, const std::string& name, bool v) { set_attr(g, name, static_cast<i64>(v ? 1 : 0), dimensionless); }
bool get_flag(const H5::Group& g, const std::string& name) { return get_int(g, name) != 0; }

void write_map(H5::Group& parent, const std::string& name, const StressMap& m, const std::vector<double>* error) {
  H5::Group g = parent.createGroup(name);
  const std::size_t n = m.nu * m.nv;
  auto check = [&](const std::vector<double>& v, const char* what, bool may_be_empty) {
    if (v.size() != n && !(may_be_empty && v.empty()))
      fail(g, std::string("map ") + what + " has " + std::to_string(v.size()) + " values, expected nu * nv = " +
                  std::to_string(n));
  };
  check(m.value, "value", false);
  check(m.weight, "weight", true);
  if (error) check(*error, "error", true);
  set_count(g, "nu", m.nu);
  set_count(g, "nv", m.nv);
  set_attr(g, "pixel", m.pixel, "d");
  set_attr(g, "first_u", static_cast<i64>(m.first_u), dimensionless);
  set_attr(g, "first_v", static_cast<i64>(m.first_v), dimensionless);
  set_attr(g, "u_min", m.u_min(), "d");
  set_attr(g, "v_min", m.v_min(), "d");
  if (n == 0) return;  // an empty map (e.g. not computed): the attributes say so
  write_matrix(g, "value", m.value, m.nv, m.nu, "k/d");
  if (!m.weight.empty()) write_matrix(g, "weight", m.weight, m.nv, m.nu, "d^3");
  if (error && !error->empty()) write_matrix(g, "error", *error, m.nv, m.nu, "k/d");
}

StressMap read_map(const H5::Group& parent, const std::string& name, std::vector<double>* error) {
  const H5::Group g = child(parent, name);
  StressMap m;
  m.nu = get_count(g, "nu");
  m.nv = get_count(g, "nv");
  m.pixel = get_double(g, "pixel");
  m.first_u = static_cast<std::ptrdiff_t>(get_int(g, "first_u"));
  m.first_v = static_cast<std::ptrdiff_t>(get_int(g, "first_v"));
  if (m.nu * m.nv == 0) return m;  // an empty map stores no datasets
  m.value = read_map_array(g, "value", m, false);
  m.weight = read_map_array(g, "weight", m, true);
  if (error) *error = read_map_array(g, "error", m, true);
  return m;
}

void write_profile(H5::Group& parent, const std::string& name, const Profile1D& p) {
  write_profile_columns(parent, name, p.x, p.value, p.weight, {});
}

void write_profile(H5::Group& parent, const std::string& name, const analysis::Profile& p) {
  write_profile_columns(parent, name, p.x, p.value, {}, p.error);
}

Profile1D read_realisation_profile(const H5::Group& parent, const std::string& name) {
  ProfileColumns c = read_profile_columns(parent, name);
  if (c.weight.size() != c.x.size()) fail(child(parent, name), "missing dataset 'weight'");
  return {std::move(c.x), std::move(c.value), std::move(c.weight)};
}

analysis::Profile read_mean_profile(const H5::Group& parent, const std::string& name) {
  ProfileColumns c = read_profile_columns(parent, name);
  return {std::move(c.x), std::move(c.value), std::move(c.error)};
}

}  // namespace gp::io
