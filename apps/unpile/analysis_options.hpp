#pragma once
// The analysis options shared by analyze, plan, run, oracle --agree and agree.
#include <unpile/decision/decision.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace unpile::cli {

struct AnalysisFlags {
  std::string analysis = "cascade";
  std::string friction_model = "auto";
  std::string failure_scope = "nearest";
  bool side_friction = false;  // the older spelling of --friction-model side
  AnalysisOptions options;
};

// `choose_analysis`: offer --analysis and --threads (agree runs both analyses itself).
void addAnalysisOptions(CLI::App& app, AnalysisFlags& flags, bool choose_analysis = true);
AnalysisOptions resolved(const AnalysisFlags& flags);

}  // namespace unpile::cli
