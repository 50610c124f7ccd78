// geodome's own SVG drawings read back, for the writers that draw them again in another
// format (DXF, PDF): every outline, line, circle and label in document order, on the layer
// its group names, in the SVG's own frame (mm, y down). Only what geodome writes: paths of
// M, L and Z; <defs>, <title> and <desc> and a sheet's white ground left out.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace geodome {

struct DrawnItem {
    enum Kind { Polyline, Line, Circle, Text } kind = Polyline;
    std::string layer;                         // CUT (group "cut"), SCORE (group "score") or LABEL
    std::vector<std::array<double, 2>> points; // a polyline's, or a line's two ends
    bool closed = false;
    double x = 0, y = 0; // a circle's centre, a label's anchor
    double size = 0;     // a circle's radius, a label's font size
    double angle = 0;    // a label's rotate(): degrees clockwise on the page
    int hAlign = 0;      // 0 start, 1 middle, 2 end (text-anchor)
    int vAlign = 0;      // 0 baseline, 2 central (dominant-baseline)
    std::string text;    // UTF-8
};

struct Drawing {
    double width = 0, height = 0; // the viewBox, mm
    std::vector<DrawnItem> items;
};

/// Throws Error(InvalidInput) for a path geodome does not write.
Drawing readDrawing(const std::string& svg);

} // namespace geodome
