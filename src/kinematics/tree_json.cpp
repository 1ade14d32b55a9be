// Kinematic trees and link poses as JSON.
#include "bioaware/kinematics/tree_json.hpp"

namespace bioaware::kinematics {

Json treeDescriptionJson(const KinematicTree& tree) {
  Json links = Json::array();
  for (const TreeLink& l : tree.links) {
    Json entry = {{"name", l.name}, {"parent", l.parent < 0 ? Json() : Json(tree.links[static_cast<std::size_t>(l.parent)].name)}};
    if (l.parent >= 0) {
      const TreeJoint& j = l.joint;
      entry["joint"] = j.name;
      entry["type"] = toString(j.type);
      entry["origin"] = matrixToJson(j.X_PJ.matrix());
      entry["axis"] = toJson(j.axis);
      entry["limits"] = j.limited ? Json::array({j.lower_SI, j.upper_SI}) : Json::array({Json(), Json()});
      entry["mimic"] = j.isMimic() ? Json{{"joint", j.mimic_of}, {"multiplier", j.multiplier}, {"offset", j.offset_SI}} : Json();
      entry["stiffness"] = j.stiffness_SI;
      entry["damping"] = j.damping_SI;
    }
    entry["mass_kg"] = l.inertia.mass_kg;
    links.push_back(entry);
  }
  Json tendons = Json::array();
  for (const FixedTendon& t : tree.tendons) {
    Json c = Json::object();
    for (std::size_t k = 0; k < t.links.size(); ++k) c[tree.links[static_cast<std::size_t>(t.links[k])].joint.name] = t.coefficients[k];
    tendons.push_back({{"name", t.name}, {"coefficients", c}, {"R_per_coordinate", toJson(tree.tendonMatrixRow(t).transpose())}});
  }
  return {{"name", tree.name},
          {"joint_names", tree.jointNames()},
          {"inputs", tree.inputs()},
          {"joint_limits", matrixToJson(tree.coordinateLimits())},
          {"links", links},
          {"synergy", tree.S.size() == 0 ? Json() : matrixToJson(tree.S)},
          {"tendons", tendons}};
}

Json linkPosesJson(const KinematicTree& tree, const TreeData& data) {
  Json out = Json::object();
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    out[tree.links[i].name] = {{"position_m", toJson(data.X[i].p)}, {"rotation", matrixToJson(data.X[i].R)}};
  }
  return out;
}

Json jointValuesJson(const KinematicTree& tree, const TreeData& data) {
  Json out = Json::object();
  for (std::size_t i = 1; i < tree.links.size(); ++i) {
    if (tree.links[i].joint.isMoving()) out[tree.links[i].joint.name] = data.value[i];
  }
  return out;
}

Json treeShapesJson(const KinematicTree& tree) {
  Json capsules = Json::array(), boxes = Json::array();
  for (const TreeLink& l : tree.links) {
    for (const LinkCapsule& c : l.capsules) {
      capsules.push_back({{"link", l.name}, {"from_m", toJson(c.from_m)}, {"to_m", toJson(c.to_m)}, {"radius_m", c.radius_m}});
    }
    for (const LinkBox& b : l.boxes) {
      boxes.push_back({{"link", l.name}, {"center_m", toJson(b.center_m)}, {"half_size_m", toJson(b.half_size_m)}, {"rotation", matrixToJson(b.R)}});
    }
  }
  return {{"capsules", capsules}, {"boxes", boxes}};
}

}  // namespace bioaware::kinematics
