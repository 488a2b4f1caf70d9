#include "geometry/sample_field.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace ab {
namespace {

// Points of the kd-tree: 3D sample points, or (u, v, 0) for the parameter-space search of one face.
struct PointCloud {
  std::vector<glm::dvec3> pts;
  std::vector<int> sampleIndex;
  size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3, uint32_t>;

struct Tree {
  PointCloud cloud;
  std::unique_ptr<KdTree> tree;
  void build() {
    tree = std::make_unique<KdTree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree->buildIndex();
  }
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
  if (samples_.empty()) throw std::invalid_argument("no samples");
  if (!(options_.power > 0.0)) throw std::invalid_argument("IDW power must be positive");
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
    t.cloud.sampleIndex.push_back(i);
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
  // Per-thread buffers: evaluate() runs once per tessellation vertex on every thread.
  thread_local std::vector<uint32_t> idx;
  thread_local std::vector<double> d2;
  idx.resize(k);
  d2.resize(k);
  const double qa[3] = {q.x, q.y, q.z};
  const size_t found = t.tree->knnSearch(qa, k, idx.data(), d2.data());
  return shepard(
      found,
      [&](size_t i) {
        return std::pair{d2[i], samples_[static_cast<size_t>(t.cloud.sampleIndex[idx[i]])].value};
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
