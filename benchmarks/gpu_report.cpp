// The reports of the GPU suite (scripts/run-gpu.sh): the GL vendor, renderer and version of the context
// the suite renders with (--gl-info FILE), and a console reporter that also appends one Markdown row per
// finished case to a file (--results-md FILE), flushed at once so a crash later in the run leaves the rows
// before it. Each frame row carries its ratio to the bare fill control of the same size (run first at
// each size, gpu_bench.cpp).
#include "benchmarks/gpu_report.h"

#include "benchmarks/bench_common.h"
#include "render/gl_api.h"
#include "render/gl_context.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>

namespace ab::bench {
namespace {

std::string jsonText(const char* s) {
  std::string out = "\"";
  for (const char* c = s ? s : ""; *c; ++c) {
    if (*c == '"' || *c == '\\') out += '\\';
    out += static_cast<unsigned char>(*c) < 0x20 ? ' ' : *c;
  }
  return out + "\"";
}

// What a case measures, from its name (BM_RenderFrame/torus/1920x1080/exact:1/side:4/float:0/real_time).
std::string modeOf(const std::string& name) {
  const bool viewer = name.starts_with("BM_ViewerFrame");
  if (name.find("/fill/") != std::string::npos) return "bare fill (control)";
  if (name.find("exact:0") != std::string::npos) return "interpolated";
  if (viewer)
    return name.find("moving:1") != std::string::npos
               ? "viewer loop, exact float scene, orbiting (motion LOD: interpolated)"
               : "viewer loop, exact float scene, still camera, crawling lenses";
  return name.find("float:1") != std::string::npos ? "exact float" : "exact double";
}

}  // namespace

int writeGlInfo(const std::string& path) {
  GlContext context(GlContextOptions{eglDevicesFirst()});
  context.makeCurrent();
  const auto text = [](GLenum what) { return reinterpret_cast<const char*>(glGetString(what)); };
  const std::string vendor = jsonText(text(GL_VENDOR)), renderer = jsonText(text(GL_RENDERER)),
                    version = jsonText(text(GL_VERSION));
  std::ofstream(path) << "{\"vendor\": " << vendor << ", \"renderer\": " << renderer << ", \"version\": " << version
                      << "}\n";
  std::printf("GL vendor: %s\nGL renderer: %s\nGL version: %s\n", text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION));
  return 0;
}

MarkdownRowReporter::MarkdownRowReporter(std::string path) : path_(std::move(path)) {
  std::ofstream(path_) << "| case | surface | size | mode | ms / frame | × bare fill |\n|---|---|---|---|---|---|\n";
}

void MarkdownRowReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  std::ofstream md(path_, std::ios::app);
  static const std::regex parts(R"(^(BM_[A-Za-z]+)/([^/]+)/(\d+x\d+))");
  for (const Run& run : runs) {
    if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
    const std::string name = run.benchmark_name();
    std::smatch m;
    if (!std::regex_search(name, m, parts)) continue;
    const std::string surface = m[2], size = m[3];
    md << "| " << m[1] << " | " << surface << " | " << size << " | " << modeOf(name) << " | ";
    if (run.error_occurred) {
      md << "FAILED: " << run.error_message << " | |\n";
      continue;
    }
    const double ms = run.GetAdjustedRealTime() * benchmark::GetTimeUnitMultiplier(benchmark::kMillisecond) /
                      benchmark::GetTimeUnitMultiplier(run.time_unit);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f", ms);
    md << buf << " | ";
    if (surface == "fill") {
      fillMs_[size] = ms;
      md << "1 |\n";
    } else if (fillMs_.count(size)) {
      std::snprintf(buf, sizeof buf, "%.1fx", ms / fillMs_[size]);
      md << buf << " |\n";
    } else {
      md << "(no fill at this size) |\n";
    }
  }
  md.flush();
}

}  // namespace ab::bench
