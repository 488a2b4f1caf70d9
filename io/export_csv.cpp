// CSV of regular uv grids per face with attributes (see export_formats.h).
#include "base/format.h"
#include "base/input_error.h"
#include "base/progress.h"
#include "geometry/brep/trim_region.h"
#include "io/export_formats.h"

#include <algorithm>
#include <string>

namespace ab {

void writeGridCsv(const SurfaceModel& model, const std::vector<Attribute>& attributes, int nu, int nv,
                  std::ostream& out, int threads, EvaluationPath path, const std::vector<NamedField>& fields,
                  Progress* progress) {
  if (nu < 2 || nv < 2) throw InputError("", 0, "--grid: need at least 2 x 2 points per face");
  out << "face,u,v,x,y,z";
  for (Attribute a : attributes) out << ',' << attributeName(a);
  for (const NamedField& f : fields) out << ',' << f.name;
  out << ",inside\n";
  // The grid is evaluated a block of points at a time (bounded memory, whatever NU is): every point goes
  // through evaluateAttributes (points of a trimmed face outside its loops are still surface points,
  // flagged rather than dropped, so every face has its nu x nv rows), the lines are formatted in parallel,
  // then printed. Point k of a face is (u index k % nu, v index k / nu): the rows in order.
  constexpr size_t kBlockPoints = 1 << 16;
  std::vector<SurfaceLocation> where;
  std::vector<char> inside;  // per point of `where`
  std::vector<std::string> lines;
  const size_t points = static_cast<size_t>(nu) * static_cast<size_t>(nv), columns = static_cast<size_t>(nu);
  const ProgressPhase exporting(progress, "exporting", model.faces.size() * points);
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const ModelFace& face = model.faces[f];
    const ParamDomain& d = face.domain;
    // Ends are copied, not computed, so the grid contains the domain corners exactly.
    auto param = [](double t0, double t1, size_t i, int n) {
      return static_cast<int>(i) + 1 == n ? t1 : t0 + (t1 - t0) * static_cast<double>(i) / (n - 1);
    };
    for (size_t k0 = 0; k0 < points; k0 += kBlockPoints) {
      where.clear();
      inside.clear();
      for (size_t k = k0; k < std::min(points, k0 + kBlockPoints); ++k) {
        const double u = param(d.u0, d.u1, k % columns, nu), v = param(d.v0, d.v1, k / columns, nv);
        where.push_back({static_cast<int>(f), u, v});
        inside.push_back(insideTrimmedRegion(face, u, v));
      }
      lines.assign(where.size(), std::string());
      evaluateAttributes(
          model, where, threads,
          [&](size_t first, std::span<const GeometricAttributes> values) {
            for (size_t j = 0; j < values.size(); ++j) {
              const SurfaceLocation& at = where[first + j];
              const GeometricAttributes& a = values[j];
              std::string& text = lines[first + j];
              text = std::to_string(f);
              for (double x : {at.u, at.v, a.point.x, a.point.y, a.point.z}) text.append(",").append(formatNumber(x));
              for (Attribute attribute : attributes) text.append(",").append(formatNumber(a.value(attribute)));
              for (const NamedField& field : fields)
                text.append(",").append(formatNumber(field.field->evaluate(at, a.point)));
              text += inside[first + j] ? ",1\n" : ",0\n";
            }
          },
          path);
      for (const std::string& l : lines) out << l;
      exporting.tick(lines.size());
    }
  }
}

}  // namespace ab
