// unpile dataset and unpile learn as a user runs them.
#include "cli_fixture.hpp"

#include <map>
#include <algorithm>
#include <set>

namespace unpile::test {
namespace {

class LearningCli : public Cli {
 protected:
  // Four small generated piles on a pallet, dropped upright so that they
  // stack and some visible pairs support (a dozen of 144 rows; dropped at
  // random orientations they spread out and as few as none do).
  void generatePiles() const {
    const Result g =
        run("generate --count 2 --kind box,mix --objects 12 --upright --container pallet --out-dir piles --threads 1");
    ASSERT_EQ(g.status, 0) << g.err;
  }
};

TEST_F(LearningCli, DatasetRowsArePairsOfVisibleObjectsLabelledByAnalyze) {
  generatePiles();
  const Result r = run("dataset --piles piles --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --out d.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(slurp(path("d.csv")));
  const std::vector<std::string> header = cells(rows.at(0));
  ASSERT_EQ(header.size(), 28u);
  EXPECT_EQ(header.front(), "pile");
  EXPECT_EQ(header.back(), "label");
  // Per pile: a few different sets, each every ordered pair of min(4, layer) objects
  // of the visible layer that `unpile scan` reports; labels are SUPP(x, y) of the
  // whole pile as `unpile analyze` reports it (its objects' "supports").
  const std::vector<std::string> piles = {"box-000001", "box-000002", "mix-000001", "mix-000002"};
  std::map<std::string, std::set<std::pair<std::string, std::string>>> supports;
  std::map<std::string, std::set<std::string>> layer;
  for (const std::string& pile : piles) {
    const Result a = run("analyze piles/" + pile + ".json");
    ASSERT_EQ(a.status, 0) << a.err;
    const nlohmann::json analysis = a.outJson();
    for (const auto& o : analysis["objects"])
      for (const auto& y : o["supports"]) supports[pile].insert({o["id"].get<std::string>(), y.get<std::string>()});
    const Result s = run("scan piles/" + pile + ".json --resolution-scale 0.25");
    ASSERT_EQ(s.status, 0) << s.err;
    const nlohmann::json scan = s.outJson();
    for (const auto& id : scan["visible_layer"]) layer[pile].insert(id.get<std::string>());
  }
  std::map<std::pair<std::string, std::string>, std::set<std::pair<std::string, std::string>>> pairs_of_set;
  int positives = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> c = cells(rows[k]);
    ASSERT_EQ(c.size(), 28u);
    EXPECT_NE(c[3], c[4]);
    EXPECT_TRUE(layer[c[0]].count(c[3]) && layer[c[0]].count(c[4])) << rows[k];
    pairs_of_set[{c[0], c[2]}].insert({c[3], c[4]});
    const bool supported = supports[c[0]].count({c[3], c[4]}) > 0;
    EXPECT_EQ(c.back(), supported ? "1" : "0") << rows[k];
    positives += supported;
  }
  EXPECT_GT(positives, 0);
  for (const auto& [set, pairs] : pairs_of_set) {
    const std::size_t s = std::min<std::size_t>(4, layer[set.first].size());
    EXPECT_EQ(pairs.size(), s * (s - 1)) << set.first << " set " << set.second;
    EXPECT_LT(std::stoi(set.second), 3);
  }
  // Same seed, same bytes; another seed draws other sets.
  ASSERT_EQ(run("dataset --piles piles --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --out e.csv").status, 0);
  EXPECT_EQ(slurp(path("d.csv")), slurp(path("e.csv")));
  ASSERT_EQ(run("dataset --piles piles --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --seed 2 --out f.csv")
                .status, 0);
  EXPECT_NE(slurp(path("d.csv")), slurp(path("f.csv")));
}

// Oracle labels: "y moved when x was removed", from the oracle reports that
// dataset writes into --oracle-dir and reads back on the next run.
TEST_F(LearningCli, OracleLabelsAreWhatMovedInTheStoredOracleReports) {
  ASSERT_EQ(run("generate --count 1 --kind box --objects 12 --container pallet --out-dir one --threads 1").status, 0);
  const std::string args = "dataset --piles one --detected 4 --sets-per-pile 3 --resolution-scale 0.25 --labels oracle "
                           "--oracle-dir oracles --out ";
  Result r = run(args + "o.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json oracle = nlohmann::json::parse(slurp(path("oracles/box-000001.oracle.json")));
  std::set<std::pair<std::string, std::string>> moved;
  for (const auto& removal : oracle["removals"])
    for (const auto& y : removal["moved"]) moved.insert({removal["removed"].get<std::string>(), y.get<std::string>()});
  const std::vector<std::string> rows = lines(slurp(path("o.csv")));
  ASSERT_GT(rows.size(), 1u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> c = cells(rows[k]);
    EXPECT_EQ(c.back(), moved.count({c[3], c[4]}) ? "1" : "0") << rows[k];
  }
  r = run(args + "p.csv");  // the stored reports again: the same rows
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("o.csv")), slurp(path("p.csv")));
}

TEST_F(LearningCli, DatasetBadInputExitsTwoAndWritesNothing) {
  fs::create_directories(path("empty"));
  Result r = run("dataset --piles empty --out d.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "empty: field '--piles': no index.json (write the piles with unpile generate --count)\n");
  r = run("dataset --piles empty --oracle-dir o --out d.csv");
  EXPECT_EQ(r.err, "unpile dataset: field '--oracle-dir': only with --labels oracle\n");
  r = run("dataset --piles empty --labels guess --out d.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(files(), std::vector<std::string>{"empty"});
}

class LearnCli : public Cli {
 protected:
  // 30 piles of 20 rows whose label follows the first two features.
  std::string syntheticCsv() const {
    std::string csv = "pile,kind,set,x,y,sigma,d,h_x,h_y,bb_xmin,bb_ymin,bb_zmin,bb_xmax,bb_ymax,bb_zmax,"
                      "dbaf_x_xm,dbaf_x_xp,dbaf_x_ym,dbaf_x_yp,dbaf_x_zm,dbaf_x_zp,"
                      "dbaf_y_xm,dbaf_y_xp,dbaf_y_ym,dbaf_y_yp,dbaf_y_zm,dbaf_y_zp,label\n";
    unsigned state = 7;
    auto next = [&] { return (state = state * 1103515245u + 12345u) / 4294967296.0; };
    for (int pile = 0; pile < 30; ++pile)
      for (int k = 0; k < 20; ++k) {
        std::vector<double> f(20);
        for (double& v : f) v = next();
        csv += std::string("p").append(std::to_string(pile)).append(",box,0,A,B,0.1,0.25");
        for (double v : f) csv.append(",").append(std::to_string(v));
        csv += f[0] < f[1] ? ",1\n" : ",0\n";
      }
    return write("data.csv", csv);
  }
};

TEST_F(LearnCli, TrainsAModelAndReportsHeldOutMetricsDeterministically) {
  syntheticCsv();
  const Result r = run("learn data.csv --model gbdt --out m.model --folds 2 --seed 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = r.outJson();
  EXPECT_EQ(report["learner"], "gbdt");
  EXPECT_EQ(report["piles"]["test"], 8);  // ceil(0.25 * 30)
  EXPECT_EQ(report["piles"]["train"], 22);
  EXPECT_EQ(report["test"]["rows"], 160);
  EXPECT_GT(report["test"]["accuracy"].get<double>(), 0.85);
  EXPECT_EQ(report["grid"].size(), 3u);
  const std::string model = slurp(path("m.model"));
  EXPECT_EQ(model.rfind("{", 0), 0u);
  ASSERT_EQ(run("learn data.csv --model gbdt --out n.model --folds 2 --seed 4 --report n.json").status, 0);
  EXPECT_EQ(slurp(path("n.model")), model);
}

TEST_F(LearnCli, BadInputExitsTwoAndWritesNothing) {
  write("bad.csv", "pile,label\np,1\n");
  Result r = run("learn bad.csv --model rf --out m.model");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("bad.csv: line 1: not an unpile dataset header", 0), 0u) << r.err;
  syntheticCsv();
  r = run("learn data.csv --model knn --out m.model");
  EXPECT_EQ(r.status, 2);
  r = run("learn data.csv --model rf --out no/such/folder/m.model");
  EXPECT_EQ(r.status, 1);  // an output that cannot be written, as for every command
  r = run("learn data.csv --model rf --out m.model --folds 40");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(files(), (std::vector<std::string>{"bad.csv", "data.csv"}));
}

}  // namespace
}  // namespace unpile::test
