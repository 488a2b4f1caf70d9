#pragma once
// What the viewer writes: the view as a scene file, the picture as a PNG and the pick list as CSV. The
// panel's buttons turn failures into the panel's message; the write* calls throw, for the actions on exit,
// where a failure is an error of the command.
#include "app/viewer/viewer_picture.h"
#include "app/viewer/viewer_state.h"
#include "render/image.h"

#include <string>

namespace ab {

// The view as a scene file of the picture's size: `render FILE` draws the same picture. Throws InputError.
void writeViewScene(const ViewerState& st, const PictureLayout& l, const std::string& path);

// The pick list as the CSV `pick --format csv` prints. Throws InputError.
void writePickList(const ViewerState& st, const std::string& path);

// The panel's buttons: failures become the panel's message.
void saveScene(ViewerState& st, const PictureLayout& l);
void exportPicks(ViewerState& st);
void savePng(ViewerState& st, const Image& picture);

}  // namespace ab
