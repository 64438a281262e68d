// Distance from points to a triangle surface (CGAL AABB tree; CGAL stays in the .cpp).
#pragma once

#include "crevasse/surface/mesh.hpp"

#include <memory>

namespace crevasse {

class SurfaceDistance {
public:
    explicit SurfaceDistance(const TriangleMesh& surface);   // surface must be non-empty
    ~SurfaceDistance();
    SurfaceDistance(const SurfaceDistance&) = delete;
    SurfaceDistance& operator=(const SurfaceDistance&) = delete;

    double distance(const Vec3& p) const;
    // Closest point on the surface; its triangle in *triangle if given.
    Vec3 closestPoint(const Vec3& p, int* triangle = nullptr) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace crevasse
