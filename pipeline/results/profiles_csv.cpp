#include "results/profiles_csv.hpp"

#include <cmath>

#include "kernels/core/format.hpp"

namespace gp {
namespace {

// NaN (or a missing error) is an empty field: "nan" is no number a spreadsheet reads.
std::string csv_number(double v) { return std::isnan(v) ? std::string() : shortest_number(v); }

}  // namespace

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string profiles_csv(const EnsembleResults& results) {
  std::string s(profiles_csv_header);
  s += '\n';
  for (const ConfigSummary& c : results.configs)
    for (const ResponseSummary& r : c.responses)
      for (const DepthSummary& d : r.depths)
        for (const auto& [kind, p] : {std::pair{"cut", &d.cut}, std::pair{"radial", &d.radial}})
          for (std::size_t i = 0; i < p->x.size(); ++i) {
            s += csv_field(c.name) + ',' + csv_field(r.method) + ',' + csv_number(r.delta_d) + ',' + kind + ',' +
                 csv_number(d.depth) + ',' + csv_number(p->x[i]) + ',' + csv_number(p->value[i]) + ',' +
                 (i < p->error.size() ? csv_number(p->error[i]) : std::string()) + '\n';
          }
  return s;
}

}  // namespace gp
