#include "plate.hpp"

#include "core/error.hpp"
#include "fab/units.hpp"
#include "flat_plate.hpp"

#include <algorithm>
#include <string>

namespace geodome {

double leastPlateHubOffset(const Dome& dome, double strutDiameter, double clearance, Unit units) {
    FlatPlateOptions flat;
    flat.width = 3.14159265358979323846 * strutDiameter / 2; // flattened: half the girth
    flat.gap = clearance;
    flat.units = units;
    const std::vector<double> radii = flatPlateEndRadii(dome, flat);
    return radii.empty() ? 0 : *std::max_element(radii.begin(), radii.end());
}

PlateEnd plateEnd(const StrutType& t, const FabricationOptions& o) {
    PlateEnd end;
    end.holeFromEnd = o.boltCircle - (t.hubOffsets[1] - o.overlap);
    end.flatLength = end.holeFromEnd + 1.5 * o.boltHole;
    // The hole needs a hole's width of strut between it and the end, and must lie on the
    // strut.
    if (end.holeFromEnd < o.boltHole || end.flatLength > t.cutLength / 2) {
        throw Error(ErrorCode::InvalidInput,
                    "--bolt-circle " + formatLength(o.boltCircle, o.units) + " puts strut " +
                        t.name + "'s bolt hole " + formatLength(end.holeFromEnd, o.units) +
                        " from its end, which needs from " + formatLength(o.boltHole, o.units) +
                        " (a hole's width) to " +
                        formatLength(t.cutLength / 2 - 1.5 * o.boltHole, o.units) +
                        "; change --bolt-circle, --hub-offset or --overlap");
    }
    return end;
}

} // namespace geodome
