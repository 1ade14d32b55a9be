// Compiling MJCF text into an mjModel/mjData pair.
#include "bioaware/physics/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <cstring>

#include "bioaware/core/error.hpp"
#include "bioaware/kinematics/mjcf.hpp"

namespace bioaware::physics {

MujocoModel::MujocoModel(const std::string& xml, const std::string& source) {
  kinematics::installMujocoHandlers();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(xml.size())) != 0) {
    throw InputError(source, "MuJoCo's virtual file system refused the scene");
  }
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML("scene.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m_) throw InputError(source, std::string("MuJoCo refused the scene: ") + error);
  d_ = mj_makeData(m_);
  if (!d_) {
    mj_deleteModel(m_);
    throw InputError(source, "MuJoCo could not allocate the scene's data");
  }
}

MujocoModel::~MujocoModel() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoModel::id(int type, const std::string& name, const std::string& what) const {
  const int i = mj_name2id(m_, type, name.c_str());
  if (i < 0) throw InputError(what, "no '" + name + "' in the MuJoCo scene");
  return i;
}

}  // namespace bioaware::physics
