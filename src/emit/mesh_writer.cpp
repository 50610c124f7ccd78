#include "mesh_writer.hpp"

#include <charconv>
#include <cstdint>
#include <functional>

namespace geodome {
namespace {

constexpr std::size_t kChunk = 1 << 20;

class ChunkedWriter {
  public:
    explicit ChunkedWriter(std::ostream& out) : out_(out) { buf_.reserve(kChunk + 256); }
    ~ChunkedWriter() { flush(); }
    ChunkedWriter(const ChunkedWriter&) = delete;
    ChunkedWriter& operator=(const ChunkedWriter&) = delete;

    ChunkedWriter& operator<<(std::string_view s) {
        buf_.append(s);
        maybeFlush();
        return *this;
    }
    ChunkedWriter& operator<<(double x) {
        appendNumber(buf_, x);
        return *this;
    }
    ChunkedWriter& operator<<(std::uint64_t i) {
        char tmp[24];
        const auto r = std::to_chars(tmp, tmp + sizeof tmp, i);
        buf_.append(tmp, r.ptr);
        return *this;
    }
    void flush() {
        out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        buf_.clear();
    }

  private:
    void maybeFlush() {
        if (buf_.size() >= kChunk) {
            flush();
        }
    }
    std::ostream& out_;
    std::string buf_;
};

std::string_view kindName(const Polyhedron& p) {
    return p.kind == PolyhedronKind::Geodesic ? "GD" : "GP";
}

void writeOff(ChunkedWriter& w, const Polyhedron& p, std::size_t edges) {
    w << "OFF\n"
      << std::uint64_t{p.vertexCount()} << " " << std::uint64_t{p.faceCount()} << " "
      << std::uint64_t{edges} << "\n";
    for (const Vec3& v : p.positions) {
        w << v.x << " " << v.y << " " << v.z << "\n";
    }
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        const auto c = p.face(f);
        w << std::uint64_t{c.size()};
        for (std::uint32_t i : c) {
            w << " " << std::uint64_t{i};
        }
        w << "\n";
    }
}

void writeObj(ChunkedWriter& w, const Polyhedron& p) {
    w << "# geodome " << polyhedronName(p) << "\n";
    for (const Vec3& v : p.positions) {
        w << "v " << v.x << " " << v.y << " " << v.z << "\n";
    }
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        w << "f";
        for (std::uint32_t i : p.face(f)) {
            w << " " << std::uint64_t{i} + 1;
        }
        w << "\n";
    }
}

// The sphere's fields, then (for a dome) more, then the closing brace.
void writeJson(ChunkedWriter& w, const Polyhedron& p,
               const std::function<void(ChunkedWriter&)>& more = {}) {
    w << "{\"kind\":\"" << kindName(p) << "\",\"m\":" << std::uint64_t(p.m)
      << ",\"n\":" << std::uint64_t(p.n) << ",\"radius\":" << p.radius;
    if (p.kind == PolyhedronKind::Goldberg) {
        w << ",\"dual\":\"" << (p.dual == DualMode::Planar ? "planar" : "centroid") << "\"";
    }
    if (p.method == Subdivision::EqualArc) {
        w << ",\"method\":\"equal-arc\"";
    }
    if (p.base != Base::Icosahedron) {
        w << ",\"base\":\"" << baseName(p.base) << "\"";
    }
    if (p.stretch != 1.0) {
        w << ",\"stretch\":" << p.stretch;
    }
    w << ",\"vertices\":[";
    for (std::size_t i = 0; i < p.vertexCount(); ++i) {
        const Vec3& v = p.positions[i];
        w << (i ? ",[" : "[") << v.x << "," << v.y << "," << v.z << "]";
    }
    w << "],\"faces\":[";
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        w << (f ? ",[" : "[");
        bool first = true;
        for (std::uint32_t i : p.face(f)) {
            w << (first ? "" : ",") << std::uint64_t{i};
            first = false;
        }
        w << "]";
    }
    w << "]";
    if (more) {
        more(w);
    }
    w << "}\n";
}

void writeNames(ChunkedWriter& w, std::string_view key, const std::vector<std::string>& names) {
    w << ",\"" << key << "\":[";
    for (std::size_t i = 0; i < names.size(); ++i) {
        w << (i ? ",\"" : "\"") << names[i] << "\"";
    }
    w << "]";
}

} // namespace

std::optional<MeshFormat> parseMeshFormat(std::string_view name) {
    if (name == "off") {
        return MeshFormat::Off;
    }
    if (name == "obj") {
        return MeshFormat::Obj;
    }
    if (name == "json") {
        return MeshFormat::Json;
    }
    return std::nullopt;
}

void appendNumber(std::string& out, double x) {
    if (x == 0.0) {
        x = 0.0; // -0 -> 0
    }
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, x, std::chars_format::general, 17);
    out.append(tmp, r.ptr);
}

void writeMesh(std::ostream& out, const Polyhedron& p, MeshFormat format) {
    ChunkedWriter w(out);
    switch (format) {
    case MeshFormat::Off:
        writeOff(w, p, p.edgeCount());
        break;
    case MeshFormat::Obj:
        writeObj(w, p);
        break;
    case MeshFormat::Json:
        writeJson(w, p);
        break;
    }
}

void writeMesh(std::ostream& out, const BuiltDome& dome, MeshFormat format) {
    ChunkedWriter w(out);
    switch (format) {
    case MeshFormat::Off:
        writeOff(w, dome.mesh, dome.edges.size());
        break;
    case MeshFormat::Obj:
        writeObj(w, dome.mesh);
        break;
    case MeshFormat::Json:
        writeJson(w, dome.mesh, [&](ChunkedWriter& j) {
            j << ",\"edges\":[";
            for (std::size_t e = 0; e < dome.edges.size(); ++e) {
                j << (e ? ",[" : "[") << std::uint64_t{dome.edges[e][0]} << ","
                  << std::uint64_t{dome.edges[e][1]} << "]";
            }
            j << "]";
            writeNames(j, "strutTypes", dome.strutTypes);
            writeNames(j, "hubTypes", dome.hubTypes);
            writeNames(j, "panelTypes", dome.panelTypes);
        });
        break;
    }
}

} // namespace geodome
