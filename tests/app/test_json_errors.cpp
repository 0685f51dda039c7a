// With --json, every failing command prints one JSON error document of the same shape on stdout
// ({"error": {"kind", "message", "file", "line", "column"}}) besides the message on stderr; the
// exit statuses stay 0/1/2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "support/run_cli.hpp"

namespace {

using airet::testing::run_cli;
using airet::testing::source_path;

nlohmann::json error_of(const airet::testing::CliResult& r) {
  const auto doc = nlohmann::json::parse(r.out);  // exactly one document on stdout
  EXPECT_TRUE(doc.contains("error")) << r.out;
  const auto& e = doc.at("error");
  for (const char* key : {"kind", "message", "file", "line", "column"})
    EXPECT_TRUE(e.contains(key)) << key << " missing in " << r.out;
  return e;
}

TEST(JsonErrors, AnUnknownRobotIsAQueryErrorDocument) {
  const auto r = run_cli({"reason", "--kb", source_path("ontology").string(), "--kb",
                          source_path("worlds/airlab").string(), "--robot", "Tiago9", "--task",
                          "pick", "--object", "CerealBox1", "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(r.err.empty());
  const auto e = error_of(r);
  EXPECT_NE(e["message"].get<std::string>().find("Tiago9"), std::string::npos);
}

TEST(JsonErrors, ABrokenWorldNamesFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "airet-json-errors";
  std::filesystem::create_directories(dir);
  const auto world = dir / "broken.yaml";
  std::ofstream(world) << "robots:\n  - name: R\n    arms: 7\n";
  const auto r = run_cli({"run", "--tree", source_path("trees/pick.xml").string(), "--world",
                          world.string(), "--mode", "baseline", "--json"});
  EXPECT_EQ(r.status, 1);
  const auto e = error_of(r);
  EXPECT_EQ(e["file"], world.string());
  EXPECT_TRUE(e["line"].is_number_integer()) << r.out;
  EXPECT_EQ(e["kind"], "world");
}

TEST(JsonErrors, AUsageErrorIsADocumentWithStatusTwo) {
  const auto r = run_cli({"reason", "--no-such-option", "--json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(error_of(r)["kind"], "usage");
}

TEST(JsonErrors, WithoutJsonNothingIsPrintedOnStdout) {
  const auto r = run_cli({"reason", "--kb", source_path("ontology").string(), "--robot", "Tiago9",
                          "--task", "pick", "--object", "X"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(r.err.empty());
}

// The commands that used to print shapes of their own (issue #11) print the same one.
TEST(JsonErrors, SimCheckBtRunAndKbCheckShareTheShape) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-json-shapes-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto world = dir / "bad.yaml";
  std::ofstream(world) << "airet_world: 1\nsmell: fresh\n";
  auto e = error_of(run_cli({"sim", "check", world.string(), "--json"}));
  EXPECT_EQ(e["kind"], "world");
  EXPECT_EQ(e["file"], world.string());
  EXPECT_EQ(e["line"], 2);

  const auto tree = dir / "bad.xml";
  std::ofstream(tree) << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\">\n"
                         "    <NoSuchNode/>\n  </BehaviorTree>\n</root>\n";
  const auto bt = run_cli({"bt", "run", tree.string(), "--json"});
  EXPECT_EQ(bt.status, 1);
  e = error_of(bt);
  EXPECT_EQ(e["file"], tree.string());
  EXPECT_EQ(e["line"], 3);

  std::ofstream(dir / "bad.ttl") << "@prefix airet: <http://purl.org/airet/ontology#> .\n"
                                    "@prefix lab: <http://purl.org/airet/airlab#> .\n"
                                    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
                                    "lab:E a airet:PriorOverPlans ;\n"
                                    "  airet:valuePriorPlan \"1.5\"^^xsd:double .\n";
  const auto kb = run_cli({"kb", "check", "--json", "--no-dl", "--kb",
                           source_path("ontology").string(), "--kb", (dir / "bad.ttl").string()});
  EXPECT_EQ(kb.status, 1);
  const auto doc = nlohmann::json::parse(kb.out);  // the report, with the first error beside it
  EXPECT_FALSE(doc["ok"].get<bool>());
  e = error_of(kb);
  EXPECT_EQ(e["kind"], "knowledge");
  EXPECT_EQ(e["file"], (dir / "bad.ttl").string());
  EXPECT_EQ(e["line"], 5);
  EXPECT_NE(e["message"].get<std::string>().find("outside [0, 1]"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// A server that cannot be reached: the URL's HOST:PORT is not taken for FILE:LINE.
TEST(JsonErrors, AnUnreachableServerHasNoFileOrLine) {
  // Port 1 on the loopback: nothing listens there, the connection is refused at once.
  const auto r = run_cli({"reason", "--server", "http://127.0.0.1:1", "--robot", "Tiago2", "--task",
                          "pick", "--object", "CerealBox1", "--json"});
  EXPECT_EQ(r.status, 1);
  const auto e = error_of(r);
  EXPECT_EQ(e["kind"], "connection");
  EXPECT_TRUE(e["file"].is_null()) << r.out;
  EXPECT_TRUE(e["line"].is_null()) << r.out;
  EXPECT_NE(e["message"].get<std::string>().find("http://127.0.0.1:1"), std::string::npos);
}

// Every command that reads an input, given a bad one with --json: exit status 1, exactly one
// document on stdout with the one "error" object (kb check keeps its report around it), the
// human message on stderr, and a message that does not repeat the file and line it names.
TEST(JsonErrors, EveryCommandFailsWithTheOneDocument) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-json-every-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "scenarios");
  const auto ttl = (dir / "bad.ttl").string();
  std::ofstream(ttl) << "@prefix x: <http://x/> .\nx:a x:b .\n";
  const auto tree = (dir / "bad.xml").string();
  std::ofstream(tree) << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\">\n"
                         "    <NoSuchNode/>\n  </BehaviorTree>\n</root>\n";
  const auto world = (dir / "bad.yaml").string();
  std::ofstream(world) << "airet_world: 1\nsmell: fresh\n";
  const auto model = (dir / "bad.json").string();
  std::ofstream(model) << "{\"A\": [[[1.0]]], \"B\": 3}\n";
  std::ofstream(dir / "scenarios" / "x.yaml") << "id: X\nbogus: 1\n";
  struct Case {
    std::vector<std::string> args;
    std::string kind, file;
    int line;  // 0: no line
  };
  const std::vector<Case> cases = {
      {{"reason", "--kb", ttl, "--robot", "R", "--task", "pick", "--object", "O"},
       "knowledge",
       ttl,
       2},
      {{"bt", "run", tree}, "tree", tree, 3},
      {{"bt", "check", tree}, "tree", tree, 3},
      {{"kb", "check", "--no-dl", "--kb", ttl}, "knowledge", ttl, 2},
      {{"kb", "show", "--kb", ttl, "X"}, "knowledge", ttl, 2},
      {{"kb", "set", "--kb", ttl, "X", "x:b", "1"}, "knowledge", ttl, 2},
      {{"kb", "stats", "--kb", ttl}, "knowledge", ttl, 2},
      {{"sim", "check", world}, "world", world, 2},
      {{"sim", "run", world, "--skill", "pick"}, "world", world, 2},
      {{"run", "--tree", source_path("trees/pick.xml").string(), "--world", world, "--mode",
        "baseline"},
       "world",
       world,
       2},
      {{"cases", "--scenarios", (dir / "scenarios").string()},
       "scenario",
       (dir / "scenarios" / "x.yaml").string(),
       2},
      {{"aif", "--model", model}, "model", model, 0},
  };
  for (const auto& c : cases) {
    auto args = c.args;
    args.push_back("--json");
    const auto r = run_cli(args);
    SCOPED_TRACE(c.args[0] + " " + c.args[1]);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_FALSE(r.err.empty()) << "no message on stderr";
    const auto e = error_of(r);
    EXPECT_EQ(e["kind"], c.kind) << r.out;
    EXPECT_EQ(e["file"], c.file) << r.out;
    if (c.line > 0)
      EXPECT_EQ(e["line"], c.line) << r.out;
    else
      EXPECT_TRUE(e["line"].is_null()) << r.out;
    EXPECT_NE(e["message"].get<std::string>().rfind(c.file, 0), 0U)
        << "the message repeats the file: " << r.out;
  }
  std::filesystem::remove_all(dir);
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// The last resort: memory runs out (here under a 150 MB address-space limit) and the CLI says so.
TEST(JsonErrors, OutOfMemoryIsAClearMessage) {
  const auto model = std::filesystem::temp_directory_path() /
                     ("airet-oom-" + std::to_string(::getpid()) + ".json");
  // 2^20 policies of 20 steps: inside the policy bound, but over 1 GB to enumerate.
  std::ofstream(model) << R"({"A": [[[1.0]]], "B": [[[[1.0, 1.0]]]], "obs": [[0]],
                              "params": {"policy_len": 20}})";
  const std::string command = "ulimit -v 150000; exec " + airet::testing::shell_quote(AIRET_CLI) +
                              " aif --json --model " + airet::testing::shell_quote(model.string()) +
                              " 2>&1";
  FILE* pipe = ::popen(("sh -c " + airet::testing::shell_quote(command)).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  std::filesystem::remove(model);
  EXPECT_EQ(WEXITSTATUS(status), 1) << out;
  EXPECT_NE(out.find("airet: out of memory"), std::string::npos) << out;
  EXPECT_NE(out.find("\"kind\": \"out_of_memory\""), std::string::npos) << out;
}
#endif

}  // namespace
