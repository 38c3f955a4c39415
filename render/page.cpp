#include "render/page.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include "render/atomic_file.hpp"
#include "render/render_error.hpp"

namespace gp::render {
namespace {

// PLplot's current-stream selection and its abort handler are process-global.
std::mutex g_plplot_mutex;
std::string g_plplot_abort;  // the first abort message while a page is drawn

void record_abort(PLCHAR_VECTOR message) {
  if (g_plplot_abort.empty()) g_plplot_abort = message ? message : "(no message)";
}

std::string value_of(const PngText& text, const std::string& key) {
  for (const auto& [k, v] : text)
    if (k == key) return v;
  return {};
}

// PLplot's text through pango is laid out at pango-cairo's default resolution of 96 units per
// inch, not 72: a font of PLplot height h comes out 96/72 times larger in cairo units (points
// here). set_font_size divides this back out (test: Page.FontSizeIsThePointSizeAsked).
constexpr double kPangoScale = 96.0 / 72.0;

// The page in whole points, as PLplot's plspage takes it; the surfaces use the same size.
struct Points {
  int w, h;
};
Points points_of(PageSize size) {
  return {static_cast<int>(std::lround(size.width_mm / kMmPerPoint)),
          static_cast<int>(std::lround(size.height_mm / kMmPerPoint))};
}

// One PLplot stream on a cairo context for the duration of a draw.
class Stream {
 public:
  Stream(PageSize size, cairo_t* cairo) {
    plgstrm(&previous_);
    plmkstrm(&stream_);
    plsdev("extcairo");
    // Images (plimagefr) as one vector rectangle per cell: the rasterised alternative is made
    // at 72 dpi whatever the surface, which blurs PNGs and coarsens PDFs.
    plsetopt("drvopt", "rasterize_image=0");
    const Points p = points_of(size);
    plspage(0.0, 0.0, p.w, p.h, 0, 0);
    plscolbg(255, 255, 255);
    plinit();
    pl_cmd(PLESC_DEVINIT, cairo);
    pladv(0);
  }
  ~Stream() {
    plend1();
    plsstrm(previous_);
  }
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;

 private:
  PLINT previous_ = 0, stream_ = 0;
};

// Draws on the context under the PLplot lock; RenderError when PLplot aborted.
void draw_with_plplot(PageSize size, cairo_t* cairo, const std::function<void(Page&)>& draw) {
  cairo_set_source_rgb(cairo, 1, 1, 1);
  cairo_paint(cairo);
  const std::lock_guard<std::mutex> lock(g_plplot_mutex);
  g_plplot_abort.clear();
  plsabort(record_abort);
  {
    Stream stream(size, cairo);
    Page page(size, cairo);
    draw(page);
  }
  plsabort(nullptr);
  if (!g_plplot_abort.empty()) throw RenderError("write_page: PLplot aborted: " + g_plplot_abort);
}

ImageRGBA to_image(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  ImageRGBA image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // CAIRO_FORMAT_ARGB32: one native-endian 32-bit word, premultiplied alpha.
      std::uint32_t word = 0;
      std::memcpy(&word, data + static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x), 4);
      const unsigned a = word >> 24;
      const auto channel = [a](unsigned premultiplied) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255u, (premultiplied * 255 + a / 2) / a));
      };
      std::uint8_t* p = image.at(x, y);
      p[0] = channel((word >> 16) & 0xff);
      p[1] = channel((word >> 8) & 0xff);
      p[2] = channel(word & 0xff);
      p[3] = static_cast<std::uint8_t>(a);
    }
  return image;
}

// Owners of cairo objects: a throw while drawing releases them.
using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using CairoPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void write_png_page(const std::filesystem::path& path, const PageOutput& out, PageSize size,
                    const std::function<void(Page&)>& draw) {
  const Points p = points_of(size);
  const double scale = out.png_dpi / 72.0;
  const int w = static_cast<int>(std::lround(p.w * scale)), h = static_cast<int>(std::lround(p.h * scale));
  const SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
  const CairoPtr cairo(cairo_create(surface.get()), cairo_destroy);
  cairo_scale(cairo.get(), static_cast<double>(w) / p.w, static_cast<double>(h) / p.h);
  draw_with_plplot(size, cairo.get(), draw);
  const cairo_status_t status = cairo_status(cairo.get());
  if (status != CAIRO_STATUS_SUCCESS)
    throw RenderError("write_page: cairo failed drawing " + path.string() + ": " + cairo_status_to_string(status));
  write_png(path, to_image(surface.get()), out.text, PngChannels::rgb);
}

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  return std::fwrite(data, 1, length, static_cast<std::FILE*>(closure)) == length ? CAIRO_STATUS_SUCCESS
                                                                                  : CAIRO_STATUS_WRITE_ERROR;
}

void write_vector_page(const std::filesystem::path& path, Format format, const PageOutput& out, PageSize size,
                       const std::function<void(Page&)>& draw) {
  const Points p = points_of(size);
  const double w = p.w, h = p.h;
  write_file_atomically(path, "write_page", [&](std::FILE* file) {
    const SurfacePtr surface(format == Format::pdf ? cairo_pdf_surface_create_for_stream(write_to_file, file, w, h)
                                                   : cairo_svg_surface_create_for_stream(write_to_file, file, w, h),
                             cairo_surface_destroy);
    if (format == Format::pdf) {
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, value_of(out.text, "figure").c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_SUBJECT,
                                     value_of(out.text, "parameters").c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, value_of(out.text, "Software").c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_KEYWORDS, value_of(out.text, "workflow").c_str());
    }
    cairo_status_t status;
    {
      const CairoPtr cairo(cairo_create(surface.get()), cairo_destroy);
      draw_with_plplot(size, cairo.get(), draw);
      status = cairo_status(cairo.get());
    }
    cairo_surface_finish(surface.get());  // flushes the document through write_to_file
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface.get());
    return status == CAIRO_STATUS_SUCCESS;
  });
}

}  // namespace

std::string extension(Format format) {
  switch (format) {
    case Format::png: return "png";
    case Format::pdf: return "pdf";
    case Format::svg: return "svg";
  }
  return "?";
}

std::vector<Format> parse_formats(std::string_view list) {
  std::vector<Format> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view item = list.substr(start, comma - start);
    Format f;
    if (item == "png") f = Format::png;
    else if (item == "pdf") f = Format::pdf;
    else if (item == "svg") f = Format::svg;
    else throw RenderError("unknown format '" + std::string(item) + "' in '" + std::string(list) + "'; choose from png, pdf, svg");
    for (Format g : out)
      if (g == f) throw RenderError("format '" + std::string(item) + "' is listed twice in '" + std::string(list) + "'");
    out.push_back(f);
    start = comma + 1;
  }
  return out;
}

void Page::viewport(const RectMm& r) const {
  plvpor(r.x / size_.width_mm, r.right() / size_.width_mm, 1.0 - r.bottom() / size_.height_mm,
         1.0 - r.y / size_.height_mm);
}

void Page::page_window() const {
  viewport({0, 0, size_.width_mm, size_.height_mm});
  plwind(0, size_.width_mm, 0, size_.height_mm);
}

void Page::paint_image(const RectMm& where, const ImageRGBA& image) const {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      const std::uint32_t word = 0xff000000u | (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
      std::memcpy(data + static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x), &word, 4);
    }
  cairo_surface_mark_dirty(surface);
  const Points pts = points_of(size_);
  cairo_save(cairo_);
  // PLplot flipped the context to y upwards (x, y) -> (x, H - y); the same flip undoes it.
  cairo_matrix_t flip;
  cairo_matrix_init(&flip, 1, 0, 0, -1, 0, pts.h);
  cairo_transform(cairo_, &flip);
  const double sx = static_cast<double>(pts.w) / size_.width_mm, sy = static_cast<double>(pts.h) / size_.height_mm;
  cairo_translate(cairo_, where.x * sx, where.y * sy);
  cairo_scale(cairo_, where.w * sx / image.width, where.h * sy / image.height);
  cairo_set_source_surface(cairo_, surface, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cairo_), CAIRO_FILTER_GOOD);
  cairo_paint(cairo_);
  cairo_restore(cairo_);
  cairo_surface_destroy(surface);
}

void set_font_size(double points) { plschr(points * kMmPerPoint / kPangoScale, 1.0); }

std::vector<std::filesystem::path> write_page(const PageOutput& output, PageSize size,
                                              const std::function<void(Page&)>& draw) {
  if (!(size.width_mm > 0 && size.height_mm > 0 && size.width_mm < 2000 && size.height_mm < 2000))
    throw RenderError("write_page: page size " + std::to_string(size.width_mm) + " x " +
                      std::to_string(size.height_mm) + " mm is not in (0, 2000) mm");
  if (!(output.png_dpi >= 50 && output.png_dpi <= 2400))
    throw RenderError("write_page: png_dpi " + std::to_string(output.png_dpi) + " is not in [50, 2400]");
  if (output.formats.empty()) throw RenderError("write_page: no output format for " + output.stem.string());
  std::vector<std::filesystem::path> written;
  for (Format f : output.formats) {
    std::filesystem::path path = output.stem;
    path += '.';
    path += extension(f);
    if (f == Format::png) write_png_page(path, output, size, draw);
    else write_vector_page(path, f, output, size, draw);
    written.push_back(path);
  }
  return written;
}

}  // namespace gp::render
