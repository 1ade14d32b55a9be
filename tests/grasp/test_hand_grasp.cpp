// Contacts on THE First Hand: J̃ against finite differences of the contact points and the
// kinematics module's fingertip Jacobian; Ω against the Hessian of fᵀp(q).
#include <gtest/gtest.h>

#include "bioaware/grasp/hand_grasp.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::expectInputError;
using bioaware::test::matricesNear;
namespace kin = bioaware::kinematics;

class HandGraspTest : public ::testing::Test {
 protected:
  kin::HandModel model = kin::loadHandModel(BIOAWARE_SOURCE_DIR "/models/hands/the_first_hand.yaml");
  Eigen::VectorXd q = model.jointsFromDofs(Eigen::VectorXd::LinSpaced(model.nu, 0.1, 0.5));
  std::vector<ContactSpec> specs() const {
    ContactSpec a{"thumb", ContactType::HardFinger};
    ContactSpec b{"index", ContactType::SoftFinger};
    ContactSpec c{"medium", ContactType::HardFinger, 1};  // on the proximal phalanx
    c.point_m = Eigen::Vector3d(0.0, 0.0, 0.0);
    return {a, b, c};
  }
};

TEST_F(HandGraspTest, ContactJacobianMatchesFiniteDifferencesAndTheFingertipJacobian) {
  auto s = specs();
  // Put the medium contact at a point on its proximal link: 2 cm along from the joint.
  kin::FingerData md(model.fingers[2]);
  kin::fingerForwardKinematics(model.fingers[2], md, q.segment(model.fingers[2].joint_offset, model.fingers[2].joints()));
  s[2].point_m = md.frames[1].p + 0.4 * (md.frames[0].p - md.frames[1].p) + 0.003 * md.frames[1].R.col(1);
  const HandGrasp g = buildHandGrasp(model, q, s, std::nullopt);
  ASSERT_EQ(g.J.rows(), 3 + 4 + 3);
  ASSERT_EQ(g.J.cols(), model.nq);
  const double h = 1e-6;
  for (int k = 0; k < model.nq; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp(k) += h;
    qm(k) -= h;
    const Eigen::MatrixXd dP = (contactPoints(model, g, qp) - contactPoints(model, g, qm)) / (2 * h);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(matricesNear(g.J_tilde.block(6 * i, k, 3, 1), dP.col(i), 1e-8)) << "contact " << i << " joint " << k;
    }
  }
  // The tip contacts' J̃ equal the kinematics module's geometric Jacobian.
  kin::HandData hd(model);
  kin::handForwardKinematics(model, hd, q);
  for (int i = 0; i < 2; ++i) {
    const kin::Finger& f = model.fingers[static_cast<std::size_t>(g.finger[static_cast<std::size_t>(i)])];
    EXPECT_TRUE(matricesNear(g.J_tilde.block(6 * i, f.joint_offset, 6, f.joints()),
                             Eigen::MatrixXd(hd.fingers[static_cast<std::size_t>(g.finger[static_cast<std::size_t>(i)])].J),
                             1e-12));
  }
  // Default normals point at the centroid of the contacts.
  EXPECT_NEAR(g.contacts[0].normal.dot((g.object_center - g.contacts[0].p_PC).normalized()), 1.0, 1e-12);
}

TEST_F(HandGraspTest, OmegaIsTheHessianOfTheContactPotential) {
  auto s = specs();
  s[1].type = ContactType::HardFinger;
  s[2].point_m.reset();
  const HandGrasp g = buildHandGrasp(model, q, s, std::nullopt);
  Eigen::VectorXd f(9);
  f << 1.0, -2.0, 3.0, 0.5, 1.5, -1.0, 2.0, 0.0, 1.0;
  const Eigen::MatrixXd Omega = preloadOmega(model, g, q, f);
  // Jᵀf = ∂(fᵀ p(q))/∂q for points fixed on the links, so Ω = ∂²(fᵀp)/∂q².
  auto potential = [&](const Eigen::VectorXd& qq) {
    const Eigen::MatrixXd P = contactPoints(model, g, qq);
    return f.segment<3>(0).dot(P.col(0)) + f.segment<3>(3).dot(P.col(1)) + f.segment<3>(6).dot(P.col(2));
  };
  const double h = 1e-4;
  for (int a = 0; a < model.nq; a += 3) {
    for (int b = 0; b < model.nq; b += 2) {
      Eigen::VectorXd qpp = q, qpm = q, qmp = q, qmm = q;
      qpp(a) += h; qpp(b) += h;
      qpm(a) += h; qpm(b) -= h;
      qmp(a) -= h; qmp(b) += h;
      qmm(a) -= h; qmm(b) -= h;
      const double hess = (potential(qpp) - potential(qpm) - potential(qmp) + potential(qmm)) / (4 * h * h);
      EXPECT_NEAR(Omega(a, b), hess, 1e-5) << a << "," << b;
    }
  }
  EXPECT_TRUE(matricesNear(Omega, Omega.transpose(), 1e-7));
}

TEST_F(HandGraspTest, BadContactsNameTheField) {
  auto s = specs();
  s[1].finger = "pinky";
  expectInputError([&] { buildHandGrasp(model, q, s, std::nullopt); }, "contacts[1].finger", "pinky");
  s = specs();
  s[0].link = 9;
  expectInputError([&] { buildHandGrasp(model, q, s, std::nullopt); }, "contacts[0].link", "1..4");
  expectInputError([&] { buildHandGrasp(model, q.head(5), specs(), std::nullopt); }, "q_joints_rad", "expected 20");
  s = specs();
  s[0].normal = Eigen::Vector3d::Zero();
  expectInputError([&] { buildHandGrasp(model, q, s, std::nullopt); }, "contacts[0].normal", "non-zero");
}

}  // namespace
}  // namespace bioaware::grasp
