// The only translation unit that includes CGAL (compile time): see uv_triangulation.h.
#include "geometry/brep/uv_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <limits>
#include <vector>

namespace ab {
namespace {

constexpr std::uint32_t kNoId = std::numeric_limits<std::uint32_t>::max();

struct VertexInfo {
  std::uint32_t id = kNoId;
  bool loop = false;  // a point of a loop (insertLoop)
};
struct FaceInfo {
  int nesting = -1;
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints (loops of a bad file that touch) are split, not refused.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

struct UvTriangulation::Impl {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  std::vector<glm::dvec2> points;

  // The id tables' storage is kept per thread from one triangulation to the next (the B-rep mesher makes
  // one per face, a few dozen points each): later ones grow only past the largest so far.
  struct Spare {
    std::vector<Cdt::Vertex_handle> handles;
    std::vector<glm::dvec2> points;
  };
  static Spare& spare() {
    thread_local Spare s;
    return s;
  }
  Impl() {
    handles.swap(spare().handles);
    points.swap(spare().points);
    handles.clear(), points.clear();
  }
  ~Impl() {
    Spare& s = spare();
    if (handles.capacity() > s.handles.capacity()) handles.swap(s.handles);
    if (points.capacity() > s.points.capacity()) points.swap(s.points);
  }

  std::uint32_t idOf(Cdt::Vertex_handle v) {
    if (v->info().id == kNoId) {
      v->info().id = static_cast<std::uint32_t>(handles.size());
      handles.push_back(v);
      points.emplace_back(v->point().x(), v->point().y());
    }
    return v->info().id;
  }

  // Vertices numbered here, not by insertPoint, are CGAL's, made where a constraint crossed a loop: they
  // lie on the loop.
  std::uint32_t createdId(Cdt::Vertex_handle v) {
    if (v->info().id == kNoId) v->info().loop = true;
    return idOf(v);
  }

  // A constrained edge that is part of a loop: both ends are loop points or points CGAL made where
  // constraints cross (not yet numbered). Other constraints (knot lines) do not bound the region.
  static bool loopEdge(Cdt::Face_handle f, int i) {
    if (!f->is_constrained(i)) return false;
    const Cdt::Vertex_handle a = f->vertex(Cdt::cw(i)), b = f->vertex(Cdt::ccw(i));
    auto onLoop = [](Cdt::Vertex_handle v) { return v->info().loop || v->info().id == kNoId; };
    return onLoop(a) && onLoop(b);
  }

  // Nesting depth of every finite face: 0 outside all loops, +1 across each loop edge (CGAL's
  // polygon-with-holes example).
  void markDomains() {
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
    // First in, first out, as vectors read from the front (a face of a few triangles allocates once, not
    // per node as std::list did); kept per thread, so that faces and rounds after the first allocate nothing.
    thread_local std::vector<Cdt::Edge> border;
    thread_local std::vector<Cdt::Face_handle> queue;
    border.clear();
    auto flood = [&](Cdt::Face_handle start, int depth) {
      if (start->info().nesting != -1) return;
      queue.assign(1, start);
      for (std::size_t head = 0; head < queue.size();) {
        Cdt::Face_handle f = queue[head++];
        if (f->info().nesting != -1) continue;
        f->info().nesting = depth;
        for (int i = 0; i < 3; ++i) {
          Cdt::Face_handle n = f->neighbor(i);
          if (n->info().nesting != -1) continue;
          if (loopEdge(f, i))
            border.emplace_back(f, i);
          else
            queue.push_back(n);
        }
      }
    };
    flood(cdt.infinite_face(), 0);
    for (std::size_t head = 0; head < border.size();) {
      const Cdt::Edge e = border[head++];
      Cdt::Face_handle n = e.first->neighbor(e.second);
      if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
    }
  }
};

UvTriangulation::UvTriangulation() : impl_(std::make_unique<Impl>()) {}
UvTriangulation::~UvTriangulation() = default;

std::uint32_t UvTriangulation::insertPoint(const glm::dvec2& uv) {
  // The point location walks from a face of the last inserted vertex: consecutive insertions (a loop's
  // points, a grid row) are neighbours, so the walk is a step or two instead of one across the triangulation.
  // Where the walk starts decides only, for a point on an edge, which of the edge's two faces it reports, and so
  // which of two equally Delaunay diagonals the flips keep among cocircular points (grid cells): the same
  // vertices, another valid triangulation.
  Impl& m = *impl_;
  const Cdt::Face_handle start = m.handles.empty() ? Cdt::Face_handle() : m.handles.back()->face();
  return m.idOf(m.cdt.insert(K::Point_2(uv.x, uv.y), start));
}

void UvTriangulation::insertConstraint(std::uint32_t a, std::uint32_t b) {
  if (a == b) return;
  Cdt& cdt = impl_->cdt;
  const Cdt::Vertex_handle va = impl_->handles.at(a), vb = impl_->handles.at(b);
  // Most constraints (short loop segments, knot chains through grid points) are already edges of the
  // triangulation: marked here on both sides, as CGAL's insert_constraint does for an edge it includes, without
  // its per-call work stack (two allocations) and intersection search.
  Cdt::Face_handle f;
  int i = 0;
  if (cdt.dimension() == 2 && cdt.is_edge(va, vb, f, i)) {
    f->set_constraint(i, true);
    f->neighbor(i)->set_constraint(cdt.mirror_index(f, i), true);
    return;
  }
  cdt.insert_constraint(va, vb);
}

void UvTriangulation::insertLoop(const std::vector<glm::dvec2>& uv, std::vector<std::uint32_t>& ids) {
  ids.clear();
  ids.reserve(uv.size());
  for (const glm::dvec2& p : uv) {
    ids.push_back(insertPoint(p));
    impl_->handles[ids.back()]->info().loop = true;
  }
  for (std::size_t i = 0; i < ids.size(); ++i) insertConstraint(ids[i], ids[(i + 1) % ids.size()]);
}

void UvTriangulation::insideTriangles(std::vector<std::array<std::uint32_t, 3>>& out) {
  impl_->markDomains();
  out.clear();
  for (auto f = impl_->cdt.finite_faces_begin(); f != impl_->cdt.finite_faces_end(); ++f)
    if (f->info().nesting % 2 == 1)
      out.push_back({impl_->createdId(f->vertex(0)), impl_->createdId(f->vertex(1)), impl_->createdId(f->vertex(2))});
}

bool UvTriangulation::isConstrained(std::uint32_t a, std::uint32_t b) const {
  Cdt::Face_handle f;
  int i = 0;
  if (!impl_->cdt.is_edge(impl_->handles.at(a), impl_->handles.at(b), f, i)) return false;
  return impl_->cdt.is_constrained(Cdt::Edge(f, i));
}

const std::vector<glm::dvec2>& UvTriangulation::points() const { return impl_->points; }

}  // namespace ab
