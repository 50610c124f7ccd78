#include "dxf_writer.hpp"

#include "svg_reader.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <dxflib/dl_dxf.h>
#include <dxflib/dl_writer_ascii.h>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace geodome {
namespace {

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180; // dxflib takes radians

// dxflib's writer, into a string: its DL_Dxf writes the sections, tables and handles
// through these four calls, which DL_WriterA would send to a file.
class StringWriter : public DL_WriterA {
  public:
    StringWriter() : DL_WriterA("/dev/null", DL_VERSION_2000) {}
    void dxfReal(int gc, double value) const override { put(gc, real(value)); }
    void dxfInt(int gc, int value) const override { put(gc, std::to_string(value)); }
    void dxfHex(int gc, int value) const override { put(gc, fmt::format("{:X}", value)); }
    void dxfString(int gc, const char* value) const override { put(gc, value ? value : ""); }
    void dxfString(int gc, const std::string& value) const override { put(gc, value); }
    const std::string& text() const { return out_; }
    /// dxflib's OBJECTS section leaves out each object's owner (group 330), which readers
    /// then repair (ezdxf's audit fixes 13 of them): while on, each object is given the
    /// dictionary that lists it (350) as its owner, the root dictionary none (0).
    void ownObjects(bool on) { owning_ = on; }

  private:
    void put(int gc, const std::string& value) const {
        out_ += fmt::format("{:>3}\n{}\n", gc, value);
        if (!owning_) {
            return;
        }
        if (gc == 5) {
            current_ = value;
            const auto it = owner_.find(value);
            out_ += fmt::format("330\n{}\n", it == owner_.end() ? "0" : it->second);
        } else if (gc == 350) {
            owner_[value] = current_;
        }
    }
    bool owning_ = false;
    mutable std::string current_;
    mutable std::map<std::string, std::string> owner_;
    // Micrometres, no exponent, no trailing zeros: "12.5", "0.0".
    static std::string real(double v) {
        if (!std::isfinite(v) || std::abs(v) < 1e-9) {
            return "0.0";
        }
        std::string s = fmt::format("{:.6f}", v);
        while (s.back() == '0') {
            s.pop_back();
        }
        if (s.back() == '.') {
            s += '0';
        }
        return s == "-0.0" ? "0.0" : s;
    }
    mutable std::string out_;
};

// Text for DXF: ASCII as it is, anything else as \U+XXXX.
std::string dxfText(const std::string& utf8) {
    std::string out;
    for (std::size_t i = 0; i < utf8.size();) {
        const auto c = static_cast<unsigned char>(utf8[i]);
        if (c < 0x80) {
            out += (c == '\n' || c == '\r') ? ' ' : static_cast<char>(c);
            ++i;
            continue;
        }
        const int n = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : 2;
        std::uint32_t cp = c & (n == 4 ? 0x07 : n == 3 ? 0x0f : 0x1f);
        for (int k = 1; k < n && i + k < utf8.size(); ++k) {
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3f);
        }
        out += fmt::format("\\U+{:04X}", cp);
        i += static_cast<std::size_t>(n);
    }
    return out;
}

} // namespace

std::string dxfFromSvg(const std::string& svg) {
    const Drawing drawing = readDrawing(svg);
    const double width = drawing.width, height = drawing.height;
    auto flip = [&](double y) { return height - y; };

    DL_Dxf dxf;
    StringWriter w;
    w.dxfString(999, "geodome");
    dxf.writeHeader(w);
    w.dxfString(9, "$INSUNITS"); // millimetres
    w.dxfInt(70, 4);
    w.dxfString(9, "$MEASUREMENT");
    w.dxfInt(70, 1);
    w.dxfString(9, "$EXTMIN");
    w.dxfReal(10, 0);
    w.dxfReal(20, 0);
    w.dxfReal(30, 0);
    w.dxfString(9, "$EXTMAX");
    w.dxfReal(10, width);
    w.dxfReal(20, height);
    w.dxfReal(30, 0);
    w.sectionEnd();
    w.sectionTables();
    dxf.writeVPort(w);
    w.tableLinetypes(3);
    dxf.writeLinetype(w, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
    dxf.writeLinetype(w, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
    dxf.writeLinetype(w, DL_LinetypeData("CONTINUOUS", "Solid line", 0, 0, 0.0));
    w.tableEnd();
    w.tableLayers(4);
    dxf.writeLayer(w, DL_LayerData("0", 0), DL_Attributes("", 7, -1, "CONTINUOUS", 1.0));
    dxf.writeLayer(w, DL_LayerData("CUT", 0), DL_Attributes("", 1, -1, "CONTINUOUS", 1.0));
    dxf.writeLayer(w, DL_LayerData("SCORE", 0), DL_Attributes("", 5, -1, "CONTINUOUS", 1.0));
    dxf.writeLayer(w, DL_LayerData("LABEL", 0), DL_Attributes("", 7, -1, "CONTINUOUS", 1.0));
    w.tableEnd();
    w.tableStyle(1);
    dxf.writeStyle(w, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
    w.tableEnd();
    dxf.writeView(w);
    dxf.writeUcs(w);
    w.tableAppid(1);
    dxf.writeAppid(w, "ACAD");
    w.tableEnd();
    dxf.writeDimStyle(w, 2.5, 1.25, 0.625, 0.625, 2.5);
    dxf.writeBlockRecord(w);
    w.tableEnd();
    w.sectionEnd();
    w.sectionBlocks();
    dxf.writeBlock(w, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Model_Space");
    dxf.writeBlock(w, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Paper_Space");
    dxf.writeBlock(w, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Paper_Space0");
    w.sectionEnd();

    w.sectionEntities();
    for (const DrawnItem& it : drawing.items) {
        const DL_Attributes on(it.layer, 256, -1, "BYLAYER", 1.0);
        switch (it.kind) {
        case DrawnItem::Polyline:
            if (it.points.size() < 2) {
                break;
            }
            dxf.writePolyline(
                w, DL_PolylineData(static_cast<int>(it.points.size()), 0, 0, it.closed ? 1 : 0),
                on);
            for (const auto& [x, y] : it.points) {
                dxf.writeVertex(w, DL_VertexData(x, flip(y), 0, 0));
            }
            dxf.writePolylineEnd(w);
            break;
        case DrawnItem::Line:
            dxf.writeLine(w,
                          DL_LineData(it.points[0][0], flip(it.points[0][1]), 0, it.points[1][0],
                                      flip(it.points[1][1]), 0),
                          on);
            break;
        case DrawnItem::Circle:
            dxf.writeCircle(w, DL_CircleData(it.x, flip(it.y), 0, it.size), on);
            break;
        case DrawnItem::Text: {
            const std::string text = dxfText(it.text);
            if (!text.empty()) {
                dxf.writeText(w,
                              DL_TextData(it.x, flip(it.y), 0, it.x, flip(it.y), 0,
                                          it.size > 0 ? it.size : 2.5, 1.0, 0, it.hAlign, it.vAlign,
                                          text, "Standard", -it.angle * kRadiansPerDegree),
                              on);
            }
            break;
        }
        }
    }
    w.sectionEnd();
    w.ownObjects(true);
    dxf.writeObjects(w);
    dxf.writeObjectsEnd(w);
    w.ownObjects(false);
    w.dxfEOF();
    return w.text();
}

} // namespace geodome
