// The colours of strut types, the same on the assembly map, the report page and the glTF.
#pragma once

#include <array>
#include <cstddef>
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

} // namespace geodome
