#include "io/mesh_input_file.hpp"

#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace crossquad {
namespace {

template <typename T>
void readArray(std::istream& in, const char* name, std::vector<T>& out) {
  std::string label;
  // 64 bits whatever size_t is (32 in WebAssembly: a shift by 32 there was undefined).
  unsigned long long count = 0;
  if (!(in >> label) || label != name) throw std::invalid_argument(std::string("mesh file: expected section ") + name);
  if (!(in >> count) || count > (1ULL << 32) || count > out.max_size())
    throw std::invalid_argument(std::string("mesh file: bad count for ") + name);
  out.resize(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < out.size(); ++i) {
    double value;
    if (!(in >> value)) throw std::invalid_argument(std::string("mesh file: section ") + name + " ends early");
    out[i] = static_cast<T>(value);
  }
}

template <typename T>
void writeArray(std::ostream& out, const char* name, const std::vector<T>& data) {
  out << name << ' ' << data.size() << '\n';
  for (std::size_t i = 0; i < data.size(); ++i) out << data[i] << (i + 1 == data.size() || i % 8 == 7 ? '\n' : ' ');
}

}  // namespace

TriangleMeshInput readMeshInput(std::istream& in) {
  std::string magic;
  int version = 0;
  if (!(in >> magic >> version) || magic != "crossquad-mesh" || version != 1)
    throw std::invalid_argument("mesh file: not a crossquad-mesh 1 file");
  TriangleMeshInput m;
  if (!(in >> m.domainCount >> m.curveCount)) throw std::invalid_argument("mesh file: missing domain and curve counts");
  readArray(in, "positions", m.positions);
  readArray(in, "triangles", m.triangles);
  readArray(in, "triangleDomain", m.triangleDomain);
  readArray(in, "constrainedEdges", m.constrainedEdges);
  readArray(in, "constrainedEdgeCurve", m.constrainedEdgeCurve);
  readArray(in, "tangentVertex", m.tangentVertex);
  readArray(in, "tangentCurve", m.tangentCurve);
  readArray(in, "tangentDirection", m.tangentDirection);
  readArray(in, "cornerVertices", m.cornerVertices);
  return m;
}

TriangleMeshInput readMeshInputFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("mesh file: cannot open " + path);
  return readMeshInput(in);
}

void writeMeshInput(std::ostream& out, const TriangleMeshInput& m) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "crossquad-mesh 1\n" << m.domainCount << ' ' << m.curveCount << '\n';
  writeArray(out, "positions", m.positions);
  writeArray(out, "triangles", m.triangles);
  writeArray(out, "triangleDomain", m.triangleDomain);
  writeArray(out, "constrainedEdges", m.constrainedEdges);
  writeArray(out, "constrainedEdgeCurve", m.constrainedEdgeCurve);
  writeArray(out, "tangentVertex", m.tangentVertex);
  writeArray(out, "tangentCurve", m.tangentCurve);
  writeArray(out, "tangentDirection", m.tangentDirection);
  writeArray(out, "cornerVertices", m.cornerVertices);
}

}  // namespace crossquad
