// `attrblocks render SCENE.json -o OUT.png [--width W --height H] [--backend gl|cpu] [--frames N --fps F]`:
// loads the scene's surfaces through io, renders with the GL (EGL headless) or the CPU reference backend
// and writes the PNG atomically. With --frames, writes OUT_0000.png ... with the lens phase advanced by
// the scene's crawl (cells per second) at F frames per second.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/png_output.h"
#include "app/progress_line.h"
#include "app/scene_model.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "render/scene.h"
#include "render/scene_renderer.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace ab {
namespace {

struct RenderOptions {
  std::string scene;
  std::string output;
  int width = 0, height = 0;
  std::string backend = "gl";
  std::string scheme;
  int frames = 0;
  double fps = 24.0;
  bool verbose = false;
  bool quiet = false;
};

std::string framePath(const std::string& output, int frame) {
  const std::filesystem::path p(output);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04d", frame);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

// Every output name, checked before the first is written: a refused frame name leaves no earlier frames.
void checkFrameOutputs(const RenderOptions& o) {
  if (o.frames <= 0) return checkOutputLocation(o.output);
  for (int f = 0; f < o.frames; ++f) checkOutputLocation(framePath(o.output, f));
}

// What --verbose reports after the backend's name: triangles, exact faces, ranges, continuity bands.
std::string verboseReport(const PreparedScene& p, Backend backend) {
  const Scene& scene = p.scene;
  std::ostringstream verbose;
  verbose << "; " << p.indices.size() / 3 << " triangles\n";
  // Faces the fragment stage evaluates per pixel in exact mode; the others show per-vertex values.
  verbose << "exact: " << p.exactFaces << " of " << countOf(static_cast<long long>(p.faces.size()), "face") << " ("
          << (scene.evaluation == Evaluation::Exact ? "exact mode" : "interpolated mode, not used") << ", "
          << (backend == Backend::Cpu ? "double"
              : p.exactInFloat        ? "float"
                                      : "double")
          << ")\n";
  // Non-geometric attributes are evaluated at the vertices only (the shaders have neither the samples nor
  // the reference), so exact mode interpolates them too.
  for (int s = 0; s < p.slotCount; ++s) {
    const AttributeSpec& a = p.scene.attributes[static_cast<std::size_t>(s)];
    verbose << rangeReport(a.name, p.displays[static_cast<std::size_t>(s)].range())
            << (a.field >= 0 ? " interpolated from vertices" : "") << "\n";
  }
  if (scene.continuity.attribute >= 0) {
    long long lines = 0;
    for (const shared::FaceParams& f : p.faces)
      for (int i = f.firstBandLine; i < f.firstBandLine + f.bandLineCount; ++i)
        lines += p.bandLines[static_cast<std::size_t>(i)].direction != shared::kBandPolyline ? 1 : 0;
    lines += p.bandPolylines;  // drawn in pieces
    verbose << "continuity bands: " << countOf(lines, "line") << " ("
            << scene.attributes[static_cast<std::size_t>(scene.continuity.attribute)].name << ")";
    if (p.bandPolylines > 0) verbose << "; " << p.bandPolylines << " curved in (u, v)";
    verbose << "\n";
  }
  return verbose.str();
}

void runRender(const RenderOptions& o) {
  // A bare surface file stands for the default scene (all faces, K, H, su, sv in a 2 x 2 layout).
  checkPngPath(o.output);
  checkFrameOutputs(o);
  WarningsOnSuccess warnings;
  ProgressLine progress(o.quiet);  // after `warnings`: the line is gone before they print
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress.progress();
  LoadedScene loaded = loadSceneOrSurface(o.scene, load);
  const Scene& scene = loaded.scene;
  const SurfaceModel& model = loaded.model;
  if (o.frames > 1 && scene.crawl == glm::dvec2(0.0))
    std::cerr << "warning: " << scene.file << ": --frames " << o.frames
              << " without lens crawl ('lens': {'crawl': [cu, cv]}) writes identical frames\n";
  warnings.add(model);
  checkFrameOutputs(o);
  const int width = o.width > 0 ? o.width : scene.width, height = o.height > 0 ? o.height : scene.height;
  const Backend backend = o.backend == "cpu" ? Backend::Cpu : Backend::Gl;
  PrepareOptions prepare = loaded.prepareOptions();
  prepare.progress = progress.progress();
  std::optional<ProgressPhase> preparing(std::in_place, progress.progress(), "preparing the picture", 0);
  PreparedScene prepared = prepareScene(scene, model, prepare);
  // The frames need only the prepared scene (which holds the surfaces it evaluates per pixel); fields may refer
  // to the model, so it stays where there are any. Dropped here, a million-face model is not in memory beside
  // the backend's copies of the buffers.
  if (loaded.fields.empty()) loaded.model = SurfaceModel{};
  // The verbose report and the lens warning read the arrays the GPU backend releases once they are uploaded.
  const std::string verbose = o.verbose ? verboseReport(prepared, backend) : std::string();
  const double lens = SceneRenderer::lensPixels(prepared, width, height);
  const auto renderer = std::make_unique<SceneRenderer>(std::move(prepared), backend, glContextOptions(),
                                                        SceneRenderer::Arrays::ReleaseAfterUpload);
  preparing.reset();
  if (o.verbose) std::cerr << "render: " << renderer->backendDescription() << verbose;
  if (lens < 1.0)
    std::cerr << "warning: " << scene.file << ": lenses are about " << formatNumber(std::round(lens * 100) / 100)
              << " px wide in a " << width << " x " << height
              << " picture (below a pixel: blank or moire); use fewer tiling blocks, a larger lens or image\n";
  if (o.frames <= 0) {
    const ProgressPhase rendering(progress.progress(), "rendering", 0);
    writePngFile(o.output, renderer->render(width, height));
    return;
  }
  const ProgressPhase rendering(progress.progress(), "rendering frames", static_cast<std::uint64_t>(o.frames));
  for (int i = 0; i < o.frames; ++i) {
    writePngFile(framePath(o.output, i), renderer->render(width, height, i / o.fps));
    rendering.tick();
  }
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render an Attribute Blocks scene (JSON) to a PNG, headless");
  cmd->footer(
      "Warnings (one line each on stderr, the picture is still written): lenses smaller than a pixel in the\n"
      "picture (too many blocks, a tiny lens or image), and --frames without lens crawl (identical frames).\n"
      "A camera with eye = target or up along the view direction is bad input (exit 2).");
  cmd->add_option("scene", o->scene,
                  "Scene file (docs/scene-format.md), or a surface file for the default scene (K, H, su, sv)")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output PNG, must end in .png (with --frames: OUT_0000.png, ...)")
      ->required();
  cmd->add_option("--width", o->width, "Image width in px (default: the scene's)")->check(CLI::Range(16, 16384));
  cmd->add_option("--height", o->height, "Image height in px (default: the scene's)")->check(CLI::Range(16, 16384));
  cmd->add_option("--backend", o->backend, "gl: EGL headless OpenGL; cpu: Embree reference renderer")
      ->check(CLI::IsMember({"gl", "cpu"}));
  cmd->add_option("--frames", o->frames, "Write N frames with the phase advanced by the scene's crawl")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--fps", o->fps, "Frames per second of --frames (default 24)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            char* end = nullptr;
            const double fps = std::strtod(text.c_str(), &end);
            return end != text.c_str() && *end == 0 && fps > 0 && std::isfinite(fps)
                       ? std::string()
                       : "expected a positive number of frames per second, got '" + text + "'";
          },
          "FPS>0"));
  addSchemeOption(*cmd, o->scheme);
  addQuietFlag(*cmd, o->quiet);
  cmd->add_flag("-v,--verbose", o->verbose,
                "Print the backend, the exact coverage ('exact: N of M faces (mode, precision)'), the continuity\n"
                "band lines ('continuity bands: N lines (ATTRIBUTE)') and one line per\n"
                "attribute: attribute NAME range [LO, HI] (RULE), followed by 'interpolated from vertices' for the\n"
                "non-geometric attributes (scene fields), which are evaluated at the tessellation's vertices only");
  cmd->callback([o] { runRender(*o); });
}

}  // namespace ab
