// unpile evaluate as a user runs it: the shipped model on a tiny generated pile
// set, its DM next to the random and highest-centre-of-mass DMs (thesis §5.5.4).
#include "cli_fixture.hpp"

#include <algorithm>
#include <map>

namespace unpile::test {
namespace {

const std::string kShippedModel = std::string(UNPILE_TEST_DATA) + "/../../data/models/default.model";

// The cells of one RFC 4180 record: a quoted cell may hold commas, a doubled
// quote is one quote.
std::vector<std::string> rfc4180Cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') out.back() += line[++k];
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

class EvaluateCli : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    ASSERT_EQ(run("generate --count 2 --kind box,mix --objects 12 --container pallet --out-dir piles --threads 1")
                  .status, 0);
    ASSERT_EQ(run("dataset --piles piles --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --out d.csv").status,
              0);
  }
};

TEST_F(EvaluateCli, CostsOfEachDecisionMakerFollowTheLabels) {
  fs::copy_file(kShippedModel, path("a.model"));
  const Result r = run("evaluate --data d.csv --model a.model --model " + quote(kShippedModel) + " --out-dir out");
  ASSERT_EQ(r.status, 0) << r.err;
  // The true cost of removing x: how many of its set it supports by the labels (eq. 5.23).
  struct Truth {
    std::map<std::string, int> cost;
    std::map<std::string, double> height;
  };
  std::map<std::string, Truth> truth;  // by "pile/set"
  const std::vector<std::string> data = lines(slurp(path("d.csv")));
  for (std::size_t k = 1; k < data.size(); ++k) {
    const std::vector<std::string> c = cells(data[k]);
    Truth& t = truth[c[0] + "/" + c[2]];
    t.cost[c[3]] += c.back() == "1";
    t.height[c[3]] = std::stod(c[7]);
  }
  const std::vector<std::string> sets = lines(slurp(path("out/sets.csv")));
  ASSERT_EQ(sets.size(), 1 + 2 * truth.size());
  std::map<std::string, double> squared;  // model/kind/DM: sum of (DMC - MPC)^2
  std::map<std::string, int> count;
  for (std::size_t k = 1; k < sets.size(); ++k) {
    const std::vector<std::string> c = cells(sets[k]);  // model,pile,kind,set,objects,...,least,model,random,highest
    ASSERT_EQ(c.size(), 12u);
    const Truth& t = truth.at(c[1] + "/" + c[3]);
    int least = 1 << 30;
    double highest = -1e300;
    std::vector<int> costs, highest_costs;  // of every object; of the highest ones
    for (const auto& [id, cost] : t.cost) {
      least = std::min(least, cost);
      costs.push_back(cost);
      highest = std::max(highest, t.height.at(id));
    }
    for (const auto& [id, h] : t.height)
      if (h == highest) highest_costs.push_back(t.cost.at(id));
    EXPECT_EQ(std::stoi(c[8]), least) << sets[k];
    EXPECT_NE(std::find(highest_costs.begin(), highest_costs.end(), std::stoi(c[11])), highest_costs.end()) << sets[k];
    for (int column : {9, 10})
      EXPECT_NE(std::find(costs.begin(), costs.end(), std::stoi(c[column])), costs.end()) << sets[k];
    for (const std::string& kind : {std::string("all"), c[2]})
      for (int dm = 0; dm < 3; ++dm) {
        const double e = std::stoi(c[9 + dm]) - least;
        squared[c[0] + "/" + kind + "/" + std::to_string(dm)] += e * e;
        ++count[c[0] + "/" + kind + "/" + std::to_string(dm)];
      }
  }
  // MSE(cost) of eq. 5.28 per model and kind, from the per-set costs.
  const nlohmann::json report = nlohmann::json::parse(slurp(path("out/evaluate.json")));
  ASSERT_EQ(report["models"].size(), 2u);
  EXPECT_EQ(report["kinds"], nlohmann::json({"all", "box", "mix"}));
  for (const auto& m : report["models"]) {
    EXPECT_EQ(m["learner"], "gbdt");
    for (const auto& k : m["by_kind"]) {
      const std::string key = m["name"].get<std::string>() + "/" + k["kind"].get<std::string>() + "/";
      const char* dms[3] = {"model", "random", "highest"};
      for (int dm = 0; dm < 3; ++dm)
        EXPECT_NEAR(k["mse_cost"][dms[dm]].get<double>(),
                    squared[key + std::to_string(dm)] / count[key + std::to_string(dm)], 1e-12)
            << key << dms[dm];
    }
  }
  // The same model under two names, the same answers; the random DM is shared.
  EXPECT_EQ(report["models"][0]["by_kind"], report["models"][1]["by_kind"]);
  // Same input and seed, same bytes.
  ASSERT_EQ(run("evaluate --data d.csv --model a.model --model " + quote(kShippedModel) + " --out-dir again").status,
            0);
  for (const char* file : {"evaluate.json", "summary.csv", "bins.csv", "sets.csv"})
    EXPECT_EQ(slurp(path(std::string("out/") + file)), slurp(path(std::string("again/") + file))) << file;
  EXPECT_FALSE(fs::exists(path("out/learning_curve.csv")));
}

TEST_F(EvaluateCli, BadInputExitsTwoAndWritesNothing) {
  Result r = run("evaluate --data missing.csv --model " + quote(kShippedModel) + " --out-dir out");
  EXPECT_EQ(r.status, 2);
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir out --bins 0");
  EXPECT_EQ(r.status, 2);
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir out --curve-fractions 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "unpile evaluate: field '--curve-fractions': only with --curve-data\n");
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir out --curve-folds 3");
  EXPECT_EQ(r.err, "unpile evaluate: field '--curve-folds': only with --curve-data\n");
  // A learning curve on a quarter of four piles: one pile, too few to split (found after the models ran).
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir out --curve-data d.csv "
          "--curve-fractions 0.25");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("d.csv (fraction 0.25: 1 of 4 piles)"), std::string::npos) << r.err;
  r = run("evaluate --data d.csv --model no.model --out-dir out");
  EXPECT_EQ(r.status, 2);
  // Rows of another sigma than the model's.
  ASSERT_EQ(run("dataset --piles piles --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --sigma 0.2 --out s.csv")
                .status, 0);
  r = run("evaluate --data s.csv --model " + quote(kShippedModel) + " --out-dir out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind(kShippedModel + ": field 'sigma'", 0), 0u) << r.err;
  // A set that lacks a pair.
  std::vector<std::string> rows = lines(slurp(path("d.csv")));
  rows.pop_back();
  std::string cut;
  for (const std::string& line : rows) cut += line + "\n";
  write("cut.csv", cut);
  r = run("evaluate --data cut.csv --model " + quote(kShippedModel) + " --out-dir out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not every ordered pair"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(path("out")));
  // An --out-dir that cannot be written: under a file, or one of its outputs a folder.
  write("file.txt", "not a folder");
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir file.txt/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("file.txt/out: field '--out-dir': cannot write file.txt/out: no folder file.txt", 0), 0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  fs::create_directories(path("taken/summary.csv"));
  r = run("evaluate --data d.csv --model " + quote(kShippedModel) + " --out-dir taken");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "taken: field '--out-dir': cannot write taken/summary.csv: it is a folder\n");
  EXPECT_FALSE(fs::exists(path("taken/evaluate.json")));
}

// A model path with a comma and quotes is one quoted cell of every table; a run
// without --curve-data leaves no learning curve of an earlier run behind.
TEST_F(EvaluateCli, TablesQuoteTextCellsAndKeepOnlyThisRunsCurve) {
  const std::string model = "my,\"odd\".model";
  fs::copy_file(kShippedModel, path(model));
  fs::create_directories(path("out"));
  write("out/learning_curve.csv", "fraction,piles,rows,success_rate,balanced_error_rate\n1,4,48,0.9,0.1\n");
  const Result r = run("evaluate --data d.csv --model " + quote(model) + " --out-dir out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(path("out/learning_curve.csv")));  // an earlier run's
  EXPECT_TRUE(nlohmann::json::parse(slurp(path("out/evaluate.json")))["learning_curve"].is_null());
  const std::map<std::string, std::size_t> columns = {{"summary.csv", 13}, {"bins.csv", 9}, {"sets.csv", 12}};
  for (const auto& [file, count] : columns) {
    const std::vector<std::string> table = lines(slurp(path("out/" + file)));
    ASSERT_GT(table.size(), 1u) << file;
    EXPECT_EQ(rfc4180Cells(table[0]).size(), count) << file;
    for (std::size_t k = 1; k < table.size(); ++k) {
      EXPECT_EQ(table[k].rfind("\"my,\"\"odd\"\".model\",", 0), 0u) << file << ": " << table[k];
      const std::vector<std::string> c = rfc4180Cells(table[k]);
      ASSERT_EQ(c.size(), count) << file << ": " << table[k];
      EXPECT_EQ(c[0], model);
    }
  }
}

}  // namespace
}  // namespace unpile::test
