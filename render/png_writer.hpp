#pragma once
// 8-bit PNG output with tEXt metadata (workflow name, parameters), written atomically
// (atomic_file.hpp): a reader never sees a half-written figure and a crash leaves the previous
// file intact.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "render/image.hpp"

namespace gp::render {

// tEXt chunks: Latin-1 key of 1 to 79 characters, any value (stored uncompressed).
using PngText = std::vector<std::pair<std::string, std::string>>;

enum class PngChannels {
  rgba,  // colour type RGBA, 4 bytes per pixel
  rgb,   // colour type RGB: the alpha channel is dropped
};

// Throws RenderError on an empty image, an invalid key, or any I/O or libpng failure
// (the temporary file is removed then).
void write_png(const std::filesystem::path& path, const ImageRGBA& image,
               const PngText& text = {}, PngChannels channels = PngChannels::rgba);

}  // namespace gp::render
