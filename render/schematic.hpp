#pragma once
// The paper's Fig. 1: the periodic cube of spheres drawn at reduced size, two planes of
// full-size spheres (dark gray: the plane through the source containing the depth axis z, i.e.
// parallel to the transmission direction; light gray: the plane perpendicular to it at depth
// h below the source, z = z_s - h, the -z face map of PROTOCOL "Stress"), and the source,
// enlarged and drawn on top of everything so that it is never hidden. The camera looks from
// above, so the light gray plane is a floor under the source (the paper's picture of a face on
// a solid floor).
//
// Two steps: render_schematic draws the spheres (GL, offscreen); draw_schematic puts that image
// on a page and annotates it with PLplot: the cube's edges, h as a dimension line from the
// source down to the light gray plane, L along a cube edge, an x, y, z axes triad and a key.
#include <cstddef>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/page.hpp"
#include "render/sphere_scene.hpp"

namespace gp::render {

struct SchematicInput {
  double box_side = 0.0;          // L, d
  std::vector<double> positions;  // x0 y0 z0 x1 y1 z1 ..., each in [0, L), d
  std::vector<double> diameters;  // one per particle, d
  std::size_t source = 0;         // index of the perturbed particle
  double depth = 0.0;             // h: the light gray plane is centred on z = z_s - h (periodic)
  double plane_thickness = 1.0;   // both planes hold the centres within +-thickness/2, d
  double reduced_scale = 0.2;     // radius factor for particles outside the planes
  double source_scale = 1.5;      // radius factor of the source
  int width = 1600;               // pixels of the rendered image
  int height = 1600;
  Projection projection = Projection::perspective;
  Vec3 view_from{1.0, -1.7, 0.9};  // direction from the cube centre towards the eye
  bool cull = true;
  unsigned thread_budget = 0;  // rasteriser threads, see create_offscreen_context
  GlBackend backend = default_gl_backend();
};

struct SchematicColours {
  static constexpr Rgb parallel_plane{85, 85, 85};          // dark gray
  static constexpr Rgb perpendicular_plane{200, 200, 200};  // light gray
  static constexpr Rgb source{215, 25, 28};
  static constexpr Rgb other{150, 175, 215};  // pale blue: the background of the picture
};

struct SchematicImage {
  ImageRGBA image;
  SceneStats stats;
  Camera camera;  // the view the image was drawn with, for the annotations
};

// The spheres of the schematic (exposed for tests and benchmarks): the source enlarged, red
// and on top; a particle in both planes is light gray (the perpendicular plane wins).
// Throws RenderError for inconsistent input (sizes, L <= 0, source out of range, a position
// outside [0, L), a non-positive diameter, thickness or scale, h outside [0, L/2]).
std::vector<Sphere> schematic_spheres(const SchematicInput& input);

// Renders the spheres.
SchematicImage render_schematic(const SchematicInput& input);

struct SchematicLabels {
  std::string depth = "h";                     // next to the h dimension line
  std::string side = "L";                      // next to the L dimension line
  double font_pt = 8.0;
};

// Where the annotations land on the page (mm), for tests: the source's projection and the end
// of the h line on the light gray plane.
struct SchematicMarks {
  double source_x = 0, source_y = 0;
  double floor_x = 0, floor_y = 0;
};

// The key to the colours (source, the two planes) in one or two lines across `where`.
void draw_schematic_key(const Page& page, const RectMm& where, double font_pt);
// The height draw_schematic_key needs for a width.
double schematic_key_height(double width_mm, double font_pt);

// The image in `where` (square, like the image) and its annotations.
SchematicMarks draw_schematic(const Page& page, const RectMm& where, const SchematicInput& input,
                              const SchematicImage& image, const SchematicLabels& labels);

}  // namespace gp::render
