#pragma once
// 64-bit FNV-1a, the hash of the cache keys (run/stage_keys.hpp) and of a packing file's bytes
// (io/import_workflow_packing.hpp). Not cryptographic: it tells apart inputs, it does not
// defend against forged ones. Fed in pieces, it gives the same value as fed at once.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gp::io {

class Fnv1aHash {
 public:
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      value_ ^= c;
      value_ *= 1099511628211ULL;
    }
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ULL;  // the 64-bit offset basis
};

}  // namespace gp::io
