// The colours of strut types, the same on the assembly map, the report page and the glTF.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

namespace geodome {

inline const std::array<const char*, 12>& reportPalette() {
    static const std::array<const char*, 12> colours{"#e6194b", "#3cb44b", "#4363d8", "#f58231",
                                                     "#911eb4", "#42d4f4", "#f032e6", "#9a6324",
                                                     "#808000", "#000075", "#469990", "#800000"};
    return colours;
}

/// Strut type t's colour, "#rrggbb".
inline std::string reportColour(std::size_t t) {
    return reportPalette()[t % reportPalette().size()];
}

/// Hub type t's colour: light, spread round the colour wheel by the golden ratio.
inline std::string hubColour(std::size_t t) {
    const double h = std::fmod(static_cast<double>(t) * 0.618033988749895, 1.0), s = 0.55, l = 0.72;
    const double c = (1 - std::abs(2 * l - 1)) * s,
                 x = c * (1 - std::abs(std::fmod(h * 6, 2.0) - 1)), m = l - c / 2;
    const int sector = static_cast<int>(h * 6) % 6;
    const double rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
    char out[8];
    std::snprintf(out, sizeof out, "#%02x%02x%02x",
                  static_cast<int>(std::lround((rgb[sector][0] + m) * 255)),
                  static_cast<int>(std::lround((rgb[sector][1] + m) * 255)),
                  static_cast<int>(std::lround((rgb[sector][2] + m) * 255)));
    return out;
}

} // namespace geodome
