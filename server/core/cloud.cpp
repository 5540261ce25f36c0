#include "core/cloud.h"

#include <algorithm>

namespace affmap {

size_t CountFinitePoints(const Cloud& cloud) {
  return static_cast<size_t>(std::count_if(cloud.points.begin(), cloud.points.end(), IsFinitePoint));
}

}  // namespace affmap
