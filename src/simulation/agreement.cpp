#include <unpile/simulation/agreement.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace unpile {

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

double Confusion::accuracy() const { return total() ? static_cast<double>(tp + tn) / total() : 1.0; }
double Confusion::precision() const { return tp + fp ? static_cast<double>(tp) / (tp + fp) : 1.0; }
double Confusion::recall() const { return tp + fn ? static_cast<double>(tp) / (tp + fn) : 1.0; }

namespace {

AnalysisAgreement compareOne(const Scene& scene, const SceneAnalysis& analysis, const OracleResult& oracle) {
  AnalysisAgreement a;
  a.equilibrium = analysis.support.equilibrium;
  std::map<int, std::set<int>> predicted;
  for (const ObjectDecision& d : analysis.decision.objects) predicted[d.object] = {d.supports.begin(), d.supports.end()};
  std::vector<int> movable;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (!scene.objects[i].is_static) movable.push_back(static_cast<int>(i));
  for (const RemovalOutcome& r : oracle.removals) {
    const std::set<int>& supports = predicted[r.removed];
    const std::set<int> moved(r.moved.begin(), r.moved.end());
    a.removal.add(!supports.empty(), !moved.empty());
    for (int x : movable)
      if (x != r.removed) a.pair.add(supports.count(x) > 0, moved.count(x) > 0);
    if (supports != moved) {
      Disagreement d;
      d.removed = scene.objects[r.removed].id;
      for (int x : supports) d.analysis.push_back(scene.objects[x].id);
      for (int x : moved) d.oracle.push_back(scene.objects[x].id);
      d.max_translation = r.max_translation;
      d.max_rotation_deg = r.max_rotation_deg;
      a.disagreements.push_back(std::move(d));
    }
  }
  return a;
}

nlohmann::json confusionJson(const Confusion& c) {
  return {{"tp", c.tp}, {"fp", c.fp}, {"fn", c.fn}, {"tn", c.tn},
          {"accuracy", c.accuracy()}, {"precision", c.precision()}, {"recall", c.recall()}};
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
  for (const Disagreement& d : a.disagreements)
    list.push_back({{"removed", d.removed},
                    {"analysis", d.analysis},
                    {"oracle", d.oracle},
                    {"max_translation", d.max_translation},
                    {"max_rotation_deg", d.max_rotation_deg}});
  return {{"equilibrium", a.equilibrium},
          {"removal", confusionJson(a.removal)},
          {"pair", confusionJson(a.pair)},
          {"disagreements", list}};
}

AnalysisAgreement analysisFromJson(const nlohmann::json& j) {
  AnalysisAgreement a;
  a.equilibrium = j.at("equilibrium").get<bool>();
  a.removal = confusionFromJson(j.at("removal"));
  a.pair = confusionFromJson(j.at("pair"));
  for (const nlohmann::json& d : j.at("disagreements")) {
    Disagreement x;
    x.removed = d.at("removed").get<std::string>();
    x.analysis = d.at("analysis").get<std::vector<std::string>>();
    x.oracle = d.at("oracle").get<std::vector<std::string>>();
    x.max_translation = d.value("max_translation", 0.0);
    x.max_rotation_deg = d.value("max_rotation_deg", 0.0);
    a.disagreements.push_back(std::move(x));
  }
  return a;
}

struct Totals {
  int piles = 0;
  long removals = 0, pairs = 0;
  Confusion removal[2], pair[2];
  int not_in_equilibrium[2] = {0, 0};
  void add(const PileAgreement& p) {
    ++piles;
    const AnalysisAgreement* a[2] = {&p.local, &p.cascade};
    removals += a[0]->removal.total();
    pairs += a[0]->pair.total();
    for (int k = 0; k < 2; ++k) {
      removal[k] += a[k]->removal;
      pair[k] += a[k]->pair;
      if (!a[k]->equilibrium) ++not_in_equilibrium[k];
    }
  }
  nlohmann::json json() const {
    nlohmann::json j = {{"piles", piles}, {"removals", removals}, {"pairs", pairs}};
    const char* names[2] = {"local", "cascade"};
    for (int k = 0; k < 2; ++k)
      j[names[k]] = {{"removal", confusionJson(removal[k])},
                     {"pair", confusionJson(pair[k])},
                     {"not_in_equilibrium", not_in_equilibrium[k]}};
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
                          const SceneAnalysis& local, const SceneAnalysis& cascade, const OracleResult& oracle) {
  PileAgreement p;
  p.scene = scene_name;
  p.kind = kind;
  p.objects = scene.movableCount();
  for (int i : oracle.control_moved) p.control_moved.push_back(scene.objects[i].id);
  p.local = compareOne(scene, local, oracle);
  p.cascade = compareOne(scene, cascade, oracle);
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

  out << "by kind and size          removal accuracy    pair precision     pair recall\n";
  out << pad("kind", 10, false) << pad("size", 7, false) << pad("piles", 6) << pad("local", 9) << pad("cascade", 9)
      << pad("local", 10) << pad("cascade", 9) << pad("local", 9) << pad("cascade", 9) << "\n";
  for (const auto& [key, t] : groups)
    out << pad(key.first, 10, false) << pad(key.second, 7, false) << pad(std::to_string(t.piles), 6)
        << pad(fixed(t.removal[0].accuracy()), 9) << pad(fixed(t.removal[1].accuracy()), 9)
        << pad(fixed(t.pair[0].precision()), 10) << pad(fixed(t.pair[1].precision()), 9)
        << pad(fixed(t.pair[0].recall()), 9) << pad(fixed(t.pair[1].recall()), 9) << "\n";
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
