#include "io/cad_model_codec.h"

#include "geometry/nurbs/offset_surface.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "io/unconverted_surface.h"

#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>

namespace ab::cad {
namespace {

constexpr char kMagic[8] = {'A', 'B', 'C', 'A', 'D', 'M', 'D', 'L'};

enum class SurfaceCode : std::uint8_t { None = 0, Nurbs = 1, Reparam = 2, Offset = 3 };

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void putCount(std::size_t n) { put(static_cast<std::uint32_t>(n)); }
  void putString(std::string_view s) {
    putCount(s.size());
    bytes_.append(s);
  }
  void putDoubles(const std::vector<double>& v) {
    putCount(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  void putSection(const char (&tag)[5], const ByteWriter& payload) {
    bytes_.append(tag, 4);
    put(static_cast<std::uint64_t>(payload.bytes_.size()));
    bytes_.append(payload.bytes_);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : rest_(bytes) {}
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::size_t getCount() {
    const std::uint32_t n = get<std::uint32_t>();
    // Every counted item takes at least one byte: a count above the bytes left is a broken transfer.
    if (n > rest_.size()) throw std::runtime_error("CAD transfer: count beyond its data");
    return n;
  }
  std::string getString() { return std::string(take(getCount())); }
  std::vector<double> getDoubles() {
    const std::size_t n = getCount();
    std::vector<double> v(n);
    const std::string_view bytes = take(n * sizeof(double));
    // An empty vector's data() may be null, and memcpy from or to null is undefined even for 0 bytes.
    if (n > 0) std::memcpy(v.data(), bytes.data(), n * sizeof(double));
    return v;
  }
  std::string_view take(std::size_t n) {
    if (n > rest_.size()) throw std::runtime_error("CAD transfer: truncated");
    std::string_view s = rest_.substr(0, n);
    rest_.remove_prefix(n);
    return s;
  }
  bool empty() const { return rest_.empty(); }

 private:
  std::string_view rest_;
};

void putNurbs(ByteWriter& w, const NurbsSurface& n) {
  w.put(static_cast<std::int32_t>(n.degreeU()));
  w.put(static_cast<std::int32_t>(n.degreeV()));
  w.put(static_cast<std::int32_t>(n.countU()));
  w.put(static_cast<std::int32_t>(n.countV()));
  w.putDoubles(n.knotsU());
  w.putDoubles(n.knotsV());
  std::vector<double> cw;
  for (const glm::dvec4& c : n.homogeneousControlPoints()) cw.insert(cw.end(), {c.x, c.y, c.z, c.w});
  w.putDoubles(cw);
}

std::shared_ptr<const NurbsSurface> getNurbs(ByteReader& r) {
  const int p = r.get<std::int32_t>(), q = r.get<std::int32_t>();
  const int nu = r.get<std::int32_t>(), nv = r.get<std::int32_t>();
  std::vector<double> ku = r.getDoubles(), kv = r.getDoubles(), flat = r.getDoubles();
  std::vector<glm::dvec4> cw;
  for (std::size_t i = 0; i + 3 < flat.size(); i += 4) cw.emplace_back(flat[i], flat[i + 1], flat[i + 2], flat[i + 3]);
  // Sizes and degrees are checked again (std::invalid_argument is a runtime error, as the decoder's own).
  return std::make_shared<NurbsSurface>(
      NurbsSurface::fromHomogeneous(p, q, std::move(ku), std::move(kv), nu, nv, std::move(cw)));
}

ParamMap getMap(ByteReader& r) {
  std::vector<double> breaks = r.getDoubles();
  return breaks.empty() ? ParamMap::identity() : ParamMap::halfAngle(std::move(breaks));
}

// A NURBS (Nurbs) or a NURBS under the half-angle parameter maps of a reparameterized CAD face (Reparam).
void putBasis(ByteWriter& w, const NurbsData& data) {
  const bool maps = !data.mapBreaksU.empty() || !data.mapBreaksV.empty();
  w.put(maps ? SurfaceCode::Reparam : SurfaceCode::Nurbs);
  putNurbs(w, *data.surface);
  if (maps) {
    w.putDoubles(data.mapBreaksU);
    w.putDoubles(data.mapBreaksV);
  }
}

std::shared_ptr<const Surface> getBasis(ByteReader& r, SurfaceCode code) {
  std::shared_ptr<const NurbsSurface> n = getNurbs(r);
  if (code == SurfaceCode::Nurbs) return n;
  ParamMap mu = getMap(r);
  ParamMap mv = getMap(r);
  return std::make_shared<ReparamNurbsSurface>(std::move(n), std::move(mu), std::move(mv));
}

// The surface answers with its NURBS data (Surface::nurbsData): the NURBS itself, or a NURBS under the
// half-angle parameter maps, or the offset of either (Offset: the distance, then the basis).
void putSurface(ByteWriter& w, const Surface* s) {
  const std::optional<NurbsData> data = s ? s->nurbsData() : std::nullopt;
  if (!data || !data->surface) {  // UnconvertedSurface (or none): the face keeps its index and domain
    w.put(SurfaceCode::None);
    return;
  }
  if (data->offset != 0.0) {
    w.put(SurfaceCode::Offset);
    w.put(data->offset);
  }
  putBasis(w, *data);
}

std::shared_ptr<const Surface> getSurface(ByteReader& r, const ParamDomain& domain) {
  switch (const SurfaceCode code = r.get<SurfaceCode>()) {
    case SurfaceCode::None:
      return std::make_shared<UnconvertedSurface>(domain);
    case SurfaceCode::Nurbs:
    case SurfaceCode::Reparam:
      return getBasis(r, code);
    case SurfaceCode::Offset: {
      const double distance = r.get<double>();
      const SurfaceCode basis = r.get<SurfaceCode>();
      if (basis != SurfaceCode::Nurbs && basis != SurfaceCode::Reparam)
        throw std::runtime_error("CAD transfer: bad offset basis code");
      return std::make_shared<OffsetSurface>(getBasis(r, basis), distance);
    }
  }
  throw std::runtime_error("CAD transfer: unknown surface code");
}

std::vector<double> flatten(const std::vector<glm::dvec2>& p) {
  std::vector<double> out;
  out.reserve(2 * p.size());
  for (const glm::dvec2& q : p) out.insert(out.end(), {q.x, q.y});
  return out;
}

ByteWriter metaSection(const SurfaceModel& m) {
  ByteWriter w;
  w.putString(m.lengthUnit);
  w.putCount(m.properties.size());
  for (const auto& [key, value] : m.properties) {
    w.putString(key);
    w.putString(value);
  }
  w.putCount(m.warnings.size());
  for (const std::string& s : m.warnings) w.putString(s);
  return w;
}

void readMeta(ByteReader r, SurfaceModel& m) {
  m.lengthUnit = r.getString();
  for (std::size_t i = 0, n = r.getCount(); i < n; ++i) {
    std::string key = r.getString();
    m.properties.emplace_back(std::move(key), r.getString());
  }
  for (std::size_t i = 0, n = r.getCount(); i < n; ++i) m.warnings.push_back(r.getString());
}

ByteWriter faceSection(const SurfaceModel& m) {
  ByteWriter w;
  w.putCount(m.faces.size());
  for (const ModelFace& f : m.faces) {
    w.putString(f.name);
    w.put(f.domain);
    putSurface(w, f.surface.get());
    w.putCount(f.trims.size());
    for (const TrimLoop& loop : f.trims) {
      w.put(static_cast<std::uint8_t>(loop.outer));
      w.putDoubles(flatten(loop.uv));
    }
  }
  return w;
}

void readFaces(ByteReader r, SurfaceModel& m) {
  for (std::size_t i = 0, n = r.getCount(); i < n; ++i) {
    ModelFace f;
    f.name = r.getString();
    f.domain = r.get<ParamDomain>();
    f.surface = getSurface(r, f.domain);
    for (std::size_t k = 0, loops = r.getCount(); k < loops; ++k) {
      TrimLoop loop;
      loop.outer = r.get<std::uint8_t>() != 0;
      const std::vector<double> uv = r.getDoubles();
      for (std::size_t j = 0; j + 1 < uv.size(); j += 2) loop.uv.emplace_back(uv[j], uv[j + 1]);
      f.trims.push_back(std::move(loop));
    }
    m.faces.push_back(std::move(f));
  }
}

ByteWriter edgeSection(const SurfaceModel& m) {
  ByteWriter w;
  w.putCount(m.edges.size());
  for (const ModelEdge& e : m.edges) {
    w.put(static_cast<std::uint8_t>(e.degenerate));
    w.putDoubles(e.t);
    std::vector<double> xyz;
    xyz.reserve(3 * e.points.size());
    for (const glm::dvec3& p : e.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    w.putDoubles(xyz);
    w.putCount(e.uses.size());
    for (const EdgeUse& u : e.uses) {
      w.put(static_cast<std::int32_t>(u.face));
      w.putDoubles(flatten(u.uv));
    }
  }
  w.putCount(m.faces.size());
  for (const ModelFace& f : m.faces) {
    w.putCount(f.boundary.size());
    for (const std::vector<LoopEdge>& loop : f.boundary) {
      w.putCount(loop.size());
      for (const LoopEdge& le : loop) {
        w.put(static_cast<std::int32_t>(le.edge));
        w.put(static_cast<std::int32_t>(le.use));
        w.put(static_cast<std::uint8_t>(le.reversed));
      }
    }
  }
  return w;
}

// Read after the faces (whatever the section order): references are checked against both.
void readEdges(ByteReader r, SurfaceModel& m) {
  for (std::size_t i = 0, n = r.getCount(); i < n; ++i) {
    ModelEdge e;
    e.degenerate = r.get<std::uint8_t>() != 0;
    e.t = r.getDoubles();
    const std::vector<double> xyz = r.getDoubles();
    if (xyz.size() != 3 * e.t.size()) throw std::runtime_error("CAD transfer: edge points do not match parameters");
    for (std::size_t j = 0; j < e.t.size(); ++j) e.points.emplace_back(xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2]);
    for (std::size_t k = 0, uses = r.getCount(); k < uses; ++k) {
      EdgeUse u;
      u.face = r.get<std::int32_t>();
      const std::vector<double> uv = r.getDoubles();
      if (uv.size() != 2 * e.t.size() || u.face < 0 || static_cast<std::size_t>(u.face) >= m.faces.size())
        throw std::runtime_error("CAD transfer: bad edge use");
      for (std::size_t j = 0; j < e.t.size(); ++j) u.uv.emplace_back(uv[2 * j], uv[2 * j + 1]);
      e.uses.push_back(std::move(u));
    }
    m.edges.push_back(std::move(e));
  }
  if (r.getCount() != m.faces.size()) throw std::runtime_error("CAD transfer: edge section's face count differs");
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (std::size_t k = 0, loops = r.getCount(); k < loops; ++k) {
      std::vector<LoopEdge> loop;
      for (std::size_t j = 0, n = r.getCount(); j < n; ++j) {
        LoopEdge le;
        le.edge = r.get<std::int32_t>();
        le.use = r.get<std::int32_t>();
        le.reversed = r.get<std::uint8_t>() != 0;
        if (le.edge < 0 || static_cast<std::size_t>(le.edge) >= m.edges.size() || le.use < 0 ||
            static_cast<std::size_t>(le.use) >= m.edges[static_cast<std::size_t>(le.edge)].uses.size() ||
            m.edges[static_cast<std::size_t>(le.edge)].uses[static_cast<std::size_t>(le.use)].face !=
                static_cast<int>(f))
          throw std::runtime_error("CAD transfer: bad boundary edge reference");
        loop.push_back(le);
      }
      m.faces[f].boundary.push_back(std::move(loop));
    }
}

}  // namespace

std::string encodeCadTransfer(const CadTransfer& t) {
  ByteWriter out;
  for (char c : kMagic) out.put(c);
  out.put(kCadModelVersion);
  if (t.failure) {
    out.put(std::uint32_t{1});
    ByteWriter fail;
    fail.putString(*t.failure);
    out.putSection("FAIL", fail);
  } else {
    out.put(std::uint32_t{3});
    out.putSection("META", metaSection(t.model));
    out.putSection("FACE", faceSection(t.model));
    out.putSection("EDGE", edgeSection(t.model));
  }
  return out.bytes();
}

CadTransfer decodeCadTransfer(std::string_view bytes) {
  ByteReader r(bytes);
  if (std::memcmp(r.take(sizeof kMagic).data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("CAD transfer: not a model transfer");
  if (r.get<std::uint32_t>() != kCadModelVersion) throw std::runtime_error("CAD transfer: other version");
  CadTransfer t;
  std::optional<ByteReader> edges;
  for (std::uint32_t i = 0, n = r.get<std::uint32_t>(); i < n; ++i) {
    const std::string_view tag = r.take(4);
    const std::uint64_t size = r.get<std::uint64_t>();
    const ByteReader payload(r.take(size));
    if (tag == "META")
      readMeta(payload, t.model);
    else if (tag == "FACE")
      readFaces(payload, t.model);
    else if (tag == "EDGE")
      edges = payload;
    else if (tag == "FAIL")
      t.failure = ByteReader(payload).getString();
    // other tags: sections of a later format revision that this reader does not use
  }
  if (!r.empty()) throw std::runtime_error("CAD transfer: bytes after the last section");
  if (edges) readEdges(*edges, t.model);
  return t;
}

}  // namespace ab::cad
