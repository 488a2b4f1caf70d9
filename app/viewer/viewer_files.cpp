// The viewer's writes (see viewer_files.h). Every file is written atomically, so a failed save leaves the
// previous file as it was.
#include "app/viewer/viewer_files.h"

#include "app/png_output.h"
#include "io/atomic_file.h"
#include "render/scene_writer.h"

#include <exception>
#include <ostream>

namespace ab {

void writeViewScene(const ViewerState& st, const PictureLayout& l, const std::string& path) {
  const std::string text = sceneToJson(st.currentScene(l.width, l.height), path);
  writeStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

void saveScene(ViewerState& st, const PictureLayout& l) {
  try {
    writeViewScene(st, l, st.scenePath);
    st.message = "saved " + st.scenePath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

void writePickList(const ViewerState& st, const std::string& path) {
  const std::string text = pickListCsv(st.prepared.scene, st.picks);
  writeStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

void exportPicks(ViewerState& st) {
  try {
    writePickList(st, st.picksPath);
    st.message = "saved " + std::to_string(st.picks.size()) + " picks to " + st.picksPath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

void savePng(ViewerState& st, const Image& picture) {
  try {
    writePngFile(st.pngPath, picture);
    st.message = "saved " + st.pngPath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

}  // namespace ab
