#include "render/schematic.hpp"

#include <plplot.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "render/axes.hpp"
#include "render/markers.hpp"
#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

// Minimum-image difference in a periodic box, in [-L/2, L/2).
double wrap(double dx, double side) { return dx - side * std::floor(dx / side + 0.5); }

void validate(const SchematicInput& in) {
  const std::size_t n = in.diameters.size();
  if (!(in.box_side > 0.0)) throw RenderError("render_schematic: box_side must be > 0");
  if (n == 0 || in.positions.size() != 3 * n) {
    throw RenderError("render_schematic: need 3 positions per diameter, got " +
                      std::to_string(in.positions.size()) + " positions for " +
                      std::to_string(n) + " diameters");
  }
  if (in.source >= n) throw RenderError("render_schematic: source index out of range");
  if (!(in.plane_thickness > 0.0) || !(in.reduced_scale > 0.0) || !(in.source_scale > 0.0)) {
    throw RenderError("render_schematic: plane_thickness, reduced_scale and source_scale must be > 0");
  }
  if (!(in.depth >= 0.0 && in.depth <= 0.5 * in.box_side))
    throw RenderError("render_schematic: depth h = " + std::to_string(in.depth) + " is not in [0, L/2]");
  for (double x : in.positions) {
    if (!(x >= 0.0 && x < in.box_side)) {
      throw RenderError("render_schematic: position " + std::to_string(x) +
                        " outside [0, L)");
    }
  }
  for (double d : in.diameters) {
    if (!(d > 0.0)) throw RenderError("render_schematic: diameters must be > 0");
  }
}

// Projects world points of the image's camera onto the page rectangle of the image.
class Projector {
 public:
  Projector(const SchematicImage& img, const RectMm& where)
      : transform_(img.camera, img.image.width, img.image.height), where_(where),
        width_(img.image.width), height_(img.image.height) {}
  // Page position (mm, y down).
  Eigen::Vector2d page(const Eigen::Vector3d& world) const {
    const Eigen::Vector2d px = transform_.view_to_pixel(transform_.to_view({world.x(), world.y(), world.z()}));
    return {where_.x + px.x() / width_ * where_.w, where_.y + px.y() / height_ * where_.h};
  }
  double view_depth(const Eigen::Vector3d& world) const {
    return -transform_.to_view({world.x(), world.y(), world.z()}).z();
  }
  const Eigen::Matrix3d rotation() const { return transform_.view().block<3, 3>(0, 0); }

 private:
  CameraTransform transform_;
  RectMm where_;
  double width_, height_;
};

// Drawing in page millimetres (y down) through the page window (y up).
struct PagePen {
  const Page& page;
  double H;
  explicit PagePen(const Page& p) : page(p), H(p.size().height_mm) { p.page_window(); }
  void line(Eigen::Vector2d a, Eigen::Vector2d b, double width_pt, Rgb colour, bool dashed = false) const {
    set_colour(colour);
    plwidth(width_pt);
    if (dashed) {
      PLINT mark = 1200, space = 900;
      plstyl(1, &mark, &space);
    }
    PLFLT x[2] = {a.x(), b.x()}, y[2] = {H - a.y(), H - b.y()};
    plline(2, x, y);
    plstyl(0, nullptr, nullptr);
  }
  // A filled arrowhead at `tip`, pointing away from `from`.
  void head(Eigen::Vector2d from, Eigen::Vector2d tip, double length_mm, Rgb colour) const {
    const Eigen::Vector2d d = (tip - from).normalized(), n{-d.y(), d.x()};
    const Eigen::Vector2d a = tip - length_mm * d + 0.35 * length_mm * n, b = tip - length_mm * d - 0.35 * length_mm * n;
    set_colour(colour);
    PLFLT x[3] = {tip.x(), a.x(), b.x()}, y[3] = {H - tip.y(), H - a.y(), H - b.y()};
    plfill(3, x, y);
  }
  // Text with its reference point (vertical centre) at `at`; just 0 = left, 0.5 = centred.
  // A halo of white under it keeps it legible over the spheres.
  void text(Eigen::Vector2d at, const std::string& s, double just, double points, bool halo = false) const {
    if (halo) {
      const double w = 1.08 * text_width_mm(s, points) + 1.0, h = 1.1 * text_height_mm(points);
      const double x0 = at.x() - just * w + (just == 0.0 ? -0.5 : 0.0);
      set_colour(kWhite);
      PLFLT xs[4] = {x0, x0 + w, x0 + w, x0}, ys[4] = {H - at.y() + 0.5 * h, H - at.y() + 0.5 * h,
                                                       H - at.y() - 0.5 * h, H - at.y() - 0.5 * h};
      plfill(4, xs, ys);
    }
    set_colour(kBlack);
    set_font_size(points);
    plptex(at.x(), H - at.y(), 1.0, 0.0, just, s.c_str());
  }
  void swatch(double x, double y, double size, Rgb colour) const {
    set_colour(colour);
    PLFLT xs[5] = {x, x + size, x + size, x, x}, ys[5] = {H - y, H - y, H - y - size, H - y - size, H - y};
    plfill(4, xs, ys);
    set_colour({90, 90, 90});
    plwidth(0.4);
    plline(5, xs, ys);
  }
};

void dimension(const PagePen& pen, Eigen::Vector2d a, Eigen::Vector2d b) {
  pen.line(a, b, 0.7, kBlack);
  pen.head(b, a, 1.6, kBlack);
  pen.head(a, b, 1.6, kBlack);
}

}  // namespace

std::vector<Sphere> schematic_spheres(const SchematicInput& in) {
  validate(in);
  const double side = in.box_side;
  const double* s = &in.positions[3 * in.source];
  std::vector<Sphere> spheres;
  spheres.reserve(in.diameters.size());
  for (std::size_t i = 0; i < in.diameters.size(); ++i) {
    const double* p = &in.positions[3 * i];
    const double radius = 0.5 * in.diameters[i];
    const bool perpendicular =
        std::abs(wrap(p[2] - s[2] + in.depth, side)) < 0.5 * in.plane_thickness;
    const bool parallel = std::abs(wrap(p[1] - s[1], side)) < 0.5 * in.plane_thickness;
    Sphere sphere{{p[0], p[1], p[2]}, radius, SchematicColours::other};
    if (i == in.source) {
      sphere.colour = SchematicColours::source;
      sphere.radius = in.source_scale * radius;
      sphere.on_top = true;
    } else if (perpendicular) {
      sphere.colour = SchematicColours::perpendicular_plane;
    } else if (parallel) {
      sphere.colour = SchematicColours::parallel_plane;
    } else {
      sphere.radius = in.reduced_scale * radius;
    }
    spheres.push_back(sphere);
  }
  return spheres;
}

SchematicImage render_schematic(const SchematicInput& in) {
  const std::vector<Sphere> spheres = schematic_spheres(in);
  SchematicImage out;
  out.camera = frame_cube(in.box_side, in.view_from, in.projection,
                          static_cast<double>(in.width) / std::max(in.height, 1));
  const std::unique_ptr<OffscreenContext> context =
      create_offscreen_context(in.backend, in.width, in.height, in.thread_budget);
  SphereRenderer renderer(*context);
  SceneOptions options;
  options.cull = in.cull;
  out.stats = renderer.draw(spheres, out.camera, options);
  out.image = context->read_pixels();
  return out;
}

namespace {

struct KeyItem {
  Rgb colour;
  const char* text;
};
const KeyItem kKey[3] = {{SchematicColours::source, "source (enlarged)"},
                         {SchematicColours::parallel_plane, "plane ∥ transmission"},
                         {SchematicColours::perpendicular_plane, "plane ⊥ transmission, at depth h"}};

double key_item_width(const KeyItem& item, double font_pt) {
  return text_height_mm(font_pt) + 1.0 + 1.08 * text_width_mm(item.text, font_pt) + 3.0;
}

}  // namespace

double schematic_key_height(double width_mm, double font_pt) {
  double line = 0;
  int lines = 1;
  for (const KeyItem& item : kKey) {
    const double w = key_item_width(item, font_pt);
    if (line > 0 && line + w > width_mm) {
      ++lines;
      line = 0;
    }
    line += w;
  }
  return lines * 1.6 * text_height_mm(font_pt);
}

void draw_schematic_key(const Page& page, const RectMm& where, double font_pt) {
  const PagePen pen(page);
  const double row = 1.6 * text_height_mm(font_pt), box = 0.8 * text_height_mm(font_pt);
  double x = where.x, y = where.y + 0.5 * row;
  for (const KeyItem& item : kKey) {
    const double w = key_item_width(item, font_pt);
    if (x > where.x && x + w > where.right()) {
      x = where.x;
      y += row;
    }
    pen.swatch(x, y - 0.5 * box, box, item.colour);
    pen.text({x + box + 1.0, y}, item.text, 0.0, font_pt);
    x += w;
  }
}

SchematicMarks draw_schematic(const Page& page, const RectMm& where, const SchematicInput& in,
                              const SchematicImage& img, const SchematicLabels& labels) {
  page.paint_image(where, img.image);
  const Projector proj(img, where);
  const PagePen pen(page);
  const double L = in.box_side;

  // The cube's edges; the three that meet at the corner farthest from the eye are hidden
  // behind the spheres and drawn dashed.
  std::array<Eigen::Vector3d, 8> corner;
  int far = 0;
  for (int k = 0; k < 8; ++k) {
    corner[k] = {k & 1 ? L : 0.0, k & 2 ? L : 0.0, k & 4 ? L : 0.0};
    if (proj.view_depth(corner[k]) > proj.view_depth(corner[far])) far = k;
  }
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4}) {
      const int b = a | bit;
      if (b == a) continue;
      const bool hidden = a == far || b == far;
      pen.line(proj.page(corner[a]), proj.page(corner[b]), 0.5, {70, 70, 70}, hidden);
    }

  // h: from the source down to the light gray plane.
  const Eigen::Vector3d s(in.positions[3 * in.source], in.positions[3 * in.source + 1],
                          in.positions[3 * in.source + 2]);
  const Eigen::Vector3d f = s - Eigen::Vector3d(0, 0, in.depth);
  SchematicMarks marks;
  const Eigen::Vector2d ps = proj.page(s), pf = proj.page(f);
  marks.source_x = ps.x();
  marks.source_y = ps.y();
  marks.floor_x = pf.x();
  marks.floor_y = pf.y();
  dimension(pen, ps, pf);
  pen.text(0.5 * (ps + pf) + Eigen::Vector2d(1.2, 0), labels.depth, 0.0, labels.font_pt, true);

  // L: along the bottom edge parallel to x that is nearest the eye, set off outwards.
  Eigen::Vector3d e0(0, 0, 0), e1(L, 0, 0);
  if (proj.view_depth(Eigen::Vector3d(L / 2, L, 0)) < proj.view_depth(Eigen::Vector3d(L / 2, 0, 0))) {
    e0 = {0, L, 0};
    e1 = {L, L, 0};
  }
  const Eigen::Vector2d a = proj.page(e0), b = proj.page(e1), centre = proj.page(Eigen::Vector3d(L / 2, L / 2, L / 2));
  Eigen::Vector2d out = 0.5 * (a + b) - centre;
  out = out.norm() > 0 ? out.normalized() : Eigen::Vector2d(0, 1);
  const double offset = 3.0;
  dimension(pen, a + offset * out, b + offset * out);
  pen.text(0.5 * (a + b) + (offset + 2.6) * out, labels.side, 0.5, labels.font_pt, true);

  // Axes triad in the upper-left corner, which the cube leaves empty from this view: the
  // world axes rotated into the view.
  const Eigen::Matrix3d R = proj.rotation();
  const Eigen::Vector2d origin(where.x + 0.08 * where.w, where.y + 0.16 * where.h);
  const char* names[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector2d d(R(0, axis), -R(1, axis));  // view y is up, the page's y down
    const Eigen::Vector2d tip = origin + 6.0 * d;
    pen.line(origin, tip, 0.7, kBlack);
    pen.head(origin, tip, 1.2, kBlack);
    const Eigen::Vector2d label_at = tip + 1.8 * (d.norm() > 1e-6 ? d.normalized() : Eigen::Vector2d(1, 0));
    pen.text(label_at, names[axis], 0.5, labels.font_pt);
  }
  return marks;
}

}  // namespace gp::render
