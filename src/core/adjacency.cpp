// Vertex rings and edges of a closed oriented polygon mesh, in time linear in its corners.
#include "polyhedron.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace geodome {

Adjacency computeAdjacency(const Polyhedron& p) {
    const std::size_t nv = p.vertexCount(), nf = p.faceCount(), nc = p.cornerCount();
    Adjacency adj;

    // Counting sort of corners by vertex: each vertex's incidences in face order.
    adj.ringStart.assign(nv + 1, 0);
    for (std::uint32_t v : p.faceVertices) {
        ++adj.ringStart[v + 1];
    }
    for (std::size_t v = 0; v < nv; ++v) {
        adj.ringStart[v + 1] += adj.ringStart[v];
    }
    // For each incidence: the face, and its corners after and before v.
    struct Incidence {
        std::uint32_t face, next, prev;
    };
    std::vector<Incidence> inc(nc);
    {
        std::vector<std::uint32_t> fill(adj.ringStart.begin(), adj.ringStart.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f) {
            const auto corners = p.face(f);
            const std::size_t k = corners.size();
            for (std::size_t i = 0; i < k; ++i) {
                inc[fill[corners[i]]++] = {f, corners[(i + 1) % k], corners[(i + k - 1) % k]};
            }
        }
    }

    // Order each ring: the face after f counter-clockwise around v is the one whose corner
    // after v is f's corner before v.
    adj.ringVertices.resize(nc);
    adj.ringFaces.resize(nc);
    for (std::size_t v = 0; v < nv; ++v) {
        const std::uint32_t begin = adj.ringStart[v], end = adj.ringStart[v + 1];
        if (end - begin < 3) {
            throw std::logic_error("computeAdjacency: a vertex has fewer than 3 faces");
        }
        std::uint32_t at = begin;
        for (std::uint32_t i = begin; i < end; ++i) {
            adj.ringFaces[i] = inc[at].face;
            adj.ringVertices[i] = inc[at].next;
            const std::uint32_t want = inc[at].prev;
            std::uint32_t found = end;
            for (std::uint32_t j = begin; j < end; ++j) {
                if (inc[j].next == want) {
                    found = j;
                    break;
                }
            }
            if (found == end || (i + 1 == end) != (found == begin)) {
                throw std::logic_error(
                    "computeAdjacency: the mesh is not a closed oriented manifold");
            }
            at = found;
        }
    }

    adj.edgeVertices.reserve(p.edgeCount());
    adj.edgeFaces.reserve(p.edgeCount());
    adj.ringEdges.resize(nc);
    for (std::uint32_t a = 0; a < nv; ++a) {
        const std::uint32_t begin = adj.ringStart[a], k = adj.ringStart[a + 1] - begin;
        for (std::uint32_t i = 0; i < k; ++i) {
            const std::uint32_t b = adj.ringVertices[begin + i];
            if (a < b) {
                adj.ringEdges[begin + i] = static_cast<std::uint32_t>(adj.edgeVertices.size());
                adj.edgeVertices.push_back({a, b});
                adj.edgeFaces.push_back(
                    {adj.ringFaces[begin + i], adj.ringFaces[begin + (i + k - 1) % k]});
            }
        }
    }
    // The far end of each edge finds its id in the near end's ring (a < b filled above).
    for (std::uint32_t b = 0; b < nv; ++b) {
        for (std::uint32_t i = adj.ringStart[b]; i < adj.ringStart[b + 1]; ++i) {
            const std::uint32_t a = adj.ringVertices[i];
            if (a < b) {
                for (std::uint32_t j = adj.ringStart[a]; j < adj.ringStart[a + 1]; ++j) {
                    if (adj.ringVertices[j] == b) {
                        adj.ringEdges[i] = adj.ringEdges[j];
                    }
                }
            }
        }
    }
    if (adj.edgeVertices.size() != p.edgeCount()) {
        throw std::logic_error("computeAdjacency: the mesh is not a topological sphere");
    }
    return adj;
}

void addDiagonals(Adjacency& adj, const Polyhedron& p,
                  const std::vector<std::array<std::uint32_t, 3>>& diagonals) {
    if (diagonals.empty()) {
        return;
    }
    const std::size_t nv = p.vertexCount();
    // Per vertex, the diagonals that start there, by the ring slot they go after.
    struct Insert {
        std::uint32_t after, other, edge;
    };
    std::vector<std::vector<Insert>> inserts(nv);
    for (const auto& [f, a, b] : diagonals) {
        const auto corners = p.face(f);
        const bool ok = std::find(corners.begin(), corners.end(), a) != corners.end() &&
                        std::find(corners.begin(), corners.end(), b) != corners.end() && a != b;
        if (!ok) {
            throw std::logic_error("addDiagonals: not two corners of the face");
        }
        const auto e = static_cast<std::uint32_t>(adj.edgeVertices.size());
        adj.edgeVertices.push_back({std::min(a, b), std::max(a, b)});
        adj.edgeFaces.push_back({f, f});
        for (const auto& [v, w] : {std::pair{a, b}, std::pair{b, a}}) {
            for (std::uint32_t i = adj.ringStart[v]; i < adj.ringStart[v + 1]; ++i) {
                if (adj.ringFaces[i] == f) { // f lies between ring slots i and i + 1
                    inserts[v].push_back({i, w, e});
                }
            }
        }
    }
    Adjacency out;
    out.edgeVertices = std::move(adj.edgeVertices);
    out.edgeFaces = std::move(adj.edgeFaces);
    out.ringStart.assign(nv + 1, 0);
    for (std::size_t v = 0; v < nv; ++v) {
        for (std::uint32_t i = adj.ringStart[v]; i < adj.ringStart[v + 1]; ++i) {
            out.ringVertices.push_back(adj.ringVertices[i]);
            out.ringFaces.push_back(adj.ringFaces[i]);
            out.ringEdges.push_back(adj.ringEdges[i]);
            for (const Insert& in : inserts[v]) {
                if (in.after == i) { // the diagonal, then the face on until the next slot
                    out.ringVertices.push_back(in.other);
                    out.ringFaces.push_back(adj.ringFaces[i]);
                    out.ringEdges.push_back(in.edge);
                }
            }
        }
        out.ringStart[v + 1] = static_cast<std::uint32_t>(out.ringVertices.size());
    }
    adj = std::move(out);
}

} // namespace geodome
