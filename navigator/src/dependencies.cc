#include "o4a/navigator/dependencies.h"

#include <nlopt.hpp>

namespace o4a::navigator {

std::string DependencyVersions() {
  return "NLopt " + std::to_string(nlopt::version_major()) + "." + std::to_string(nlopt::version_minor()) +
         "." + std::to_string(nlopt::version_bugfix());
}

}  // namespace o4a::navigator
