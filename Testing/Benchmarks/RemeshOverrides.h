// Remesher option overrides for the benchmark drivers' experiments:
// PARAADAPT_REMESH="name=value,..." (a bare name means 1), applied to a
// RemeshOptions before a run. remesh_spread.sh varies options through it.
#ifndef paraadapt_RemeshOverrides_h
#define paraadapt_RemeshOverrides_h

#include "Remesher.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace paraadapt_bench
{
/// Applies the overrides of PARAADAPT_REMESH (if set) to `options`; false,
/// with the offending name in `unknown`, on a name it does not know.
inline bool ApplyRemeshOverrides(paraadapt::RemeshOptions& options, std::string& unknown)
{
  const char* overrides = std::getenv("PARAADAPT_REMESH");
  if (!overrides)
    return true;
  const std::string list = overrides;
  std::size_t start = 0;
  while (start < list.size())
  {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, end - start);
    const std::size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const double value = eq == std::string::npos ? 1.0 : std::atof(item.c_str() + eq + 1);
    if (name == "insertionDistance")
      options.insertionDistance = value;
    else if (name == "featureInsertionDistance")
      options.featureInsertionDistance = value;
    else if (name == "insertionQuality")
      options.insertionQuality = value;
    else if (name == "delaunay")
      options.delaunayInsertion = value != 0;
    else if (name == "passes")
      options.passes = static_cast<int>(value);
    else if (name == "swap")
      options.swap = value != 0;
    else if (name == "smooth")
      options.smooth = value != 0;
    else if (name == "collapse")
      options.collapse = value != 0;
    else if (name == "collapseQuality")
      options.collapseQuality = value;
    else if (name == "collapseQualityRatio")
      options.collapseQualityRatio = value;
    else if (name == "collapseNewEdgeLength")
      options.collapseNewEdgeLength = value;
    else if (name == "renumber")
      options.renumber = value != 0;
    else if (name == "swapQuality")
      options.swapQuality = value;
    else if (name == "badQuality")
      options.badQuality = value;
    else if (name == "swapSurface")
      options.swapSurface = value != 0;
    else if (name == "smoothQualityGain")
      options.smoothQualityGain = value;
    else if (name == "smoothLengthGain")
      options.smoothLengthGain = value;
    else if (name == "splitOffset")
      options.splitOffset = value;
    else if (name == "maxCavityTets")
      options.maxCavityTets = static_cast<int>(value);
    else
    {
      unknown = name;
      return false;
    }
    start = end + 1;
  }
  return true;
}
} // namespace paraadapt_bench

#endif
