// The traced separatrices made ready for the layout graph (paper section 3.3, and
// the clean-up numerics make necessary before it): problems of the starts reported,
// twins dropped, and the lines that a limit cycle stopped cut where they first cross
// another line.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"
#include "layout/local_size_field.hpp"
#include "topology/separatrix_starts.hpp"
#include "topology/trace_separatrix.hpp"

namespace crossquad {

/// A singularity with fewer or more exits than its valence still gets the lines it
/// has: the faces around it then have other corner counts, which their patterns take.
/// One repaired defect per problem of `starts`.
void reportStartProblems(const SeparatrixStarts& starts, std::vector<LayoutDefect>& defects);

/// Twins: a separatrix joining singularities A and B traced from both ends (the way
/// back was not recognised at the far end) gives two lines a few h apart and a thin
/// lens between them; the later one is dropped when no point of it is farther from
/// the earlier one than kTwinSpread of its length (two genuinely different
/// connections, round a hole, are much farther apart). Per line of `traced`: dropped.
/// h: the mean background edge length (for the message).
std::vector<bool> findTwinSeparatrices(const SeparatrixStarts& starts, const TracedSeparatrices& traced, double h,
                                       std::vector<LayoutDefect>& defects);

/// Lines that end at a sharp convex corner (interior angle below kSharpTipDegrees in
/// the line's domain): dropped, one repaired defect each; the faces they would have
/// cut are meshed as they come (a singularity left with fewer lines is meshed by the
/// patterns of its faces). Per line of `traced`: dropped.
std::vector<bool> findLinesIntoSharpTips(const TriangleMesh& mesh, const SeparatrixStarts& starts,
                                         const TracedSeparatrices& traced, std::vector<LayoutDefect>& defects);

/// Lines stopped by the length or step bound (limit cycles: gear12's lines wind round
/// the rim for ever) are cut where they first cross another line or their own earlier
/// part, beyond kCycleCutStart local h from their start: they end there as a
/// T-junction, as in a motorcycle graph. The others come first, so a cut line never
/// ends on a piece of line that is cut away later. Per line of `traced`: cut (its
/// polyline, segment domains and length shortened in place).
std::vector<bool> cutLimitCycles(TracedSeparatrices& traced, const LocalSizeField& localSize,
                                 std::vector<LayoutDefect>& defects);

/// The first point (by arc length, beyond `skip`) where `line` crosses one of
/// `others` or its own part more than `selfGap` of arc length back: the index of the
/// segment and the point; -1 when none.
int firstCrossing(const std::vector<Eigen::Vector2d>& line,
                  const std::vector<const std::vector<Eigen::Vector2d>*>& others, double skip, double selfGap,
                  Eigen::Vector2d& point);

}  // namespace crossquad
