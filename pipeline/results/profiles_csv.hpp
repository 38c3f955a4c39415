#pragma once
// profiles.csv of `greenpack run`: every ensemble-mean profile of a run, one row per point
// (docs/FORMAT.md, "profiles.csv"; column spec docs/schema/profiles.columns.json).
//
// Columns: config, method, delta_d (d), profile ("cut" | "radial"), depth (d), x (d), value and
// error (sigma h^2 / F, dimensionless). Fields are quoted as RFC 4180 asks (a field holding a
// comma, a double quote, CR or LF is enclosed in double quotes, its quotes doubled); lines end
// in LF. Numbers are the shortest decimal text that reads back to the same double
// (std::to_chars); an empty field is no number (no error estimate from one realisation, or NaN).
#include <string>
#include <string_view>

#include "results/ensemble_results.hpp"

namespace gp {

// The header line's fields, in order.
inline constexpr std::string_view profiles_csv_header = "config,method,delta_d,profile,depth,x,value,error";

std::string profiles_csv(const EnsembleResults& results);

// One CSV field as RFC 4180 writes it: as is, or quoted when it needs to be.
std::string csv_field(std::string_view text);

}  // namespace gp
