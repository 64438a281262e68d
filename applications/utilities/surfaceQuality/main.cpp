// surfaceQuality: topology, triangle angles and (with -reference) the symmetric
// Hausdorff distance of a triangle surface.
#include "crevasse/retile/quality.hpp"
#include "crevasse/surface/io.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {
const char* usage =
    "Usage: surfaceQuality SURFACE [-reference REF] [-samples K]\n"
    "\n"
    "Prints a table of quality figures of SURFACE (.off .obj .stl .ply .vtp):\n"
    "  vertices, triangles, Euler characteristic V - E + F, components, boundary loops,\n"
    "  non-manifold edges, degenerate triangles (area <= 1e-12 x longest edge^2),\n"
    "  smallest / largest angle, mean of the triangles' minimum angles, the share of\n"
    "  triangles whose minimum angle is at least 20 degrees, a histogram of minimum angles.\n"
    "  With -reference REF also the distance to REF:\n"
    "  Hausdorff distance, symmetric: both surfaces are sampled at their vertices, edge\n"
    "  midpoints and K area-weighted random points (default 20000, fixed seed), each sample's\n"
    "  distance to the other surface taken exactly (CGAL AABB tree, point-triangle);\n"
    "  the maximum of both directions, also in % of REF's bounding-box diagonal;\n"
    "  the mean distance and the largest distance of SURFACE's vertices from REF.\n";
}

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string surface, reference;
    int samples = 20000;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        }
        if (a == "-reference" || a == "-samples") {
            if (i + 1 >= args.size()) {
                std::cerr << "Error: " << a << ": missing value\n\n" << usage;
                return 1;
            }
            const std::string v = args[++i];
            if (a == "-reference") {
                reference = v;
            } else {
                std::size_t used = 0;
                try {
                    samples = std::stoi(v, &used);
                } catch (const std::exception&) {
                    used = 0;
                }
                if (used != v.size() || samples < 0) {
                    std::cerr << "Error: -samples: not a non-negative integer: '" << v << "'\n";
                    return 1;
                }
            }
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "Error: unknown option " << a << "\n\n" << usage;
            return 1;
        } else if (surface.empty()) {
            surface = a;
        } else {
            std::cerr << "Error: more than one SURFACE given\n\n" << usage;
            return 1;
        }
    }
    if (surface.empty()) {
        std::cerr << "Error: SURFACE is required\n\n" << usage;
        return 1;
    }
    std::string current = surface;
    try {
        const crevasse::TriangleMesh mesh = crevasse::readMesh(surface);
        if (mesh.triangles.empty()) throw std::runtime_error("no triangles");
        crevasse::TriangleMesh ref;
        if (!reference.empty()) {
            current = reference;
            ref = crevasse::readMesh(reference);
            if (ref.triangles.empty()) throw std::runtime_error("no triangles");
        }
        std::cout << "surfaceQuality: " << surface;
        if (!reference.empty()) std::cout << " against " << reference;
        std::cout << "\n" << crevasse::qualityTable(mesh, reference.empty() ? nullptr : &ref, samples);
    } catch (const crevasse::MeshIOError& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "Error: " << current << ": " << e.what() << "\n";
        return 1;
    }
    return 0;
}
