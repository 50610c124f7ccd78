// PDF of geodome's drawings (issue 24: a paper model as one file to print): a page each, at
// true size, so that printing at 100% (no "fit to page") gives the model's size. Cut lines
// red and folds blue dashed, 0.2 mm wide so that a printer shows them; labels in the
// standard Helvetica (no font embedded). Written here, with no compression and no date, so
// the same drawings give the same bytes.
#pragma once

#include <string>
#include <vector>

namespace geodome {

/// One page per SVG (geodome's own, as svg_reader reads them), titled `title`.
std::string pdfFromSvgs(const std::vector<std::string>& svgs, const std::string& title);

} // namespace geodome
