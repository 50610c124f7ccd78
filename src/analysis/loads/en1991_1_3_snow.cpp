// EN 1991-1-3, snow loads: the roof shape coefficient of Table 5.2.
#include "analysis/analysis.hpp"

namespace geodome {

double snowShape(double alpha) {
    return alpha <= 30 ? 0.8 : alpha >= 60 ? 0.0 : 0.8 * (60 - alpha) / 30;
}

} // namespace geodome
