// Views of the hands: link poses and objects as JSON for the report and the dashboard.
#include "bioaware/grasp/hand_view.hpp"

#include "bioaware/kinematics/hand_tree.hpp"
#include "bioaware/kinematics/tree_json.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"

namespace bioaware::grasp {

namespace kin = bioaware::kinematics;

HandView treeView(const kin::KinematicTree& tree, const Eigen::Ref<const Eigen::VectorXd>& q, std::string title) {
  kin::TreeData data(tree);
  kin::treeForwardKinematicsChecked(tree, data, q, "q");
  return {std::move(title), data.X, std::nullopt, {}};
}

HandView softHandGraspView(const SoftHandModel& model, const kin::KinematicTree& tree, const SoftHandGraspResult& grasp,
                           const CylinderObject& object, std::string title) {
  const Eigen::VectorXd q_dh = dhAngles(model, grasp.q_contact + grasp.dq);
  HandView v = treeView(tree, kin::treeCoordinatesFromHandJoints(model.hand, tree, q_dh), std::move(title));
  v.object = object;
  v.object_pose.p = object.center;
  v.object_pose.R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), object.axis.normalized()).toRotationMatrix();
  return v;
}

Json handViewJson(const kin::KinematicTree& tree, const std::vector<HandView>& views) {
  Json names = Json::array();
  for (const kin::TreeLink& l : tree.links) names.push_back(l.name);
  Json list = Json::array();
  for (const HandView& v : views) {
    Json links = Json::object();
    for (std::size_t i = 0; i < tree.links.size() && i < v.links.size(); ++i) {
      links[tree.links[i].name] = {{"position_m", toJson(v.links[i].p)}, {"rotation", matrixToJson(v.links[i].R)}};
    }
    Json object;
    if (v.object) {
      object = {{"name", v.object->name}, {"radius_m", v.object->radius_m}, {"height_m", v.object->height_m},
                {"position_m", toJson(v.object_pose.p)}, {"rotation", matrixToJson(v.object_pose.R)}};
    }
    list.push_back({{"title", v.title}, {"links", links}, {"object", object}});
  }
  return {{"hand", tree.name}, {"shapes", kin::treeShapesJson(tree)}, {"links", names}, {"views", list}};
}

}  // namespace bioaware::grasp
