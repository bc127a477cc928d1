// Points that one global id names more than once on a process. Pieces of one
// mesh appended on one rank (a .pvtu read by fewer ranks than wrote it, as
// ParaView's reader does) keep one copy each of the points they share, under
// one id; left apart, the copies make the seam between the pieces a boundary.
#ifndef paraadapt_RepeatedIds_h
#define paraadapt_RepeatedIds_h

#include "Types.h"

#include <vector>

namespace paraadapt
{
/// Per point, the first point with its global id (itself for the first),
/// or an empty vector when no id repeats, the usual case: that is found with
/// a bitmap over the ids' range when it is small, else a hash set, without a
/// sort. O(n).
std::vector<Index> FirstPointOfEachId(const std::vector<GlobalId>& ids);
} // namespace paraadapt

#endif
