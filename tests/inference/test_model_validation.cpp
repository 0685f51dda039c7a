// Every malformed model is rejected with the JSON path of the offending array.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "airet/inference/io.hpp"

using namespace airet::inference;
using nlohmann::json;

namespace {

json valid() {
  return json::parse(R"({
    "A": [[[0.9, 0.2], [0.1, 0.8]], [[[0.5,0.5],[0.5,0.5]]]],
    "B": [[[[1.0, 0.0], [0.0, 1.0]], [[0.0, 1.0], [1.0, 0.0]]]],
    "obs": [[0, 0]]
  })");
}

// Two modalities need A[1] over the single factor: fix the fixture's second modality.
json fixture() {
  json j = valid();
  j["A"][1] = json::parse("[[0.5, 0.3], [0.5, 0.7]]");
  return j;
}

std::string error_of(const json& j) {
  try {
    parse_model(j);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelValidation, FixtureIsValidAndDefaultsAreFilled) {
  const ModelFile f = parse_model(fixture());
  EXPECT_EQ(f.model.num_states, std::vector<int>{2});
  EXPECT_EQ(f.model.num_controls, std::vector<int>{2});
  EXPECT_EQ(f.model.C.size(), 2u);
  EXPECT_NEAR(f.model.D[0](0), 0.5, 1e-15);
}

TEST(ModelValidation, AColumnNotNormalised) {
  json j = fixture();
  j["A"][1] = json::parse("[[0.5, 0.3], [0.43, 0.7]]");
  EXPECT_EQ(error_of(j), "A[1][:][0]: column sums to 0.93, not 1");
}

TEST(ModelValidation, AColumnWithinPymdpToleranceIsAccepted) {
  json j = fixture();
  j["A"][1] = json::parse("[[0.5, 0.3], [0.500005, 0.7]]");
  EXPECT_EQ(error_of(j), "");
}

TEST(ModelValidation, AColumnPathHasEveryStateIndex) {
  json j = fixture();
  // Two factors: B for a second factor, A over both.
  j["B"].push_back(json::parse("[[[1.0],[0.0],[0.0]],[[0.0],[1.0],[0.0]],[[0.0],[0.0],[1.0]]]"));
  j["A"] = json::parse(R"([[[[1,1,1],[1,1,1]],[[0,0,0],[0,0,0.5]]]])");
  j["obs"] = json::parse("[[0]]");
  EXPECT_EQ(error_of(j), "A[0][:][1][2]: column sums to 1.5, not 1");
}

TEST(ModelValidation, BColumnNotNormalised) {
  json j = fixture();
  j["B"][0][1][0][1] = 0.5;  // B[0][1][0][1]: s'=1, s=0, u=1
  EXPECT_EQ(error_of(j), "B[0][:][0][1]: column sums to 0.5, not 1");
}

TEST(ModelValidation, NegativeEntry) {
  json j = fixture();
  j["A"][0] = json::parse("[[1.1, 0.2], [-0.1, 0.8]]");
  EXPECT_EQ(error_of(j), "A[0][1][0]: negative entry -0.1");
}

TEST(ModelValidation, NonFiniteEntry) {
  json j = fixture();
  j["A"][0][0][0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(j).find("A[0][0][0]: entry is not finite"), std::string::npos);
}

TEST(ModelValidation, WrongAShape) {
  json j = fixture();
  j["A"][0] = json::parse("[[0.9, 0.2, 0.0], [0.1, 0.8, 1.0]]");
  EXPECT_NE(error_of(j).find("A[0]: shape [2,3] does not match"), std::string::npos);
}

TEST(ModelValidation, RaggedArray) {
  json j = fixture();
  j["A"][0] = json::parse("[[0.9, 0.2], [0.1]]");
  EXPECT_EQ(error_of(j), "A[0][1]: has 1 entries, expected 2 (ragged array)");
}

TEST(ModelValidation, ENotOnePerPolicy) {
  json j = fixture();
  j["E"] = json::parse("[0.5, 0.3, 0.2]");
  EXPECT_EQ(error_of(j), "E: has 3 entries, expected 2 (one per policy)");
}

TEST(ModelValidation, DNotNormalisedOrWrongLength) {
  json j = fixture();
  j["D"] = json::parse("[[0.6, 0.6]]");
  EXPECT_EQ(error_of(j), "D[0]: sums to 1.2, not 1");
  j["D"] = json::parse("[[1.0]]");
  EXPECT_EQ(error_of(j), "D[0]: has 1 states, expected 2");
}

TEST(ModelValidation, CWrongLengthOrTooFewSteps) {
  json j = fixture();
  j["C"] = json::parse("[[1, 0, 0], [0, 0]]");
  EXPECT_EQ(error_of(j), "C[0]: has 3 outcomes, expected 2");
  j["C"] = json::parse("[[[1, 0], [0, 1]], [0, 0]]");
  j["params"] = {{"policy_len", 3}};
  EXPECT_EQ(error_of(j), "C[0]: has preferences for 2 steps, fewer than policy_len 3");
}

TEST(ModelValidation, PoliciesOutOfRange) {
  json j = fixture();
  j["policies"] = json::parse("[[[0]], [[2]]]");
  EXPECT_EQ(error_of(j), "policies[1][0][0]: action 2 out of range (factor has 2 controls)");
}

TEST(ModelValidation, ObservationOutOfRange) {
  json j = fixture();
  j["obs"] = json::parse("[[0, 0], [0, 5]]");
  EXPECT_EQ(error_of(j), "obs[1][1]: outcome 5 out of range (modality has 2 outcomes)");
}

TEST(ModelValidation, DirichletNegativeAndLearningWithoutPrior) {
  json j = fixture();
  j["pD"] = json::parse("[[1.0, -2.0]]");
  EXPECT_EQ(error_of(j), "pD[0][1]: negative entry -2");
  j.erase("pD");
  j["learn"] = json::parse(R"(["B"])");
  EXPECT_EQ(error_of(j), "learn: \"B\" needs pB");
}

TEST(ModelValidation, UnknownKeysAndParameterValues) {
  json j = fixture();
  j["params"] = {{"gama", 2.0}};
  EXPECT_EQ(error_of(j), "params.gama: unknown parameter");
  j["params"] = {{"sampling_mode", "partial"}};
  EXPECT_EQ(error_of(j),
            "params.sampling_mode: unknown value \"partial\" (expected one of marginal, full)");
  j["params"] = {{"policy_len", 0}};
  EXPECT_EQ(error_of(j), "params.policy_len: must be at least 1");
}

// Spaces that would not fit in memory are refused before anything is allocated for them.
TEST(ModelValidation, AJointOutcomeSpaceTooLargeIsRefusedWithItsSize) {
  json j = json::parse(R"({"B": [[[[1.0]]]], "obs": [[]]})");
  j["A"] = json::array();
  for (int m = 0; m < 20; ++m)
    j["A"].push_back(
        json::parse("[[0.1],[0.1],[0.1],[0.1],[0.1],"
                    "[0.1],[0.1],[0.1],[0.1],[0.1]]"));
  j["obs"][0] = std::vector<int>(20, 0);
  const auto e = error_of(j);
  EXPECT_NE(e.find("A: the joint outcome space 10 x 10 x"), std::string::npos) << e;
  EXPECT_NE(e.find("larger than 4194304 entries"), std::string::npos) << e;
  // The per-modality form of the information gain does not need the joint space.
  j["params"] = {{"info_gain", "per_modality"}};
  EXPECT_EQ(error_of(j), "");
}

TEST(ModelValidation, APolicySpaceTooLargeIsRefusedUnlessThePoliciesAreGiven) {
  json j = fixture();
  j["params"] = {{"policy_len", 21}};  // 2^21 policies
  EXPECT_NE(error_of(j).find("params.policy_len: the policy space (2)^21 is larger than 1048576"),
            std::string::npos)
      << error_of(j);
  j["params"] = {{"policy_len", 20}};  // 2^20: at the limit, allowed
  j["policies"] = json::parse("[[[0]], [[1]]]");
  EXPECT_EQ(error_of(j), "");
}

TEST(ModelValidation, TheAgentRefusesTheSameSpaces) {
  ModelFile f = parse_model(fixture());
  Params p = f.params;
  p.policy_len = 40;
  try {
    Agent agent(f.model, p, std::nullopt, {});
    ADD_FAILURE() << "accepted 2^40 policies";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("(2)^40"), std::string::npos) << e.what();
  }
}
