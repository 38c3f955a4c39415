#include "io/export_xdmf.hpp"

#include <sstream>

#include "io/hdf5_file.hpp"
#include "kernels/core/format.hpp"
#include "io/atomic_file.hpp"

namespace gp::io {
namespace {

void set_utf8_attr(H5::DataSet& ds, const std::string& name, const std::string& value) {
  const H5::StrType type = utf8_string_type();
  ds.createAttribute(name, type, H5::DataSpace()).write(type, value);
}

// Column c of a field as its own N-vector (the Scalar attributes of a multi-column field).
std::vector<double> column(const ParticleField& f, std::size_t c, std::size_t n) {
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = f.values[f.width() * i + c];
  return out;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string data_item(const std::string& dims, const std::string& file, const std::string& dataset) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" +
         xml_escaped(file) + ":/particles/" + dataset + "</DataItem>";
}

// One Attribute element, its unit in an Information child (the name stays a plain identifier).
std::string attribute(const std::string& name, const std::string& type, const std::string& unit,
                      const std::string& item) {
  return "   <Attribute Name=\"" + xml_escaped(name) + "\" AttributeType=\"" + type + "\" Center=\"Node\">\n" +
         "    <Information Name=\"unit\" Value=\"" + xml_escaped(unit) + "\"/>\n    " + item + "\n   </Attribute>\n";
}

}  // namespace

std::filesystem::path xdmf_data_path(const std::filesystem::path& xdmf) {
  std::filesystem::path data = xdmf;
  return data.replace_extension(".particles.h5");
}

void write_xdmf(const std::filesystem::path& xdmf, const ParticleTable& t) {
  const std::filesystem::path data = xdmf_data_path(xdmf);
  const std::string n = std::to_string(t.N);
  write_atomically(data, [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/particles");
    set_attr(g, "L", t.L, "d");
    set_attr(g, "source_file", t.origin);
    for (const ParticleField& f : t.fields) {
      write_matrix(g, f.name, f.values, t.N, f.width(), f.unit);
      H5::DataSet ds = g.openDataSet(f.name);
      set_utf8_attr(ds, "meaning", f.meaning);
      std::string columns;
      for (const std::string& c : f.columns) columns += (columns.empty() ? "" : " ") + c;
      set_utf8_attr(ds, "columns", columns);
      if (f.width() > 1 && f.name != "position" && f.name != "displacement")
        for (std::size_t c = 0; c < f.width(); ++c) write_matrix(g, f.columns[c], column(f, c, t.N), t.N, 1, f.unit);
    }
  });
  const std::string h5 = data.filename().string();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"particles\" GridType=\"Uniform\">\n"
    << "   <Information Name=\"box\" Value=\"periodic cube [0, " << shortest_number(t.L) << ")^3, d\"/>\n"
    << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n";
  for (const ParticleField& f : t.fields) {
    if (f.name == "position") {
      x << "   <Geometry GeometryType=\"XYZ\">\n    " << data_item(n + " 3", h5, f.name) << "\n   </Geometry>\n";
    } else if (f.width() == 1 || f.name == "displacement") {
      x << attribute(f.name, f.width() == 1 ? "Scalar" : "Vector", f.unit, data_item(f.width() == 1 ? n : n + " 3", h5, f.name));
    } else {
      for (const std::string& c : f.columns) x << attribute(c, "Scalar", f.unit, data_item(n, h5, c));
    }
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_file_atomically(xdmf, x.str());
}

}  // namespace gp::io
