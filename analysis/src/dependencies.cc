#include "o4a/analysis/dependencies.h"

#include <CGAL/version.h>
#include <ceres/version.h>
#include <gudhi/Simplex_tree.h>

#include <nanoflann.hpp>
#include <sstream>

namespace o4a::analysis {

std::string DependencyVersions() {
  std::ostringstream s;
  s << "Ceres " << CERES_VERSION_STRING << ", CGAL " << CGAL_VERSION_STR << ", nanoflann 0x" << std::hex
    << NANOFLANN_VERSION << std::dec << ", GUDHI (header-only), Spectra (header-only)";
  return s.str();
}

}  // namespace o4a::analysis
