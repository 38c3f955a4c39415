#include "io/parameter_record.hpp"

#include <algorithm>
#include <type_traits>

#include "io/hdf5_file.hpp"

namespace gp::io {

void write_parameter_record(H5::Group& g, Stage stage, const Workflow& w) {
  for (const auto& [name, value] : stage_record(stage, w)) {
    const std::string n(name);
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::int64_t> || std::is_same_v<V, double> || std::is_same_v<V, std::string>)
            set_attr(g, n, v);
          else if constexpr (std::is_same_v<V, bool>)
            set_attr(g, n, std::int64_t{v});
          else if constexpr (std::is_same_v<V, std::vector<double>>)
            write_matrix(g, n, v, v.size(), 1);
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
