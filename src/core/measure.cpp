#include "measure.hpp"

#include <algorithm>
#include <cmath>

namespace geodome {

std::vector<double> edgeLengths(const Polyhedron& p, const Adjacency& adj) {
    std::vector<double> out;
    out.reserve(adj.edgeVertices.size());
    for (const auto& [a, b] : adj.edgeVertices) {
        out.push_back(norm(p.positions[b] - p.positions[a]));
    }
    return out;
}

std::vector<LengthClass> lengthClasses(std::vector<double> values, double tolerance) {
    std::sort(values.begin(), values.end());
    std::vector<LengthClass> out;
    double previous = 0;
    for (double v : values) {
        if (out.empty() || v - previous > tolerance) {
            out.push_back({v, 0});
        }
        ++out.back().count;
        previous = v;
    }
    return out;
}

Vec3 faceNormal(const Polyhedron& p, std::size_t f) {
    const auto c = p.face(f);
    Vec3 normal{};
    for (std::size_t i = 0; i < c.size(); ++i) {
        normal = normal + cross(p.positions[c[i]], p.positions[c[(i + 1) % c.size()]]);
    }
    return normalized(normal);
}

double faceDeviation(const Polyhedron& p, std::size_t f) {
    const auto c = p.face(f);
    if (c.size() <= 3) {
        return 0.0;
    }
    Vec3 centre{};
    for (std::uint32_t v : c) {
        centre = centre + p.positions[v];
    }
    centre = centre / static_cast<double>(c.size());
    const Vec3 normal = faceNormal(p, f);
    double worst = 0.0;
    for (std::uint32_t v : c) {
        worst = std::max(worst, std::abs(dot(p.positions[v] - centre, normal)));
    }
    return worst;
}

double maxFaceDeviation(const Polyhedron& p) {
    double worst = 0.0;
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        worst = std::max(worst, faceDeviation(p, f));
    }
    return worst;
}

Dimples findDimples(const Polyhedron& p, const Adjacency& adj,
                    const std::vector<std::uint8_t>* faceKept) {
    auto kept = [&](std::uint32_t f) { return faceKept == nullptr || (*faceKept)[f] != 0; };
    std::vector<Vec3> centre(p.faceCount());
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        for (std::uint32_t v : p.face(f)) {
            centre[f] = centre[f] + p.positions[v];
        }
        centre[f] = centre[f] / static_cast<double>(p.face(f).size());
    }
    Dimples d;
    const double r = p.radius;
    for (std::size_t e = 0; e < adj.edgeVertices.size(); ++e) {
        const auto [a, b] = adj.edgeVertices[e];
        const auto [f, g] = adj.edgeFaces[e];
        if ((kept(f) || kept(g)) && norm(p.positions[b] - p.positions[a]) < 1e-9 * r) {
            ++d.empty;
        }
        if (f == g || !kept(f) || !kept(g)) {
            continue; // a diagonal across one face, or not between two kept faces
        }
        const double rise = std::max(dot(centre[g] - centre[f], faceNormal(p, f)),
                                     dot(centre[f] - centre[g], faceNormal(p, g)));
        if (rise > 1e-9 * r) {
            ++d.inward;
            d.deepest = std::max(d.deepest, rise / r);
        }
    }
    return d;
}

} // namespace geodome
