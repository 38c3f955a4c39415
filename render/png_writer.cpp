#include "render/png_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "render/atomic_file.hpp"
#include "render/render_error.hpp"

namespace gp::render {
namespace {

void check_key(const std::string& key) {
  if (key.empty() || key.size() > 79) {
    throw RenderError("write_png: tEXt key must have 1 to 79 characters, got \"" + key + "\"");
  }
}

struct WriteStructs {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, &info); }
};

// libpng reports errors by longjmp: everything with a destructor (rows, chunks, structs) is
// made by the caller, so the jump back to this setjmp skips none. Returns false on error.
bool encode(WriteStructs& s, std::FILE* file, const ImageRGBA& image, PngChannels channels,
            std::vector<png_text>& chunks, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_init_io(s.png, file);
  png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               channels == PngChannels::rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!chunks.empty()) png_set_text(s.png, s.info, chunks.data(), static_cast<int>(chunks.size()));
  png_write_info(s.png, s.info);
  if (channels == PngChannels::rgb) png_set_filler(s.png, 0, PNG_FILLER_AFTER);  // strip alpha
  png_write_image(s.png, rows.data());
  png_write_end(s.png, nullptr);
  return true;
}

bool encode_file(std::FILE* file, const ImageRGBA& image, const PngText& text,
                 PngChannels channels) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.at(0, y));
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(text[i].first.c_str());
    chunks[i].text = const_cast<char*>(text[i].second.c_str());
    chunks[i].text_length = text[i].second.size();
  }
  WriteStructs s;
  return s.info != nullptr && encode(s, file, image, channels, chunks, rows);
}

}  // namespace

void write_png(const std::filesystem::path& path, const ImageRGBA& image, const PngText& text,
               PngChannels channels) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError("write_png: image is empty or its pixel buffer has the wrong size");
  }
  for (const auto& [key, value] : text) check_key(key);

  write_file_atomically(path, "write_png",
                        [&](std::FILE* file) { return encode_file(file, image, text, channels); });
}

}  // namespace gp::render
