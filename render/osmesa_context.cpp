#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <string>
#include <vector>

#include "render/render_error.hpp"

namespace gp::render::detail {
namespace {

OSMesaContext create_core_context(int major, int minor) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         minor,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

void* osmesa_lookup(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

// OSMesa renders into client memory that we own; its default framebuffer is the target.
class OsmesaContext final : public OffscreenContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
    context_ = create_core_context(4, 5);
    if (context_ == nullptr) context_ = create_core_context(3, 3);
    if (context_ == nullptr) {
      throw RenderError(
          "create_offscreen_context: OSMesa could not create a GL 4.5 or 3.3 core-profile "
          "context (is libosmesa6 from Mesa installed?)");
    }
    try {
      make_current();
      gl_ = load_gl_functions(osmesa_lookup, "OSMesa");
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GlBackend backend() const override { return GlBackend::osmesa; }
  const GlFunctions& gl() const override { return gl_; }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw RenderError("create_offscreen_context: OSMesa cannot bind a " +
                        std::to_string(width_) + " x " + std::to_string(height_) +
                        " framebuffer (larger than OSMESA_MAX_WIDTH/HEIGHT?)");
    }
  }

  ImageRGBA read_pixels() override {
    make_current();
    gl_.Finish();
    // OSMesa stores row 0 at the bottom (OSMESA_Y_UP); PNG order is top row first.
    ImageRGBA image(width_, height_);
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
      std::copy_n(buffer_.data() + (height_ - 1 - y) * row, row, image.pixels.data() + y * row);
    }
    return image;
  }

 private:
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
  GlFunctions gl_;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace gp::render::detail
