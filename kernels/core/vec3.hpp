#pragma once
// Small fixed-size 3-vector used inside kernels. Positions, forces and displacements of a
// packing are stored flat (x0, y0, z0, x1, ...) in std::vector<double>; Vec3 is the value type
// a kernel works with for one particle or one bond.
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

namespace gp {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  constexpr double& operator[](std::size_t a) { return a == 0 ? x : (a == 1 ? y : z); }
  constexpr double operator[](std::size_t a) const { return a == 0 ? x : (a == 1 ? y : z); }
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
};

constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return a *= s; }
constexpr Vec3 operator*(Vec3 a, double s) { return a *= s; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Read and write particle i of a flat 3N array.
inline Vec3 load3(std::span<const double> v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
inline void store3(std::span<double> v, std::size_t i, const Vec3& a) {
  v[3 * i] = a.x; v[3 * i + 1] = a.y; v[3 * i + 2] = a.z;
}

}  // namespace gp
