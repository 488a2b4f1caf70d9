#pragma once
// Reports of the GPU suite (gpu_report.cpp): the GL strings of the suite's context, and a console reporter
// that appends one Markdown row per finished case (with its ratio to the bare fill of the same size).
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace ab::bench {

// Writes {"vendor", "renderer", "version"} of a headless context as JSON to `path` and prints them.
int writeGlInfo(const std::string& path);

class MarkdownRowReporter : public benchmark::ConsoleReporter {
 public:
  explicit MarkdownRowReporter(std::string path);  // writes the table's header
  void ReportRuns(const std::vector<Run>& runs) override;

 private:
  std::string path_;
  std::map<std::string, double> fillMs_;  // the bare fill's ms per frame, by size
};

}  // namespace ab::bench
