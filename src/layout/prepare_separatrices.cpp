#include "layout/prepare_separatrices.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"
#include "layout/polyline_distance.hpp"

namespace crossquad {

void reportStartProblems(const SeparatrixStarts& starts, std::vector<LayoutDefect>& defects) {
  for (const auto& p : starts.problems)
    defects.push_back({LayoutDefectKind::SeparatrixStart, p.what + ": traced with the exits found", p.where, true});
}

std::vector<bool> findTwinSeparatrices(const SeparatrixStarts& starts, const TracedSeparatrices& traced, double h,
                                       std::vector<LayoutDefect>& defects) {
  std::vector<bool> twin(traced.lines.size(), false);
  for (std::size_t li = 0; li < traced.lines.size(); ++li) {
    const TracedSeparatrix& a = traced.lines[li];
    const SeparatrixStart& sa = starts.starts[a.start];
    if (a.end != TraceEnd::Singularity || sa.source != SeparatrixSource::FieldSingularity) continue;
    for (std::size_t lj = 0; lj < li; ++lj) {
      const TracedSeparatrix& b = traced.lines[lj];
      const SeparatrixStart& sb = starts.starts[b.start];
      if (twin[lj] || b.end != TraceEnd::Singularity || sb.source != SeparatrixSource::FieldSingularity) continue;
      const bool same = (sb.sourceIndex == a.endSingularity && b.endSingularity == sa.sourceIndex) ||
                        (sb.sourceIndex == sa.sourceIndex && b.endSingularity == a.endSingularity);
      if (!same || a.endSingularity == sa.sourceIndex) continue;
      const double far = polylineDistance(a.polyline, b.polyline);
      if (far < layout_tol::kTwinSpread * a.length) {
        twin[li] = true;
        defects.push_back({LayoutDefectKind::TwinSeparatrix,
                           "separatrix from " + pointText(sa.origin) + " to " + pointText(a.polyline.back()) +
                               " is the twin of an earlier one (at most " + std::to_string(far / h) +
                               " h away): dropped",
                           a.polyline[a.polyline.size() / 2], true});
        break;
      }
    }
  }
  return twin;
}

namespace {

/// The interior angle (degrees) of domain `domain` at mesh vertex v: the angles at v
/// of its triangles in that domain, summed.
double interiorAngleDegrees(const TriangleMesh& mesh, int v, int domain) {
  double angle = 0;
  for (int t : mesh.vertexTriangles(v)) {
    if (mesh.triangleDomain(t) != domain) continue;
    const auto& tri = mesh.triangle(t);
    const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    const Eigen::Vector2d a = mesh.point(tri[(k + 1) % 3]) - mesh.point(v),
                          b = mesh.point(tri[(k + 2) % 3]) - mesh.point(v);
    angle += std::abs(plane::turnAngle(a, b));
  }
  return plane::degrees(angle);
}

}  // namespace

std::vector<bool> findLinesIntoSharpTips(const TriangleMesh& mesh, const SeparatrixStarts& starts,
                                         const TracedSeparatrices& traced, std::vector<LayoutDefect>& defects) {
  std::vector<bool> dropped(traced.lines.size(), false);
  for (std::size_t li = 0; li < traced.lines.size(); ++li) {
    const TracedSeparatrix& line = traced.lines[li];
    if (line.end != TraceEnd::Corner || line.endVertex < 0 || line.segmentDomain.empty()) continue;
    const double angle = interiorAngleDegrees(mesh, line.endVertex, line.segmentDomain.back());
    if (!(angle < layout_tol::kSharpTipDegrees)) continue;
    dropped[li] = true;
    const SeparatrixStart& st = starts.starts[line.start];
    defects.push_back({LayoutDefectKind::LineIntoSharpTip,
                       "separatrix from " + pointText(st.origin) + " ends at a sharp corner (" +
                           std::to_string(static_cast<int>(std::round(angle))) + " deg) at " +
                           pointText(mesh.point(line.endVertex)) + ", which takes one quad: dropped",
                       mesh.point(line.endVertex), true});
  }
  return dropped;
}

std::vector<bool> cutLimitCycles(TracedSeparatrices& traced, const LocalSizeField& localSize,
                                 std::vector<LayoutDefect>& defects) {
  std::vector<bool> cutAtCrossing(traced.lines.size(), false);
  std::vector<const std::vector<Eigen::Vector2d>*> finalLines;
  std::vector<int> bounded;
  for (std::size_t li = 0; li < traced.lines.size(); ++li) {
    const TraceEnd e = traced.lines[li].end;
    if (e == TraceEnd::LengthBound || e == TraceEnd::StepBound)
      bounded.push_back(static_cast<int>(li));
    else
      finalLines.push_back(&traced.lines[li].polyline);
  }
  for (int li : bounded) {
    TracedSeparatrix& tl = traced.lines[li];
    if (tl.polyline.size() < 3) continue;
    const double local = localSize(tl.polyline.front());
    Eigen::Vector2d x;
    const int seg = firstCrossing(tl.polyline, finalLines, layout_tol::kCycleCutStart * local,
                                  layout_tol::kCycleSelfGap * local, x);
    if (seg < 0) continue;
    defects.push_back({LayoutDefectKind::LimitCycleCut,
                       "separatrix from " + pointText(tl.polyline.front()) + " stopped by the " + traceEndName(tl.end) +
                           " (a limit cycle): cut where it first crosses a line, at " + pointText(x),
                       x, true});
    tl.polyline.resize(seg + 1);
    tl.polyline.push_back(x);
    tl.segmentDomain.resize(seg + 1);
    tl.length = plane::polylineLength(tl.polyline);
    cutAtCrossing[li] = true;
    finalLines.push_back(&tl.polyline);
  }
  return cutAtCrossing;
}

int firstCrossing(const std::vector<Eigen::Vector2d>& line,
                  const std::vector<const std::vector<Eigen::Vector2d>*>& others, double skip, double selfGap,
                  Eigen::Vector2d& point) {
  // Bounding boxes of chunks of kCrossingChunk segments prune the test.
  struct Chunk {
    const std::vector<Eigen::Vector2d>* poly;
    std::size_t first, last;
    Eigen::Vector2d lo, hi;
    bool self;
  };
  const std::size_t chunk = layout_tol::kCrossingChunk;
  std::vector<Chunk> chunks;
  auto addChunks = [&](const std::vector<Eigen::Vector2d>* poly, bool self) {
    for (std::size_t i = 0; i + 1 < poly->size(); i += chunk) {
      Chunk c{poly, i, std::min(i + chunk, poly->size() - 1), (*poly)[i], (*poly)[i], self};
      for (std::size_t k = c.first; k <= c.last; ++k) {
        c.lo = c.lo.cwiseMin((*poly)[k]);
        c.hi = c.hi.cwiseMax((*poly)[k]);
      }
      chunks.push_back(c);
    }
  };
  for (const auto* o : others) addChunks(o, false);
  addChunks(&line, true);
  std::vector<double> arc(line.size(), 0);
  for (std::size_t i = 1; i < line.size(); ++i) arc[i] = arc[i - 1] + (line[i] - line[i - 1]).norm();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (arc[i + 1] <= skip) continue;
    const Eigen::Vector2d a0 = line[i], r = line[i + 1] - a0;
    const Eigen::Vector2d lo = a0.cwiseMin(line[i + 1]), hi = a0.cwiseMax(line[i + 1]);
    double bestT = 2;
    for (const Chunk& c : chunks) {
      if ((c.lo.array() > hi.array()).any() || (c.hi.array() < lo.array()).any()) continue;
      for (std::size_t k = c.first; k < c.last; ++k) {
        if (c.self && (k + 2 > i || arc[i] - arc[k + 1] < selfGap)) continue;
        const Eigen::Vector2d b0 = (*c.poly)[k], sv = (*c.poly)[k + 1] - b0;
        double t = 0, u = 0;
        if (!plane::lineIntersection(a0, r, b0, sv, layout_tol::kParallel, t, u)) continue;
        if (t < 0 || t > 1 || u < 0 || u > 1) continue;
        if (arc[i] + t * r.norm() <= skip) continue;
        bestT = std::min(bestT, t);
      }
    }
    if (bestT <= 1) {
      point = a0 + bestT * r;
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace crossquad
