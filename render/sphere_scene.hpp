#pragma once
// Instanced sphere rendering into an OffscreenContext: one icosphere mesh per level of detail,
// each sphere an instance (centre, radius, colour), drawn with GL 3.3 core shaders, after CPU
// culling (culling.hpp) that never removes a visible sphere.
#include <cstddef>
#include <span>

#include "render/camera.hpp"
#include "render/culling.hpp"
#include "render/icosphere.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"

namespace gp::render {

struct Sphere {
  Vec3 centre;  // world, d
  double radius;  // d
  Rgb colour;
  bool on_top = false;  // drawn after the others over whatever is in front of it (never culled)
};

struct SceneOptions {
  Rgb background = kWhite;
  bool cull = true;          // frustum and occlusion culling (off: draw every sphere)
  CullOptions culling;       // used when cull is true
  // Level of detail: the coarsest icosphere whose silhouette lies within this many pixels
  // of the true sphere's outline at its projected size.
  double max_silhouette_error_px = 0.5;
  Vec3 light_direction{-0.4, 0.6, 1.0};  // view space, towards the light
};

struct SceneStats {
  std::size_t drawn = 0;
  std::size_t culled_frustum = 0;
  std::size_t culled_occluded = 0;
  std::size_t culled() const { return culled_frustum + culled_occluded; }
};

class SphereRenderer {
 public:
  // Makes the context current, compiles the shaders and uploads the meshes; the context must
  // outlive the renderer.
  explicit SphereRenderer(OffscreenContext& context);
  ~SphereRenderer();
  SphereRenderer(const SphereRenderer&) = delete;
  SphereRenderer& operator=(const SphereRenderer&) = delete;

  // Clears to the background and draws the spheres; read the result with
  // context.read_pixels(). Throws RenderError for a bad camera or a non-positive radius.
  SceneStats draw(std::span<const Sphere> spheres, const Camera& camera,
                  const SceneOptions& options = {});

 private:
  OffscreenContext& context_;
  Icospheres meshes_;
  unsigned program_ = 0, vao_ = 0, mesh_vbo_ = 0, mesh_ebo_ = 0, instance_vbo_ = 0;
};

}  // namespace gp::render
