// The mesh formats read back to the polyhedron that was written.
#include "core/core.hpp"
#include "emit/mesh_writer.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace geodome;

TEST_CASE("JSON holds the polyhedron with 17 significant digits") {
    const Polyhedron gp = buildGoldberg(2, 1);
    std::ostringstream out;
    writeMesh(out, gp, MeshFormat::Json);
    const auto j = nlohmann::json::parse(out.str());
    CHECK(j["kind"] == "GP");
    CHECK(j["m"] == 2);
    CHECK(j["n"] == 1);
    CHECK(j["dual"] == "planar");
    REQUIRE(j["vertices"].size() == gp.vertexCount());
    REQUIRE(j["faces"].size() == gp.faceCount());
    for (std::size_t i = 0; i < gp.vertexCount(); ++i) {
        // 17 digits round-trip: the doubles read back bit for bit.
        CHECK(j["vertices"][i][0].get<double>() == gp.positions[i].x);
        CHECK(j["vertices"][i][1].get<double>() == gp.positions[i].y);
        CHECK(j["vertices"][i][2].get<double>() == gp.positions[i].z);
    }
    for (std::size_t f = 0; f < gp.faceCount(); ++f) {
        const auto c = gp.face(f);
        CHECK(j["faces"][f].get<std::vector<std::uint32_t>>() ==
              std::vector<std::uint32_t>(c.begin(), c.end()));
    }
}

TEST_CASE("OFF and OBJ read back") {
    const Polyhedron gd = buildGeodesic(3, 1);
    std::ostringstream off, obj;
    writeMesh(off, gd, MeshFormat::Off);
    writeMesh(obj, gd, MeshFormat::Obj);

    std::istringstream in(off.str());
    std::string magic;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> magic >> nv >> nf >> ne;
    CHECK(magic == "OFF");
    CHECK(nv == gd.vertexCount());
    CHECK(nf == gd.faceCount());
    CHECK(ne == gd.edgeCount());
    for (std::size_t i = 0; i < nv; ++i) {
        Vec3 v;
        in >> v.x >> v.y >> v.z;
        CHECK(v == gd.positions[i]);
    }
    for (std::size_t f = 0; f < nf; ++f) {
        std::size_t k = 0;
        std::uint32_t a = 0, b = 0, c = 0;
        in >> k >> a >> b >> c;
        CHECK(k == 3);
        CHECK(std::vector<std::uint32_t>{a, b, c} ==
              std::vector<std::uint32_t>(gd.face(f).begin(), gd.face(f).end()));
    }
    CHECK(in.good());

    std::istringstream objIn(obj.str());
    std::string line;
    std::size_t vs = 0, fs = 0;
    while (std::getline(objIn, line)) {
        vs += line.rfind("v ", 0) == 0;
        if (line.rfind("f ", 0) == 0) {
            std::istringstream ls(line.substr(2));
            std::uint32_t a = 0;
            ls >> a;
            CHECK(a == gd.face(fs)[0] + 1); // OBJ is 1-based
            ++fs;
        }
    }
    CHECK(vs == gd.vertexCount());
    CHECK(fs == gd.faceCount());
}

TEST_CASE("numbers are written the same whatever the locale") {
    std::string s;
    appendNumber(s, 0.1);
    s += ' ';
    appendNumber(s, -0.0);
    s += ' ';
    appendNumber(s, 1.0);
    s += ' ';
    appendNumber(s, 1e-20);
    CHECK(s == "0.10000000000000001 0 1 9.9999999999999995e-21");
}
