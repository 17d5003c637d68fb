// LayoutGraph::finish: the graph stage of the layout in order (each step in the file
// named after it, see layout_graph.hpp).
#include "layout/layout_graph.hpp"

namespace crossquad {

BlockLayout LayoutGraph::finish(const FaceOptions& options, std::vector<LayoutDefect>& defects) {
  opt_ = options;
  // 1. Clean-up: contract short edges, prune dangling separatrix pieces, remove slivers.
  cleanUp(defects);
  // 2. Repairs that add a field line (with setStreamline), each followed by the clean-up.
  addRepairLines(defects);
  // 3. The final faces as blocks; the ones that cannot be are refused (unrepaired defects).
  return extractBlocks(defects);
}

int LayoutGraph::finalNode(int n) const {
  if (n < 0 || finalIndex_.empty()) return -1;
  return finalIndex_[find(n)];
}

}  // namespace crossquad
