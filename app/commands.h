#pragma once
// Each subcommand of the attrblocks executable registers itself on the CLI11 app; its callback does the
// work and throws InputError on bad input (main turns that into one line on stderr and exit status 2).
namespace CLI {
class App;
}

namespace ab {

void addProbeCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addPickCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addContinuityCommand(CLI::App& app);
void addEditCommand(CLI::App& app);
void addSamplesCommand(CLI::App& app);

}  // namespace ab
