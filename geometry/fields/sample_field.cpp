#include "geometry/fields/sample_field.h"

#include "base/input_error.h"

#include <glm/geometric.hpp>
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace ab {
namespace {

// Points of the kd-tree: 3D sample points, or (u, v, 0) for the parameter-space search of one face, in
// Morton order (so that a leaf's points, and the leaves of one region, lie together in memory), with the
// samples' values beside them in the same order.
struct PointCloud {
  std::vector<glm::dvec3> pts;
  std::vector<double> values;
  size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3, uint32_t>;

// 21 bits of each coordinate, interleaved.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

void mortonOrder(PointCloud& cloud) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const glm::dvec3& p : cloud.pts) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 extent = glm::max(hi - lo, glm::dvec3(1e-300));
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(cloud.pts.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const glm::dvec3 t = (cloud.pts[i] - lo) / extent * 2097151.0;
    // The order only serves memory locality: a coordinate that is not finite goes to cell 0.
    auto cell = [](double x) { return x >= 0.0 && x <= 2097151.0 ? static_cast<std::uint64_t>(x) : 0; };
    keys[i] = {spreadBits(cell(t.x)) | spreadBits(cell(t.y)) << 1 | spreadBits(cell(t.z)) << 2,
               static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());
  PointCloud sorted;
  for (const auto& [key, i] : keys) {
    sorted.pts.push_back(cloud.pts[i]);
    sorted.values.push_back(cloud.values[i]);
  }
  cloud = std::move(sorted);
}

// nanoflann's result set for the k nearest as a max-heap on the squared distance (KNNResultSet keeps
// them sorted by insertion, k/2 moves per accepted point). `bound` starts the search with a known upper
// bound on the k-th distance (nothing farther is accepted).
class NearestHeap {
 public:
  using DistanceType = double;
  using IndexType = uint32_t;
  using CountType = std::size_t;
  NearestHeap(std::pair<double, uint32_t>* heap, std::size_t capacity, double bound)
      : heap_(heap), capacity_(capacity), bound_(bound) {}
  std::size_t size() const { return count_; }
  bool full() const { return count_ == capacity_; }
  double worstDist() const { return count_ < capacity_ ? bound_ : heap_[0].first; }
  bool addPoint(double d2, uint32_t index) {
    if (count_ < capacity_) {
      heap_[count_++] = {d2, index};
      std::push_heap(heap_, heap_ + count_);
      return true;
    }
    // nanoflann reads worstDist() once per leaf: a point of the same leaf may be farther by now.
    if (d2 >= heap_[0].first) return true;
    // Replace the farthest (the root) and sift the new one down.
    std::size_t i = 0;
    while (true) {
      std::size_t child = 2 * i + 1;
      if (child >= capacity_) break;
      if (child + 1 < capacity_ && heap_[child + 1].first > heap_[child].first) ++child;
      if (heap_[child].first <= d2) break;
      heap_[i] = heap_[child];
      i = child;
    }
    heap_[i] = {d2, index};
    return true;
  }

 private:
  std::pair<double, uint32_t>* heap_;
  std::size_t capacity_;
  std::size_t count_ = 0;
  double bound_;
};

struct Tree {
  PointCloud cloud;
  std::unique_ptr<KdTree> tree;
  void build() {
    mortonOrder(cloud);
    tree = std::make_unique<KdTree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
    tree->buildIndex();
  }
  static constexpr std::size_t kLeafSize = 16;
};

// Shepard's weight of a sample at squared distance d2 > 0: |d|^-p (p = 2, the default, without pow).
double shepardWeight(double d2, double power) { return power == 2.0 ? 1.0 / d2 : std::pow(d2, -0.5 * power); }

// Shepard's weighted mean over n samples, sample(i) giving (squared distance, value); a zero distance
// returns that value.
template <class Sample>
double shepard(std::size_t n, const Sample& sample, double power) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [d2, value] = sample(i);
    if (d2 <= 0.0) return value;
    const double w = shepardWeight(d2, power);
    num += w * value;
    den += w;
  }
  if (!(den > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return num / den;
}

glm::dvec3 queryPoint(IdwSpace space, const SurfaceLocation& where, const glm::dvec3& point) {
  return space == IdwSpace::Space ? point : glm::dvec3(where.u, where.v, 0.0);
}

}  // namespace

struct SampleField::Index {
  std::map<int, Tree> trees;  // by face in parameter space; one tree under key -1 in space
};

SampleField::SampleField(std::vector<SurfaceDatum> samples, IdwOptions options)
    : samples_(std::move(samples)), options_(options), index_(std::make_unique<Index>()) {
  if (samples_.empty()) throw GeometryError("no samples");
  if (!(options_.power > 0.0)) throw GeometryError("IDW power must be positive");
  const int n = static_cast<int>(samples_.size());
  k_ = options_.neighbours > 0 ? std::min(options_.neighbours, n) : (n < 256 ? n : 32);
  lo_ = hi_ = samples_[0].value;
  for (int i = 0; i < n; ++i) {
    const SurfaceDatum& s = samples_[static_cast<size_t>(i)];
    lo_ = std::min(lo_, s.value);
    hi_ = std::max(hi_, s.value);
    const int key = options_.space == IdwSpace::Space ? -1 : s.location.face;
    Tree& t = index_->trees[key];
    t.cloud.pts.push_back(queryPoint(options_.space, s.location, s.point));
    t.cloud.values.push_back(s.value);
  }
  for (auto& [key, t] : index_->trees) t.build();
}

SampleField::~SampleField() = default;

double SampleField::evaluate(const SurfaceLocation& where, const glm::dvec3& point) const {
  const int key = options_.space == IdwSpace::Space ? -1 : where.face;
  auto it = index_->trees.find(key);
  if (it == index_->trees.end()) return std::numeric_limits<double>::quiet_NaN();
  const Tree& t = it->second;
  const glm::dvec3 q = queryPoint(options_.space, where, point);
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    return std::numeric_limits<double>::quiet_NaN();
  const size_t k = std::min(static_cast<size_t>(k_), t.cloud.pts.size());
  // Per-thread state: evaluate() runs once per tessellation vertex on every thread, and consecutive calls
  // ask about nearby points. The previous query's k nearest lie within r + |q - q'| of this one, so that
  // distance bounds the search from the start (the same k nearest, fewer points tried). The tree pointer
  // may name a destroyed field's tree at the same address: that costs a second search, never a result.
  struct Last {
    const Tree* tree = nullptr;
    std::size_t k = 0;
    glm::dvec3 q{0.0};
    double radius = 0.0;
  };
  thread_local std::vector<std::pair<double, uint32_t>> heap;
  thread_local Last last;
  heap.resize(k);
  double bound = std::numeric_limits<double>::max();
  if (last.tree == &t && last.k == k) {
    const double r = (last.radius + glm::length(q - last.q)) * (1.0 + 1e-9);
    bound = r * r;
  }
  const double qa[3] = {q.x, q.y, q.z};
  auto search = [&](double within) {
    NearestHeap result(heap.data(), k, within);
    t.tree->findNeighbors(result, qa, nanoflann::SearchParams());
    return result.size();
  };
  // Whenever k are found within a bound, they are the k nearest. Fewer (a bound left by another field's
  // tree; the bound above always holds k): search again without one.
  std::size_t found = search(bound);
  if (found < k) found = search(std::numeric_limits<double>::max());
  last = {&t, k, q, found == k ? std::sqrt(heap[0].first) : std::numeric_limits<double>::infinity()};
  return shepard(
      found,
      [&](size_t i) {
        return std::pair{heap[i].first, t.cloud.values[heap[i].second]};
      },
      options_.power);
}

double shepardBruteForce(const std::vector<SurfaceDatum>& samples, const SurfaceLocation& where,
                         const glm::dvec3& point, const IdwOptions& options) {
  const glm::dvec3 q = queryPoint(options.space, where, point);
  std::vector<std::pair<double, double>> all;
  for (const SurfaceDatum& s : samples) {
    if (options.space == IdwSpace::Parameter && s.location.face != where.face) continue;
    const glm::dvec3 d = queryPoint(options.space, s.location, s.point) - q;
    all.emplace_back(glm::dot(d, d), s.value);
  }
  return shepard(
      all.size(), [&all](std::size_t i) { return all[i]; }, options.power);
}

}  // namespace ab
