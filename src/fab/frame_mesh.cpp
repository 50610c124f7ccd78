#include "frame_mesh.hpp"

#include "core/error.hpp"
#include "layout/detail/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The kept struts at v, as unit directions and edge ids.
std::vector<std::pair<std::uint32_t, Vec3>> keptDirections(const Dome& d, std::uint32_t v) {
    std::vector<std::pair<std::uint32_t, Vec3>> out;
    const auto ring = d.adjacency.ring(v);
    for (std::uint32_t i = 0; i < ring.size(); ++i) {
        const std::uint32_t e = d.adjacency.ringEdge(v, i);
        if (d.strutKept[e]) {
            out.push_back({e, normalized(d.sphere.positions[ring[i]] - d.sphere.positions[v])});
        }
    }
    return out;
}

} // namespace

double smallestStrutAngle(const Dome& d, std::uint32_t v) {
    const auto dirs = keptDirections(d, v);
    double smallest = kPi;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        for (std::size_t j = i + 1; j < dirs.size(); ++j) {
            smallest = std::min(
                smallest, std::acos(std::clamp(dot(dirs[i].second, dirs[j].second), -1.0, 1.0)));
        }
    }
    return smallest;
}

double nodeDistance(const Dome& d, std::uint32_t v, const FrameMeshOptions& o) {
    return o.nodeFactor * (o.strutDiameter / 2) / std::tan(smallestStrutAngle(d, v) / 2);
}

TriangleMesh fuseFrame(const Dome& d, const FrameMeshOptions& o) {
    if (!(o.strutDiameter > 0) || !std::isfinite(o.strutDiameter)) {
        throw Error(ErrorCode::InvalidInput, "the strut diameter must be a length > 0");
    }
    if (o.sides < 3 || o.sides > 256) {
        throw Error(ErrorCode::InvalidInput,
                    "the frame's strut sides must be 3 to 256: got " + std::to_string(o.sides));
    }
    if (!(o.nodeFactor > 1.0) || o.nodeFactor > 10) {
        throw Error(ErrorCode::InvalidInput, "the node size factor must be > 1 and <= 10");
    }
    const Polyhedron& p = d.sphere;
    const double r = o.strutDiameter / 2;
    const auto s = static_cast<std::uint32_t>(o.sides);

    std::vector<double> node(p.vertexCount(), 0.0);
    for (std::uint32_t v : d.hubs) {
        node[v] = nodeDistance(d, v, o);
    }

    // Each strut's two end rings, in phase: w0 is normal to the plane through the strut and
    // the dome's centre, the same at both ends, so the prism does not twist.
    TriangleMesh mesh;
    std::map<std::uint32_t, std::uint32_t> ringBase; // edge -> first point of its ring at end 0
    for (std::uint32_t e : d.struts) {
        const auto [a, b] = d.adjacency.edgeVertices[e];
        const Vec3 pa = p.positions[a], pb = p.positions[b];
        const double length = norm(pb - pa);
        if (node[a] + node[b] >= length - 1e-9 * p.radius) {
            throw Error(ErrorCode::InvalidInput,
                        "the struts are too thick for this dome: at " +
                            formatLength(o.strutDiameter, o.units) +
                            " across, the nodes of a strut of length " +
                            formatLength(length, o.units) +
                            " would meet (use a thinner --strut-diameter)");
        }
        const Vec3 u = (pb - pa) / length;
        const Vec3 w0 = normalized(cross(u, pa + pb));
        const Vec3 w1 = cross(u, w0);
        ringBase[e] = static_cast<std::uint32_t>(mesh.points.size());
        for (int end = 0; end < 2; ++end) {
            const Vec3 centre = end == 0 ? pa + node[a] * u : pb - node[b] * u;
            for (std::uint32_t k = 0; k < s; ++k) {
                const double phi = 2 * kPi * k / s;
                mesh.points.push_back(centre + r * (std::cos(phi) * w0 + std::sin(phi) * w1));
            }
        }
        // Prism sides: (a_k, a_k+1, b_k+1) and (a_k, b_k+1, b_k) face outward.
        const std::uint32_t ra = ringBase[e], rb = ra + s;
        for (std::uint32_t k = 0; k < s; ++k) {
            const std::uint32_t k1 = (k + 1) % s;
            mesh.triangles.push_back({ra + k, ra + k1, rb + k1});
            mesh.triangles.push_back({ra + k, rb + k1, rb + k});
        }
    }

    // Each node: the hull of its struts' rings, less the ring faces the prisms open onto.
    for (std::uint32_t v : d.hubs) {
        std::vector<Vec3> pts;
        std::vector<std::uint32_t> global, ringOf;
        std::vector<Vec3> axes;
        std::uint32_t ring = 0;
        for (const auto& [e, dir] : keptDirections(d, v)) {
            const std::uint32_t base = ringBase[e] + (d.adjacency.edgeVertices[e][0] == v ? 0 : s);
            for (std::uint32_t k = 0; k < s; ++k) {
                pts.push_back(mesh.points[base + k] - p.positions[v]);
                global.push_back(base + k);
                ringOf.push_back(ring);
            }
            axes.push_back(dir);
            ++ring;
        }
        const auto hull = detail::convexHull(pts, 1e-9 * (node[v] + r));
        std::size_t dropped = 0;
        for (const auto& t : hull) {
            const Vec3 nrm = normalized(cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]));
            const std::uint32_t rg = ringOf[t[0]];
            if (ringOf[t[1]] == rg && ringOf[t[2]] == rg && dot(nrm, axes[rg]) > 1 - 1e-6) {
                ++dropped;
                continue;
            }
            mesh.triangles.push_back({global[t[0]], global[t[1]], global[t[2]]});
        }
        if (dropped != axes.size() * (s - 2)) {
            throw std::logic_error("fuseFrame: a strut's end ring is not a face of its node");
        }
    }

    // Every edge in exactly two triangles, in opposite directions: one closed shell.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            if (++directed[{t[k], t[(k + 1) % 3]}] != 1) {
                throw std::logic_error("fuseFrame: an edge is used twice in one direction");
            }
        }
    }
    for (const auto& [e, count] : directed) {
        if (directed.count({e.second, e.first}) != 1) {
            throw std::logic_error("fuseFrame: the frame mesh is not closed");
        }
    }
    return mesh;
}

} // namespace geodome
