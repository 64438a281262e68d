// Nearest-crack distance with a CGAL AABB tree (kept in this one file: CGAL is header-heavy).
#include "crevasse/cracks/output.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>

namespace crevasse::cracks {

std::vector<double> distanceToSegments(const std::vector<Vec3>& points, const std::vector<std::array<Vec3, 2>>& segments) {
    // Distances only (no topology decision), so a plain double kernel is enough.
    using K = CGAL::Simple_cartesian<double>;
    using Segment = K::Segment_3;
    using Iterator = std::vector<Segment>::const_iterator;
    using Primitive = CGAL::AABB_segment_primitive<K, Iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

    std::vector<double> out(points.size(), 0.0);
    if (segments.empty()) return out;
    std::vector<Segment> segs;
    segs.reserve(segments.size());
    for (const auto& s : segments)
        segs.emplace_back(K::Point_3(s[0].x(), s[0].y(), s[0].z()), K::Point_3(s[1].x(), s[1].y(), s[1].z()));
    Tree tree(segs.cbegin(), segs.cend());
    tree.accelerate_distance_queries();
    for (std::size_t i = 0; i < points.size(); ++i)
        out[i] = std::sqrt(tree.squared_distance(K::Point_3(points[i].x(), points[i].y(), points[i].z())));
    return out;
}

}  // namespace crevasse::cracks
