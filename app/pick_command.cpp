// `attrblocks pick SCENE.json|SURFACE --pixel X,Y ...`: casts the camera ray of `render` (same size) through
// each pixel centre onto the drawn triangles, refines the hit on the exact surface and prints the exact
// attributes there with what `render` draws at that pixel, one record per pixel. Needs no GL context.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/pick_record.h"
#include "app/progress_line.h"
#include "app/scene_model.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace ab {
namespace {

struct PickOptions {
  std::string input;
  std::vector<std::string> pixels;
  int width = 0, height = 0;
  std::string backend = "gl";
  std::string format = "json";
  std::string scheme;
  bool quiet = false;
};

void runPick(const PickOptions& o) {
  WarningsOnSuccess warnings;
  ProgressLine progress(o.quiet);  // after `warnings`: the line is gone before they print
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress.progress();
  LoadedScene input = loadSceneOrSurface(o.input, load);
  warnings.add(input.model);
  const Scene& scene = input.scene;
  const int width = o.width > 0 ? o.width : scene.width, height = o.height > 0 ? o.height : scene.height;
  std::vector<std::pair<int, int>> pixels;
  for (const std::string& text : o.pixels) pixels.push_back(parsePixel(text, "--pixel", o.input));
  const std::vector<PickRecord> records = pickPixels(input, width, height, pixels, progress.progress());
  progress.finish();
  if (o.format == "csv") std::cout << pickCsvHeader(scene) << '\n';
  for (const PickRecord& r : records) std::cout << (o.format == "csv" ? pickCsv(r) : pickJson(r).dump()) << '\n';
}

}  // namespace

void addPickCommand(CLI::App& app) {
  auto o = std::make_shared<PickOptions>();
  CLI::App* sub = app.add_subcommand("pick", "Exact attributes at pixels of a scene's rendered view");
  sub->footer(
      "Casts the camera ray of 'render' at the same size through the pixel centre onto the triangles the\n"
      "renderers draw (Embree), then refines the hit with Newton on the exact surface in double precision\n"
      "(S(u,v) = ray point, inside the face's domain and trims, residual < 1e-12 of the model size) and\n"
      "evaluates the attributes exactly there. No GL context is needed (any --backend). Pixel (0,0) is the\n"
      "top-left pixel of the PNG 'render' writes at that size (legend panel included: it hits nothing).\n"
      "One record per pixel with the keys of 'probe' plus \"pixel\", \"hit\", \"attribute\" (the lens\n"
      "attribute shown there, null outside the lenses), \"shown\" (the value its ramp maps), \"color\"\n"
      "[r,g,b] 0-255 (what 'render' draws there, from the renderers' shared lens/ramp code), \"span\" [i,j]\n"
      "(knot span indices from the domain start; null for subdivision faces) and \"refined\" (false: Newton\n"
      "left the face and the tessellation's hit is reported); a pixel without surface gives\n"
      "{\"pixel\":[x,y],\"hit\":false}. A surface file instead of a scene shows all faces with K, H, su, sv\n"
      "in a 2 x 2 block and automatic ranges.");
  sub->add_option("input", o->input, "Scene file (.json) or surface file")->required()->check(CLI::ExistingFile);
  sub->add_option("--pixel", o->pixels, "Pixel X,Y from the top-left corner (repeatable)")->required();
  sub->add_option("--width", o->width, "Image width in px (default: the scene's)")->check(CLI::Range(16, 16384));
  sub->add_option("--height", o->height, "Image height in px (default: the scene's)")->check(CLI::Range(16, 16384));
  sub->add_option("--backend", o->backend, "Accepted for symmetry with 'render' (gl or cpu); pick needs no renderer")
      ->check(CLI::IsMember({"gl", "cpu"}))
      ->capture_default_str();
  addFormatOption(*sub, o->format);
  addSchemeOption(*sub, o->scheme);
  addQuietFlag(*sub, o->quiet);
  sub->callback([o] { runPick(*o); });
}

}  // namespace ab
