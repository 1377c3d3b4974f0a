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
  EXPECT_NE(error_of(doc).find("/free: expected two free parameters"), std::string::npos)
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

}  // namespace
}  // namespace hic::impedance_design
