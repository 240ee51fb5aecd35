#include "robot/figure_bounds.hpp"

namespace spotkick::robot {

namespace {

// Half extents of SHAPE along its own axes.
Eigen::Vector3d half_extents(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::box:
      return 0.5 * shape.size;
    case ShapeType::cylinder:  // size = (radius, radius, length), axis z
      return {shape.size.x(), shape.size.x(), 0.5 * shape.size.z()};
    case ShapeType::sphere:
      return Eigen::Vector3d::Constant(shape.size.x());
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

Eigen::AlignedBox3d visual_bounds(const RobotModel& model,
                                  const std::vector<Eigen::Isometry3d>& frame_from_link) {
  Eigen::AlignedBox3d box;  // empty
  for (size_t i = 0; i < model.links().size(); ++i) {
    for (const Shape& v : model.links()[i].visuals) {
      const Eigen::Isometry3d pose = frame_from_link[i] * v.link_from_shape;
      // The rotated box's extent along each frame axis: |R| times the half extents.
      const Eigen::Vector3d reach = pose.linear().cwiseAbs() * half_extents(v);
      box.extend(pose.translation() - reach);
      box.extend(pose.translation() + reach);
    }
  }
  return box;
}

}  // namespace spotkick::robot
