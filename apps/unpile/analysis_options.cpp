#include "analysis_options.hpp"
#include "option_checks.hpp"

namespace unpile::cli {

void addAnalysisOptions(CLI::App& app, AnalysisFlags& flags, bool choose_analysis) {
  if (choose_analysis) {
    app.add_option("--analysis", flags.analysis, "cascade (default: removals cascade, joint equilibrium) or local "
                                                 "(thesis Alg. 5.2 with transitive closure)")
        ->check(CLI::IsMember({"cascade", "local"}));
    app.add_option("--threads", flags.options.support.threads, "removals analysed in parallel (0: all cores)")
        ->check(nonNegative());
  }
  app.add_option("--contact-tolerance", flags.options.contacts.tolerance,
                 "gap or penetration within which objects touch, m")
      ->check(positive());
  app.add_option("--contact-band", flags.options.support.contact_band,
                 "auto model's step after side friction: when the pile cannot stand even with it, the contacts of "
                 "what cannot are found again within this gap, m (not above --contact-tolerance: off)")
      ->check(nonNegative());
  app.add_option("--max-friction-scale", flags.options.support.max_friction_scale,
                 "auto model's last step: when the pile still cannot stand, every friction coefficient is scaled by "
                 "the least of 1.1, 1.2, ... up to this that lets it (default sqrt(2), Bullet's bound; 1: off)")
      ->check(between(1.0, 10.0));
  app.add_option("--vertical-tolerance-deg", flags.options.support.statics.vertical_plane_tolerance_deg,
                 "separating planes this close to vertical give no ACT relation")
      ->check(between(0.0, 45.0));
  app.add_option("--friction-edges", flags.options.support.statics.friction_cone_edges,
                 "edges of the inscribed friction pyramid")
      ->check(between(3, 64));
  app.add_option("--friction-model", flags.friction_model,
                 "friction across vertical contacts: auto (default: only when the pile cannot stand as given "
                 "without it), thesis (never, §5.2.3 case 3) or side (always)")
      ->check(CLI::IsMember({"auto", "thesis", "side"}));
  app.add_flag("--side-friction", flags.side_friction, "the same as --friction-model side");
  app.add_option("--failure-scope", flags.failure_scope,
                 "who falls when what is left cannot stand jointly: the least-residual bodies of the nearest "
                 "region around the removal that cannot stand (nearest, default) or of the whole connected "
                 "component (component)")
      ->check(CLI::IsMember({"component", "nearest"}));
}

AnalysisOptions resolved(const AnalysisFlags& flags) {
  AnalysisOptions o = flags.options;
  o.support.analysis = flags.analysis == "local" ? SupportAnalysis::kLocal : SupportAnalysis::kCascade;
  const std::string model = flags.side_friction ? "side" : flags.friction_model;
  o.support.statics.side_friction = model == "side";
  o.support.side_friction_when_needed = model == "auto";
  o.support.statics.failure_scope = flags.failure_scope == "nearest" ? StaticsOptions::FailureScope::kNearest
                                                                      : StaticsOptions::FailureScope::kComponent;
  return o;
}

}  // namespace unpile::cli
