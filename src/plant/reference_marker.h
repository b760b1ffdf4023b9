// The y_d marker of a 1-DoF MuJoCo model (a mocap body): moved to y_d along a slide joint's
// axis (x, as models/msd.xml lays it out), or turned to y_d about a hinge's axis (the body
// sits on the axis, its geoms hanging as the arm does at angle 0, models/pendulum.xml). One
// rule for the simulation (mujoco_plant) and the video (render/scene_view).
#pragma once

#include <mujoco/mujoco.h>

namespace ppcbed {

inline void PlaceReferenceMarker(const mjModel* model, mjData* data, int joint, int mocap, double yd) {
  if (mocap < 0) return;
  if (model->jnt_type[joint] == mjJNT_HINGE) {
    mju_axisAngle2Quat(data->mocap_quat + 4 * mocap, model->jnt_axis + 3 * joint, yd);
  } else {
    data->mocap_pos[3 * mocap] = yd;
  }
}

}  // namespace ppcbed
