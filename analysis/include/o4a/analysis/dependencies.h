#pragma once
#include <string>

namespace o4a::analysis {
// Versions of the libraries the analysis toolkit links (Ceres, CGAL, Spectra, GUDHI, nanoflann).
std::string DependencyVersions();
}  // namespace o4a::analysis
