// analyze --format dot (the support graph for Graphviz) and view (the HTML page)
// on piles with known answers: stack3.json is floor <- A <- B <- C (C costs 0,
// B 1, A 2); the noisy example cannot stand as given.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace {

using nlohmann::json;
using unpile::test::Cli;
using unpile::test::quote;
using unpile::test::quotedExample;
using unpile::test::quotedStack3;
using unpile::test::Result;
using unpile::test::slurp;

// Edges "a->b" of a Graphviz SVG: dot writes each as <g class="edge"><title>a&#45;&gt;b</title>.
std::set<std::string> svgEdges(const std::string& svg) {
  std::set<std::string> edges;
  const std::regex edge(R"(<g id="edge\d+" class="edge">\s*<title>([^<]*)&#45;&gt;([^<]*)</title>)");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), edge); it != std::sregex_iterator(); ++it)
    edges.insert((*it)[1].str() + "->" + (*it)[2].str());
  return edges;
}

// The DOT edges of one style ("solid" or "dashed").
std::set<std::string> dotEdges(const std::string& dot, const std::string& style) {
  std::set<std::string> edges;
  const std::regex edge("\"([^\"]*)\" -> \"([^\"]*)\" \\[style=" + style);
  for (auto it = std::sregex_iterator(dot.begin(), dot.end(), edge); it != std::sregex_iterator(); ++it)
    edges.insert((*it)[1].str() + "->" + (*it)[2].str());
  return edges;
}

TEST_F(Cli, SupportGraphOfAStackHasItsSupportAndActEdgesAndGraphvizDrawsThem) {
  const Result r = run("analyze " + quotedStack3() + " --format dot --out stack3.dot");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string dot = slurp(path("stack3.dot"));
  // SUPP, direct only (A supports C through B); ACT: each box presses on the one below.
  EXPECT_EQ(dotEdges(dot, "solid"), (std::set<std::string>{"floor->A", "A->B", "B->C"}));
  EXPECT_EQ(dotEdges(dot, "dashed"), (std::set<std::string>{"A->floor", "B->A", "C->B"}));
  EXPECT_NE(dot.find("\"C\" [label=\"C\\ncost 0\", shape=ellipse, fillcolor=\"#2ca02c\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"A\" [label=\"A\\ncost 2\", shape=ellipse, fillcolor=\"#fd8d3c\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"floor\" [label=\"floor\", shape=box"), std::string::npos) << dot;

  ASSERT_EQ(std::system(("dot -Tsvg " + quote(path("stack3.dot").string()) + " -o " +
                         quote(path("stack3.svg").string()))
                            .c_str()),
            0);
  EXPECT_EQ(svgEdges(slurp(path("stack3.svg"))),
            (std::set<std::string>{"floor->A", "A->B", "B->C", "A->floor", "B->A", "C->B"}));
}

TEST_F(Cli, SupportGraphMarksWhatCannotStand) {
  ASSERT_EQ(run("refine " + quotedExample("boxes20_noisy.json") + " --out refined.json").status, 0);
  const Result a = run("analyze refined.json");
  ASSERT_EQ(a.status, 0) << a.err;
  const json analysis = a.outJson();
  ASSERT_FALSE(analysis["unstable"].empty());
  const Result d = run("analyze refined.json --format dot");
  ASSERT_EQ(d.status, 0) << d.err;
  for (const json& id : analysis["undetermined"]) {
    const bool unstable = std::find(analysis["unstable"].begin(), analysis["unstable"].end(), id) !=
                          analysis["unstable"].end();
    const std::string node = "\"" + id.get<std::string>() + "\" [label=\"" + id.get<std::string>() + "\\n" +
                             (unstable ? "cannot stand" : "undetermined") + "\"";
    EXPECT_NE(d.out.find(node), std::string::npos) << node;
  }
}

// The page's data: the JSON in its #unpile-data script element.
json pageData(const std::string& html) {
  const std::string start = "<script type=\"application/json\" id=\"unpile-data\">";
  const std::size_t from = html.find(start) + start.size();
  return json::parse(html.substr(from, html.find("</script>", from) - from));
}

TEST_F(Cli, ViewPageHoldsThePileItsAnalysisAndPlanAndNeedsNoNetwork) {
  ASSERT_EQ(run("analyze " + quotedStack3() + " --out a.json").status, 0);
  ASSERT_EQ(run("plan " + quotedStack3() + " --out p.json").status, 0);
  const Result r = run("view " + quotedStack3() + " --report a.json --plan p.json --out pile.html");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(path("pile.html"));
  // three.js is inlined: nothing to fetch (the browser test refuses every request and sees none).
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("import("), std::string::npos);
  EXPECT_NE(html.find("WebGLRenderer"), std::string::npos);
  const json data = pageData(html);
  std::map<std::string, json> objects;
  for (const json& o : data["objects"]) objects[o["id"]] = o;
  ASSERT_EQ(objects.size(), 4u);
  EXPECT_EQ(objects["C"]["colour"], "#2ca02c");
  EXPECT_EQ(objects["B"]["colour"], "#ffd92f");
  EXPECT_EQ(objects["A"]["colour"], "#fd8d3c");
  EXPECT_EQ(objects["A"]["supports"], json({"B", "C"}));
  EXPECT_EQ(objects["C"]["supported_by"], json({"floor", "A", "B"}));
  EXPECT_EQ(objects["floor"]["class"], "static");
  // A's box: 8 corners within [-0.2, 0.2]^2 x [0, 0.2], its centre at (0, 0, 0.1).
  ASSERT_EQ(objects["A"]["parts"].size(), 1u);
  EXPECT_EQ(objects["A"]["parts"][0]["vertices"].size(), 8u);
  for (const json& v : objects["A"]["parts"][0]["vertices"]) {
    EXPECT_NEAR(std::abs(v[0].get<double>()), 0.2, 1e-12);
    EXPECT_NEAR(std::abs(v[2].get<double>() - 0.1), 0.1, 1e-12);
  }
  EXPECT_EQ(data["support"].size(), 3u);  // direct relations only
  EXPECT_EQ(data["contacts"].size(), 3u);
  json removed = json::array();
  for (const json& step : data["plan"]) removed.push_back(step["remove"]);
  EXPECT_EQ(removed, json({"C", "B", "A"}));
}

TEST_F(Cli, ViewWithoutReportDrawsTheSceneUncoloured) {
  const Result r = run("view " + quotedStack3() + " --out pile.html");
  ASSERT_EQ(r.status, 0) << r.err;
  const json data = pageData(slurp(path("pile.html")));
  for (const json& o : data["objects"])
    if (!o["static"].get<bool>()) EXPECT_EQ(o["class"], "unknown") << o["id"];
  EXPECT_TRUE(data["plan"].empty());
}

TEST_F(Cli, ViewRejectsAReportOfAnotherSceneAndWritesNothing) {
  write("other.json", R"({"objects": [{"id": "Z", "cost": 0, "supports": []}], "contacts": [], "support": []})");
  Result r = run("view " + quotedStack3() + " --report other.json --out pile.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("other.json: field 'objects[0].id': 'Z' is not an object of"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);

  write("plan.json", R"({"steps": [{"cost": 0}]})");
  r = run("view " + quotedStack3() + " --plan plan.json --out pile.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("plan.json: field 'steps[0].remove': missing"), std::string::npos) << r.err;

  write("broken.json", "{");
  r = run("view " + quotedStack3() + " --report broken.json --out pile.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("broken.json: unreadable JSON"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("pile.html")));
}

TEST_F(Cli, ViewDrawsTheScenesCloudAndRejectsAMissingOne) {
  const std::string scan = "scan " + quotedStack3() + " --sensor ideal --resolution 40 30";
  ASSERT_EQ(run(scan + " --out cloud.pcd --scene-out scanned.json").status, 0);
  Result r = run("view scanned.json --out pile.html");
  ASSERT_EQ(r.status, 0) << r.err;
  const json data = pageData(slurp(path("pile.html")));
  EXPECT_GT(data["cloud"].size(), 0u);
  EXPECT_EQ(data["cloud"].size() % 3, 0u);
  r = run("view scanned.json --cloud-points 10 --out few.html");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LE(pageData(slurp(path("few.html")))["cloud"].size(), 30u);

  std::filesystem::remove(path("cloud.pcd"));
  r = run("view scanned.json --out missing.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("scanned.json: field 'cloud': no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("missing.html")));
  write("cloud.pcd", "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n");
  r = run("view scanned.json --out bad.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("scanned.json: field 'cloud': "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cloud.pcd: point cloud: PCD has no x y z fields"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("bad.html")));
}

// An organized cloud's rays without a return (NaN) are not drawn.
TEST_F(Cli, ViewLeavesOutTheMissesOfAnOrganizedCloud) {
  const std::string scan = "scan " + quotedStack3() + " --sensor ideal --resolution 40 30";
  ASSERT_EQ(run(scan + " --organized --out grid.ply --scene-out scanned.json").status, 0);
  const json report = json::parse(run(scan + " --no-visibility").out);
  const Result r = run("view scanned.json --out pile.html");
  ASSERT_EQ(r.status, 0) << r.err;
  const json cloud = pageData(slurp(path("pile.html")))["cloud"];
  EXPECT_EQ(cloud.size(), 3 * report["points"].get<std::size_t>());
  EXPECT_LT(cloud.size(), 3u * 40 * 30);
  for (const json& v : cloud) ASSERT_TRUE(v.is_number());
}

}  // namespace
