#pragma once
// SVG pictures of one cell in the spirit of the paper's Fig. 4 and Fig. 6: the cube with its corner
// signs, face saddles and body saddles, the TPTD tetrahedra, the PL isosurface of the TPTD
// decomposition and, beside it, the trilinear isosurface (marching tetrahedra on a fine Kuhn grid).
// Start here: cell_svg; `tptd cases regenerate` writes one per catalogue_cells() entry into
// docs/cases/.
#include <string>

#include "tptd/cell.h"

namespace tptd::cases {

// @param[in] cell      the eight corner values
// @param[in] isovalue  the isosurface drawn, and the corner signs (red above, blue below)
// @param[in] title     the caption's text, inserted as it is (not XML-escaped)
// @return  a complete 750 x 260 SVG document
// @throws std::invalid_argument, ImpossibleCaseError  from decompose_tptd (core's tptd.h)
std::string cell_svg(const Cell& cell, double isovalue, const std::string& title);

}  // namespace tptd::cases
