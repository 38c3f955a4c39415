#include "render/sphere_scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/gl_program.hpp"
#include "render/render_error.hpp"

namespace gp::render {
namespace {

// Level 5 (20480 triangles) keeps the outline within 0.5 px up to ~ 1800 px radius.
constexpr int kMaxLevel = 5;

// GLSL 3.30 so that the 3.3 fallback context runs the same shaders.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 unit_position;    // icosphere vertex = outward normal
layout(location = 1) in vec4 centre_radius;    // per instance
layout(location = 2) in vec4 colour;           // per instance, normalised bytes
uniform mat4 view;
uniform mat4 projection;
out vec3 view_normal;
out vec3 view_position;
flat out vec3 base_colour;
void main() {
  vec4 p = view * vec4(centre_radius.xyz + centre_radius.w * unit_position, 1.0);
  view_position = p.xyz;
  view_normal = mat3(view) * unit_position;
  base_colour = colour.rgb;
  gl_Position = projection * p;
}
)";

// Blinn-Phong with a head-on fill so that the unlit side stays readable in print.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 view_normal;
in vec3 view_position;
flat in vec3 base_colour;
uniform vec3 light_direction;
uniform bool perspective;
out vec4 fragment;
void main() {
  vec3 n = normalize(view_normal);
  vec3 to_eye = perspective ? normalize(-view_position) : vec3(0.0, 0.0, 1.0);
  float diffuse = max(dot(n, light_direction), 0.0);
  float fill = max(dot(n, to_eye), 0.0);
  float specular = pow(max(dot(n, normalize(light_direction + to_eye)), 0.0), 48.0);
  vec3 c = base_colour * (0.25 + 0.55 * diffuse + 0.25 * fill) + vec3(0.25 * specular);
  fragment = vec4(min(c, vec3(1.0)), 1.0);
}
)";

struct Instance {
  float centre_radius[4];
  std::uint8_t colour[4];
};

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

SphereRenderer::SphereRenderer(OffscreenContext& context)
    : context_(context), meshes_(make_icospheres(kMaxLevel)) {
  context_.make_current();
  const GlFunctions& gl = context_.gl();
  program_ = link_program(gl, kVertexShader, kFragmentShader);
  gl.GenVertexArrays(1, &vao_);
  gl.BindVertexArray(vao_);
  gl.GenBuffers(1, &mesh_vbo_);
  gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes_.vertices.size() * sizeof(float)),
               meshes_.vertices.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  gl.GenBuffers(1, &mesh_ebo_);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ebo_);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(meshes_.indices.size() * sizeof(std::uint32_t)),
               meshes_.indices.data(), GL_STATIC_DRAW);
  gl.GenBuffers(1, &instance_vbo_);
  gl.EnableVertexAttribArray(1);
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribDivisor(1, 1);
  gl.VertexAttribDivisor(2, 1);
  gl.BindVertexArray(0);
  if (gl.GetError() != GL_NO_ERROR) throw RenderError("SphereRenderer: GL setup failed");
}

SphereRenderer::~SphereRenderer() {
  context_.make_current();
  const GlFunctions& gl = context_.gl();
  gl.DeleteBuffers(1, &instance_vbo_);
  gl.DeleteBuffers(1, &mesh_ebo_);
  gl.DeleteBuffers(1, &mesh_vbo_);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteProgram(program_);
}

SceneStats SphereRenderer::draw(std::span<const Sphere> spheres, const Camera& camera,
                                const SceneOptions& options) {
  const CameraTransform transform(camera, context_.width(), context_.height());
  for (const Sphere& s : spheres) {
    if (!(s.radius > 0.0) || !std::isfinite(s.radius)) {
      throw RenderError("SphereRenderer::draw: sphere radius must be positive and finite, got " +
                        std::to_string(s.radius));
    }
  }

  // Level of detail per sphere, from its projected radius at its nearest depth.
  std::vector<int> level(spheres.size());
  std::vector<CullSphere> cull_input;
  std::vector<std::size_t> cull_index;  // sphere of each cull input: those drawn on top are never culled
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Eigen::Vector3d c = transform.to_view(spheres[i].centre);
    const double depth = std::max(-c.z() - spheres[i].radius, transform.near_plane());
    const double radius_px = spheres[i].radius * transform.pixels_per_unit(depth);
    int k = 0;
    while (k < kMaxLevel &&
           radius_px * (1.0 - meshes_.levels[k].inradius) > options.max_silhouette_error_px) {
      ++k;
    }
    level[i] = k;
    // The inradius is shrunk by a float-rounding allowance: the GPU builds the mesh in float.
    if (spheres[i].on_top) continue;
    cull_input.push_back({spheres[i].centre, spheres[i].radius,
                          spheres[i].radius * meshes_.levels[k].inradius * (1.0 - 1e-5)});
    cull_index.push_back(i);
  }

  SceneStats stats;
  std::vector<std::uint8_t> visible(spheres.size(), 1);
  if (options.cull) {
    const CullResult culled = cull_spheres(cull_input, transform, options.culling);
    for (std::size_t c = 0; c < cull_index.size(); ++c) visible[cull_index[c]] = culled.visible[c];
    stats.culled_frustum = culled.culled_frustum;
    stats.culled_occluded = culled.culled_occluded;
  }

  // Instances grouped into passes (the depth-tested spheres, then those drawn on top) and
  // within a pass by level, input order kept within a level, so that drawing with and without
  // culling issues the surviving spheres in the same order.
  constexpr int kGroups = 2 * (kMaxLevel + 1);
  std::vector<Instance> instances;
  instances.reserve(spheres.size());
  std::vector<std::size_t> group_start(kGroups + 1, 0);
  for (int g = 0; g < kGroups; ++g) {
    group_start[g] = instances.size();
    const bool on_top = g > kMaxLevel;
    const int k = g % (kMaxLevel + 1);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const Sphere& s = spheres[i];
      if (level[i] != k || !visible[i] || s.on_top != on_top) continue;
      instances.push_back({{static_cast<float>(s.centre[0]), static_cast<float>(s.centre[1]),
                            static_cast<float>(s.centre[2]), static_cast<float>(s.radius)},
                           {s.colour.r, s.colour.g, s.colour.b, 255}});
    }
  }
  group_start[kGroups] = instances.size();
  stats.drawn = instances.size();

  context_.make_current();
  const GlFunctions& gl = context_.gl();
  gl.Viewport(0, 0, context_.width(), context_.height());
  gl.ClearColor(options.background.r / 255.0f, options.background.g / 255.0f,
                options.background.b / 255.0f, 1.0f);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  gl.FrontFace(GL_CCW);
  if (instances.empty()) return stats;

  gl.UseProgram(program_);
  const Eigen::Matrix4f view = to_float(transform.view());
  const Eigen::Matrix4f projection = to_float(transform.projection());
  gl.UniformMatrix4fv(gl.GetUniformLocation(program_, "view"), 1, GL_FALSE, view.data());
  gl.UniformMatrix4fv(gl.GetUniformLocation(program_, "projection"), 1, GL_FALSE,
                      projection.data());
  const Eigen::Vector3f light =
      Eigen::Vector3d(options.light_direction[0], options.light_direction[1],
                      options.light_direction[2])
          .normalized()
          .cast<float>();
  gl.Uniform3fv(gl.GetUniformLocation(program_, "light_direction"), 1, light.data());
  gl.Uniform1i(gl.GetUniformLocation(program_, "perspective"), transform.perspective() ? 1 : 0);

  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
                instances.data(), GL_STREAM_DRAW);
  bool on_top_started = false;
  for (int g = 0; g < kGroups; ++g) {
    const std::size_t first = group_start[g], count = group_start[g + 1] - first;
    if (count == 0) continue;
    // The on-top pass starts on a cleared depth buffer: its spheres hide everything drawn
    // before and still hide each other correctly.
    if (g > kMaxLevel && !on_top_started) {
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      on_top_started = true;
    }
    // GL 3.3 has no base-instance draw, so the instance attributes are re-pointed per group.
    const auto offset = reinterpret_cast<const void*>(first * sizeof(Instance));
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), offset);
    gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Instance),
                           static_cast<const char*>(offset) + offsetof(Instance, colour));
    const IcosphereLevel& mesh = meshes_.levels[g % (kMaxLevel + 1)];
    gl.DrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(mesh.index_count),
                             GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(mesh.first_index * sizeof(std::uint32_t)),
                             static_cast<GLsizei>(count));
  }
  gl.BindVertexArray(0);
  if (gl.GetError() != GL_NO_ERROR) throw RenderError("SphereRenderer::draw: GL error");
  return stats;
}

}  // namespace gp::render
