// The nets of the design's Table 1 (section 4.2) and of the octahedron and tetrahedron;
// see base_net.hpp.
#include "base_net.hpp"

#include <cassert>
#include <cmath>
#include <numeric>

namespace geodome {
namespace {

int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

// Reflection of p in the plane through the origin that contains a and b. The plane through
// the centre and an edge is a mirror of each regular base, and it swaps the two faces
// on that edge, so it carries one face's far vertex to the other's.
Vec3 reflectAcrossEdgePlane(Vec3 p, Vec3 a, Vec3 b) {
    const Vec3 nrm = normalized(cross(a, b));
    return p - (2.0 * dot(p, nrm)) * nrm;
}

} // namespace

BaseNet::BaseNet(Base base, std::span<const NetJoin> joins) : base_(base), joins_(joins) {
    // Each join crosses one edge of each of its two faces, and every face edge is crossed
    // once: three per face.
    const int faces = static_cast<int>(2 * joins.size() / 3);
    corners_.resize(static_cast<std::size_t>(faces));
    neighbours_.resize(static_cast<std::size_t>(faces));
    edgeIds_.resize(static_cast<std::size_t>(faces));

    // Which corners coincide: turning the "from" face about X takes each corner c of the
    // "to" face to S+(c, X) in the "from" face's plane (for a half turn, to c1 + c2 - c).
    // Any triangle shows the pattern; use GD(1,0)'s.
    const PrimaryTriangle unit(1, 0);
    std::vector<int> parent(static_cast<std::size_t>(3 * faces));
    std::iota(parent.begin(), parent.end(), 0);
    for (const NetJoin& j : joins) {
        const Neighbour back{j.from, j.about, false, j.halfTurn, j.edge};
        for (int c = 0; c < 3; ++c) {
            const IsoVec image = back.toNeighbour(unit.corner(static_cast<Corner>(c)), unit);
            for (int fc = 0; fc < 3; ++fc) {
                if (unit.corner(static_cast<Corner>(fc)) == image) {
                    parent[findRoot(parent, 3 * j.to + c)] = findRoot(parent, 3 * j.from + fc);
                }
            }
        }
    }
    std::vector<int> idOfRoot(parent.size(), -1);
    int next = 0;
    for (int slot = 0; slot < 3 * faces; ++slot) {
        int& id = idOfRoot[findRoot(parent, slot)];
        if (id < 0) {
            id = next++;
        }
        corners_[slot / 3][slot % 3] = id;
    }
    const int vertices = next;
    assert(vertices - faces / 2 * 3 + faces == 2); // Euler: V - E + F = 2, E = 3F / 2

    for (const NetJoin& j : joins) {
        Neighbour& a = neighbours_[j.from][static_cast<int>(fromEdge(j))];
        Neighbour& b = neighbours_[j.to][static_cast<int>(toEdge(j))];
        assert(a.face < 0 && b.face < 0);
        a = {j.to, j.about, true, j.halfTurn, j.edge};
        b = {j.from, j.about, false, j.halfTurn, j.edge};
    }

    for (auto& ids : edgeIds_) {
        ids.fill(-1);
    }
    for (int f = 0; f < faces; ++f) {
        for (int e = 0; e < 3; ++e) {
            const int u = corners_[f][e], v = corners_[f][(e + 1) % 3];
            const std::array<int, 2> ends = {std::min(u, v), std::max(u, v)};
            int id = -1;
            for (std::size_t k = 0; k < edgeEnds_.size(); ++k) {
                if (edgeEnds_[k] == ends) {
                    id = static_cast<int>(k);
                }
            }
            if (id < 0) {
                id = static_cast<int>(edgeEnds_.size());
                edgeEnds_.push_back(ends);
            }
            edgeIds_[f][e] = id;
        }
    }
    assert(static_cast<int>(edgeEnds_.size()) == 3 * faces / 2);

    // Positions: face 0 has B at the top and O, A on the ring below it at height h and
    // radius r, 360/k degrees apart counter-clockwise seen from above (k faces meet at a
    // vertex); every other vertex follows by mirroring across shared edges. Only sqrt is
    // used, which is correctly rounded everywhere, so every machine gets the same bits.
    //   icosahedron: h = 1/sqrt(5), r = 2/sqrt(5), 72 degrees;
    //   octahedron:  h = 0, r = 1, 90 degrees (the equator);
    //   tetrahedron: h = -1/3, r = sqrt(8)/3, 120 degrees.
    double h = 0, r = 1, cosA = 0, sinA = 1;
    if (base == Base::Icosahedron) {
        const double s5 = std::sqrt(5.0);
        h = 1.0 / s5;
        r = 2.0 / s5;
        cosA = (s5 - 1.0) / 4.0;
        sinA = std::sqrt(10.0 + 2.0 * s5) / 4.0;
    } else if (base == Base::Tetrahedron) {
        h = -1.0 / 3.0;
        r = std::sqrt(8.0) / 3.0;
        cosA = -0.5;
        sinA = std::sqrt(3.0) / 2.0;
    }
    positions_.resize(static_cast<std::size_t>(vertices));
    std::vector<bool> placed(static_cast<std::size_t>(vertices));
    auto place = [&](int v, Vec3 p) {
        positions_[v] = p;
        placed[v] = true;
    };
    place(corners_[0][2], {0.0, 0.0, 1.0});
    place(corners_[0][0], {r, 0.0, h});
    place(corners_[0][1], {r * cosA, r * sinA, h});
    for (bool grew = true; grew;) {
        grew = false;
        for (int f = 0; f < faces; ++f) {
            for (int e = 0; e < 3; ++e) {
                const int u = corners_[f][e], v = corners_[f][(e + 1) % 3],
                          w = corners_[f][(e + 2) % 3];
                const int g = neighbours_[f][e].face;
                if (!(placed[u] && placed[v] && placed[w])) {
                    continue;
                }
                for (int c = 0; c < 3; ++c) {
                    const int far = corners_[g][c];
                    if (!placed[far] && far != u && far != v) {
                        place(far,
                              reflectAcrossEdgePlane(positions_[w], positions_[u], positions_[v]));
                        grew = true;
                    }
                }
            }
        }
    }
}

bool BaseNet::edgeRunsUp(int f, Edge e) const {
    const int i = static_cast<int>(e);
    return corners_[f][i] < corners_[f][(i + 1) % 3];
}

const BaseNet& baseNet(Base base) {
    static const BaseNet icosahedron(Base::Icosahedron, kTable1);
    static const BaseNet octahedron(Base::Octahedron, kOctahedronJoins);
    static const BaseNet tetrahedron(Base::Tetrahedron, kTetrahedronJoins);
    return base == Base::Octahedron    ? octahedron
           : base == Base::Tetrahedron ? tetrahedron
                                       : icosahedron;
}

} // namespace geodome
