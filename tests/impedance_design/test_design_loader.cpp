// The design file reader (impedance_design/design_loader.h): what it accepts, and errors that
// name the file, the JSON pointer and the rule.
#include <gtest/gtest.h>

#include "common/error.h"
#include "design_fixture.h"
#include "impedance_design/environment_cases.h"

namespace hic::impedance_design {
namespace {

using testing::force_design;
using testing::parse;

std::string error_of(const nlohmann::json& doc) {
  try {
    parse(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DesignLoader, ReadsTheForceDesign) {
  const DesignSpec spec = parse(force_design());
  EXPECT_EQ(spec.stage, "press");
  EXPECT_EQ(spec.axis, 1);
  EXPECT_DOUBLE_EQ(spec.sample_rate, 1000.0);  // the scenario's
  ASSERT_EQ(spec.free.size(), 2u);
  EXPECT_EQ(spec.free[1].spacing, Spacing::Logarithmic);
  const auto envs = environment_cases(spec);
  ASSERT_EQ(envs.size(), 3u);
  EXPECT_EQ(envs[0].label, "k=500");
  EXPECT_EQ(envs[2].label, "k=50000");
  // Ze = m s + b + k/s with k = 50000 at s = 1: 0.2 + 20 + 50000.
  EXPECT_NEAR(envs[2].Ze(1.0).real(), 50020.2, 1e-9);
}

TEST(DesignLoader, CornersOfTwoRangesAreFour) {
  auto doc = force_design();
  doc["environment"] = nlohmann::json::parse(
      R"({"parameters": [{"name": "k", "logspace": [500, 50000, 9]},
                         {"name": "b", "linspace": [5, 40, 7]}]})");
  EXPECT_EQ(environment_cases(parse(doc)).size(), 4u);
  doc["environment"]["sampling"] = "grid";
  EXPECT_EQ(environment_cases(parse(doc)).size(), 63u);
}

TEST(DesignLoader, ErrorsArePlaced) {
  auto doc = force_design();
  doc["objectiv"] = 1;
  EXPECT_NE(error_of(doc).find("did you mean 'objective'"), std::string::npos) << error_of(doc);

  doc = force_design();
  doc["name"] = "../up";
  EXPECT_NE(error_of(doc).find("/name: a design name is at most 100"), std::string::npos)
      << error_of(doc);

  doc = force_design();
  doc["stage"] = "pres";
  EXPECT_NE(error_of(doc).find("design.json: /stage: the scenario has no stage 'pres'"),
            std::string::npos) << error_of(doc);

  doc = force_design();
  doc["free"][1]["name"] = "k";
  EXPECT_NE(error_of(doc).find("/free/1/name: the axis's Zm 'M*s + B' does not read 'k'"),
            std::string::npos) << error_of(doc);

  doc = force_design();
  doc["free"][0]["name"] = "Bx";
  EXPECT_NE(error_of(doc).find("/free/0/name: the scenario has no parameter 'Bx'"),
            std::string::npos) << error_of(doc);

  doc = force_design();
  doc["free"][0]["linspace"] = {400, 5, 10};
  EXPECT_NE(error_of(doc).find("/free/0/linspace: expected low < high"), std::string::npos)
      << error_of(doc);

  doc = force_design();
  doc["free"].erase(1);
  EXPECT_NE(error_of(doc).find("/free: expected 2 to 8 free parameters"), std::string::npos)
      << error_of(doc);

  doc = force_design();
  doc["environment"]["impedances"] = {"m*s + b + k/s"};
  EXPECT_NE(error_of(doc).find("/environment: give exactly one of"), std::string::npos)
      << error_of(doc);

  doc = force_design();
  doc["constraints"]["spectral_radius_margin"] = 1.5;
  EXPECT_NE(error_of(doc).find("/constraints/spectral_radius_margin"), std::string::npos)
      << error_of(doc);

  doc = force_design();
  doc["environment"] = nlohmann::json::parse(R"({"impedances": ["b + k/s +"]})");
  EXPECT_NE(error_of(doc).find("/environment/impedances/0"), std::string::npos) << error_of(doc);
}

// More than two free parameters: the optimiser searches them, the chart's grid the first two.
TEST(DesignLoader, ThreeFreeParametersAreOptimized) {
  auto doc = testing::position_design_three();
  const DesignSpec spec = parse(doc);
  ASSERT_EQ(spec.free.size(), 3u);
  EXPECT_EQ(spec.search.method, SearchSpec::Method::Optimize);
  EXPECT_EQ(spec.free[2].points, 0);
  EXPECT_EQ(spec.free[2].spacing, Spacing::Logarithmic);
  EXPECT_EQ(spec.search.evaluations, SearchSpec{}.evaluations);

  doc["search"] = nlohmann::json::parse(R"({"method": "grid"})");
  EXPECT_NE(error_of(doc).find("/search/method: a grid searches the chart's two axes only"),
            std::string::npos) << error_of(doc);

  doc = testing::position_design_three();
  doc["free"][2]["logspace"] = {0.2, 5, 10};
  EXPECT_NE(error_of(doc).find("/free/2/logspace: expected [low, high]"), std::string::npos)
      << error_of(doc);

  doc = testing::position_design_three();
  doc["free"][2]["name"] = "B";
  EXPECT_NE(error_of(doc).find("/free/2: 'B' is free twice"), std::string::npos) << error_of(doc);

  doc = testing::position_design_three();
  doc["search"] = nlohmann::json::parse(R"({"evaluations": 5})");
  EXPECT_NE(error_of(doc).find("/search/evaluations"), std::string::npos) << error_of(doc);

  doc = testing::position_design_three();
  doc["search"] = nlohmann::json::parse(R"({"tolerance": 0.5})");
  EXPECT_NE(error_of(doc).find("/search/tolerance: the relative tolerance is in (0, 0.1)"),
            std::string::npos) << error_of(doc);

  doc = testing::position_design_three();
  for (int i = 0; i < 6; ++i) doc["free"].push_back(doc["free"][2]);
  EXPECT_NE(error_of(doc).find("/free: expected 2 to 8 free parameters"), std::string::npos)
      << error_of(doc);
}

TEST(DesignLoader, TheOptimizerIsAskedForOrNot) {
  auto doc = force_design();
  EXPECT_EQ(parse(doc).search.method, SearchSpec::Method::Grid);
  doc["search"] = nlohmann::json::parse(R"({"method": "optimize", "evaluations": 500})");
  const DesignSpec spec = parse(doc);
  EXPECT_EQ(spec.search.method, SearchSpec::Method::Optimize);
  EXPECT_EQ(spec.search.evaluations, 500);
  doc["search"] = nlohmann::json::parse(R"({"evaluations": 500})");
  EXPECT_NE(error_of(doc).find("/search/evaluations: 'evaluations' and 'tolerance' are the "
                               "optimiser's"),
            std::string::npos) << error_of(doc);
  doc["search"] = nlohmann::json::parse(R"({"method": "anneal"})");
  EXPECT_NE(error_of(doc).find("/search/method"), std::string::npos) << error_of(doc);
}

}  // namespace
}  // namespace hic::impedance_design
