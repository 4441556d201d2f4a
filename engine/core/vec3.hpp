// A 3-vector with the handful of operations the DEM kernels need. Vec3 holds doubles; Vec3T<Lanes>
// holds one component of several contacts per register (core/lanes.hpp), so that the contact laws are
// written once for one contact and for a batch.
// Plain aggregate (no Eigen in the hot loops: it keeps the kernels inlinable and the layout explicit).
#pragma once

#include <cmath>
#include <type_traits>

namespace dem {

template <class T>
struct Vec3T {
  T x{}, y{}, z{};

  constexpr Vec3T& operator+=(const Vec3T& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3T& operator-=(const Vec3T& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3T& operator*=(const T& s) { x *= s; y *= s; z *= s; return *this; }
  friend constexpr bool operator==(const Vec3T&, const Vec3T&) = default;
};

using Vec3 = Vec3T<double>;

template <class T> constexpr Vec3T<T> operator+(Vec3T<T> a, const Vec3T<T>& b) { return a += b; }
template <class T> constexpr Vec3T<T> operator-(Vec3T<T> a, const Vec3T<T>& b) { return a -= b; }
template <class T> constexpr Vec3T<T> operator-(const Vec3T<T>& a) { return {-a.x, -a.y, -a.z}; }
template <class T> constexpr Vec3T<T> operator*(Vec3T<T> a, const std::type_identity_t<T>& s) { return a *= s; }
template <class T> constexpr Vec3T<T> operator*(const std::type_identity_t<T>& s, Vec3T<T> a) { return a *= s; }
// A number times a batch of vectors (T = Lanes): the number multiplies every lane.
template <class T> requires(!std::is_same_v<T, double>)
constexpr Vec3T<T> operator*(double s, Vec3T<T> a) { a.x *= s; a.y *= s; a.z *= s; return a; }
template <class T> requires(!std::is_same_v<T, double>)
constexpr Vec3T<T> operator*(Vec3T<T> a, double s) { return s * a; }
template <class T> constexpr T dot(const Vec3T<T>& a, const Vec3T<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> constexpr T norm2(const Vec3T<T>& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(norm2(a)); }
inline bool is_finite(const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

}  // namespace dem
