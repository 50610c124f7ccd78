#include "gltf_writer.hpp"

#include "report_palette.hpp"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <tiny_gltf.h>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;

// glTF is metres with +Y up; the dome is in its units with +Z up.
struct Frame {
    double metres;
    Vec3 operator()(Vec3 v) const { return metres * Vec3{v.x, v.z, -v.y}; }
    Vec3 direction(Vec3 v) const { return {v.x, v.z, -v.y}; }
};

struct MeshData {
    std::vector<float> positions, normals;
    std::vector<std::uint32_t> indices;
    void vertex(Vec3 p, Vec3 n) {
        positions.insert(positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y),
                                           static_cast<float>(p.z)});
        normals.insert(normals.end(),
                       {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
    }
    std::uint32_t count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
};

// A closed cylinder of radius r from y = -h/2 to h/2 (a strut, along its local +Y).
MeshData cylinder(double r, double h, int sides) {
    MeshData m;
    for (int i = 0; i <= sides; ++i) {
        const double a = 2 * kPi * i / sides;
        const Vec3 n{std::cos(a), 0, std::sin(a)};
        m.vertex({r * n.x, -h / 2, r * n.z}, n);
        m.vertex({r * n.x, h / 2, r * n.z}, n);
    }
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(sides); ++i) {
        const std::uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
        m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
    for (int end : {-1, 1}) {
        const std::uint32_t centre = m.count();
        m.vertex({0, end * h / 2, 0}, {0, static_cast<double>(end), 0});
        for (int i = 0; i <= sides; ++i) {
            const double a = 2 * kPi * i / sides;
            m.vertex({r * std::cos(a), end * h / 2, r * std::sin(a)},
                     {0, static_cast<double>(end), 0});
        }
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(sides); ++i) {
            if (end > 0) {
                m.indices.insert(m.indices.end(), {centre, centre + i + 2, centre + i + 1});
            } else {
                m.indices.insert(m.indices.end(), {centre, centre + i + 1, centre + i + 2});
            }
        }
    }
    return m;
}

MeshData sphere(double r, int rings, int segments) {
    MeshData m;
    for (int i = 0; i <= rings; ++i) {
        const double t = kPi * i / rings;
        for (int j = 0; j <= segments; ++j) {
            const double p = 2 * kPi * j / segments;
            const Vec3 n{std::sin(t) * std::cos(p), std::cos(t), -std::sin(t) * std::sin(p)};
            m.vertex(r * n, n);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i) {
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
            const std::uint32_t a = i * row + j, b = a + row;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    return m;
}

// A panel type's outline in its own frame (x, y; normal +z), both faces, as a fan.
MeshData panelMesh(const std::vector<std::array<double, 2>>& outline, double metres) {
    MeshData m;
    for (int side : {1, -1}) {
        const std::uint32_t first = m.count();
        for (const auto& p : outline) {
            m.vertex({metres * p[0], metres * p[1], 0}, {0, 0, static_cast<double>(side)});
        }
        for (std::uint32_t i = 1; i + 1 < outline.size(); ++i) {
            if (side > 0) {
                m.indices.insert(m.indices.end(), {first, first + i, first + i + 1});
            } else {
                m.indices.insert(m.indices.end(), {first, first + i + 1, first + i});
            }
        }
    }
    return m;
}

class Builder {
  public:
    int mesh(const std::string& name, const MeshData& d, int material) {
        const int pos = accessor(d.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                 TINYGLTF_TARGET_ARRAY_BUFFER, true);
        const int nrm = accessor(d.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                 TINYGLTF_TARGET_ARRAY_BUFFER, false);
        const int idx = accessor(d.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                 TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
        tinygltf::Primitive p;
        p.attributes["POSITION"] = pos;
        p.attributes["NORMAL"] = nrm;
        p.indices = idx;
        p.material = material;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh mesh;
        mesh.name = name;
        mesh.primitives.push_back(p);
        model.meshes.push_back(mesh);
        return static_cast<int>(model.meshes.size() - 1);
    }
    int material(const std::string& name, const std::string& hex, double alpha) {
        tinygltf::Material m;
        m.name = name;
        const auto c = [&](int i) {
            return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
        };
        m.pbrMetallicRoughness.baseColorFactor = {c(0), c(1), c(2), alpha};
        m.pbrMetallicRoughness.metallicFactor = 0.0;
        m.pbrMetallicRoughness.roughnessFactor = 0.8;
        if (alpha < 1) {
            m.alphaMode = "BLEND";
            m.doubleSided = true;
        }
        model.materials.push_back(m);
        return static_cast<int>(model.materials.size() - 1);
    }
    // A node placing a mesh: columns x, y, z of its frame, and its origin (glTF axes).
    void node(const std::string& name, int mesh, Vec3 x, Vec3 y, Vec3 z, Vec3 o) {
        tinygltf::Node n;
        n.name = name;
        n.mesh = mesh;
        n.matrix = {x.x, x.y, x.z, 0, y.x, y.y, y.z, 0, z.x, z.y, z.z, 0, o.x, o.y, o.z, 1};
        model.nodes.push_back(n);
        scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    std::string glb() {
        model.buffers.push_back(buffer);
        model.scenes.push_back(scene);
        model.defaultScene = 0;
        model.asset.version = "2.0";
        model.asset.generator = "geodome";
        std::ostringstream out;
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, false, true)) {
            throw std::runtime_error("tinygltf could not write the glTF");
        }
        return out.str();
    }

  private:
    template <class T>
    int accessor(const std::vector<T>& data, int component, int type, int target, bool bounds) {
        while (buffer.data.size() % 4 != 0) {
            buffer.data.push_back(0);
        }
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.data.size();
        v.byteLength = data.size() * sizeof(T);
        v.target = target;
        const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
        buffer.data.insert(buffer.data.end(), bytes, bytes + v.byteLength);
        model.bufferViews.push_back(v);
        tinygltf::Accessor a;
        a.bufferView = static_cast<int>(model.bufferViews.size() - 1);
        a.componentType = component;
        a.type = type;
        const int width = type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
        a.count = data.size() / static_cast<std::size_t>(width);
        if (bounds) { // POSITION needs min and max
            a.minValues.assign(3, INFINITY);
            a.maxValues.assign(3, -INFINITY);
            for (std::size_t i = 0; i < data.size(); ++i) {
                const double x = static_cast<double>(data[i]);
                a.minValues[i % 3] = std::min(a.minValues[i % 3], x);
                a.maxValues[i % 3] = std::max(a.maxValues[i % 3], x);
            }
        }
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size() - 1);
    }

    tinygltf::Model model;
    tinygltf::Scene scene;
    tinygltf::Buffer buffer;
};

// Any unit vector perpendicular to u.
Vec3 perpendicular(Vec3 u) {
    const Vec3 a = std::abs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return normalized(cross(u, a));
}

} // namespace

std::string domeGlb(const CutListView& v, double strutDiameter) {
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    const Polyhedron& p = d.sphere;
    const Frame f{millimetresPer(v.units) / 1000};
    const double r = f.metres * strutDiameter / 2;
    Builder b;
    std::vector<int> hubMesh, panelMesh_;
    // A mesh per strut type's chord: a merged type (--merge-within) has several.
    std::vector<std::vector<std::pair<double, int>>> strutMesh;
    for (std::size_t t = 0; t < frameStruts(cl).size(); ++t) {
        const StrutType& s = cl.struts[t];
        const int mat = b.material("strut " + s.name, reportColour(t), 1.0);
        std::vector<double> chords{s.length};
        for (const MergedChord& m : s.merged) {
            chords.push_back(m.length);
        }
        strutMesh.emplace_back();
        for (double chord : chords) {
            strutMesh.back().emplace_back(
                f.metres * chord,
                b.mesh("strut " + s.name, cylinder(r, f.metres * chord, 12), mat));
        }
    }
    for (std::size_t t = 0; t < frameHubs(cl).size(); ++t) {
        const int mat = b.material("hub " + cl.hubs[t].name, hubColour(t), 1.0);
        hubMesh.push_back(b.mesh("hub " + cl.hubs[t].name, sphere(1.6 * r, 8, 12), mat));
    }
    for (std::size_t t = 0; t < cl.panels.size(); ++t) {
        const int mat = b.material("panel " + cl.panels[t].name, "#9ec5e8", 0.45);
        panelMesh_.push_back(
            b.mesh("panel " + cl.panels[t].name, panelMesh(cl.panels[t].outline, f.metres), mat));
    }
    for (std::uint32_t e : cl.options.frame ? d.struts : std::vector<std::uint32_t>{}) {
        const auto t = static_cast<std::size_t>(cl.strutTypeOfEdge[e]);
        const auto [a, c] = d.adjacency.edgeVertices[e];
        const Vec3 pa = f(p.positions[a]), pc = f(p.positions[c]);
        const Vec3 y = normalized(pc - pa), x = perpendicular(y), z = cross(x, y);
        const double chord = norm(pc - pa);
        const auto mesh = std::min_element(
            strutMesh[t].begin(), strutMesh[t].end(), [&](const auto& m, const auto& n) {
                return std::abs(m.first - chord) < std::abs(n.first - chord);
            });
        b.node("strut " + cl.struts[t].name, mesh->second, x, y, z, 0.5 * (pa + pc));
    }
    for (std::uint32_t h : cl.options.frame ? d.hubs : std::vector<std::uint32_t>{}) {
        const auto t = static_cast<std::size_t>(cl.hubTypeOfVertex[h]);
        b.node("hub " + cl.hubs[t].name, hubMesh[t], {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
               f(p.positions[h]));
    }
    for (std::uint32_t face : d.panels) {
        const auto t = static_cast<std::size_t>(cl.panelTypeOfFace[face]);
        const PanelPlacement pl = panelPlacement(d, cl, face);
        b.node("panel " + cl.panels[t].name, panelMesh_[t], f.direction(pl.x), f.direction(pl.y),
               f.direction(pl.normal), f(pl.origin));
    }
    return b.glb();
}

} // namespace geodome
