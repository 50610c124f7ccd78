// The icosahedron net of the design's Table 1 (section 4.2); see icosahedron_net.hpp.
#include "icosahedron_net.hpp"

#include <cassert>
#include <numeric>

namespace geodome {
namespace {

int findRoot(std::array<int, 60>& parent, int i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

// Reflection of p in the plane through the origin that contains a and b. The plane through
// the centre and an edge is a mirror of the regular icosahedron, and it swaps the two faces
// on that edge, so it carries one face's far vertex to the other's.
Vec3 reflectAcrossEdgePlane(Vec3 p, Vec3 a, Vec3 b) {
    const Vec3 nrm = normalized(cross(a, b));
    return p - (2.0 * dot(p, nrm)) * nrm;
}

} // namespace

IcosahedronNet::IcosahedronNet() {
    // Which corners coincide: rotating the "from" face about X takes each corner c of the
    // "to" face to S+(c, X) in the "from" face's plane. Any triangle shows the pattern; use
    // GD(1,0)'s.
    const PrimaryTriangle unit(1, 0);
    std::array<int, 60> parent{};
    std::iota(parent.begin(), parent.end(), 0);
    for (const NetJoin& j : kTable1) {
        for (int c = 0; c < 3; ++c) {
            const IsoVec image =
                rotatePlusAbout(unit.corner(static_cast<Corner>(c)), unit.corner(j.about));
            for (int fc = 0; fc < 3; ++fc) {
                if (unit.corner(static_cast<Corner>(fc)) == image) {
                    parent[findRoot(parent, 3 * j.to + c)] = findRoot(parent, 3 * j.from + fc);
                }
            }
        }
    }
    std::array<int, 60> idOfRoot;
    idOfRoot.fill(-1);
    int next = 0;
    for (int slot = 0; slot < 60; ++slot) {
        int& id = idOfRoot[findRoot(parent, slot)];
        if (id < 0) {
            id = next++;
        }
        corners_[slot / 3][slot % 3] = id;
    }
    assert(next == kVertices);

    for (const NetJoin& j : kTable1) {
        Neighbour& a = neighbours_[j.from][static_cast<int>(fromEdge(j.about))];
        Neighbour& b = neighbours_[j.to][static_cast<int>(toEdge(j.about))];
        assert(a.face < 0 && b.face < 0);
        a = {j.to, j.about, true};
        b = {j.from, j.about, false};
    }

    int nextEdge = 0;
    for (auto& ids : edgeIds_) {
        ids.fill(-1);
    }
    for (int f = 0; f < kFaces; ++f) {
        for (int e = 0; e < 3; ++e) {
            const int u = corners_[f][e], v = corners_[f][(e + 1) % 3];
            const std::array<int, 2> ends = {std::min(u, v), std::max(u, v)};
            int id = -1;
            for (int k = 0; k < nextEdge; ++k) {
                if (edgeEnds_[k] == ends) {
                    id = k;
                }
            }
            if (id < 0) {
                id = nextEdge++;
                edgeEnds_[id] = ends;
            }
            edgeIds_[f][e] = id;
        }
    }
    assert(nextEdge == kEdges);

    // Positions: face 0 has B at the top and O, A on the upper ring at height 1/sqrt(5)
    // and ring radius 2/sqrt(5), 72 degrees apart counter-clockwise seen from above; every
    // other vertex follows by mirroring across shared edges. Only sqrt is used, which is
    // correctly rounded everywhere, so every machine gets the same bits.
    const double s5 = std::sqrt(5.0);
    const double h = 1.0 / s5, r = 2.0 / s5;
    const double cos72 = (s5 - 1.0) / 4.0, sin72 = std::sqrt(10.0 + 2.0 * s5) / 4.0;
    std::array<bool, kVertices> placed{};
    auto place = [&](int v, Vec3 p) {
        positions_[v] = p;
        placed[v] = true;
    };
    place(corners_[0][2], {0.0, 0.0, 1.0});
    place(corners_[0][0], {r, 0.0, h});
    place(corners_[0][1], {r * cos72, r * sin72, h});
    for (bool grew = true; grew;) {
        grew = false;
        for (int f = 0; f < kFaces; ++f) {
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

bool IcosahedronNet::edgeRunsUp(int f, Edge e) const {
    const int i = static_cast<int>(e);
    return corners_[f][i] < corners_[f][(i + 1) % 3];
}

const IcosahedronNet& icosahedronNet() {
    static const IcosahedronNet net;
    return net;
}

} // namespace geodome
