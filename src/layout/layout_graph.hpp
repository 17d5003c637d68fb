// The planar graph of the block layout under construction: nodes, polyline edges
// (boundary / interface chains and separatrix pieces), the crossings between
// separatrices, and the clean-up and face walk that turn it into a BlockLayout.
// Used by buildBlockLayout; separately testable on hand-made polylines.
#pragma once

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
  struct FaceOptions {
    double nodeMerge = 0;     ///< absolute: contract edges shorter than this
    double sliverWidth = 0;   ///< absolute: faces thinner than this lose a separatrix edge
    double cornerAngle = 0;   ///< radians: |interior angle - pi| above this is a corner
    double tangentReach = 0;  ///< absolute: where directions at a node are measured
    int maxRepairRounds = 50;
    double repairCornerAngle = 0;  ///< radians: see LayoutOptions::repairCornerAngleDeg
  };

  /// h: the background edge length (scale of the exactness tolerances).
  explicit LayoutGraph(double h) : h_(h) {}

  int addNode(const Eigen::Vector2d& p, LayoutNodeKind kind, int valence, int meshVertex);
  const LayoutNode& node(int n) const { return nodes_[n]; }
  /// An edge along a boundary / interface curve (curve >= 0) or a separatrix piece,
  /// with the domains on its left and right (-1: outside).
  void addEdge(int from, int to, std::vector<Eigen::Vector2d> polyline, int curve, int separatrix, int left,
               int right);
  /// All crossings between the lines (and of a line with itself): a Crossing node and
  /// a cut on both lines each; a line end lying on another line cuts that line there.
  void addLineCrossings(std::vector<Line>& lines);
  /// The line split at its cuts into edges (both sides in its segment's domain).
  void addLine(const Line& line);

  /// Clean-up (contract short edges, prune dangling separatrix pieces, remove
  /// separatrix edges of sliver faces), then faces, corners and blocks. Problems are
  /// appended to `defects`.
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

  int find(int n) const;
  void contract(double nodeMerge);
  void pruneDangling(std::vector<LayoutDefect>& defects);
  std::vector<Face> faces(double reach) const;
  Eigen::Vector2d halfDirection(int half, double reach) const;

  double h_;
  std::vector<LayoutNode> nodes_;
  mutable std::vector<int> parent_;
  std::vector<Edge> edges_;
  std::vector<int> finalIndex_;
};

}  // namespace crossquad
