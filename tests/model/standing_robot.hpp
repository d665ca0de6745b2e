// Test fixture: the embedded Cheetah 3 on flat ground with contact of the given stiffness,
// at its nominal stand (0, -0.8, 1.6) rad with the lowest foot 2 mm above the ground.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "footfall/model/plant.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/model/terrain.hpp"

namespace footfall::model::test {

struct StandingRobot {
  std::shared_ptr<const Terrain> terrain = make_terrain(TerrainSpec{});
  ContactParams contact;
  std::unique_ptr<RobotModel> model;
  Eigen::VectorXd q0, joints_nom;  // q of the stand; its joint angles
  explicit StandingRobot(double stiffness = 1e5) {
    contact.stiffness = stiffness;
    model = std::make_unique<RobotModel>(load_quadruped(embedded_cheetah3_urdf()), ModelOptions{},
                                         terrain, contact);
    q0 = model->standing_q(Eigen::Vector3d(0.0, -0.8, 1.6), *terrain, 0.002);
    joints_nom = model->joint_angles(q0);
  }
};

}  // namespace footfall::model::test
