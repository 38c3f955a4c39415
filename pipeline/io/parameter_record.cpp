#include "io/parameter_record.hpp"

#include <algorithm>
#include <type_traits>

#include "io/hdf5_file.hpp"

namespace gp::io {

namespace {
// The parameter table's unit of the parameter recorded as `attribute` ("1" where it has none).
std::string unit_of(std::string_view attribute) {
  for (const ParameterSpec& p : parameters())
    if (p.attribute == attribute) return p.unit.empty() ? std::string(dimensionless) : std::string(p.unit);
  throw std::logic_error("parameter record: no parameter is recorded as " + std::string(attribute));
}
}  // namespace

void write_parameter_record(H5::Group& g, Stage stage, const Workflow& w) {
  for (const auto& [name, value] : stage_record(stage, w)) {
    const std::string n(name);
    const std::string unit = unit_of(name);
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::int64_t> || std::is_same_v<V, double>)
            set_attr(g, n, v, unit);
          else if constexpr (std::is_same_v<V, std::string>)
            set_attr(g, n, v);
          else if constexpr (std::is_same_v<V, bool>)
            set_attr(g, n, std::int64_t{v}, dimensionless);
          else if constexpr (std::is_same_v<V, std::vector<double>>)
            write_matrix(g, n, v, v.size(), 1, unit);
          else
            throw std::logic_error("parameter record: " + n + " has no file representation");
        },
        value);
  }
}

void read_parameter_record(const H5::Group& g, Stage stage, Workflow& w,
                           std::initializer_list<std::string_view> required) {
  for (const ParameterSpec& p : parameters()) {
    if (p.stage != stage) continue;
    const std::string n(p.attribute);
    const ParameterValue current = p.get(w);
    const bool list = std::holds_alternative<std::vector<double>>(current);
    if (!(list ? g.nameExists(n) : has_attr(g, n))) {
      if (std::find(required.begin(), required.end(), p.attribute) != required.end())
        throw FileError(where(g) + ": missing parameter '" + n + "'");
      continue;
    }
    if (list) {
      p.set(w, read_matrix(g, n, 1, nullptr));
      continue;
    }
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::int64_t>)
            p.set(w, get_int(g, n));
          else if constexpr (std::is_same_v<V, double>)
            p.set(w, get_double(g, n));
          else if constexpr (std::is_same_v<V, bool>)
            p.set(w, get_int(g, n) != 0);
          else if constexpr (std::is_same_v<V, std::string>)
            p.set(w, get_string(g, n));
        },
        current);
  }
}

}  // namespace gp::io
