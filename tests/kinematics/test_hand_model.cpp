// Hand model files: THE First Hand loads as the thesis describes it, and every kind of bad
// field is refused with a message that names it.
#include "bioaware/kinematics/hand_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "hand_fixture.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;

namespace {

std::string modelText() {
  std::ifstream in(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/the_first_hand.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The model text with the first match of `pattern` replaced.
std::string edited(const std::string& pattern, const std::string& replacement) {
  const std::string text = modelText();
  std::string out = std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern not found: " << pattern;
  return out;
}

}  // namespace

TEST(HandModel, TheFirstHandHasTheThesisStructure) {
  const HandModel& h = test::theFirstHand();
  ASSERT_EQ(h.fingers.size(), 5u);
  const std::vector<std::string> names{"thumb", "index", "medium", "ring", "little"};
  const std::vector<int> joints{4, 4, 3, 4, 5}, dofs{4, 3, 2, 3, 4};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(h.fingers[i].name, names[i]);
    EXPECT_EQ(h.fingers[i].joints(), joints[i]);
    EXPECT_EQ(h.fingers[i].dofs(), dofs[i]);
  }
  EXPECT_EQ(h.nq, 20);
  EXPECT_EQ(h.nu, 16);
  EXPECT_NEAR(h.servo.range_rad, M_PI, 1e-15);
  EXPECT_NEAR(h.servo.speed_rad_per_s, M_PI / 3, 1e-15);
  // (1.21): the index's last row couples the distal joint to the intermediate one.
  EXPECT_NEAR(h.fingers[1].S(3, 2), 2.0 / 3.0, 1e-15);
  // Table 1.1 row 2: θ = π/2 + θ2; table 1.5 row 1: θ = π + θ1.
  EXPECT_NEAR(h.fingers[0].dh[1].theta_offset_rad, M_PI / 2, 1e-15);
  EXPECT_NEAR(h.fingers[4].dh[0].theta_offset_rad, M_PI, 1e-15);
  EXPECT_EQ(h.fingerIndex("ring"), 3);
  const Eigen::VectorXd q = h.jointsFromDofs(Eigen::VectorXd::Ones(16));
  EXPECT_NEAR(q[7], 2.0 / 3.0, 1e-15);  // index distal = k · 1
}

TEST(HandModel, BadFieldsAreNamed) {
  const std::string src = "hand.yaml";
  struct Case {
    std::string pattern, replacement, field, detail;
  };
  const std::vector<Case> cases = {
      {"  range_deg: 180\n", "", "hand.yaml: servo.range_deg", "missing"},
      {"range_deg: 180", "range_deg: wide", "servo.range_deg", "'wide'"},
      {"speed_deg_per_s: 60", "speed_deg_per_s: .nan", "servo.speed_deg_per_s", "finite"},
      {"pulley_radius_m: \\[0.005, 0.005, 0.005, 0.005\\]", "pulley_radius_m: [0.005, -0.005, 0.005, 0.005]",
       "fingers[0].tendons.pulley_radius_m[1]", "positive"},
      {"a1_m: 0.004", "a1_m: -0.004", "fingers[0].tendons.joints[2].a1_m", "positive"},
      {"joint_limits_deg: \\[\\[0, 30\\]", "joint_limits_deg: [[40, 30]", "fingers[0].joint_limits_deg[0]", "exceeds"},
      {"dof_limits_deg: \\[\\[0, 30\\], \\[0, 70\\], \\[0, 95\\], \\[0, 90\\]\\]",
       "dof_limits_deg: [[0, 30], [0, 70], [0, 95], [0, 120]]", "fingers[0].synergy[3]", "outside its joint_limits_deg"},
      {"a_m: 0.0504", "a_m: [1, 2]", "fingers[1].dh[1].a_m", "a sequence"},
      {"type: flexion", "type: elastic", "fingers[0].tendons.joints[2].type", "'elastic'"},
      {"sign: 1", "sign: 2", "fingers[0].tendons.joints[0].sign", "1 or -1"},
      {"synergy: \\[\\[1, 0\\], \\[0, 1\\], \\[0, 0.6666666666666666\\]\\]", "synergy: [[1, 0], [0, 1]]",
       "fingers[2].synergy", "expected 3 rows"},
      {"name: ring", "name: index", "fingers[3].name", "duplicate"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pattern);
    test::expectInputError([&] { parseHandModel(edited(c.pattern, c.replacement), src); }, c.field, c.detail);
  }
  test::expectInputError([] { loadHandModel("/no/such/hand.yaml"); }, "/no/such/hand.yaml", "cannot open");
}

TEST(HandModel, PosesOutsideTheLimitsAreListed) {
  const HandModel m = loadHandModel(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/the_first_hand.yaml");
  EXPECT_TRUE(dofsOutsideLimits(m, m.restDofs()).empty());
  EXPECT_TRUE(jointsOutsideLimits(m, m.jointsFromDofs(m.restDofs())).empty());
  Eigen::VectorXd sigma = m.restDofs();
  sigma[0] = 100.0;                 // `kinematics fk --q 100,...`: far beyond any joint
  sigma[m.nu - 1] = -100.0;
  const auto out = dofsOutsideLimits(m, sigma);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].index, 0);
  EXPECT_EQ(out[0].finger, m.fingers.front().name);
  EXPECT_EQ(out[0].local, 0);
  EXPECT_EQ(out[0].value_rad, 100.0);
  EXPECT_EQ(out[0].hi_rad, m.fingers.front().dof_limits_rad(0, 1));
  EXPECT_EQ(out[1].index, m.nu - 1);
  EXPECT_EQ(out[1].finger, m.fingers.back().name);
  // On the limit is inside (the tendon maps accept it too); NaN is outside.
  sigma = m.restDofs();
  sigma[0] = m.fingers.front().dof_limits_rad(0, 1);
  EXPECT_TRUE(dofsOutsideLimits(m, sigma).empty());
  sigma[0] = std::nan("");
  EXPECT_EQ(dofsOutsideLimits(m, sigma).size(), 1u);
  Eigen::VectorXd q = m.jointsFromDofs(m.restDofs());
  q[3] = 10.0;
  ASSERT_EQ(jointsOutsideLimits(m, q).size(), 1u);
  EXPECT_EQ(jointsOutsideLimits(m, q)[0].index, 3);
  test::expectInputError([&] { dofsOutsideLimits(m, Eigen::VectorXd::Zero(3)); }, "q", "expected 16");
}

TEST(HandModel, UnknownKeysAreRefusedWithTheClosestKnownOne) {
  // A misspelt optional or required key of any block: named, with the key it resembles.
  test::expectInputError([] { parseHandModel(edited("servo:", "srevo: {model: x, range_deg: 1, speed_deg_per_s: 1}\nservo:"), "h.yaml"); },
                         "h.yaml: srevo", "did you mean servo?");
  test::expectInputError([] { parseHandModel(edited("name: THE First Hand", "name: THE First Hand\nnmae: x"), "h.yaml"); },
                         "h.yaml: nmae", "did you mean name?");
  // The SoftHand's file is a hand as well: its own block is known.
  EXPECT_NO_THROW(loadHandModel(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/pisa_iit_softhand.yaml"));
}
