#include <unpile/simulation/agreement.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace unpile {

std::string toString(DisagreementCause cause) {
  switch (cause) {
    case DisagreementCause::kUnstableAsGiven: return "unstable_as_given";
    case DisagreementCause::kNudged: return "nudged";
    case DisagreementCause::kKnockedOver: return "knocked_over";
    case DisagreementCause::kHeldByAnalysis: return "held_by_analysis";
    case DisagreementCause::kCrept: return "crept";
    case DisagreementCause::kStayed: return "stayed";
  }
  return "?";
}

void Confusion::add(bool analysis, bool oracle) {
  if (analysis && oracle) ++tp;
  else if (analysis) ++fp;
  else if (oracle) ++fn;
  else ++tn;
}

Confusion& Confusion::operator+=(const Confusion& c) {
  tp += c.tp;
  fp += c.fp;
  fn += c.fn;
  tn += c.tn;
  return *this;
}

namespace {

std::optional<double> ratio(long numerator, long denominator) {
  if (denominator == 0) return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

std::optional<double> Confusion::accuracy() const { return ratio(tp + tn, total()); }
std::optional<double> Confusion::precision() const { return ratio(tp, tp + fp); }
std::optional<double> Confusion::recall() const { return ratio(tp, tp + fn); }

namespace {

constexpr DisagreementCause kCauses[] = {
    DisagreementCause::kUnstableAsGiven, DisagreementCause::kNudged, DisagreementCause::kKnockedOver,
    DisagreementCause::kHeldByAnalysis,  DisagreementCause::kCrept,  DisagreementCause::kStayed};

DisagreementCause causeFromString(const std::string& name) {
  for (DisagreementCause c : kCauses)
    if (toString(c) == name) return c;
  throw std::invalid_argument("unknown disagreement cause '" + name + "'");
}

// Objects in contact, from the analysis' own contact network.
std::vector<std::set<int>> touching(const Scene& scene, const SceneAnalysis& analysis) {
  std::vector<std::set<int>> t(scene.objects.size());
  for (const Contact& c : analysis.contacts) {
    t[c.a].insert(c.b);
    t[c.b].insert(c.a);
  }
  return t;
}

class PairSorter {
 public:
  PairSorter(const Scene& scene, const SceneAnalysis& analysis, const OracleOptions& thresholds)
      : touching_(touching(scene, analysis)),
        unstable_(analysis.support.unstable.begin(), analysis.support.unstable.end()),
        thresholds_(thresholds) {}

  // X moved when Z was removed; the analysis has X staying.
  DisagreementCause missed(int z, int x, const std::set<int>& predicted, double translation, double rotation) const {
    if (unstable_.count(x)) return DisagreementCause::kUnstableAsGiven;
    if (translation < 2 * thresholds_.translation_threshold && rotation < 2 * thresholds_.rotation_threshold_deg)
      return DisagreementCause::kNudged;
    bool touches = touching_[x].count(z) > 0;
    for (int y : predicted) touches = touches || touching_[x].count(y) > 0;
    return touches ? DisagreementCause::kHeldByAnalysis : DisagreementCause::kKnockedOver;
  }

  // The analysis has X falling; it stayed.
  DisagreementCause falseAlarm(double translation, double rotation) const {
    const bool crept = translation > 0.5 * thresholds_.translation_threshold ||
                       rotation > 0.5 * thresholds_.rotation_threshold_deg;
    return crept ? DisagreementCause::kCrept : DisagreementCause::kStayed;
  }

 private:
  std::vector<std::set<int>> touching_;
  std::set<int> unstable_;
  OracleOptions thresholds_;
};

double deviation(const std::vector<double>& per_object, int x) {
  return static_cast<size_t>(x) < per_object.size() ? per_object[x] : 0.0;
}

AnalysisAgreement compareOne(const Scene& scene, const SceneAnalysis& analysis, const OracleResult& oracle,
                             const OracleOptions& thresholds) {
  AnalysisAgreement a;
  a.equilibrium = analysis.support.equilibrium;
  for (int u : analysis.support.unstable) a.unstable.push_back(scene.objects[u].id);
  const PairSorter sorter(scene, analysis, thresholds);
  std::map<int, std::set<int>> predicted;
  std::set<int> unsafe;  // what the robot must not take: it moves something, or the analysis cannot say
  for (const ObjectDecision& d : analysis.decision.objects) {
    predicted[d.object] = {d.supports.begin(), d.supports.end()};
    if (!d.safe()) unsafe.insert(d.object);
  }
  const std::vector<int> movable = scene.movableObjects();
  for (const RemovalOutcome& r : oracle.removals) {
    const std::set<int>& supports = predicted[r.removed];
    const std::set<int> moved(r.moved.begin(), r.moved.end());
    a.removal.add(unsafe.count(r.removed) > 0, !moved.empty());
    for (int x : movable)
      if (x != r.removed) a.pair.add(supports.count(x) > 0, moved.count(x) > 0);
    if (supports == moved) continue;
    Disagreement d;
    d.removed = scene.objects[r.removed].id;
    for (int x : supports) d.analysis.push_back(scene.objects[x].id);
    for (int x : moved) d.oracle.push_back(scene.objects[x].id);
    d.max_translation = r.max_translation;
    d.max_rotation_deg = r.max_rotation_deg;
    for (int x : movable) {
      const bool said = supports.count(x) > 0, seen = moved.count(x) > 0;
      if (said == seen) continue;
      const double t = deviation(r.translation, x), q = deviation(r.rotation_deg, x);
      d.pairs.push_back({scene.objects[x].id, seen ? sorter.missed(r.removed, x, supports, t, q) : sorter.falseAlarm(t, q),
                         t, q});
    }
    a.disagreements.push_back(std::move(d));
  }
  return a;
}

nlohmann::json rateJson(const std::optional<double>& rate) { return rate ? nlohmann::json(*rate) : nlohmann::json(); }

nlohmann::json confusionJson(const Confusion& c) {
  return {{"tp", c.tp},
          {"fp", c.fp},
          {"fn", c.fn},
          {"tn", c.tn},
          {"accuracy", rateJson(c.accuracy())},
          {"precision", rateJson(c.precision())},
          {"recall", rateJson(c.recall())}};
}

Confusion confusionFromJson(const nlohmann::json& j) {
  Confusion c;
  c.tp = j.at("tp").get<long>();
  c.fp = j.at("fp").get<long>();
  c.fn = j.at("fn").get<long>();
  c.tn = j.at("tn").get<long>();
  return c;
}

nlohmann::json analysisJson(const AnalysisAgreement& a) {
  nlohmann::json list = nlohmann::json::array();
  for (const Disagreement& d : a.disagreements) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const PairDisagreement& p : d.pairs)
      pairs.push_back({{"id", p.id}, {"cause", toString(p.cause)}, {"translation", p.translation},
                       {"rotation_deg", p.rotation_deg}});
    list.push_back({{"removed", d.removed},
                    {"analysis", d.analysis},
                    {"oracle", d.oracle},
                    {"max_translation", d.max_translation},
                    {"max_rotation_deg", d.max_rotation_deg},
                    {"pairs", pairs}});
  }
  return {{"equilibrium", a.equilibrium},
          {"unstable", a.unstable},
          {"removal", confusionJson(a.removal)},
          {"pair", confusionJson(a.pair)},
          {"disagreements", list}};
}

AnalysisAgreement analysisFromJson(const nlohmann::json& j) {
  AnalysisAgreement a;
  a.equilibrium = j.at("equilibrium").get<bool>();
  a.unstable = j.value("unstable", std::vector<std::string>{});
  a.removal = confusionFromJson(j.at("removal"));
  a.pair = confusionFromJson(j.at("pair"));
  for (const nlohmann::json& d : j.at("disagreements")) {
    Disagreement x;
    x.removed = d.at("removed").get<std::string>();
    x.analysis = d.at("analysis").get<std::vector<std::string>>();
    x.oracle = d.at("oracle").get<std::vector<std::string>>();
    x.max_translation = d.value("max_translation", 0.0);
    x.max_rotation_deg = d.value("max_rotation_deg", 0.0);
    for (const nlohmann::json& p : d.value("pairs", nlohmann::json::array()))
      x.pairs.push_back({p.at("id").get<std::string>(), causeFromString(p.at("cause").get<std::string>()),
                         p.value("translation", 0.0), p.value("rotation_deg", 0.0)});
    a.disagreements.push_back(std::move(x));
  }
  return a;
}

struct Totals {
  int piles = 0;
  long removals = 0, pairs = 0;
  Confusion removal[2], pair[2];
  int not_in_equilibrium[2] = {0, 0};
  std::map<DisagreementCause, long> causes[2];
  void add(const PileAgreement& p) {
    ++piles;
    const AnalysisAgreement* a[2] = {&p.local, &p.cascade};
    removals += a[0]->removal.total();
    pairs += a[0]->pair.total();
    for (int k = 0; k < 2; ++k) {
      removal[k] += a[k]->removal;
      pair[k] += a[k]->pair;
      if (!a[k]->equilibrium) ++not_in_equilibrium[k];
      for (const Disagreement& d : a[k]->disagreements)
        for (const PairDisagreement& x : d.pairs) ++causes[k][x.cause];
    }
  }
  long count(int k, DisagreementCause c) const {
    const auto it = causes[k].find(c);
    return it == causes[k].end() ? 0 : it->second;
  }
  nlohmann::json json() const {
    nlohmann::json j = {{"piles", piles}, {"removals", removals}, {"pairs", pairs}};
    const char* names[2] = {"local", "cascade"};
    for (int k = 0; k < 2; ++k) {
      nlohmann::json by_cause = nlohmann::json::object();
      for (DisagreementCause c : kCauses) by_cause[toString(c)] = count(k, c);
      j[names[k]] = {{"removal", confusionJson(removal[k])},
                     {"pair", confusionJson(pair[k])},
                     {"not_in_equilibrium", not_in_equilibrium[k]},
                     {"pair_disagreements_by_cause", by_cause}};
    }
    return j;
  }
};

std::string sizeBucket(int objects) {
  const int lo = objects / 10 * 10;
  return std::to_string(lo) + "-" + std::to_string(lo + 9);
}

std::string fixed(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// A rate in a table; "-" where it is 0/0.
std::string fixed(const std::optional<double>& rate) { return rate ? fixed(*rate) : "-"; }

std::string pad(const std::string& s, size_t width, bool right = true) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::string joinIds(const std::vector<std::string>& ids) {
  std::string s = "[";
  for (size_t i = 0; i < ids.size(); ++i) s += (i ? " " : "") + ids[i];
  return s + "]";
}

void matrices(std::ostringstream& out, const char* title, const Confusion c[2], const char* positive,
              const char* negative) {
  out << title << "\n";
  out << pad("", 22) << pad("local", 24) << pad("cascade", 24) << "\n";
  out << pad("", 22);
  for (int k = 0; k < 2; ++k) out << pad(std::string("oracle ") + positive, 14) << pad(negative, 10);
  out << "\n";
  out << pad(std::string("analysis ") + positive, 22, false);
  for (int k = 0; k < 2; ++k) out << pad(std::to_string(c[k].tp), 14) << pad(std::to_string(c[k].fp), 10);
  out << "\n" << pad(std::string("analysis ") + negative, 22, false);
  for (int k = 0; k < 2; ++k) out << pad(std::to_string(c[k].fn), 14) << pad(std::to_string(c[k].tn), 10);
  out << "\n" << pad("accuracy", 22, false);
  for (int k = 0; k < 2; ++k) out << pad(fixed(c[k].accuracy()), 24);
  out << "\n" << pad("precision", 22, false);
  for (int k = 0; k < 2; ++k) out << pad(fixed(c[k].precision()), 24);
  out << "\n" << pad("recall", 22, false);
  for (int k = 0; k < 2; ++k) out << pad(fixed(c[k].recall()), 24);
  out << "\n\n";
}

}  // namespace

PileAgreement comparePile(const std::string& scene_name, const std::string& kind, const Scene& scene,
                          const SceneAnalysis& local, const SceneAnalysis& cascade, const OracleResult& oracle,
                          const OracleOptions& oracle_options) {
  PileAgreement p;
  p.scene = scene_name;
  p.kind = kind;
  p.objects = scene.movableCount();
  for (int i : oracle.control_moved) p.control_moved.push_back(scene.objects[i].id);
  p.local = compareOne(scene, local, oracle, oracle_options);
  p.cascade = compareOne(scene, cascade, oracle, oracle_options);
  return p;
}

nlohmann::json agreementJson(const std::vector<PileAgreement>& piles) {
  Totals total;
  std::map<std::string, Totals> by_kind, by_size;
  nlohmann::json list = nlohmann::json::array();
  for (const PileAgreement& p : piles) {
    total.add(p);
    by_kind[p.kind].add(p);
    by_size[sizeBucket(p.objects)].add(p);
    list.push_back({{"scene", p.scene},
                    {"kind", p.kind},
                    {"objects", p.objects},
                    {"control_moved", p.control_moved},
                    {"local", analysisJson(p.local)},
                    {"cascade", analysisJson(p.cascade)}});
  }
  nlohmann::json kinds = nlohmann::json::object(), sizes = nlohmann::json::object();
  for (const auto& [k, t] : by_kind) kinds[k] = t.json();
  for (const auto& [k, t] : by_size) sizes[k] = t.json();
  return {{"positive", "analysis: unsafe / SUPP(removed, X); oracle: something / X moved"},
          {"total", total.json()},
          {"by_kind", kinds},
          {"by_size", sizes},
          {"piles", list}};
}

std::vector<PileAgreement> agreementFromJson(const nlohmann::json& report) {
  std::vector<PileAgreement> piles;
  try {
    for (const nlohmann::json& j : report.at("piles")) {
      PileAgreement p;
      p.scene = j.at("scene").get<std::string>();
      p.kind = j.at("kind").get<std::string>();
      p.objects = j.at("objects").get<int>();
      p.control_moved = j.value("control_moved", std::vector<std::string>{});
      p.local = analysisFromJson(j.at("local"));
      p.cascade = analysisFromJson(j.at("cascade"));
      piles.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not an agreement report: ") + e.what());
  }
  return piles;
}

std::string agreementTable(const std::vector<PileAgreement>& piles, int max_listed) {
  Totals total;
  std::map<std::pair<std::string, std::string>, Totals> groups;
  for (const PileAgreement& p : piles) {
    total.add(p);
    groups[{p.kind, sizeBucket(p.objects)}].add(p);
  }
  std::ostringstream out;
  out << "analyze vs oracle: " << total.piles << " piles, " << total.removals << " removals, " << total.pairs
      << " ordered pairs\n";
  out << "(the oracle is the truth; not in equilibrium per the analysis: local " << total.not_in_equilibrium[0]
      << ", cascade " << total.not_in_equilibrium[1] << " piles)\n\n";
  matrices(out, "per removal", total.removal, "unsafe", "safe");
  matrices(out, "per ordered pair (Z, X): SUPP(Z, X) vs X moved when Z was removed", total.pair, "yes", "no");

  out << "by kind and size          removal accuracy    removal recall    pair precision     pair recall\n";
  out << pad("kind", 10, false) << pad("size", 7, false) << pad("piles", 6) << pad("local", 9) << pad("cascade", 9)
      << pad("local", 9) << pad("cascade", 9) << pad("local", 10) << pad("cascade", 9) << pad("local", 9)
      << pad("cascade", 9) << "\n";
  for (const auto& [key, t] : groups)
    out << pad(key.first, 10, false) << pad(key.second, 7, false) << pad(std::to_string(t.piles), 6)
        << pad(fixed(t.removal[0].accuracy()), 9) << pad(fixed(t.removal[1].accuracy()), 9)
        << pad(fixed(t.removal[0].recall()), 9) << pad(fixed(t.removal[1].recall()), 9)
        << pad(fixed(t.pair[0].precision()), 10) << pad(fixed(t.pair[1].precision()), 9)
        << pad(fixed(t.pair[0].recall()), 9) << pad(fixed(t.pair[1].recall()), 9) << "\n";
  out << "\n";

  out << "ordered pairs that disagree, by cause (docs/evaluation.md)" << pad("local", 10) << pad("cascade", 10)
      << "\n";
  for (DisagreementCause c : kCauses) {
    if (c == kCauses[0]) out << "  missed: X moved, the analysis has it staying\n";
    if (c == DisagreementCause::kCrept) out << "  false alarm: the analysis has X falling, it stayed\n";
    out << pad("    " + toString(c), 58, false) << pad(std::to_string(total.count(0, c)), 10)
        << pad(std::to_string(total.count(1, c)), 10) << "\n";
  }
  out << "\n";

  const char* names[2] = {"local", "cascade"};
  for (int k = 0; k < 2; ++k) {
    long count = 0;
    for (const PileAgreement& p : piles) count += static_cast<long>((k ? p.cascade : p.local).disagreements.size());
    out << "disagreements, " << names[k] << " analysis: " << count << " removals\n";
    int listed = 0;
    for (const PileAgreement& p : piles) {
      for (const Disagreement& d : (k ? p.cascade : p.local).disagreements) {
        if (listed++ >= max_listed) break;
        out << "  " << p.scene << "  removed " << d.removed << ": analysis " << joinIds(d.analysis) << "  oracle "
            << joinIds(d.oracle) << "  (oracle max " << fixed(d.max_translation) << " m, "
            << fixed(d.max_rotation_deg, 1) << " deg)\n";
      }
    }
    if (count > max_listed) out << "  ... " << count - max_listed << " more (see the JSON report)\n";
    out << "\n";
  }
  return out.str();
}

}  // namespace unpile
