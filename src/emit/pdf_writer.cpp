#include "pdf_writer.hpp"

#include "svg_reader.hpp"

#include <cmath>
#include <fmt/format.h>

namespace geodome {
namespace {

constexpr double kPointsPerMm = 72 / 25.4;
constexpr double kPi = 3.14159265358979323846;
constexpr double kLineWidth = 0.2; // mm
// Helvetica's cap height over its size: a centred label's baseline sits this much below.
constexpr double kCentralDrop = 0.359;

// Helvetica's advance widths (its AFM, per 1000 of the size), for ASCII 32 to 126.
constexpr int kWidths[95] = {
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333,  278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667,  611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278,  556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500,  500, 334, 260, 334, 584};

std::string num(double v) {
    std::string s = fmt::format("{:.4f}", v);
    while (s.back() == '0') {
        s.pop_back();
    }
    if (s.back() == '.') {
        s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

// A PDF string literal of ASCII; anything else as '?'.
std::string literal(const std::string& utf8, double* width) {
    std::string out = "(";
    *width = 0;
    for (std::size_t i = 0; i < utf8.size(); ++i) {
        auto c = static_cast<unsigned char>(utf8[i]);
        if (c >= 0x80) {
            while (i + 1 < utf8.size() &&
                   (static_cast<unsigned char>(utf8[i + 1]) & 0xc0) == 0x80) {
                ++i;
            }
            c = '?';
        }
        if (c < 32 || c > 126) {
            c = ' ';
        }
        *width += kWidths[c - 32] / 1000.0;
        if (c == '(' || c == ')' || c == '\\') {
            out += '\\';
        }
        out += static_cast<char>(c);
    }
    return out + ")";
}

std::string page(const Drawing& d) {
    // In millimetres with y down, as the SVG: one matrix for the page.
    std::string s = fmt::format("{} 0 0 {} 0 {} cm\n{} w 1 J 1 j\n", num(kPointsPerMm),
                                num(-kPointsPerMm), num(d.height * kPointsPerMm), num(kLineWidth));
    std::string layer;
    auto use = [&](const std::string& l) {
        if (l == layer) {
            return;
        }
        layer = l;
        s += l == "CUT"     ? "1 0 0 RG [] 0 d\n"
             : l == "SCORE" ? "0 0 1 RG [2 1] 0 d\n"
                            : "0 G [] 0 d\n";
    };
    for (const DrawnItem& it : d.items) {
        switch (it.kind) {
        case DrawnItem::Polyline:
        case DrawnItem::Line:
            if (it.points.size() < 2) {
                break;
            }
            use(it.layer);
            for (std::size_t i = 0; i < it.points.size(); ++i) {
                s += fmt::format("{} {} {}\n", num(it.points[i][0]), num(it.points[i][1]),
                                 i ? "l" : "m");
            }
            s += it.closed ? "h S\n" : "S\n";
            break;
        case DrawnItem::Circle: {
            use(it.layer);
            const double r = it.size, k = 0.5522847498 * r, x = it.x, y = it.y;
            s += fmt::format("{} {} m\n", num(x + r), num(y));
            s += fmt::format("{} {} {} {} {} {} c\n", num(x + r), num(y + k), num(x + k),
                             num(y + r), num(x), num(y + r));
            s += fmt::format("{} {} {} {} {} {} c\n", num(x - k), num(y + r), num(x - r),
                             num(y + k), num(x - r), num(y));
            s += fmt::format("{} {} {} {} {} {} c\n", num(x - r), num(y - k), num(x - k),
                             num(y - r), num(x), num(y - r));
            s += fmt::format("{} {} {} {} {} {} c h S\n", num(x + k), num(y - r), num(x + r),
                             num(y - k), num(x + r), num(y));
            break;
        }
        case DrawnItem::Text: {
            double width = 0;
            const std::string str = literal(it.text, &width);
            if (it.text.empty()) {
                break;
            }
            // Glyphs along (cos a, sin a) on the y-down page, their up along (sin a, -cos a).
            const double a = it.angle * kPi / 180, size = it.size > 0 ? it.size : 2.5;
            const double c = std::cos(a), sn = std::sin(a);
            const double along = -width * size * (it.hAlign == 1 ? 0.5 : it.hAlign == 2 ? 1 : 0);
            const double up = it.vAlign == 2 ? -kCentralDrop * size : 0;
            const double x = it.x + along * c + up * sn, y = it.y + along * sn - up * c;
            s += fmt::format("BT /F1 {} Tf {} {} {} {} {} {} Tm 0 g {} Tj ET\n", num(size), num(c),
                             num(sn), num(sn), num(-c), num(x), num(y), str);
            break;
        }
        }
    }
    return s;
}

} // namespace

std::string pdfFromSvgs(const std::vector<std::string>& svgs, const std::string& title) {
    std::vector<std::string> objects; // object i + 1
    std::string kids;
    for (std::size_t i = 0; i < svgs.size(); ++i) {
        kids += fmt::format("{}{} 0 R", i ? " " : "", 5 + 2 * i);
    }
    double dummy = 0;
    objects.push_back("<< /Type /Catalog /Pages 2 0 R >>");
    objects.push_back(fmt::format("<< /Type /Pages /Kids [{}] /Count {} >>", kids, svgs.size()));
    objects.push_back("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding "
                      "/WinAnsiEncoding >>");
    objects.push_back(fmt::format("<< /Title {} /Producer (geodome) >>", literal(title, &dummy)));
    for (std::size_t i = 0; i < svgs.size(); ++i) {
        const Drawing d = readDrawing(svgs[i]);
        const std::string content = page(d);
        objects.push_back(fmt::format("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 {} {}] "
                                      "/Resources << /Font << /F1 3 0 R >> >> /Contents {} 0 R >>",
                                      num(d.width * kPointsPerMm), num(d.height * kPointsPerMm),
                                      6 + 2 * i));
        objects.push_back(
            fmt::format("<< /Length {} >>\nstream\n{}endstream", content.size(), content));
    }
    std::string out = "%PDF-1.4\n%\xe2\xe3\xcf\xd3\n";
    std::vector<std::size_t> offsets;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        offsets.push_back(out.size());
        out += fmt::format("{} 0 obj\n{}\nendobj\n", i + 1, objects[i]);
    }
    const std::size_t xref = out.size();
    out += fmt::format("xref\n0 {}\n0000000000 65535 f \n", objects.size() + 1);
    for (std::size_t o : offsets) {
        out += fmt::format("{:010} 00000 n \n", o);
    }
    out += fmt::format("trailer\n<< /Size {} /Root 1 0 R /Info 4 0 R >>\nstartxref\n{}\n%%EOF\n",
                       objects.size() + 1, xref);
    return out;
}

} // namespace geodome
