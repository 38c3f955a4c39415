#pragma once
// The paper's Table 1 (mean coordination number z of each configuration, five realisations each)
// as data, and our own table built from per-realisation contact statistics
// (docs/protocol.md, "Packings", step 4) for comparison with it.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/ensemble.hpp"

namespace gp::analysis {

struct PaperCoordination {
  std::string_view config;  // "FCC", "C2", ..., "C12" (Ci removes 500 i lattice sites)
  double z;                 // mean contacts per particle
};

inline constexpr std::array<PaperCoordination, 7> paper_table1{{
    {"FCC", 12.0},
    {"C2", 11.85},
    {"C4", 11.71},
    {"C6", 11.22},
    {"C8", 10.68},
    {"C10", 10.29},
    {"C12", 8.92},
}};

// The paper's z for a configuration, NaN when Table 1 has no entry (e.g. "C3").
double paper_z(std::string_view config);

struct RealisationContacts {
  double z = 0.0;     // 2 N_c / N
  double z_nr = 0.0;  // 2 N_c' / (N - N_r), over non-rattlers
  double f_av = 0.0;  // mean contact force, k d
};

struct ConfigContacts {
  std::string config;
  std::vector<RealisationContacts> realisations;
};

struct CoordinationRow {
  std::string config;
  std::size_t n = 0;  // realisations
  Estimate z;
  Estimate z_nr;
  Estimate f_av;
  double paper_z = 0.0;  // NaN when the paper has none
};

// One row per configuration, in the given order; ensemble statistics follow ensemble.hpp (a
// single realisation has no error). Throws AnalysisError for a configuration with no
// realisations.
std::vector<CoordinationRow> coordination_table(const std::vector<ConfigContacts>& configs);

// A Markdown table: config | n | z | z_nr | f_av | z (paper). Means with "± error" when there is
// one; z and z_nr to 3 decimals, f_av to 3 significant digits, paper z to 2 decimals, "-" when
// the paper has none.
std::string to_markdown(const std::vector<CoordinationRow>& rows);

}  // namespace gp::analysis
