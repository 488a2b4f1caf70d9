#include "app/viewer/progress_bar.h"

#include "app/progress_line.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace ab {
namespace {

// An ImGui context for the bar alone, with its own GLFW (no callbacks: the viewer's stay installed) and
// OpenGL 3 backends; the viewer's context is current again when it goes.
class BarContext {
 public:
  explicit BarContext(WindowContext& window) : previous_(ImGui::GetCurrentContext()), own_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(own_);
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), false);
    ImGui_ImplOpenGL3_Init("#version 450 core");
  }
  ~BarContext() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(own_);
    ImGui::SetCurrentContext(previous_);
  }
  BarContext(const BarContext&) = delete;
  BarContext& operator=(const BarContext&) = delete;

 private:
  ImGuiContext* previous_;
  ImGuiContext* own_;
};

// One frame: the bar in a small window in the middle of the otherwise blank window.
void drawBarFrame(WindowContext& window, const Progress::Snapshot& s, double seconds) {
  window.pollEvents(false);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * size.x, 0.5f * size.y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(420.0f, 0.8f * size.x), 0.0f));
  ImGui::Begin("Preparing", nullptr,
               ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoSavedSettings);
  const std::string text = s.phase.empty() ? std::string("preparing") : progressText(s);
  ImGui::TextUnformatted(text.c_str());
  // An unknown amount: a bar that sweeps, as ImGui has no indeterminate bar of its own.
  const float fraction = s.total > 0 ? static_cast<float>(s.done) / static_cast<float>(s.total)
                                     : static_cast<float>(std::fmod(seconds, 1.0));
  ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), s.total > 0 ? nullptr : "");
  ImGui::End();
  ImGui::Render();
  window.drawImage(Image(1, 1));  // clears the back buffer (white, as the viewer's background)
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  window.swapBuffers();
}

}  // namespace

void runWithProgressBar(WindowContext& window, const Progress& progress, const std::function<void()>& work) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr failed;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failed = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_all();
  });
  const auto start = std::chrono::steady_clock::now();
  std::optional<BarContext> bar;
  std::unique_lock<std::mutex> lock(mutex);
  // Quick work (a control point dragged) returns at once; longer work gets a frame of the bar every 30 ms.
  finished.wait_until(lock, start + std::chrono::milliseconds(kProgressBarDelayMs), [&] { return done; });
  while (!done) {
    lock.unlock();
    if (!bar) bar.emplace(window);
    drawBarFrame(window, progress.snapshot(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    lock.lock();
    finished.wait_for(lock, std::chrono::milliseconds(30), [&] { return done; });
  }
  lock.unlock();
  worker.join();
  if (failed) std::rethrow_exception(failed);
}

}  // namespace ab
