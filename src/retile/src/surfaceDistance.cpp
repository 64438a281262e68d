// Point-to-surface distance with a CGAL AABB tree over the triangles.
#include "crevasse/retile/surfaceDistance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace crevasse {

namespace {
using K = CGAL::Simple_cartesian<double>;   // distances only: no topology decided here
using Triangle3 = K::Triangle_3;
using Iterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 toCgal(const Vec3& p) { return K::Point_3(p.x(), p.y(), p.z()); }
}  // namespace

struct SurfaceDistance::Impl {
    std::vector<Triangle3> triangles;
    Tree tree;
};

SurfaceDistance::SurfaceDistance(const TriangleMesh& surface) : impl_(std::make_unique<Impl>()) {
    if (surface.triangles.empty()) throw std::invalid_argument("SurfaceDistance: empty surface");
    impl_->triangles.reserve(surface.triangles.size());
    for (const Triangle& t : surface.triangles)
        impl_->triangles.emplace_back(toCgal(surface.points[t[0]]), toCgal(surface.points[t[1]]),
                                      toCgal(surface.points[t[2]]));
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();

    impl_->tree.accelerate_distance_queries();
}

SurfaceDistance::~SurfaceDistance() = default;

double SurfaceDistance::distance(const Vec3& p) const {
    return std::sqrt(impl_->tree.squared_distance(toCgal(p)));
}

Vec3 SurfaceDistance::closestPoint(const Vec3& p, int* triangle) const {
    const auto hit = impl_->tree.closest_point_and_primitive(toCgal(p));
    if (triangle) *triangle = int(hit.second - impl_->triangles.cbegin());
    return Vec3(hit.first.x(), hit.first.y(), hit.first.z());
}

}  // namespace crevasse
