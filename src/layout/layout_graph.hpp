// The planar graph of the block layout under construction: nodes, polyline edges
// (boundary / interface chains and separatrix pieces), the crossings between
// separatrices, and the clean-up and face walk that turn it into a BlockLayout.
// Used by buildBlockLayout; separately testable on hand-made polylines.
//
// Its methods are implemented by step, one file each:
//   layout_graph.cpp               finish(): the steps below in order
//   layout_graph_construction.cpp  nodes, edges, crossings between lines, lines split into edges
//   layout_graph_cleanup.cpp       contraction of short edges, dangling ends, slivers
//   layout_graph_faces.cpp         directions at nodes, the face walk
//   layout_graph_corners.cpp       which nodes of a face are block corners
//   layout_graph_repairs.cpp       repairs that add field lines (and remove lenses)
//   layout_graph_blocks.cpp        the final faces as blocks
// Tolerances: layout_tolerances.hpp.
#pragma once

#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"

namespace crossquad {

class LayoutGraph {
 public:
  /// A point where a line is split: param = segment index + fraction along it.
  struct Cut {
    double param = 0;
    int node = -1;
  };
  /// A separatrix polyline before it is split into edges.
  struct Line {
    std::vector<Eigen::Vector2d> points;
    std::vector<int> segmentDomain;  ///< per segment
    int startNode = -1, endNode = -1;
    int separatrix = -1;
    std::vector<Cut> cuts;
    bool freeEnd = false;  ///< ends inside the domain (length bound)
  };
  /// Lengths below are in units of the local size (setLocalSize; h without one).
  struct FaceOptions {
    double nodeMerge = 0;     ///< contract edges shorter than this
    double sliverWidth = 0;   ///< faces thinner than this lose a separatrix edge
    double cornerAngle = 0;   ///< radians: |interior angle - pi| above this is a corner
    double tangentReach = 0;  ///< where directions at a node are measured
    int maxRepairRounds = 50;
    double repairCornerAngle = 0;  ///< radians: see LayoutOptions::repairCornerAngleDeg
    int maxRepairLines = 0;        ///< repair lines (setStreamline) at most
    int repairCandidates = 16;     ///< seed points tried on a curve no line reaches
  };
  /// The local background edge length at a point.
  using LocalSize = std::function<double(const Eigen::Vector2d&)>;
  /// A field line from `point` in `domain` along the cross branch closest to
  /// `direction`, as traced through the background mesh (the repairs cut it where it
  /// first meets the graph).
  using Streamline = std::function<std::vector<Eigen::Vector2d>(const Eigen::Vector2d& point,
                                                                const Eigen::Vector2d& direction, int domain)>;

  /// h: the background edge length (scale of the exactness tolerances).
  explicit LayoutGraph(double h) : h_(h) {}
  void setLocalSize(LocalSize f) { localSize_ = std::move(f); }
  /// Enables the repairs that add lines; their separatrix indices start at
  /// `separatrixCount` (the traced ones come first).
  void setStreamline(Streamline f, int separatrixCount) {
    streamline_ = std::move(f);
    nextSeparatrix_ = separatrixCount;
  }
  /// The lines the repairs added, in the order of their separatrix indices.
  /// Their start and end nodes are graph node ids (finalNode maps them).
  const std::vector<Separatrix>& repairLines() const { return repairLines_; }
  const std::vector<std::pair<int, int>>& repairEnds() const { return repairEnds_; }

  int addNode(const Eigen::Vector2d& p, LayoutNodeKind kind, int valence, int meshVertex);
  const LayoutNode& node(int n) const { return nodes_[n]; }
  /// An edge along a boundary / interface curve (curve >= 0) or a separatrix piece,
  /// with the domains on its left and right (-1: outside).
  void addEdge(int from, int to, std::vector<Eigen::Vector2d> polyline, int curve, int separatrix, int left, int right);
  /// All crossings between the lines (and of a line with itself): a Crossing node and
  /// a cut on both lines each; a line end lying on another line cuts that line there.
  void addLineCrossings(std::vector<Line>& lines);
  /// The line split at its cuts into edges (both sides in its segment's domain).
  void addLine(const Line& line);

  /// Clean-up (contract short edges, prune dangling separatrix pieces, remove
  /// separatrix edges of sliver faces), the repairs that add field lines (with
  /// setStreamline), then faces, corners and blocks. Problems are appended to `defects`.
  BlockLayout finish(const FaceOptions& options, std::vector<LayoutDefect>& defects);
  /// The index in the finished layout of a node given to addNode (-1 if gone).
  int finalNode(int n) const;

 private:
  struct Edge {
    int from = -1, to = -1;
    std::vector<Eigen::Vector2d> pts;
    int curve = -1, separatrix = -1;
    int left = -1, right = -1;
    bool alive = true;
  };
  struct Face {
    std::vector<int> half;  ///< half-edges 2e (from -> to) / 2e + 1 (to -> from)
    double area = 0, perimeter = 0;
    int domain = -1;
    bool exterior = false;
    bool mixedDomains = false;
    bool usesBothSides = false;
    std::vector<Eigen::Vector2d> polygon;
  };

  /// A face's corners as found (after the weak-corner repair).
  struct Corners {
    std::vector<bool> corner;
    std::vector<double> angle;
    std::vector<std::size_t> at;
    std::string weakRepair;  ///< non-empty when weak corners were taken back
  };
  struct Hit {
    bool found = false;
    double arc = 0;
    int segment = -1;  ///< of the line
    int edge = -1, edgeSegment = -1;
    double edgeParam = 0;
    int node = -1;  ///< when it ends at a node instead (a singularity)
    Eigen::Vector2d point{0, 0};
  };
  struct Seed {
    Eigen::Vector2d point, direction;
    int node = -1;                  ///< an existing node, or ...
    int edge = -1, edgeIndex = -1;  ///< ... the polyline point edgeIndex of edge
  };
  /// The repairs that add lines, in the order they are tried on the faces of a round
  /// (layout_graph_repairs.cpp).
  enum class RepairPass { Hole, Bridge, ReflexCorner, Lens, WindingSide, FewCorners };
  /// What one face offers a repair line: seeds, the edges the line must not end on,
  /// and the defect's message.
  struct RepairAttempt {
    std::vector<Seed> seeds;
    std::set<int> reject;
    std::string what;
  };
  /// Kept over the rounds of repairs.
  struct RepairState {
    std::set<std::pair<int, int>> hopeless;  ///< faces no seed repairs: (first half, size)
    std::set<int> cornerUsed;                ///< nodes (find()) that already got a corner line
    std::set<int> cornerLineSeps;            ///< separatrix ids of the corner lines
    std::set<int> cutLineSeps;               ///< separatrix ids of the lines cutting a face of < 2 corners
  };

  // Construction (layout_graph_construction.cpp).
  int find(int n) const;
  double size(int n) const;
  double sizeAt(const Eigen::Vector2d& p) const { return localSize_ ? localSize_(p) : h_; }

  // Clean-up (layout_graph_cleanup.cpp): contract, prune, slivers, in that order.
  void cleanUp(std::vector<LayoutDefect>& defects);
  void contract(double nodeMerge);
  void contractShortEdges(double nodeMerge);
  void dropTinyLoops(double nodeMerge);
  void dropDoubledEdges(double nodeMerge);
  void pruneDangling(std::vector<LayoutDefect>& defects);
  // Planarisation (layout_graph_planarise.cpp).
  /// Puts a node at every proper crossing of two live edges (not two curves), one at
  /// a time: the number put.
  int planarise(std::vector<LayoutDefect>& defects);
  /// The domain containing p (winding numbers of the curve edges), -1 outside all.
  int domainAt(const Eigen::Vector2d& p) const;
  /// A line piece at a node in `made` (null: any), between two nodes on curves, whose
  /// middle is outside its domain: removed when outside all, else given the domain it is in.
  void relabelLinesBetweenCurves(const std::set<int>* made, std::vector<LayoutDefect>& defects);
  void removeSlivers(std::vector<LayoutDefect>& defects);
  /// What makes a face a sliver (sliverEdge).
  enum class SliverKind {
    Thin,             ///< thinner than the sliver width: nearly coincident lines
    InsideOut,        ///< clockwise: a line outside the domain
    OverlappingLoop,  ///< a separatrix loop from a node back to it with the face on both its sides
  };
  /// The separatrix edge to remove from the first sliver among `fs` (-1: none), where
  /// that sliver is and what kind it is.
  int sliverEdge(const std::vector<Face>& fs, Eigen::Vector2d& where, SliverKind& kind) const;

  // The face walk (layout_graph_faces.cpp).
  std::vector<Face> faces() const;
  /// The half-edge cycles of the faces, walked with the edges at each node sorted by angle.
  std::vector<std::vector<int>> faceCycles() const;
  Face measureFace(std::vector<int> half) const;
  /// The direction of a half-edge at its origin, measured reachScale x tangentReach
  /// local h along it (at most maxReach, and at most kTangentReachMaxFraction of the edge).
  Eigen::Vector2d halfDirection(int half, double reachScale = 1,
                                double maxReach = std::numeric_limits<double>::infinity()) const;
  /// Sorts (angle, half-edge) pairs of one node by the angle of each half-edge,
  /// measured further along where two are nearly equal (writes the angles).
  void sortByDirection(std::vector<std::pair<double, int>>& list) const;
  /// Moves the lines measured inside a boundary node's outside sector to the domain
  /// side of the nearer boundary half-edge (the list is cyclic, counter-clockwise).
  void keepLinesOutOfExteriorSectors(std::vector<std::pair<double, int>>& list) const;
  /// Where the first halves of two lines from the node cross, measures every
  /// half-edge again just beyond the farthest such crossing (where it leaves the disk
  /// round the node, at least minRadius from it) and sorts by that: the order the
  /// rest of the graph sees.
  void orderBeyondCrossings(std::vector<std::pair<double, int>>& list, double minRadius) const;
  int halfOrigin(int half) const { return half % 2 == 0 ? edges_[half / 2].from : edges_[half / 2].to; }
  /// The domain on the left of a half-edge (-1: outside); its twin's is on its right.
  int halfLeftDomain(int half) const { return half % 2 == 0 ? edges_[half / 2].left : edges_[half / 2].right; }
  /// The local size along the face, weighted by edge length (h for an empty face).
  double meanSizeAlong(const Face& f) const;
  /// Arc length of the face's half-edges k0, k0 + 1, ... up to k1 (excluded), cyclically.
  double runLength(const Face& f, std::size_t k0, std::size_t k1) const;

  // Face corners (layout_graph_corners.cpp).
  /// `lastResort`: the face is final (no repair line will be tried on it), so a
  /// step of two lines in one side may be taken as kinks too (see the .cpp).
  Corners faceCorners(const Face& f, bool lastResort = false) const;
  Corners measureCorners(const Face& f) const;
  void takeBackCurveSteps(const Face& f, bool lastResort, Corners& c) const;
  void takeBackWeakCorners(Corners& c) const;
  void takeBackShortFifthSide(const Face& f, Corners& c) const;
  void takeBackCornerClusters(const Face& f, Corners& c) const;

  // Repairs that add field lines (layout_graph_repairs.cpp).
  void addRepairLines(std::vector<LayoutDefect>& defects);
  /// One repair on the faces as they are: true when the graph changed.
  bool repairOneFace(RepairState& state, std::vector<LayoutDefect>& defects);
  /// The seeds a pass offers face `f` (false: the pass does not apply to it).
  bool holeRepair(const Face& f, RepairAttempt& a) const;
  bool bridgeRepair(const Face& f, RepairAttempt& a) const;
  bool reflexCornerRepair(const Face& f, const RepairState& state, RepairAttempt& a) const;
  bool windingSideRepair(const Face& f, RepairAttempt& a) const;
  /// A lens face loses its longer separatrix edge: true when it did.
  bool removeLens(const Face& f, const RepairState& state, std::vector<LayoutDefect>& defects);
  bool fewCornersRepair(const Face& f, RepairAttempt& a) const;
  /// Seeds in the middle of the first side of `f` (between two corners) that turns by
  /// more than kMaxSideTurn, normals into the face; that side's edges go to `reject`.
  std::vector<Seed> windingSideSeeds(const Face& f, std::set<int>& reject) const;
  /// Seeds along a closed run of half-edges (a curve no line reaches), normals to the left.
  std::vector<Seed> runSeeds(const std::vector<int>& run, int count) const;
  Hit firstHit(const std::vector<Eigen::Vector2d>& line, const std::set<int>& ignoreNear, double ignoreArc) const;
  /// Splits edge e at its polyline point / at a point inside segment k: the new node.
  /// With `node` >= 0 that node is the split (planarisation: one node for two edges).
  int splitEdgeAtPoint(int e, int index, int node = -1);
  int splitEdgeInSegment(int e, int k, double t, const Eigen::Vector2d& p, int node = -1);
  /// Traces from the best seed and inserts the line up to where it meets the graph;
  /// false when no seed gives a line that meets an edge outside `reject`.
  bool repairWith(const std::vector<Seed>& seeds, int domain, const std::set<int>& reject, const std::string& what,
                  std::vector<LayoutDefect>& defects);
  /// The seed whose line meets the graph first (-1: none), that line and its hit.
  int bestRepairSeed(const std::vector<Seed>& seeds, int domain, const std::set<int>& reject, Hit& best,
                     std::vector<Eigen::Vector2d>& bestLine) const;

  // Faces to blocks (layout_graph_blocks.cpp).
  BlockLayout extractBlocks(std::vector<LayoutDefect>& defects);
  /// The live nodes and edges into `layout` (finalIndex_): per graph edge, its index there.
  std::vector<int> exportGraph(BlockLayout& layout);
  void reportLoneSingularities(std::vector<LayoutDefect>& defects) const;
  /// Per face: refused because it is the smallest face round a hole of its domain.
  std::vector<bool> refuseFacesAroundHoles(const std::vector<Face>& fs, std::vector<LayoutDefect>& defects) const;
  /// The corners of a face of more than kMaxBlockCorners less its flattest ones.
  std::vector<std::size_t> capCorners(const Face& f, const Corners& c, std::vector<LayoutDefect>& defects) const;
  Block assembleBlock(const Face& f, const std::vector<std::size_t>& at, const std::vector<int>& edgeIndex) const;
  void reportShortSide(const Face& f, const Block& b, const std::vector<std::size_t>& at, const BlockLayout& layout,
                       std::vector<LayoutDefect>& defects) const;

  double h_;
  LocalSize localSize_;
  std::vector<std::pair<int, int>> repairEnds_;  ///< graph nodes of each repair line
  Streamline streamline_;
  int nextSeparatrix_ = 0;
  std::vector<Separatrix> repairLines_;
  FaceOptions opt_;
  mutable std::vector<double> nodeSize_;
  std::vector<LayoutNode> nodes_;
  mutable std::vector<int> parent_;
  std::vector<Edge> edges_;
  std::vector<int> finalIndex_;
};

}  // namespace crossquad
