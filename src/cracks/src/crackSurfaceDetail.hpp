// Small helpers shared by the parts of the crack solver (crackSurface.cpp: the driver;
// crackStress.cpp, crackShadow.cpp: the stress solver; crackSplit.cpp: mesh editing).
#pragma once

#include "crevasse/cracks/element.hpp"
#include "crevasse/surface/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace crevasse::cracks::detail {

inline constexpr double kPi = 3.14159265358979323846;
// The stress shadow is cut off where exp(-x/L) < 1 %.
inline constexpr double kShadowReach = 4.6;

inline Mat2 unpack(const Vec3& s) {
    Mat2 m;
    m << s(0), s(1), s(1), s(2);
    return m;
}

inline Vec3 pack(const Mat2& m) { return Vec3(m(0, 0), 0.5 * (m(0, 1) + m(1, 0)), m(1, 1)); }

inline Mat3 symmTensorAt(const Field& f, std::size_t i) {
    const double* v = &f.values[i * 6];
    Mat3 m;
    m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    return m;
}

inline std::string elementName(const char* what, int i) { return std::string(what) + " " + std::to_string(i); }

inline double angleBetween(const Vec3& a, const Vec3& b) {
    const double c = a.normalized().dot(b.normalized());
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}


}  // namespace crevasse::cracks::detail
