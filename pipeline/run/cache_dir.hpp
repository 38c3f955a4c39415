#pragma once
// Where `greenpack run` keeps its stage cache unless --cache says otherwise: one cache per
// user, shared by every workflow and output folder (stage files are named by the hash of every
// parameter that determines them, so sharing is safe), and never inside or beside the output
// folder the user named.
#include <filesystem>

namespace gp {

inline constexpr const char* default_cache_rule =
    "default: $XDG_CACHE_HOME/greenpack, else $HOME/.cache/greenpack, else ./.greenpack-cache";

// The XDG base-directory rule: $XDG_CACHE_HOME/greenpack if XDG_CACHE_HOME is an absolute path,
// else $HOME/.cache/greenpack if HOME is set, else .greenpack-cache in the working directory.
std::filesystem::path default_cache_dir();

}  // namespace gp
