#pragma once
// Cache keys: a stage's result is stored under a key derived from every parameter that
// determines it, so a rerun or another workflow with the same parameters reuses it. "Every"
// by construction: the key text lists each parameter the table (workflow/parameters.hpp)
// declares for the stage, built-in solver settings included. The key is a 64-bit FNV-1a hash
// of that canonical text (doubles in hexadecimal, so no rounding).
#include <cstdint>
#include <string>

#include "stages/response_stage.hpp"

namespace gp {

struct StageKey {
  std::string text;   // canonical parameters, e.g. "packing/3 cells=16 phi=0x1.7be76c8b43958p-1 ..."
  std::string hash;   // 16 hex digits of FNV-1a(text)
};

StageKey packing_key(const PackingSpec& spec);
// Depends on the packing's key and every response parameter.
StageKey response_key(const StageKey& packing, const ResponseSpec& spec);

}  // namespace gp
