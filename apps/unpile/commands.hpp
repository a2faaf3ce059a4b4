#pragma once
// The subcommands of the unpile CLI. Each registers its options on the app and
// returns the action to run when it was chosen; parsing, error reporting and
// exit codes live in main.cpp.
#include <unpile/io/scene_io.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace unpile::cli {

using Action = std::function<int()>;

// readScene, with the reader's warnings (likely misspelt fields) on stderr.
SceneDocument loadScene(const std::string& path);

Action addValidate(CLI::App& app);
Action addRefine(CLI::App& app);
Action addPerturb(CLI::App& app);
Action addCompare(CLI::App& app);
Action addAnalyze(CLI::App& app);
Action addPlan(CLI::App& app);
Action addRun(CLI::App& app);
Action addGenerate(CLI::App& app);
Action addOracle(CLI::App& app);
Action addAgree(CLI::App& app);
Action addScan(CLI::App& app);
Action addView(CLI::App& app);
Action addExport(CLI::App& app);
Action addDataset(CLI::App& app);
Action addLearn(CLI::App& app);
Action addWorlds(CLI::App& app);
Action addDecide(CLI::App& app);
Action addEvaluate(CLI::App& app);

}  // namespace unpile::cli
