// greenpack.read_results: a results.h5 (checked by the C++ reader first) as nested dicts of
// NumPy arrays, numbers and str, so a notebook never opens the file layout itself.
#include "bindings.hpp"
#include "io/hdf5_file.hpp"
#include "io/results_file.hpp"

namespace gp::python {
namespace {

py::object read_strings(const H5::DataSet& ds) {
  const H5::StrType type = ds.getStrType();
  const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
  const bool scalar = ds.getSpace().getSimpleExtentNdims() == 0;
  std::vector<std::string> out;
  if (type.isVariableStr()) {
    std::vector<char*> raw(static_cast<std::size_t>(n));
    ds.read(raw.data(), type);
    for (char* s : raw) out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(type.getId(), ds.getSpace().getId(), H5P_DEFAULT, raw.data());
  } else {
    const std::size_t width = type.getSize();
    std::vector<char> raw(width * static_cast<std::size_t>(n));
    ds.read(raw.data(), type);
    for (hssize_t i = 0; i < n; ++i) {
      std::string s(raw.data() + width * static_cast<std::size_t>(i), width);
      out.push_back(s.substr(0, s.find('\0')));
    }
  }
  if (scalar) return py::str(out.empty() ? "" : out.front());
  return py::cast(out);
}

py::object read_dataset(const H5::DataSet& ds) {
  if (ds.getTypeClass() == H5T_STRING) return read_strings(ds);
  const H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  std::vector<py::ssize_t> shape(dims.begin(), dims.end());
  if (ds.getTypeClass() == H5T_INTEGER) {
    py::array_t<std::int64_t> a(shape);
    if (a.size() > 0) ds.read(a.mutable_data(), H5::PredType::NATIVE_INT64);
    return std::move(a);
  }
  py::array_t<double> a(shape);
  if (a.size() > 0) ds.read(a.mutable_data(), H5::PredType::NATIVE_DOUBLE);
  return std::move(a);
}

py::object read_attribute(const H5::Attribute& a) {
  switch (a.getTypeClass()) {
    case H5T_INTEGER: {
      std::int64_t v = 0;
      a.read(H5::PredType::NATIVE_INT64, &v);
      return py::int_(v);
    }
    case H5T_FLOAT: {
      double v = 0;
      a.read(H5::PredType::NATIVE_DOUBLE, &v);
      return py::float_(v);
    }
    case H5T_STRING: {
      std::string v;
      a.read(a.getStrType(), v);
      return py::str(v);
    }
    default:
      return py::none();
  }
}

py::dict read_group(const H5::Group& g) {
  py::dict d;
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    const H5::Attribute a = g.openAttribute(static_cast<unsigned>(i));
    d[py::str(a.getName())] = read_attribute(a);
  }
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
    const std::string name = g.getObjnameByIdx(i);
    if (g.childObjType(name) == H5O_TYPE_GROUP)
      d[py::str(name)] = read_group(g.openGroup(name));
    else if (g.childObjType(name) == H5O_TYPE_DATASET)
      d[py::str(name)] = read_dataset(g.openDataSet(name));
  }
  return d;
}

py::dict read_results(const std::string& path) {
  io::read_results_file(path);  // the C++ reader's checks: FileError naming what is wrong
  const H5::H5File file = io::open_for_reading(path);
  try {
    return read_group(file.openGroup("/results"));
  } catch (const H5::Exception& e) {
    throw io::FileError(path + ": unreadable: " + e.getDetailMsg());
  }
}

}  // namespace

void bind_results(py::module_& m) {
  m.def("read_results", &read_results, py::arg("path"),
        "A results.h5 as nested dicts: attributes as numbers and str, datasets as NumPy arrays\n"
        "(lists of str for string lists); configs['C2']['response_0']['depth_0']['cut']['value'], ...\n"
        "(docs/FORMAT.md, 'Results file')");
}

}  // namespace gp::python
