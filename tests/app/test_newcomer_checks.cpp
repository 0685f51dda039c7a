// Issue 17: a newcomer's mistakes are caught where they are made, with file and line and exit 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_cli.hpp"

using airet::testing::run_cli;
using airet::testing::source_path;
namespace fs = std::filesystem;

namespace {

class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("airet-newcomer-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  fs::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  fs::path path_;
};

const char* kPrefixes =
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
    "@prefix airet: <http://purl.org/airet/ontology#> .\n"
    "@prefix lab: <http://purl.org/airet/airlab#> .\n";  // the store starts at line 5

std::string tree(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n" + body +
         "</Sequence>\n</BehaviorTree>\n</root>\n";  // the body starts at line 4
}

}  // namespace

TEST(NewcomerChecks, KbCheckRefusesAServoPickOnAVacuumGripper) {
  TempDir dir;
  const auto extra =
      dir.write("extra.ttl", std::string(kPrefixes) +
                                 "lab:PickServoCylinderTiago2Left\n"
                                 "    a owl:NamedIndividual , airet:PickServoCylinder ;\n"
                                 "    airet:actionOf lab:Tiago2 ;\n"
                                 "    airet:usesArm lab:LeftArmTiago2 ;\n"
                                 "    airet:usesGripper lab:VacuumGripTiago2 ;\n"
                                 "    airet:hasPriorOverPlans lab:E_LeftArmTiago2 .\n");
  const auto r = run_cli({"kb", "check", "--no-dl", "--kb", source_path("ontology").string(),
                          "--kb", source_path("worlds/airlab").string(), "--kb", extra.string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(extra.string() + ":6: error: lab:PickServoCylinderTiago2Left is a "
                                        "airet:PickServoCylinder"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("type it airet:PickVacCylinder"), std::string::npos) << r.err;
}

TEST(NewcomerChecks, KbCheckOfTheShippedStoreIsClean) {
  const auto r = run_cli({"kb", "check", "--no-dl", "--kb", source_path("ontology").string(),
                          "--kb", source_path("worlds/airlab").string()});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(": 0 error(s)"), std::string::npos) << r.out;
}

TEST(NewcomerChecks, ABareDecimalForADoubleIsNamedAtItsLine) {
  TempDir dir;
  const auto extra =
      dir.write("extra.ttl", std::string(kPrefixes) +
                                 "lab:Jam1 a owl:NamedIndividual , airet:BoxProduct ;\n"
                                 "    airet:width 0.07 .\n");
  const auto r = run_cli(
      {"kb", "check", "--no-dl", "--kb", source_path("ontology").string(), "--kb", extra.string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(extra.string() + ":6: error: airet:width of lab:Jam1 is the xsd:decimal "
                                        "0.07 (a bare 0.07 in Turtle is one) where its range "
                                        "xsd:double is expected"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("write \"0.07\"^^xsd:double"), std::string::npos) << r.err;
}

TEST(NewcomerChecks, BtCheckNamesAWrongPredicateAndTaskAtTheirLines) {
  TempDir dir;
  const auto file = dir.write(
      "t.xml", tree("<Reason robot=\"Tiago1\" task=\"grab\" object=\"{object}\" priors=\"{p}\"/>\n"
                    "<DesiredState predicate=\"isholding\" object=\"{object}\" priors=\"{p}\"/>\n"
                    "<DesiredState predicate=\"isHolding\" side=\"middle\" priors=\"{p}\"/>\n"));
  const auto r = run_cli({"bt", "check", file.string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4: error: Reason: task=\"grab\" is not one of pick | "
                                       "place | move"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(file.string() + ":5: error: DesiredState: predicate=\"isholding\" is not "
                                       "one of isHolding | isPlacedAt | isAt | isReachable (did "
                                       "you mean \"isHolding\"?)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(":6: error: DesiredState: side=\"middle\""), std::string::npos) << r.err;
}

TEST(NewcomerChecks, BtCheckWithKnowledgeNamesAnUnknownProduct) {
  TempDir dir;
  const auto file = dir.write(
      "t.xml",
      tree("<Reason robot=\"Tiago1\" task=\"pick\" object=\"CerealBox9\" priors=\"{p}\"/>\n"
           "<IsPlacedAt object=\"CerealBox1\" target=\"Basket1\"/>\n"));
  const auto r = run_cli({"bt", "check", file.string(), "--kb", source_path("ontology").string(),
                          "--kb", source_path("worlds/airlab").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4: error: Reason: object=\"CerealBox9\" names nothing in "
                                       "the knowledge (closest: "),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find(":5:"), std::string::npos) << r.err;  // both names are known
}

TEST(NewcomerChecks, TheShippedTreesPassBtCheckWithTheirKnowledge) {
  for (const char* name :
       {"pick.xml", "pick-and-place.xml", "pick-left-then-right.xml", "stock-shelves.xml"}) {
    const auto r =
        run_cli({"bt", "check", source_path(std::string("trees/") + name).string(), "--kb",
                 source_path("ontology").string(), "--kb", source_path("worlds/airlab").string()});
    EXPECT_EQ(r.status, 0) << name << "\n" << r.out << r.err;
  }
}

TEST(NewcomerChecks, BtRunOfAnAiretTreeSaysToUseAiretRun) {
  const auto r = run_cli({"bt", "run", source_path("trees/pick.xml").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("is an Airet node"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("airet run --tree"), std::string::npos) << r.err;
}

TEST(NewcomerChecks, AiretRunRefusesABadPortBeforeAnyTrial) {
  TempDir dir;
  const auto file = dir.write(
      "t.xml",
      tree("<Reason robot=\"{robot}\" task=\"pick\" object=\"{object}\" priors=\"{p}\"/>\n"
           "<DesiredState predicate=\"isHolding\" object=\"{object}\" priors=\"{p}\"/>\n"));
  const auto r = run_cli(
      {"run", "--tree", file.string(), "--world", source_path("worlds/airlab/world.yaml").string(),
       "--kb", source_path("ontology").string(), "--kb", source_path("worlds/airlab").string(),
       "--robot", "Tiago1", "--object", "Hagelslag9"});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4: error: Reason: object=\"Hagelslag9\" (from {object}) "
                                       "names nothing in the knowledge"),
            std::string::npos)
      << r.err;
}

// `reason` on a store `kb check` refuses: an action's prior node described nowhere is named as a
// warning at its line, and the action is undecided rather than given a made-up E.
TEST(NewcomerChecks, ReasonWarnsAboutAPriorNodeDescribedNowhere) {
  TempDir dir;
  const auto extra = dir.write("extra.ttl", std::string(kPrefixes) +
                                                "lab:PickVacBoxTiago2Left airet:hasPriorOverPlans "
                                                "lab:E_Missing .\n");
  const auto r = run_cli({"reason", "--kb", source_path("ontology").string(), "--kb",
                          source_path("worlds/airlab").string(), "--kb", extra.string(), "--robot",
                          "Tiago2", "--task", "pick", "--object", "CerealBox1"});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find(extra.string() + ":5: warning: lab:E_Missing (a prior node of "
                                        "lab:PickVacBoxTiago2Left) is described nowhere"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(`airet kb check` refuses this store)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("not decidable: prior node lab:E_Missing has no sub-factors"),
            std::string::npos)
      << r.out;
}

// bt check with the knowledge names an unknown place as it names an unknown product.
TEST(NewcomerChecks, BtCheckWithKnowledgeNamesAnUnknownPlace) {
  TempDir dir;
  const auto file =
      dir.write("t.xml", tree("<IsPlacedAt object=\"CerealBox1\" target=\"Baskett1\"/>\n"));
  const auto r = run_cli({"bt", "check", file.string(), "--kb", source_path("ontology").string(),
                          "--kb", source_path("worlds/airlab").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4: error: IsPlacedAt: target=\"Baskett1\" names nothing"),
            std::string::npos)
      << r.err;
}
