#include "stl.hpp"

#include <algorithm>
#include <boost/geometry/algorithms/expand.hpp>
#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

namespace geodome {
namespace {

std::optional<TriangleSoup> parseBinary(std::string_view b) {
    if (b.size() < 84) {
        return std::nullopt;
    }
    std::uint32_t n = 0;
    std::memcpy(&n, b.data() + 80, 4);
    if (b.size() != 84 + std::size_t{n} * 50) {
        return std::nullopt;
    }
    TriangleSoup out(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const char* at = b.data() + 84 + std::size_t{t} * 50 + 12; // skip the normal
        for (int c = 0; c < 3; ++c) {
            float xyz[3];
            std::memcpy(xyz, at + 12 * c, 12);
            if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
                return std::nullopt; // a corner at NaN or infinity is no mesh
            }
            out[t][static_cast<std::size_t>(c)] = {xyz[0], xyz[1], xyz[2]};
        }
    }
    return out;
}

std::optional<TriangleSoup> parseAscii(std::string_view b) {
    std::istringstream in{std::string(b)};
    std::string word;
    in >> word;
    if (word != "solid") {
        return std::nullopt;
    }
    TriangleSoup out;
    std::array<Vec3, 3> tri{};
    int corner = 0;
    while (in >> word) {
        if (word == "vertex") {
            Vec3 v;
            if (!(in >> v.x >> v.y >> v.z) || corner > 2 || !std::isfinite(v.x) ||
                !std::isfinite(v.y) || !std::isfinite(v.z)) {
                return std::nullopt;
            }
            tri[static_cast<std::size_t>(corner++)] = v;
        } else if (word == "endloop") {
            if (corner != 3) {
                return std::nullopt;
            }
            out.push_back(tri);
            corner = 0;
        }
    }
    return out;
}

} // namespace

std::optional<TriangleSoup> parseStl(std::string_view bytes) {
    if (auto binary = parseBinary(bytes)) {
        return binary;
    }
    return parseAscii(bytes);
}

std::optional<std::string> canonicalBinaryStl(std::string_view bytes) {
    if (!parseBinary(bytes)) {
        return std::nullopt;
    }
    using Facet = std::array<char, 50>;
    const std::size_t n = (bytes.size() - 84) / 50;
    std::vector<Facet> facets(n);
    for (std::size_t t = 0; t < n; ++t) {
        const char* at = bytes.data() + 84 + t * 50;
        Facet& f = facets[t];
        std::memcpy(f.data(), at, 12); // the normal
        std::size_t first = 0;
        for (std::size_t c = 1; c < 3; ++c) {
            if (std::memcmp(at + 12 + 12 * c, at + 12 + 12 * first, 12) < 0) {
                first = c;
            }
        }
        for (std::size_t c = 0; c < 3; ++c) {
            std::memcpy(f.data() + 12 + 12 * c, at + 12 + 12 * ((first + c) % 3), 12);
        }
        f[48] = f[49] = 0;
    }
    std::sort(facets.begin(), facets.end(), [](const Facet& a, const Facet& b) {
        return std::memcmp(a.data(), b.data(), a.size()) < 0;
    });
    std::string out(bytes.substr(0, 84));
    out.reserve(bytes.size());
    for (const Facet& f : facets) {
        out.append(f.data(), f.size());
    }
    return out;
}

MeshCheck checkMesh(const TriangleSoup& soup) {
    MeshCheck c;
    std::map<std::tuple<double, double, double>, std::uint32_t> ids;
    std::vector<std::array<std::uint32_t, 3>> tris;
    c.min = {INFINITY, INFINITY, INFINITY};
    c.max = {-INFINITY, -INFINITY, -INFINITY};
    for (const auto& t : soup) {
        std::array<std::uint32_t, 3> ix{};
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec3 v = t[k];
            const auto [it, fresh] =
                ids.try_emplace({v.x, v.y, v.z}, static_cast<std::uint32_t>(ids.size()));
            ix[k] = it->second;
            c.min = {std::min(c.min.x, v.x), std::min(c.min.y, v.y), std::min(c.min.z, v.z)};
            c.max = {std::max(c.max.x, v.x), std::max(c.max.y, v.y), std::max(c.max.z, v.z)};
        }
        c.volume += dot(t[0], cross(t[1], t[2])) / 6;
        if (ix[0] != ix[1] && ix[1] != ix[2] && ix[0] != ix[2]) {
            tris.push_back(ix);
        }
    }
    c.vertices = ids.size();
    c.triangles = tris.size();
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> directed;
    for (std::uint32_t t = 0; t < tris.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            directed[{tris[t][k], tris[t][(k + 1) % 3]}].push_back(t);
        }
    }
    std::vector<std::uint32_t> parent(tris.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](std::uint32_t i) {
        while (parent[i] != i) {
            i = parent[i] = parent[parent[i]];
        }
        return i;
    };
    for (const auto& [e, faces] : directed) {
        const auto twin = directed.find({e.second, e.first});
        const bool good = faces.size() == 1 && twin != directed.end() && twin->second.size() == 1;
        if (e.first < e.second || twin == directed.end()) {
            ++c.edges;
            c.openEdges += good ? 0 : 1;
        }
        for (std::uint32_t f : faces) {
            parent[root(f)] = root(faces[0]);
        }
        if (twin != directed.end()) {
            parent[root(twin->second[0])] = root(faces[0]);
        }
    }
    for (std::uint32_t t = 0; t < tris.size(); ++t) {
        c.shells += root(t) == t;
    }
    return c;
}

double PrintProfile::perimeterSpacing() const {
    return perimeterLine() - layerHeight * (1 - std::atan(1.0));
}

double socketWallFor(double strut, const PrintProfile& profile) {
    const double pair = 2 * profile.perimeterLine(); // a loop from each face
    int loops = std::max(1, profile.perimeters);
    while (loops * pair < strut / 12) {
        ++loops;
    }
    return loops * pair;
}

double socketDepthFor(double strut) {
    return std::max(10.0, 0.5 * std::ceil(strut / 0.5 - 1e-9)); // to a round half millimetre
}

double estimateFilament(const TriangleSoup& soup, const PrintProfile& pr) {
    namespace bg = boost::geometry;
    namespace bgi = boost::geometry::index;
    using Point = bg::model::point<double, 3, bg::cs::cartesian>;
    using Box = bg::model::box<Point>;
    auto bounds = [](std::initializer_list<Vec3> points) {
        Box b(Point(HUGE_VAL, HUGE_VAL, HUGE_VAL), Point(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL));
        for (const Vec3& v : points) {
            bg::expand(b, Point(v.x, v.y, v.z));
        }
        return b;
    };
    const double wall = pr.perimeters * pr.perimeterSpacing();
    double volume = 0;
    struct Face {
        std::size_t triangle = 0;
        double area = 0, shell = 0; // mm^2; the walls' and skin's depth it carries, mm
        Vec3 centre, in;            // its centroid, and its inward unit normal
    };
    std::vector<Face> faces;
    std::vector<std::pair<Box, std::size_t>> boxes;
    for (std::size_t i = 0; i < soup.size(); ++i) {
        const auto& t = soup[i];
        const Vec3 n = cross(t[1] - t[0], t[2] - t[0]); // twice the area, outward
        volume += dot(t[0], cross(t[1], t[2])) / 6;
        const double twice = norm(n);
        if (twice == 0) {
            continue;
        }
        const double nz = n.z / twice;
        const double depth =
            std::sqrt(std::max(0.0, 1 - nz * nz)) * wall +
            std::abs(nz) * (nz > 0 ? pr.topLayers : pr.bottomLayers) * pr.layerHeight;
        boxes.emplace_back(bounds({t[0], t[1], t[2]}), faces.size());
        faces.push_back({i, twice / 2, depth, (t[0] + t[1] + t[2]) / 3, -(1 / twice) * n});
    }
    if (!(volume > 0)) {
        return 0;
    }
    // Where the part is thinner than both faces' shells together (a thin wall, a hollow
    // prong's), each face carries at most half of it: the other face across the part, found
    // along the inward normal among the triangles near it.
    const bgi::rtree<std::pair<Box, std::size_t>, bgi::quadratic<16>> tree(boxes.begin(),
                                                                           boxes.end());
    double shell = 0;
    // At most this many triangles looked at near a face: a mesh heaped in one place (a part
    // of many tiny facets) gets the face's whole shell rather than work without bound.
    constexpr std::size_t kNearest = 256;
    std::vector<std::size_t> near;
    for (const Face& f : faces) {
        near.clear();
        const Vec3 far = f.centre + 2 * f.shell * f.in;
        for (auto it = tree.qbegin(bgi::intersects(bounds({f.centre, far}))); it != tree.qend();
             ++it) {
            if (near.size() == kNearest) {
                near.clear();
                break;
            }
            near.push_back(it->second);
        }
        double across = 2 * f.shell;
        for (const std::size_t k : near) {
            const auto& t = soup[faces[k].triangle];
            // Moller-Trumbore: where the inward ray meets triangle t, if it does
            const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], p = cross(f.in, e2);
            const double det = dot(e1, p);
            if (std::abs(det) < 1e-12) {
                continue;
            }
            const Vec3 s = f.centre - t[0];
            const double u = dot(s, p) / det;
            const Vec3 q = cross(s, e1);
            const double v = dot(f.in, q) / det, at = dot(e2, q) / det;
            if (u >= 0 && v >= 0 && u + v <= 1 && at > 1e-6) {
                across = std::min(across, at);
            }
        }
        shell += f.area * std::min(f.shell, across / 2);
    }
    shell = std::min(volume, shell);
    return shell + (volume - shell) * pr.infill;
}

} // namespace geodome
