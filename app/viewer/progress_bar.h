#pragma once
// runWithProgressBar: the viewer's long work (preparing the scene: tessellation, ranges) on a worker thread,
// while the window shows an ImGui progress bar of it (phase, percentage, time left: app/progress_line.h's
// words). The bar has an ImGui context of its own, so it can run while the viewer's frame is half built (an
// edit in the edit panel re-tessellates from inside that frame); the viewer's frame then goes on as before.
#include "base/progress.h"
#include "render/window_context.h"

#include <functional>

namespace ab {

// Returns when `work` is done and rethrows what it threw. Work of less than kProgressBarDelayMs draws nothing.
inline constexpr int kProgressBarDelayMs = 150;
void runWithProgressBar(WindowContext& window, const Progress& progress, const std::function<void()>& work);

}  // namespace ab
