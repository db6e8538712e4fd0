// SPDX-License-Identifier: BSD-3-Clause
#include "FilterDefaults.h"

namespace meshskeleton
{

GeodesicMethod LargeMeshGeodesics::Choose(GeodesicMethod method, long long numberOfVertices) const
{
  return method == GeodesicMethod::Heat && this->HeatMaximumVertices > 0 &&
      numberOfVertices > this->HeatMaximumVertices
    ? this->Method
    : method;
}

} // namespace meshskeleton
